#pragma once
// A physics module: one effect (elasticity, a boundary condition, later faults, cohesion, contact). The app adds
// only the modules a scene asks for; the integrator calls them in a fixed order, so the sum of their forces on a
// node is the same on every rank count.
#include "fracas/Discretization.hpp"
#include "fracas/EnergyLedger.hpp"
#include "fracas/LoopBatch.hpp"
#include "fracas/Material.hpp"
#include "fracas/MemoryUse.hpp"
#include "fracas/StateRegistry.hpp"

#include <Kokkos_Core.hpp>

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace fracas {

using NodalView = Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace>;  // (node, component), Tpetra layout
using ConstNodalView = Kokkos::View<const double**, Kokkos::LayoutLeft, MemSpace>;

// What a module sees at set-up.
struct SetupContext {
  const Discretization& mesh;
  StateRegistry& registry;
  const Material& material;
  const InitialStress& initialStress;
  ConstNodalView displacementOverlap;  // always current when modules are asked for forces, output or energy
};

// What a module sees during a step. Overlap views cover owned nodes (first rows) and ghosts.
struct StepState {
  ConstNodalView displacementOverlap;
  // Filled only when some module needsOverlapVelocity(); the half-step velocity, to be read in addForces only (on
  // one rank it is velocityOwned itself, which later in the step holds the end-of-step velocity).
  ConstNodalView velocityOverlap;
  ConstNodalView displacementOwned;
  ConstNodalView velocityOwned;    // in addForces: half-step velocity; in accumulate: end-of-step velocity
  // In addForces and addCouplingForces of a module that queuesLoops(), where not null: the queue for its loops
  // (LoopBatch.hpp), run by the integrator after the velocity update. Elsewhere null: launch at once.
  LoopBatch* loops = nullptr;
  double time = 0.0;
  double dt = 0.0;
};

// A bound on the time step and what sets it, for the run summary and --check.
struct TimeStepLimit {
  double dt = std::numeric_limits<double>::infinity();
  std::string reason;
};

// Multi-rate stepping (Scene->Time->Substeps, ExplicitIntegrator.hpp): the nodes of the elements that touch a
// penalty spring take several short steps within each long step of the other nodes.
enum class StepRate {
  Fast,   // penalty springs: forces and accumulate at every short step
  Slow,   // the others (loads, dashpots, output): forces at both rates, as a function of the state alone (each
          // rate keeps its own nodes' sums), accumulate once per long step
  Split,  // elasticity: the elements that touch a node of a rate are computed at that rate
};

class Module {
 public:
  virtual ~Module() = default;
  virtual std::string name() const = 0;

  // Allocates the module's state and registers it (output, checkpoint).
  virtual void setup(const SetupContext& context) {}

  // Lumped mass of owned nodes (one column) and the implicit nodal dashpots (columns cxx, cyy, cxy) that the
  // integrator treats with the trapezoidal rule, so dashpots never limit the time step.
  virtual void addLumpedMass(Kokkos::View<double*, MemSpace> mass) const {}
  virtual void addNodalDamping(Kokkos::View<double* [3], MemSpace> damping) const {}

  virtual TimeStepLimit stableTimeStep() const { return {}; }
  // Penalty springs between nodes (cohesive interfaces, contact) stiffen the system beyond the elements. A module
  // with springs adds, per owned node, a Gershgorin bound on its row of the spring stiffness (sum over the springs
  // at the node of twice the spring's largest stiffness, N/m per metre of thickness); the integrator adds
  // max(row / mass)  to the square of the other modules' highest frequency (Weyl), so springs of several modules
  // meeting at one node are bounded together. `springBoundReason` says what the springs are.
  virtual void addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const {}
  virtual std::string springBoundReason() const { return {}; }
  virtual bool needsOverlapVelocity() const { return false; }

  // Initial conditions on owned nodes (before the first force evaluation).
  virtual void initialize(NodalView displacementOwned, NodalView velocityOwned) {}
  // True when those initial conditions set waves off everywhere at once (a pulse): then no point of the scene
  // is at rest until a wave from a nucleation patch reaches it (see faults::CausalityGuard).
  virtual bool disturbsEverywhere() const { return false; }

  // Adds this module's forces on owned nodes (dashpot forces excluded: see addNodalDamping). Add into forceOwned
  // (+= or -=), never assign or scale it: every node's force starts at +0 and, only ever summed, is never -0, which
  // the exact shortcuts of the gather rely on (DirectCorners.hpp, SlotGather.hpp). Its values are there only in
  // this call and addCouplingForces: the integrator's velocity update sets them back to zero.
  virtual void addForces(const StepState& state, NodalView forceOwned) = 0;

  // Forces that respond to the sum of all other forces (split-node fault tractions), added after every module's
  // addForces. `mass` and `dashpots` are the integrator's nodal mass and dashpots.
  virtual void addCouplingForces(const StepState& state, NodalView forceOwned,
                                 Kokkos::View<const double*, MemSpace> mass,
                                 Kokkos::View<const double* [3], MemSpace> dashpots) {}
  virtual bool hasCouplingForces() const { return false; }
  // True when addForces and addCouplingForces queue every loop in state.loops where it is set, and read no
  // loop's result on the host before the step ends: the integrator then runs all of a step's loops in one
  // parallel launch (LoopBatch.hpp). Otherwise it runs what is queued before calling the module, whose loops
  // launch at once.
  virtual bool queuesLoops() const { return false; }

  // Multi-rate stepping. A module's rate; by default the modules with springs are fast. A Split module is told
  // once which overlap nodes are fast, and then computes its forces and accumulates one rate at a time, in place
  // of addForces and accumulate.
  virtual StepRate stepRate() const { return springBoundReason().empty() ? StepRate::Slow : StepRate::Fast; }
  virtual void splitRates(const Kokkos::View<const char*, MemSpace>& fastOverlapNodes) {}
  // A Split module's stable step for the items of one rate (after splitRates).
  virtual TimeStepLimit stableTimeStepAt(StepRate rate) const { return stableTimeStep(); }
  virtual void addForcesAt(StepRate rate, const StepState& state, NodalView forceOwned) {}
  virtual void accumulateAt(StepRate rate, const StepState& state) {}

  // Zeroes the prescribed components of owned velocities and accelerations.
  virtual void constrain(NodalView velocityOwned, NodalView accelerationOwned) const {}

  // Once per step, after the velocity update: integrate dissipated power and work of the step.
  virtual void accumulate(const StepState& state) {}

  // This rank's share of the module's energies.
  virtual void addEnergy(const StepState& state, EnergyLedger& ledger) const {}

  // Module-specific output (fault time series, ...): opened once in the run's work directory, offered every step
  // (the module keeps its own interval), closed at the end. Collective.
  virtual void openOutput(const std::string& directory, long resumeAfterStep) {}
  virtual void writeOutput(const StepState& state, long step, bool last) {}
  // After a restart, the restored state of step `step` (already recorded before the interruption), for a series
  // whose next record time falls inside the next step and so blends this state with the next (RecordSchedule).
  virtual void resumeOutput(const StepState& state, long step) {}
  // Writes what the module keeps in memory of its output, before a checkpoint (so that the files hold every
  // record up to its step) and when a run fails. Not collective.
  virtual void flushOutput() {}
  // The simulated time between the module's records [s]; 0: none of its own (multi-rate stepping keeps its long
  // step within the shortest record interval, so that no record is lost).
  virtual double recordInterval() const { return 0.0; }

  // What the module's arrays take on this rank, for --check.
  virtual MemoryUse memoryUse() const { return {}; }

  // Numbers for summary.json, as {group, {(name, value)}}: a fault's derived scales under "faults"->its name, so
  // scripts read them from the run instead of asking an executable. Empty group: none.
  struct SummaryNumbers {
    std::string group, name;
    std::vector<std::pair<std::string, double>> values;
  };
  virtual SummaryNumbers summaryNumbers() const { return {}; }

  // Derived quantities for --check, as (name, value with unit) lines; warnings start with "WARNING".
  virtual std::vector<std::pair<std::string, std::string>> derivedQuantities() const { return {}; }
};

}  // namespace fracas
