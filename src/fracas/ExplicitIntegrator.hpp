#pragma once
// Explicit central differences in velocity-Verlet form, lumped mass, over the nodal state in Tpetra vectors:
//   v += dt/2 a;  u += dt v;  import u (and v) to the ghosts;  f = sum of module forces, then the coupling
//   forces that respond to that sum (split-node fault tractions);
//   (M + dt/2 C) v_new = M v + dt/2 f;  a = (f - C v_new) / M
// where C holds the nodal dashpots (absorbing boundaries, mass damping), treated with the trapezoidal rule so
// they never limit the time step. Modules are called in a fixed order.
//
// Multi-rate stepping (setSubsteps(m), after Belytschko's nodal partition): the fast nodes (those of an element
// that touches a penalty spring) take m short steps h = dt / m within each step dt of the other, slow, nodes.
// Every node sums all of its forces, each at its own rate: a fast node every short step (the elements that touch
// it, the springs, the loads), a slow node once per step (its elements, the loads). In between, a slow node moves
// at its half-step velocity, v + dt/2 a, which is the linear interpolation of its positions at the two ends of
// the step that the fast nodes' elements see. With m = 1 this is the single-rate step, bit for bit.
#include "fracas/Discretization.hpp"
#include "fracas/EnergyLedger.hpp"
#include "fracas/LoopBatch.hpp"
#include "fracas/Module.hpp"

#include <Tpetra_MultiVector.hpp>

#include <memory>
#include <vector>

namespace fracas {

class ExplicitIntegrator {
 public:
  // Allocates the state, sets the modules up (they register their state) and registers its own: displacement,
  // velocity and acceleration (nodes), time and step (global).
  ExplicitIntegrator(const Discretization& mesh, std::vector<std::unique_ptr<Module>> modules,
                     StateRegistry& registry, const Material& material, const InitialStress& initialStress);

  // The smallest of the modules' limits, tightened by the modules' penalty springs (Module::addSpringStiffness).
  // Collective: the spring bound reduces over ranks.
  TimeStepLimit stableTimeStep() const;
  void setTimeStep(double dt) { dt_ = dt; }
  double timeStep() const { return dt_; }

  // Multi-rate stepping (above), set up before initialize(): splitRates sorts the nodes and elements into the two
  // rates (collective); slowStableTimeStep is then the long step's limit, that of the modules' items at the slow
  // rate (the elements of the slow nodes, the loads), and setSubsteps sets m >= 1.
  void splitRates();
  TimeStepLimit slowStableTimeStep() const;
  long long fastNodeCount() const;  // collective: the fast nodes of all ranks
  void setSubsteps(int m);
  int substeps() const { return substeps_; }
  bool multiRate() const { return multiRate_; }
  // What the nodal state takes on this rank (u, v, a, f owned; v overlap, and u overlap where there are ghosts;
  // mass; dashpots).
  size_t nodalStateBytes() const;

  // Fresh start: initial conditions, then the forces and accelerations at t = 0.
  void initialize();
  // After the registry restored a checkpoint: refresh the ghosts (the restored acceleration is kept as is).
  void restored();
  void step();

  double time() const { return time_; }
  long stepCount() const { return step_; }

  // Collective: every module's energies plus the kinetic energy, summed over ranks.
  EnergyLedger energy() const;
  // Collective: true if every velocity and displacement is finite on every rank.
  bool allFinite() const;
  // Collective: the largest nodal speed.
  double maxSpeed() const;

  const std::vector<std::unique_ptr<Module>>& modules() const { return modules_; }
  StepState currentState() const;

 private:
  // The forces and the velocity update; with `loops`, the loops of the modules that queue theirs (Module::
  // queuesLoops) and the integrator's own are queued there and run together before the constraints.
  void computeAccelerations(const StepState& state, LoopBatch* loops = nullptr);
  // Multi-rate stepping (MultiRateStep.cpp): the forces on the nodes of one rate, into f_, then their update.
  void multiRateStep();
  void addRateForces(StepRate rate, const StepState& state);
  void updateRateVelocity(StepRate rate, double halfStep);
  void accumulateRate(StepRate rate, const StepState& end);
  // Imports u (and v) into their overlap copies, where there are ghosts; runs `pending` first if it imports.
  void refreshOverlap(LoopBatch* pending = nullptr);
  void listDampedNodes();
  // Runs update(begin, end) over the owned nodes in chunks (VerletUpdates.hpp), as the kernel `name`: queued in
  // `loops` where given, else at once.
  template <class Update>
  void forEachNodeChunk(const char* name, const Update& update, LoopBatch* loops = nullptr) const {
    const LO n = mesh_.numOwnedNodes();
    constexpr int kNodesPerChunk = 512;  // one call of the update (CpuClones.hpp) per chunk
    const auto chunks = [=](int first, int last) {
      for (int chunk = first; chunk < last; ++chunk) {
        const int begin = chunk * kNodesPerChunk, end = begin + kNodesPerChunk;
        update(begin, end < n ? end : n);
      }
    };
    LoopBatch::addOrRun(loops, name, (n + kNodesPerChunk - 1) / kNodesPerChunk, chunks);
  }
  static NodalView nodal(MultiVector& mv) { return mv.getLocalViewDevice(Tpetra::Access::ReadWrite); }

  const Discretization& mesh_;
  std::vector<std::unique_ptr<Module>> modules_;
  bool needOverlapVelocity_ = false;
  bool hasDashpots_ = false;
  bool forcesCleared_ = false;  // f_ is all zero (the last velocity update cleared it)
  bool multiRate_ = false;
  LoopBatch stepLoops_;  // single-rate steps: the queue of a step's loops (kept for its capacity)
  int substeps_ = 1;
  double dt_ = 0.0, time_ = 0.0;
  long step_ = 0;
  Teuchos::RCP<MultiVector> u_, v_, a_, f_;
  Teuchos::RCP<MultiVector> uOverlap_, vOverlap_;  // u_ and v_ themselves where no rank has ghosts
  Kokkos::View<double*, MemSpace> mass_;
  Kokkos::View<double* [3], MemSpace> dashpots_;
  Kokkos::View<int*, MemSpace> dampedNodes_;  // where few nodes carry dashpots, those (VelocityUpdate); else empty
  Kokkos::View<unsigned char*, MemSpace> fastNodes_;  // multi-rate stepping: 1 for a fast owned node, else 0
};

}  // namespace fracas
