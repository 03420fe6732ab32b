// The `dsem` command line: the demo runs and summarises; bad input gives one
// clear message and a non-zero exit.
#include "TestSupport.hpp"
#include "scene/HugePages.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

namespace {

using dsem::testing::CommandResult;
using dsem::testing::runDsem;

TEST(Cli, DemoRunsAndSummarises) {
  const CommandResult r = runDsem("demo --bodies 24 --time 0.05 --threads 2");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("time step: dt ="), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ETA"), std::string::npos) << r.output;  // progress line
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

// The tunable dsem adds to GLIBC_TUNABLES before it starts itself again
// (scene/HugePages.hpp): added to what is there, never over a choice made.
TEST(HugePages, TheTunableIsAddedToWhatIsSetAndNeverOverridden) {
  EXPECT_EQ(dsem::hugePageTunables(nullptr), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(dsem::hugePageTunables(""), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(dsem::hugePageTunables("glibc.malloc.check=3"), "glibc.malloc.check=3:glibc.malloc.hugetlb=1");
  EXPECT_EQ(dsem::hugePageTunables("glibc.malloc.hugetlb=0"), "");
  EXPECT_EQ(dsem::hugePageTunables("glibc.malloc.check=3:glibc.malloc.hugetlb=1"), "");
}

// dsem asks for huge pages by starting itself again with the tunable, unless
// DSEM_HUGE_PAGES=0; where the pages live changes no number of a run.
TEST(HugePages, DsemRequestsThemAndTheyChangeNoNumber) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "a sanitizer build has its own allocator and does not ask";
#endif
  if (dsem::hugePageMode() != "madvise") GTEST_SKIP() << "the kernel's huge-page mode is not madvise";
  dsem::testing::TempDir dir;
  const std::string args = "ccnbd --material brisbane-tuff-eq2 --particles 150 --until-load 1kN --no-vtk --no-pictures --quiet --threads 2 --out ";
  const std::string clean = "env -u GLIBC_TUNABLES -u DSEM_HUGE_PAGES_STARTED -u LD_PRELOAD";
  const CommandResult with = runDsem(args + dir.file("with"), clean + " -u DSEM_HUGE_PAGES");
  const CommandResult without = runDsem(args + dir.file("without"), clean + " DSEM_HUGE_PAGES=0");
  ASSERT_EQ(with.status, 0) << with.output;
  ASSERT_EQ(without.status, 0) << without.output;
  const std::string summaryWith = dsem::testing::slurp(dir.file("with") + "/summary.json");
  const std::string summaryWithout = dsem::testing::slurp(dir.file("without") + "/summary.json");
  EXPECT_NE(summaryWith.find("\"huge_pages\": \"requested\""), std::string::npos) << summaryWith;
  EXPECT_NE(summaryWithout.find("\"huge_pages\": \"not requested\""), std::string::npos) << summaryWithout;
  const std::string history = dsem::testing::slurp(dir.file("with") + "/history.csv");
  EXPECT_GT(history.size(), 1000u);
  EXPECT_EQ(history, dsem::testing::slurp(dir.file("without") + "/history.csv"));
  EXPECT_EQ(dsem::testing::slurp(dir.file("with") + "/cracks.csv"),
            dsem::testing::slurp(dir.file("without") + "/cracks.csv"));
}

TEST(Cli, StaticMethodRunsAPlatenTestAndRefusesBadSettings) {
  dsem::testing::TempDir dir;
  const std::string out = dir.file("static");
  const CommandResult r =
      runDsem("ccnbd --material brisbane-tuff-eq2 --particles 150 --method static --until-load 1kN --no-vtk --no-pictures --quiet --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string summary = dsem::testing::slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"method\": \"static\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"static_newton_iterations\""), std::string::npos);
  // Every body at rest, and the residual column filled in.
  const std::string history = dsem::testing::slurp(out + "/history.csv");
  EXPECT_NE(history.find("kinetic_J,unbalanced_force_N"), std::string::npos);
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"ccnbd --method implicit", "--method must be dynamic, static or hybrid"},
      {"ccnbd --method static --static-increment 0", "--static-increment must be in"},
      {"ccnbd --method hybrid --handover-ratio 2", "--handover-ratio must"},
      {"ccnbd --contact-kernels curved", "--contact-kernels must be planar or 3d"},
      {"ccnbd --edge-force-point far", "--edge-force-point must be closest or mean"},
      {"study frobnicate", "the one study is speed-accuracy"},
      {"study speed-accuracy --bogus", "unknown flag '--bogus'"},
      {"study speed-accuracy --resolutions 10", "--resolutions: whole numbers in"},
  };
  for (const auto& c : cases) {
    const CommandResult bad = runDsem(std::string(c.args) + " --out " + dir.file("bad"));
    EXPECT_EQ(bad.status, 2) << c.args;
    EXPECT_NE(bad.output.find(c.message), std::string::npos) << c.args << " -> " << bad.output;
  }
}

