#pragma once
// The explicit loop around a built scene: output, energy log, checkpoints, progress, NaN checks, signals, and
// the run directory's commit (success), fail (blow-up) or hold (interrupted, for --restart).
#include "fracas/driver/Scene.hpp"

namespace fracas::driver {

struct RunOptions {
  bool restart = false;
  bool quiet = false;
  long stopAfterSteps = -1;  // checkpoint and stop after this many steps of this run, as if interrupted
  double startSeconds = 0.0;  // what starting MPI and Kokkos took (the caller measures it), for the set-up split
};

enum class RunOutcome { Finished, Interrupted };

// Collective. Throws RunError when the run fails (its work directory is then renamed <output>.failed).
RunOutcome runScene(Scene& scene, const RunOptions& options);

}  // namespace fracas::driver
