// One run per output folder (io/FolderLock, apps/OutputFolder): a second run
// on a folder in use is refused at once and changes nothing there, and the
// first run's files stay complete.
#include "TestSupport.hpp"
#include "io/FolderLock.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

namespace {

using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

TEST(FolderLock, ASecondLockOnAFolderInUseIsRefusedAndNamesTheHolder) {
  TempDir dir;
  const std::string out = dir.file("run");
  std::optional<dsem::FolderLock> first(std::in_place, out);
  try {
    dsem::FolderLock second(out);
    ADD_FAILURE() << "a second lock on a folder in use was granted";
  } catch (const dsem::FolderBusy& e) {
    EXPECT_EQ(e.holderPid, static_cast<long>(getpid()));
    EXPECT_NE(std::string(e.what()).find("'" + out + "' is in use by another dsem run (pid "), std::string::npos)
        << e.what();
  }
  first.reset();  // released with its holder
  EXPECT_NO_THROW(dsem::FolderLock again(out));
}

// `dsem ccnbd --out X` started while another run writes into X: the second
// exits 2 with the reason, and the first, stopped by Ctrl-C afterwards, leaves
// a complete set of files and no earlier-N folder.
TEST(FolderLock, ASecondRunOnTheSameFolderIsRefusedAndTheFirstCompletes) {
  TempDir dir;
  const std::string out = dir.file("run");
  const pid_t first = fork();
  ASSERT_GE(first, 0);
  if (first == 0) {
    const int log = open((dir.path / "first.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(log, 1);
    dup2(log, 2);
    execl(DSEM_BINARY, DSEM_BINARY, "ccnbd", "--material", "brisbane-tuff-eq2", "--particles", "300", "--strain-rate",
          "0.05", "--no-vtk", "--no-pictures", "--threads", "1", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // The first run holds the lock once its pid is in the lock file.
  const std::string pid = std::to_string(first) + "\n";
  for (int i = 0; i < 600 && slurp(out + "/.lock") != pid; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(slurp(out + "/.lock"), pid) << slurp(dir.file("first.log"));
  const auto second = runDsem("ccnbd --material brisbane-tuff-eq2 --particles 300 --no-vtk --quiet --out " + out);
  EXPECT_EQ(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("the output folder '" + out + "' is in use by another dsem run (pid " +
                               std::to_string(first) + ")"),
            std::string::npos)
      << second.output;
  kill(first, SIGINT);
  int raw = 0;
  ASSERT_EQ(waitpid(first, &raw, 0), first);
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 130) << slurp(dir.file("first.log"));  // interrupted, every file written
  for (const char* f : {"history.csv", "cracks.csv", "summary.json", "final.bin"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  EXPECT_FALSE(std::filesystem::exists(out + "/history.csv.tmp"));
  EXPECT_FALSE(std::filesystem::exists(out + "/earlier-1"));
  EXPECT_NE(slurp(out + "/summary.json").find("\"stop_reason\": \"interrupted"), std::string::npos)
      << slurp(out + "/summary.json");
  // A pool command locks its own top folder too.
  dsem::FolderLock held(dir.file("sweep"));
  const auto pool = runDsem("sweep --betas 0 --particles 60 --out " + dir.file("sweep"));
  EXPECT_EQ(pool.status, 2) << pool.output;
  EXPECT_NE(pool.output.find("is in use by another dsem run"), std::string::npos) << pool.output;
}

}  // namespace