TEST(Cli, StudyChartsEveryKnobAgainstItsReferenceAndResumes) {
  // A tiny disc, each run to 2 kN (flags after -- go to every run), keeps it
  // short: every knob's runs, the table with one finite error per run, the
  // chart and the page; a second call reruns nothing.
  dsem::testing::TempDir dir;
  const std::string out = dir.file("study");
  const std::string args = "study speed-accuracy --material brisbane-tuff-eq2 --particles 60 --resolutions 60,100 --jobs 2 --out " + out +
                           " --docs " + dir.file("docs") + " -- --until-load 2kN";
  const CommandResult r = runDsem(args);
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = dsem::testing::slurp(out + "/study.csv");
  int rows = 0, finite = 0;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "series,value,cells,wall_s,cmod_2000N_m,peak_load_N,cmod_2000N_error,peak_error,first_break_to_notch_tip_m,"
            "stop_reason,command");
  while (std::getline(lines, line)) {
    ++rows;
    std::vector<std::string> f(1);  // fields; a quoted one may hold commas
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        f.emplace_back();
      else
        f.back() += c;
    }
    ASSERT_EQ(f.size(), 11u) << line;
    finite += !f[6].empty() ? 1 : 0;  // the CMOD error: every run reaches 2 kN
  }
  // The reference, 5 + 4 + 3 + 2 + 2 + 4 knob settings, 2 runs to 2 kN, 2 resolutions.
  EXPECT_EQ(rows, 25);
  EXPECT_EQ(finite, rows);
  EXPECT_TRUE(std::filesystem::exists(out + "/speed-accuracy.md"));
  EXPECT_NE(dsem::testing::slurp(out + "/speed-accuracy.md").find("| method | static |"), std::string::npos);
  // --docs: the repository's copy, its picture beside it under img/.
  const std::string docsPage = dsem::testing::slurp(dir.file("docs") + "/speed-accuracy.md");
  EXPECT_NE(docsPage.find("](img/speed_accuracy.png)"), std::string::npos);
  EXPECT_NE(docsPage.find("## The targets"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir.file("docs") + "/img/speed_accuracy.png"));
  // A second call finds every run finished and rewrites the same table.
  const CommandResult again = runDsem(args);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(dsem::testing::slurp(out + "/study.csv"), csv);
}

// Under the rock law (the default material) the method series is explicit
// against hybrid: the static method and the late handover are refused there,
// so the study leaves them out, and every explicit point says --method dynamic.
TEST(Cli, StudyUnderTheRockLawComparesTheHybridWithExplicitRuns) {
  dsem::testing::TempDir dir;
  const std::string out = dir.file("study");
  const CommandResult r = runDsem("study speed-accuracy --particles 200 --resolutions 200,300 --jobs 2 --out " + out +
                                  " -- --until-load 2kN --threads 1");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = dsem::testing::slurp(out + "/study.csv");
  EXPECT_EQ(csv.find("static"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("handover 0"), std::string::npos) << csv;
  EXPECT_NE(csv.find("reference,\"0.25 /s, dt 0.3, ramp 0.5 ms\",200,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("--dt-safety 0.3 --ramp-time 0.0005"), std::string::npos) << csv;  // a gentle start
  EXPECT_NE(csv.find("dsem ccnbd --particles 200 --method dynamic --strain-rate 0.25 --dt-safety 0.3"), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("method,hybrid,200,"), std::string::npos) << csv;
  int rows = 0;
  for (char c : csv) rows += c == '\n';
  EXPECT_EQ(rows, 1 + 22);  // the reference, 5 + 4 + 3 + 2 + 2 + 2 knob settings, 1 run to 2 kN, 2 resolutions
  EXPECT_NE(dsem::testing::slurp(out + "/speed-accuracy.md").find("(the default method's aim)"), std::string::npos);
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(runDsem("--help").status, 0);
  EXPECT_EQ(runDsem("demo --help").status, 0);
  const CommandResult v = runDsem("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.output.find("dsem 0."), std::string::npos);
}

}  // namespace
