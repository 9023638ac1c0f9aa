// Earlier results survive a refused, failed or interrupted run; only a successful one replaces them.
#include "OutputFixture.hpp"

#include "fracas/Errors.hpp"
#include "output/RunDirectory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fracas::test {
namespace {
namespace fs = std::filesystem;

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A finished run whose results are <out>/result.txt holding `text`.
void completedRun(const std::string& out, const std::string& text) {
  RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm());
  if (worldComm()->getRank() == 0) writeText(run.workPath() + "/result.txt", text);
  run.commit();
}

TEST(RunDirectory, FreshRunWorksBesideTheResultsInANewDirectory) {
  SharedTempDir dir(*worldComm(), "rundir-fresh");
  const std::string out = dir.path() + "/out";
  if (worldComm()->getRank() == 0) {
    fs::create_directories(out + ".running/checkpoints");
    writeText(out + ".running/stale.txt", "from an older run");
  }
  RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm());
  EXPECT_EQ(run.workPath(), out + ".running");
  EXPECT_EQ(run.checkpointPath(), out + ".running/checkpoints");
  if (worldComm()->getRank() == 0) {
    EXPECT_TRUE(fs::is_directory(run.checkpointPath()));
    EXPECT_FALSE(fs::exists(out + ".running/stale.txt"));
    EXPECT_FALSE(fs::exists(out));  // nothing is committed yet
  }
}

TEST(RunDirectory, CommitReplacesTheOldResults) {
  SharedTempDir dir(*worldComm(), "rundir-commit");
  const std::string out = dir.path() + "/out";
  completedRun(out, "first");
  if (worldComm()->getRank() == 0) {
    EXPECT_EQ(readText(out + "/result.txt"), "first");
    EXPECT_FALSE(fs::exists(out + ".running"));
  }
  {
    RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm());
    if (worldComm()->getRank() == 0) writeText(run.workPath() + "/other.txt", "second");
    run.commit();
  }
  if (worldComm()->getRank() == 0) {
    EXPECT_FALSE(fs::exists(out + "/result.txt"));
    EXPECT_EQ(readText(out + "/other.txt"), "second");
    EXPECT_FALSE(fs::exists(out + ".running"));
    EXPECT_FALSE(fs::exists(out + ".old"));
  }
}

TEST(RunDirectory, AFailedRunLeavesTheEarlierResultsIntact) {
  SharedTempDir dir(*worldComm(), "rundir-failed");
  const std::string out = dir.path() + "/out";
  completedRun(out, "first");
  if (worldComm()->getRank() == 0) {  // an older failure, to be replaced
    fs::create_directories(out + ".failed");
    writeText(out + ".failed/older.txt", "older failure");
  }
  {
    RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm());
    if (worldComm()->getRank() == 0) writeText(run.workPath() + "/result.txt", "broken");
    run.fail();
  }
  if (worldComm()->getRank() == 0) {
    EXPECT_EQ(readText(out + "/result.txt"), "first");
    EXPECT_EQ(readText(out + ".failed/result.txt"), "broken");
    EXPECT_FALSE(fs::exists(out + ".failed/older.txt"));
    EXPECT_FALSE(fs::exists(out + ".running"));
  }
}

TEST(RunDirectory, ResumeNeedsAnInterruptedRunWithACheckpoint) {
  SharedTempDir dir(*worldComm(), "rundir-resume");
  const std::string out = dir.path() + "/out";
  try {
    RunDirectory(out, RunDirectory::Mode::Resume, *worldComm());
    FAIL() << "resumed without an interrupted run";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing to restart from in"), std::string::npos) << e.what();
  }
  {
    RunDirectory interrupted(out, RunDirectory::Mode::Fresh, *worldComm());
    if (worldComm()->getRank() == 0) writeText(interrupted.workPath() + "/fields.h5", "partial");
  }  // neither committed nor failed, as when the run is killed
  EXPECT_THROW(RunDirectory(out, RunDirectory::Mode::Resume, *worldComm()), InputError);  // no checkpoint yet
  if (worldComm()->getRank() == 0) {
    writeText(out + ".running/checkpoints/checkpoint_000000005.h5.tmp", "unfinished");
  }
  EXPECT_THROW(RunDirectory(out, RunDirectory::Mode::Resume, *worldComm()), InputError);  // an unfinished one
  if (worldComm()->getRank() == 0) writeText(out + ".running/checkpoints/checkpoint_000000004.h5", "");
  RunDirectory resumed(out, RunDirectory::Mode::Resume, *worldComm());
  if (worldComm()->getRank() == 0) {
    EXPECT_EQ(readText(resumed.workPath() + "/fields.h5"), "partial");
  }
}

TEST(RunDirectory, ACommitCutOffHalfWayIsRepairedAtTheNextStart) {
  SharedTempDir dir(*worldComm(), "rundir-repair");
  const std::string out = dir.path() + "/out";
  completedRun(out, "first");
  if (worldComm()->getRank() == 0) fs::rename(out, out + ".old");  // as after the first rename of a commit
  RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm());
  if (worldComm()->getRank() == 0) {
    EXPECT_EQ(readText(out + "/result.txt"), "first");
    EXPECT_FALSE(fs::exists(out + ".old"));
  }
}

TEST(RunDirectory, AnOutputPathThatIsAFileIsAnInputError) {
  SharedTempDir dir(*worldComm(), "rundir-file");
  if (worldComm()->getRank() == 0) writeText(dir.path() + "/out", "not a directory");
  EXPECT_THROW(RunDirectory(dir.path() + "/out", RunDirectory::Mode::Fresh, *worldComm()), InputError);
}

}  // namespace
}  // namespace fracas::test
