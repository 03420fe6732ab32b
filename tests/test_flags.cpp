// The command line's flags (apps/Flags.hpp, CLI11): CLI11's own errors become
// dsem's one-line messages, the last of a repeated flag wins while every one is
// checked, every command's help lists its flags; and summary.json, written and
// read by nlohmann-json, gives back every double bit for bit.
#include "TestSupport.hpp"
#include "apps/Flags.hpp"
#include "apps/PointRuns.hpp"
#include "io/RunOutput.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace {

using dsem::cli::UsageError;
using dsem::testing::CommandResult;
using dsem::testing::runDsem;

struct Parsed {
  double length = 0.075;
  long count = 3;
  std::string method = "dynamic";
  bool quiet = false;
  std::string file;
  std::vector<std::string> extras;
};

// Parses `args` with a small app of each kind of flag; returns the message of
// the UsageError it throws, "" when it parses.
std::string parse(const dsem::cli::Args& args, Parsed& p, bool takeExtras = false) {
  const auto app = dsem::cli::commandApp("test", "usage: dsem test [flags]", "A test app.");
  dsem::cli::quantityFlag(*app, "--length", dsem::cli::Quantity::Length, "a length", [&](double v) {
    if (!(v > 0)) throw UsageError("--length must be > 0");
    p.length = v;
  });
  dsem::cli::integerFlag(*app, "--count", "N", "a count", [&](long n) { p.count = n; });
  dsem::cli::choiceFlag(*app, "--method", {"dynamic", "static", "hybrid"}, "a method", [&](std::size_t k) {
    p.method = k == 0 ? "dynamic" : k == 1 ? "static" : "hybrid";
  });
  dsem::cli::switchFlag(*app, "--quiet", "no lines", [&] { p.quiet = true; });
  dsem::cli::textFlag(*app, "FILE", "FILE", "a file", [&](const std::string& f) { p.file = f; });
  try {
    dsem::cli::parseFlags(*app, args, "dsem test --help", takeExtras ? &p.extras : nullptr);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(FlagsCli, ValuesGoThroughTheUnitParsersAndTheLastOneWins) {
  Parsed p;
  EXPECT_EQ(parse({"--length", "75mm", "--count", "12", "--method", "static", "--quiet", "f.xml"}, p), "");
  EXPECT_EQ(p.length, 0.075);
  EXPECT_EQ(p.count, 12);
  EXPECT_EQ(p.method, "static");
  EXPECT_TRUE(p.quiet);
  EXPECT_EQ(p.file, "f.xml");
  Parsed q;
  EXPECT_EQ(parse({"--length", "1m", "--length=2cm", "--count", "-4"}, q), "");
  EXPECT_EQ(q.length, 0.02);
  EXPECT_EQ(q.count, -4);  // a negative number is a value, not a flag
  // Every value given is checked, even one a later value replaces.
  Parsed r;
  EXPECT_EQ(parse({"--length", "-1m", "--length", "2m"}, r), "--length must be > 0");
}

TEST(FlagsCli, CliErrorsBecomeOneLineMessages) {
  const struct {
    dsem::cli::Args args;
    const char* message;
  } cases[] = {
      {{"--bogus"}, "unknown flag '--bogus' (see dsem test --help)"},
      {{"--bogus", "3"}, "unknown flag '--bogus' (see dsem test --help)"},
      {{"--length"}, "--length needs a value"},
      // As before CLI11: the word after a flag is its value, even one that looks like a flag.
      {{"--length", "--quiet"}, "--length: '--quiet' is not a number"},
      {{"--length", "75kN"}, "--length: unknown unit 'kN' in '75kN' (use m, cm, mm, um)"},
      {{"--count", "2.5"}, "--count: '2.5' is not an integer"},
      {{"--method", "implicit"}, "--method must be dynamic, static or hybrid, not 'implicit'"},
      {{"a.xml", "b.xml"}, "unexpected argument 'b.xml' (see dsem test --help)"},
  };
  for (const auto& c : cases) {
    Parsed p;
    const std::string message = parse(c.args, p);
    EXPECT_EQ(message, c.message);
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  Parsed p;
  EXPECT_EQ(parse({"a.xml", "b.xml", "c.xml"}, p, true), "");
  EXPECT_EQ(p.extras, (std::vector<std::string>{"b.xml", "c.xml"}));
}

TEST(FlagsCli, EveryCommandsHelpListsItsFlagsAndExitsZero) {
  const struct {
    const char* command;
    std::vector<const char*> flags;
  } cases[] = {
      {"ccnbd", {"--beta deg", "--kn N/m", "--until-load N", "--no-vtk", "-o FILE", "(default 0.0015)"}},
      {"brazilian", {"usage: dsem brazilian", "--diameter m", "(default 0.075)"}},
      {"demo", {"--bodies N", "(default 300)", "--time s", "(default 0.4", "--seed N", "--threads N", "--quiet"}},
      {"run", {"usage: dsem run FILE", "--until-step N", "--until-load N", "--max-strain -", "--no-vtk"}},
      {"info", {"usage: dsem info FILE"}},
      {"convert", {"usage: dsem convert FROM TO"}},
      {"calibrate", {"--target KEY=AIM", "--free LIST", "--max-evaluations N", "--jobs N", "(default calibration)"}},
      {"calibrate --material brisbane-tuff-eq2",
       {"--kn-ratios LIST", "(default 0.5,1,2,4,8)", "--target BETA:CMOD", "--jobs N", "(default calibration)"}},
      {"sweep", {"--betas LIST", "--material NAME|FILE", "(default sweep)", "--vtk"}},
      {"study speed-accuracy", {"--resolutions LIST", "--beta deg", "--docs DIR", "(default study)"}},
      {"study", {"usage: dsem study speed-accuracy"}},
  };
  // The help wins over a bad value given with it, before or after.
  EXPECT_EQ(runDsem("ccnbd --particles 5 --help").status, 0);
  EXPECT_EQ(runDsem("ccnbd -h --particles 5").status, 0);
  for (const auto& c : cases) {
    const CommandResult r = runDsem(std::string(c.command) + " --help");
    EXPECT_EQ(r.status, 0) << c.command;
    for (const char* flag : c.flags) EXPECT_NE(r.output.find(flag), std::string::npos) << c.command << ": " << flag;
  }
}

TEST(FlagsCli, TheCommandsRefuseCliErrorsWithExitTwo) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"run a.xml --until-step", "dsem run: --until-step needs a value"},
      {"run a.xml b.xml", "dsem run: one scene file only ('a.xml' and 'b.xml')"},
      {"info a.xml b.xml", "dsem info: usage: dsem info FILE"},
      {"convert a.xml", "dsem convert: usage: dsem convert FROM TO"},
      {"calibrate --material brisbane-tuff-eq2 --kn-ratios 1", "dsem calibrate: --kn-ratios needs at least 2 values"},
      {"calibrate --free eps-th", "dsem calibrate: --free: 'eps-th' is not a parameter the fit can move"},
      {"sweep --bogus", "dsem sweep: unknown flag '--bogus' (see dsem sweep --help; flags for the runs go after --)"},
      {"brazilian --threads", "dsem brazilian: --threads needs a value"},
      {"ccnbd --no-vtk=false", "dsem ccnbd: --no-vtk is a switch and takes no value (not '--no-vtk=false')"},
      {"ccnbd --material=nope", "dsem ccnbd: --material 'nope': no such file"},
  };
  for (const auto& c : cases) {
    const CommandResult r = runDsem(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.output.find(c.message), 0u) << c.args << " -> " << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << c.args << " -> " << r.output;  // one line
  }
}

