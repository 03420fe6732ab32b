// Write errors in words (io/RunOutput, io/VtkRecorder): a write that fails
// names the file and the system's reason in one line, the run exits non-zero,
// keeps the history rows it wrote completely and leaves no .tmp behind. The
// failure is real: the shell's file-size limit (ulimit -f, with SIGXFSZ
// ignored) makes the kernel refuse the write with EFBIG, as a full disk
// refuses it with ENOSPC.
#include "TestSupport.hpp"
#include "io/RunOutput.hpp"
#include "io/VtkRecorder.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <sstream>

namespace {

using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

std::vector<std::string> tmpFilesUnder(const std::string& dir) {
  std::vector<std::string> found;
  for (const auto& f : std::filesystem::recursive_directory_iterator(dir))
    if (f.path().extension() == ".tmp") found.push_back(f.path().string());
  return found;
}

TEST(WriteErrors, AFullDiskIsSaidInWords) {
  EXPECT_EQ(dsem::systemErrorText(ENOSPC), "No space left on device (errno 28)");
  // A VTK writer reports the errno it met; its own codes by their name.
  EXPECT_EQ(dsem::vtkWriterErrorText(28), "No space left on device (errno 28)");
  EXPECT_NE(dsem::vtkWriterErrorText(20007).find("(VTK error code 20007)"), std::string::npos);
}

const char* kLimited = "trap '' XFSZ; ulimit -f ";

TEST(WriteErrors, AHistoryThatCannotBeWrittenStopsTheRunAndKeepsItsCompleteRows) {
  TempDir dir;
  const std::string out = dir.file("run");
  const auto r = runDsem("ccnbd --material brisbane-tuff-eq2 --particles 300 --threads 1 --quiet --no-vtk --out " + out,
                         std::string(kLimited) + "100;");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("dsem ccnbd: error: cannot write '" + out + "/history.csv.tmp': File too large (errno 27)"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(tmpFilesUnder(out).empty());
  // The rows written so far, each one whole: 11 fields and a line end.
  const std::string history = slurp(out + "/history.csv");
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(history.back(), '\n');
  std::istringstream lines(history);
  int rows = 0;
  for (std::string line; std::getline(lines, line); ++rows) {
    int commas = 0;
    for (char c : line) commas += c == ',';
    EXPECT_EQ(commas, 10) << "row " << rows << ": " << line;
  }
  EXPECT_GT(rows, 100);
}

TEST(WriteErrors, AVtkFrameThatCannotBeWrittenIsOneLineAndVtksTraceGoesToItsLog) {
  TempDir dir;
  const std::string out = dir.file("run");
  const auto r = runDsem("ccnbd --material brisbane-tuff-eq2 --particles 300 --threads 1 --quiet --out " + out,
                         std::string(kLimited) + "15;");
  EXPECT_EQ(r.status, 1) << r.output;
  const std::string line = "dsem ccnbd: error: VtkRecorder: cannot write '" + out +
                           "/vtk/particles_000000000.vtu.tmp': File too large (errno 27) (VTK's own report: " + out +
                           "/vtk/vtk.log)\n";
  EXPECT_EQ(r.output.substr(r.output.size() - std::min(r.output.size(), line.size())), line) << r.output;
  EXPECT_EQ(r.output.find("vtkExecutive"), std::string::npos) << r.output;  // no trace on the terminal
  EXPECT_NE(slurp(out + "/vtk/vtk.log").find("vtkXMLUnstructuredGridWriter"), std::string::npos);
  EXPECT_TRUE(tmpFilesUnder(out).empty());
}

}  // namespace
