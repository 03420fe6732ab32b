// The `dsem` command line: the demo runs and summarises; bad input gives one
// clear message and a non-zero exit.
#include "TestSupport.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace {

using dsem::testing::CommandResult;
using dsem::testing::runDsem;

TEST(Cli, DemoRunsAndSummarises) {
  const CommandResult r = runDsem("demo --bodies 24 --time 0.05 --threads 2");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("time step: dt ="), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ETA"), std::string::npos) << r.output;      // progress line
  EXPECT_NE(r.output.find("summary:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0 below the plate top"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("nan"), std::string::npos) << r.output;
}

TEST(Cli, BadInputIsOneClearErrorAndNonZeroExit) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"", "usage: dsem"},
      {"frobnicate", "unknown command 'frobnicate'"},
      {"demo --bogus", "unknown flag '--bogus'"},
      {"demo --bodies -3", "--bodies must be in"},
      {"demo --bodies", "--bodies needs a value"},
      {"demo --time abc", "'abc' is not a number"},
      {"demo --time -1", "--time must be in"},
      {"demo --time 1e300", "--time must be in"},
      {"demo --threads 0", "--threads must be in"},
  };
  for (const auto& c : cases) {
    const CommandResult r = runDsem(c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << " -> " << r.output;
  }
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(runDsem("--help").status, 0);
  EXPECT_EQ(runDsem("demo --help").status, 0);
  const CommandResult v = runDsem("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.output.find("dsem 0."), std::string::npos);
}

}  // namespace
