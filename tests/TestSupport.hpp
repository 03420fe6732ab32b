#pragma once
// Helpers shared by the tests: run the `dsem` binary and capture its output,
// a scratch directory removed at the end of a test, a whole file as a string.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace dsem::testing {

struct CommandResult {
  int status;          // exit status, -1 when the command did not exit normally
  std::string output;  // stdout and stderr together
};

// Runs `dsem ARGS` through the shell (ARGS may hold shell syntax), with the
// environment assignments `env` ("NAME=value ...") in front.
inline CommandResult runDsem(const std::string& args, const std::string& env = "") {
  const std::string cmd = env + " " + std::string(DSEM_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  CommandResult r{-1, ""};
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  // A shell reports its child's death by SIGABRT, SIGKILL or SIGSEGV as 128 +
  // the signal (dsem's own 130 after Ctrl-C is a normal exit).
  if (r.status == 134 || r.status == 137 || r.status == 139) r.status = -1;
  return r;
}

// A fresh directory per test, removed at the end even when the test fails.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "dsem-test-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace dsem::testing
