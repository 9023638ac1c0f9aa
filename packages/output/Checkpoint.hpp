#pragma once
// Restart state: every field registered with `checkpoint`, gathered to rank 0 and stored in global order, so a
// run can be resumed on any number of ranks. One file per checkpoint:
//   checkpoint_NNNNNNNNN.h5 (NNNNNNNNN = step), attributes step (int64), time (double), num_nodes and
//   num_elements (int64) of the mesh, scene (the scene record: one "parameter path = value" line each, see
//   Scene::record) and checksum (fnv1a64 over step, time, the counts and the scene lines);
//   /fields/<name>: entities x components native double (bit-exact), with attributes location, components, unit
//   and checksum (fnv1a64 over the raw values).
#include "fracas/Discretization.hpp"
#include "fracas/StateRegistry.hpp"

#include <string>
#include <vector>

namespace fracas {

// Collective. Writes the checkpoint of `step` (under a temporary name, renamed when complete, so a checkpoint
// file is always whole), then deletes all but the newest `keep` (>= 1) checkpoints. Throws RunError on every
// rank if it cannot be written.
void writeCheckpoint(const std::string& checkpointDir, const Discretization& disc, const StateRegistry& registry,
                     long step, double time, int keep = 2, const std::vector<std::string>& sceneRecord = {});

struct CheckpointInfo {
  long step;
  double time;
  std::string file;
  std::vector<std::string> skipped;  // rank 0: newer checkpoints that did not verify, "file: why"
};

// Collective. Restores every checkpoint field of `registry` from the newest checkpoint in `checkpointDir` that
// verifies (its checksums match), through the fields' `write`; damaged newer ones are listed in `skipped`.
// Throws InputError on every rank if there is no intact checkpoint, or if the newest intact one belongs to
// another run: another mesh, a scene record that differs from `sceneRecord` (the message names the parameters
// that changed), a missing field of the registry or one of another shape. Fields in the file that the registry
// does not have are ignored.
CheckpointInfo readLatestCheckpoint(const std::string& checkpointDir, const Discretization& disc,
                                    const StateRegistry& registry, const std::vector<std::string>& sceneRecord = {});

}  // namespace fracas
