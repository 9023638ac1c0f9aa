#include "output/RunDirectory.hpp"

#include "fracas/Errors.hpp"
#include "output/CheckpointFiles.hpp"
#include "output/RunOnRoot.hpp"

#include <filesystem>
#include <iostream>
#include <system_error>

namespace fracas {
namespace fs = std::filesystem;
namespace {

std::string withoutTrailingSlashes(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

std::string oldPath(const std::string& finalPath) { return finalPath + ".old"; }

// Throws an error of kind E if `error` is set: "cannot <action>: <reason>".
template <class E>
void check(const std::error_code& error, const std::string& action) {
  if (error) throw E("cannot " + action + ": " + error.message());
}

// A commit that was cut off between its two renames leaves the previous results in <final>.old (and maybe
// nothing at <final>): put them back, or finish the clean-up if the new results had already arrived.
void recoverInterruptedCommit(const std::string& finalPath) {
  std::error_code error;
  const std::string old = oldPath(finalPath);
  if (!fs::exists(old, error)) return;
  if (fs::exists(finalPath, error)) {
    fs::remove_all(old, error);
    check<InputError>(error, "remove " + old + " left by an interrupted run");
  } else {
    fs::rename(old, finalPath, error);
    check<InputError>(error, "restore " + finalPath + " from " + old);
  }
}

}  // namespace

RunDirectory::RunDirectory(const std::string& finalPath, Mode mode, const Teuchos::Comm<int>& comm)
    : finalPath_(withoutTrailingSlashes(finalPath)), comm_(&comm) {
  runOnRoot(comm, [&] {
    if (finalPath_.empty()) throw InputError("the output directory has no name");
    recoverInterruptedCommit(finalPath_);
    std::error_code error;
    if (fs::exists(finalPath_, error) && !fs::is_directory(finalPath_, error))
      throw InputError("the output path " + finalPath_ + " exists and is not a directory");
    const std::string work = workPath();
    if (mode == Mode::Fresh) {
      fs::remove_all(work, error);
      check<InputError>(error, "remove the stale work directory " + work);
      fs::create_directories(checkpointPath(), error);
      check<InputError>(error, "create the work directory " + work);
      return;
    }
    if (!fs::is_directory(work, error))
      throw InputError("nothing to restart from in " + work + ": there is no interrupted run");
    if (listCheckpoints(checkpointPath()).empty())
      throw InputError("nothing to restart from in " + work + ": it holds no checkpoint");
  });
}

std::string RunDirectory::workPath() const { return finalPath_ + ".running"; }
std::string RunDirectory::checkpointPath() const { return workPath() + "/checkpoints"; }
std::string RunDirectory::failedPath() const { return finalPath_ + ".failed"; }

void RunDirectory::commit() {
  runOnRoot(*comm_, [&] {
    const std::string work = workPath(), old = oldPath(finalPath_);
    std::error_code error;
    if (!fs::is_directory(work, error)) throw RunError("cannot commit the results: " + work + " is gone");
    const bool replacing = fs::exists(finalPath_, error);
    if (replacing) {
      fs::remove_all(old, error);
      check<RunError>(error, "remove " + old);
      fs::rename(finalPath_, old, error);
      check<RunError>(error, "move the previous results " + finalPath_ + " aside to " + old);
    }
    fs::rename(work, finalPath_, error);
    if (error) {
      std::error_code ignored;
      if (replacing) fs::rename(old, finalPath_, ignored);  // keep the previous results where they were
      check<RunError>(error, "move " + work + " to " + finalPath_);
    }
    // The new results are in place; a leftover .old is removed at the next start if this fails.
    fs::remove_all(old, error);
    if (error) std::cerr << "fracas: warning: could not remove " << old << ": " << error.message() << "\n";
  });
}

void RunDirectory::fail() noexcept {
  if (comm_->getRank() != 0) return;
  try {
    const std::string work = workPath(), failed = failedPath();
    std::error_code error;
    if (!fs::exists(work, error)) return;
    fs::remove_all(failed, error);
    if (!error) fs::rename(work, failed, error);
    if (error)
      std::cerr << "fracas: warning: could not set the failed run's output aside as " << failed << ": "
                << error.message() << "\n";
  } catch (...) {
    // Already on an error path: a second failure must not replace the first one.
  }
}

}  // namespace fracas
