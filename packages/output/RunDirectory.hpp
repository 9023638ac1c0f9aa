#pragma once
// Where a run writes, arranged so that an earlier run's results are never destroyed half-way and nothing that
// Fracas did not write is ever touched. A run works in `<final>.running`; only a successful run replaces
// `<final>` (commit), a failed one is set aside as `<final>.failed` (fail), and an interrupted one stays
// `<final>.running`, from where `--restart` resumes it. Every directory it creates carries a stamp
// (ResultStamp.hpp); an existing `<final>`, `.running`, `.failed` or `.old` without the stamp is refused, and
// the work directory is locked so that a second run of the same output is refused while the first one runs.
#include <Teuchos_Comm.hpp>

#include <string>

namespace fracas {

class RunDirectory {
 public:
  enum class Mode {
    Fresh,  // start over in a new work directory (a stale one is removed, with a warning if it holds checkpoints)
    Resume  // continue in the work directory of an interrupted run, which must hold a checkpoint
  };

  // Not collective, no side effects. Throws InputError if `finalPath` names no directory of its own (empty,
  // ".", "..", "/") or if it, or one of its siblings that a run would replace, exists without Fracas' stamp.
  static void checkLocation(const std::string& finalPath);

  // Collective; the file system is touched by rank 0 only and every rank throws the same InputError if the
  // directory cannot be set up. `comm` must outlive this object.
  RunDirectory(const std::string& finalPath, Mode mode, const Teuchos::Comm<int>& comm);
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;

  const std::string& finalPath() const { return finalPath_; }
  std::string workPath() const;        // <final>.running
  std::string checkpointPath() const;  // <final>.running/checkpoints
  std::string failedPath() const;      // <final>.failed

  // Collective. Makes the work directory the result: `<final>` is replaced without a moment where neither the
  // old nor the new results exist. Throws RunError on every rank if that fails.
  void commit();
  // Sets the work directory aside as `<final>.failed`, replacing an older one; `<final>` stays as it was.
  // Not collective (it is called on error paths, which not every rank may reach) and never throws: rank 0
  // does the move, a problem is reported on std::cerr.
  void fail() noexcept;

 private:
  // An exclusive flock on a directory, held through an open descriptor until released or destroyed (also when
  // the constructor of RunDirectory throws after taking it).
  class DirectoryLock {
   public:
    DirectoryLock() = default;
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;
    ~DirectoryLock() { release(); }
    void acquire(const std::string& directory);  // throws InputError if another process holds it
    void release();

   private:
    int fd_ = -1;
  };

  std::string finalPath_;
  const Teuchos::Comm<int>* comm_;
  DirectoryLock lock_;  // rank 0: on the work directory
};

}  // namespace fracas
