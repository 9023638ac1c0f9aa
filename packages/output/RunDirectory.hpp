#pragma once
// Where a run writes, arranged so that an earlier run's results are never destroyed half-way. A run works in
// `<final>.running`; only a successful run replaces `<final>` (commit), a failed one is set aside as
// `<final>.failed` (fail), and an interrupted one stays `<final>.running`, from where `--restart` resumes it.
#include <Teuchos_Comm.hpp>

#include <string>

namespace fracas {

class RunDirectory {
 public:
  enum class Mode {
    Fresh,  // start over in a new work directory (a stale one is removed)
    Resume  // continue in the work directory of an interrupted run, which must hold a checkpoint
  };

  // Collective; the file system is touched by rank 0 only and every rank throws the same InputError if the
  // directory cannot be set up. `comm` must outlive this object.
  RunDirectory(const std::string& finalPath, Mode mode, const Teuchos::Comm<int>& comm);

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
  std::string finalPath_;
  const Teuchos::Comm<int>* comm_;
};

}  // namespace fracas
