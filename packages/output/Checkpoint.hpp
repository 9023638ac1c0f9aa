#pragma once
// Restart state: every field registered with `checkpoint`, gathered to rank 0 and stored in global order, so a
// run can be resumed on any number of ranks. One file per checkpoint:
//   checkpoint_NNNNNNNNN.h5 (NNNNNNNNN = step), attributes step (int64), time (double), num_nodes and
//   num_elements (int64) of the mesh; /fields/<name>: entities x components native double (bit-exact), with
//   attributes location, components and unit.
#include "fracas/Discretization.hpp"
#include "fracas/StateRegistry.hpp"

#include <string>

namespace fracas {

// Collective. Writes the checkpoint of `step` (under a temporary name, renamed when complete, so a checkpoint
// file is always whole), then deletes all but the newest `keep` (>= 1) checkpoints. Throws RunError on every
// rank if it cannot be written.
void writeCheckpoint(const std::string& checkpointDir, const Discretization& disc, const StateRegistry& registry,
                     long step, double time, int keep = 2);

struct CheckpointInfo {
  long step;
  double time;
  std::string file;
};

// Collective. Restores every checkpoint field of `registry` from the newest checkpoint in `checkpointDir`
// through the fields' `write`. Throws InputError on every rank if there is no checkpoint, if it was written
// for a different mesh, or if it lacks a field of the registry or holds it in another shape. Fields in the file
// that the registry does not have are ignored.
CheckpointInfo readLatestCheckpoint(const std::string& checkpointDir, const Discretization& disc,
                                    const StateRegistry& registry);

}  // namespace fracas
