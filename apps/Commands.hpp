#pragma once
// One function per `dsem` subcommand; each returns the process exit status.
#include <string>
#include <vector>

namespace dsem::cli {

using Args = std::vector<std::string>;

int demoCommand(const Args& args);

// Thrown for bad command-line input; main() prints it and exits with status 2.
struct UsageError : std::exception {
  explicit UsageError(std::string m) : message(std::move(m)) {}
  const char* what() const noexcept override { return message.c_str(); }
  std::string message;
};

// Parses a number, accepting an optional unit suffix from `units` (e.g. {"mm",1e-3}).
double parseNumber(const std::string& flag, const std::string& text);
long parseInteger(const std::string& flag, const std::string& text);

}  // namespace dsem::cli
