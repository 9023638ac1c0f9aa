#include "fracas/output/RunDirectory.hpp"

#include "fracas/Errors.hpp"
#include "fracas/output/CheckpointFiles.hpp"
#include "fracas/output/ResultStamp.hpp"
#include "fracas/output/RunOnRoot.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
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

// Removes `path` only if it is one of Fracas' own directories (a no-op if absent).
void removeOwnDirectory(const std::string& path, std::error_code& error) {
  const bool present = fs::exists(fs::symlink_status(path, error));
  error.clear();
  if (!present) return;
  if (!isFracasResult(path)) {
    error = std::make_error_code(std::errc::operation_not_permitted);
    return;
  }
  fs::remove_all(path, error);
}

// A commit that was cut off between its two renames leaves the previous results in <final>.old (and maybe
// nothing at <final>): put them back, or finish the clean-up if the new results had already arrived.
void recoverInterruptedCommit(const std::string& finalPath) {
  std::error_code error;
  const std::string old = oldPath(finalPath);
  if (!fs::exists(old, error)) return;
  if (fs::exists(finalPath, error)) {
    removeOwnDirectory(old, error);
    check<InputError>(error, "remove " + old + " left by an interrupted run");
  } else {
    fs::rename(old, finalPath, error);
    check<InputError>(error, "restore " + finalPath + " from " + old);
  }
}

}  // namespace

void RunDirectory::checkLocation(const std::string& finalPath) {
  const std::string path = withoutTrailingSlashes(finalPath);
  const std::string leaf = fs::path(path).filename().string();
  if (path.empty() || leaf.empty() || leaf == "." || leaf == ".." || path == "/")
    throw InputError("the output directory '" + finalPath +
                     "' names no directory of its own (empty, '.', '..' or '/'); give Output->Directory a "
                     "path that ends in a new name");
  requireAbsentOrFracasResult(path, "replace the results in");
  requireAbsentOrFracasResult(path + ".running", "remove the stale work directory");
  requireAbsentOrFracasResult(path + ".failed", "replace the failed run in");
  requireAbsentOrFracasResult(oldPath(path), "remove the previous results in");
}

RunDirectory::RunDirectory(const std::string& finalPath, Mode mode, const Teuchos::Comm<int>& comm)
    : finalPath_(withoutTrailingSlashes(finalPath)), comm_(&comm) {
  runOnRoot(comm, [&] {
    checkLocation(finalPath_);
    recoverInterruptedCommit(finalPath_);
    const std::string work = workPath();
    std::error_code error;
    if (mode == Mode::Resume) {
      if (!fs::is_directory(work, error))
        throw InputError("nothing to restart from in " + work + ": there is no interrupted run");
      lock_.acquire(work);
      if (listCheckpoints(checkpointPath()).empty())
        throw InputError("nothing to restart from in " + work + ": it holds no checkpoint");
      return;
    }
    if (fs::exists(work, error)) {
      lock_.acquire(work);  // refuses if a run is still writing there
      const auto checkpoints = listCheckpoints(checkpointPath());
      if (!checkpoints.empty())
        std::cerr << "fracas: warning: starting afresh discards the interrupted run in " << work
                  << " (its newest checkpoint is step " << checkpoints.back().step
                  << "); --restart would have continued it\n";
      removeOwnDirectory(work, error);
      check<InputError>(error, "remove the stale work directory " + work);
      lock_.release();
    }
    fs::create_directories(work, error);
    check<InputError>(error, "create the work directory " + work);
    stampAsFracasResult(work);
    lock_.acquire(work);
    fs::create_directories(checkpointPath(), error);
    check<InputError>(error, "create the work directory " + work);
  });
}

void RunDirectory::DirectoryLock::acquire(const std::string& directory) {
  release();
  fd_ = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw InputError("cannot open the work directory " + directory + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    release();
    if (why == EWOULDBLOCK)
      throw InputError("another fracas run is writing to " + directory +
                       " (it holds the directory's lock); wait for it to finish or give this run another "
                       "Output->Directory");
    throw InputError("cannot lock the work directory " + directory + ": " + std::strerror(why));
  }
}

void RunDirectory::DirectoryLock::release() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::string RunDirectory::workPath() const { return finalPath_ + ".running"; }
std::string RunDirectory::checkpointPath() const { return workPath() + "/checkpoints"; }
std::string RunDirectory::failedPath() const { return finalPath_ + ".failed"; }

void RunDirectory::commit() {
  runOnRoot(*comm_, [&] {
    const std::string work = workPath(), old = oldPath(finalPath_);
    std::error_code error;
    if (!isFracasResult(work)) throw RunError("cannot commit the results: " + work + " is gone");
    const bool replacing = fs::exists(fs::symlink_status(finalPath_, error));
    if (replacing) {
      if (!isFracasResult(finalPath_))
        throw RunError("cannot commit the results: " + finalPath_ + " appeared during the run and was not " +
                       "written by Fracas; the new results stay in " + work);
      removeOwnDirectory(old, error);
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
    removeOwnDirectory(old, error);
    if (error) std::cerr << "fracas: warning: could not remove " << old << ": " << error.message() << "\n";
  });
}

void RunDirectory::fail() noexcept {
  if (comm_->getRank() != 0) return;
  try {
    const std::string work = workPath(), failed = failedPath();
    std::error_code error;
    if (!isFracasResult(work)) return;
    removeOwnDirectory(failed, error);
    if (!error) fs::rename(work, failed, error);
    if (error)
      std::cerr << "fracas: warning: could not set the failed run's output aside as " << failed << ": "
                << error.message() << "; it stays in " << work << "\n";
  } catch (...) {
    // Already on an error path: a second failure must not replace the first one.
  }
}

}  // namespace fracas
