// Earlier results survive a refused, failed or interrupted run; only a successful one replaces them.
#include "OutputFixture.hpp"

#include "fracas/Errors.hpp"
#include "fracas/output/ResultStamp.hpp"
#include "fracas/output/RunDirectory.hpp"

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
    stampAsFracasResult(out + ".running");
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
    stampAsFracasResult(out + ".failed");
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

// What `work` throws as InputError ("" if nothing).
template <class Work>
std::string inputErrorOf(Work work) {
  try {
    work();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunDirectory, ADirectoryThatFracasDidNotWriteIsRefusedAndKept) {
  SharedTempDir dir(*worldComm(), "rundir-foreign");
  const std::string out = dir.path() + "/userdata";
  for (const std::string sibling : {"", ".running", ".failed", ".old"}) {
    if (worldComm()->getRank() == 0) {
      fs::create_directories(out + sibling);
      writeText(out + sibling + "/thesis.txt", "years of work");
    }
    const std::string why = inputErrorOf([&] { RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm()); });
    EXPECT_NE(why.find(out + sibling + " is a directory that Fracas did not write"), std::string::npos) << why;
    const std::string check = inputErrorOf([&] { RunDirectory::checkLocation(out); });
    EXPECT_EQ(check, why);
    worldComm()->barrier();  // every rank has looked before rank 0 clears the way for the next case
    if (worldComm()->getRank() == 0) {
      EXPECT_EQ(readText(out + sibling + "/thesis.txt"), "years of work");
      fs::remove_all(out + sibling);
    }
  }
}

TEST(RunDirectory, AFileOrSymbolicLinkInTheWayIsRefusedAndKept) {
  SharedTempDir dir(*worldComm(), "rundir-link");
  const std::string out = dir.path() + "/out", target = dir.path() + "/elsewhere";
  completedRun(target, "someone else's");
  if (worldComm()->getRank() == 0) fs::create_directory_symlink(target, out);
  const std::string why = inputErrorOf([&] { RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm()); });
  EXPECT_NE(why.find("is a symbolic link"), std::string::npos) << why;
  if (worldComm()->getRank() == 0) EXPECT_EQ(readText(target + "/result.txt"), "someone else's");
}

TEST(RunDirectory, APathThatNamesNoDirectoryOfItsOwnIsRefused) {
  for (const std::string path : {"", ".", "..", "/", "results/..", "results/.", "./"})
    EXPECT_NE(inputErrorOf([&] { RunDirectory::checkLocation(path); }).find("names no directory of its own"),
              std::string::npos)
        << "'" << path << "'";
}

TEST(RunDirectory, ASecondRunOfTheSameOutputIsRefusedWhileTheFirstRuns) {
  SharedTempDir dir(*worldComm(), "rundir-lock");
  const std::string out = dir.path() + "/out";
  RunDirectory first(out, RunDirectory::Mode::Fresh, *worldComm());
  if (worldComm()->getRank() == 0) writeText(first.workPath() + "/fields.h5", "being written");
  const std::string why = inputErrorOf([&] { RunDirectory second(out, RunDirectory::Mode::Fresh, *worldComm()); });
  EXPECT_NE(why.find("another fracas run is writing to " + out + ".running"), std::string::npos) << why;
  if (worldComm()->getRank() == 0) EXPECT_EQ(readText(first.workPath() + "/fields.h5"), "being written");
  first.commit();
  completedRun(out, "after the first");  // the lock is gone with the first run's directory object
}

TEST(RunDirectory, EveryDirectoryItLeavesCarriesTheStamp) {
  SharedTempDir dir(*worldComm(), "rundir-stamp");
  const std::string out = dir.path() + "/out";
  completedRun(out, "first");
  {
    RunDirectory run(out, RunDirectory::Mode::Fresh, *worldComm());
    run.fail();
  }
  { RunDirectory interrupted(out, RunDirectory::Mode::Fresh, *worldComm()); }
  if (worldComm()->getRank() == 0)
    for (const std::string sibling : {"", ".failed", ".running"}) EXPECT_TRUE(isFracasResult(out + sibling)) << sibling;
}

}  // namespace
}  // namespace fracas::test
