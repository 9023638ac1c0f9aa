#pragma once
// Nothing on a fault may rupture before a P wave from a nucleation patch could have reached it. Outside the
// patches every fault starts below its strength (FaultFactory refuses anything else), so where the initial state
// holds no pulse the P waves that leave the patches at t = 0 are the first news any point gets. A front that
// beats them is a numerical artefact (measured: a slip-weakening distance far below what the mesh resolves, on
// the small steps of a damage zone, runs at 1.1 c_p), and the run that carries it is wrong: the guard stops it.
#include "fracas/faults/FaultModule.hpp"

#include <array>
#include <vector>

namespace fracas::faults {

class CausalityGuard {
 public:
  // `faults`: every fault of the scene; `pWaveSpeed` the fastest wave [m/s]; `timeStep` [s]. The guard is off
  // (check() does nothing) when no fault has a nucleation patch or `disturbedEverywhere` (a pulse).
  CausalityGuard(std::vector<const FaultModule*> faults, double pWaveSpeed, double timeStep, bool disturbedEverywhere);

  // Collective. Throws RunError on every rank, naming the point and its times, when a point of a fault has at its
  // latest record a rupture time earlier than the P wave from the nearest patch point allows, less the slack.
  void check(const Teuchos::Comm<int>& comm);

  // The slack: a discrete wave front is smeared over a few elements (two of the fault's longest), plus a step.
  double slack() const { return slack_; }
  bool active() const { return active_; }

 private:
  struct Watched {
    const FaultModule* fault;
    std::vector<double> earliest;  // per point: distance to the nearest patch point over c_p [s]
    long recordsSeen = 0;
  };
  std::vector<Watched> watched_;
  double slack_ = 0.0;
  bool active_ = false;
};

}  // namespace fracas::faults