// Flags that set the same thing: the one given last wins, as when each flag
// was applied in the order given.
TEST(FlagsCli, TheLastOfPairedFlagsWins) {
  dsem::testing::TempDir dir;
  const std::string base = "ccnbd --material brisbane-tuff-eq2 --particles 60 --until-load 1kN --quiet --no-pictures ";
  ASSERT_EQ(runDsem(base + "--vtk-every 100000 --no-vtk --out " + dir.file("off")).status, 0);
  ASSERT_EQ(runDsem(base + "--no-vtk --vtk-every 100000 --out " + dir.file("on")).status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.file("off/scene.pvd")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("on/scene.pvd")));
  // --until-failure then --until-load: the run stops at the load.
  ASSERT_EQ(runDsem(base + "--no-vtk --until-failure --until-load 0.5kN --out " + dir.file("load")).status, 0);
  EXPECT_NE(dsem::testing::slurp(dir.file("load/summary.json")).find("\"target_load_N\": 500,"), std::string::npos);
}

TEST(RunOutput, SummaryJsonDoublesReadBackBitIdentical) {
  dsem::testing::TempDir dir;
  const std::string path = dir.file("summary.json");
  const std::vector<double> values = {0.1,     1.0 / 3,  0.075,   2.3341587655176222e-08, 1e-300, 5e-324,
                                      DBL_MAX, -DBL_MIN, -0.0,    9007199254740992.0,     1e20,   3.0,
                                      -2.0,    0.0,      123456.5};
  std::vector<std::pair<std::string, dsem::JsonValue>> fields;
  for (std::size_t k = 0; k < values.size(); ++k) fields.emplace_back("v" + std::to_string(k), values[k]);
  dsem::writeSummaryJson(path, fields);
  const auto summary = dsem::cli::readSummary(path);
  ASSERT_EQ(summary.size(), values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    const double back = dsem::cli::summaryNumber(summary, "v" + std::to_string(k));
    EXPECT_EQ(std::memcmp(&back, &values[k], sizeof back), 0) << values[k] << " read back as " << back;
  }
  // A whole number is written as %.17g wrote it, without ".0".
  const std::string text = dsem::testing::slurp(path);
  EXPECT_NE(text.find("\"v11\": 3,\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"v13\": 0,\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\"v0\": 0.1,\n"), std::string::npos) << text;
}

}  // namespace
