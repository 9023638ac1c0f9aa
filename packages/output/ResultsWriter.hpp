#pragma once
// Snapshots of the output fields in <work>/fields.h5 (layout in SnapshotLayout.hpp), with <work>/fields.xmf
// describing them for ParaView, rewritten after every snapshot. Data are gathered to rank 0, which alone
// touches the files; every public call is collective and all ranks throw together.
#include "fracas/Discretization.hpp"
#include "fracas/RecordSchedule.hpp"
#include "fracas/StateRegistry.hpp"
#include "fracas/output/SnapshotLayout.hpp"

#include <string>
#include <vector>

namespace fracas {

class ResultsWriter {
 public:
  // Throws InputError if a name is not a registered output field (the message lists those available).
  // resumeAfterStep < 0: a new fields.h5 holding the mesh. resumeAfterStep >= 0: continue the existing file of
  // an interrupted run, dropping the snapshots taken after that step (they are taken again); InputError if
  // there is no such file or it was written for another mesh.
  ResultsWriter(const Discretization& disc, const StateRegistry& registry, const std::string& workPath,
                const std::vector<std::string>& fieldNames, long resumeAfterStep = -1);

  // Appends /snapshots/NNNNNN with the current values of the fields, then rewrites fields.xmf. A snapshot at a
  // time between two steps (see RecordSchedule) blends the kept values of the step before with the current ones:
  // `weight` is the current values' share, `step` the step after the snapshot's time.
  void writeSnapshot(long step, double time, double weight = 1.0);
  // Keeps the current values for the next snapshot's blend.
  void keepForBlend();

  std::string h5Path() const;
  std::string xdmfPath() const;
  long numSnapshots() const { return nextIndex_; }  // the index the next snapshot gets

 private:
  void createFile() const;
  void resumeFile(long resumeAfterStep);
  void writeDescription() const;

  const Discretization& disc_;
  std::vector<const FieldEntry*> fields_;
  std::string workPath_;
  long nextIndex_ = 0;
  std::vector<SeriesBlend> blends_;  // per field, rank 0's gathered values
  std::vector<SnapshotRecord> snapshots_;  // rank 0 only
};

}  // namespace fracas
