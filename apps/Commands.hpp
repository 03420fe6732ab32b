#pragma once
// One function per `dsem` subcommand; each returns the process exit status.
#include <memory>
#include <string>
#include <vector>

namespace dsem {
class Scene;
}

namespace dsem::cli {

using Args = std::vector<std::string>;

int demoCommand(const Args& args);
int ccnbdCommand(const Args& args);
int brazilianCommand(const Args& args);
int ucsCommand(const Args& args);
int calibrateCommand(const Args& args);
// dsem calibrate for a material of the rock law (calibrateCommand hands over to it).
int rockCalibrateCommand(const Args& args);
int sweepCommand(const Args& args);
int studyCommand(const Args& args);
int runCommand(const Args& args);
int infoCommand(const Args& args);
int convertCommand(const Args& args);

// Thrown for bad command-line input; main() prints it and exits with status 2.
struct UsageError : std::exception {
  explicit UsageError(std::string m) : message(std::move(m)) {}
  const char* what() const noexcept override { return message.c_str(); }
  std::string message;
};

// The scene a test command builds from its flags, as `-o FILE` would write it,
// not run (the Python module's dsem.ccnbd, dsem.brazilian and dsem.ucs): every
// check the command makes, its UsageError for bad input. --help, -o and the
// output flags are refused (UsageError), since nothing is run or written.
std::unique_ptr<Scene> platenTestScene(const Args& args, bool brazilian);
std::unique_ptr<Scene> ucsTestScene(const Args& args);

// Integers; quantities with units are parsed by parseQuantity (apps/Units.hpp).
long parseInteger(const std::string& flag, const std::string& text);

}  // namespace dsem::cli
