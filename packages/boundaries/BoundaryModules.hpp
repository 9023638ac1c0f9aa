#pragma once
// Outer boundary conditions, one module per kind so a scene pays only for the kinds it uses:
//   DeadLoadModule   - constant tractions: sigma0 . n on every non-fixed side (so a prestressed body stays at
//                      rest) plus a user traction on "traction" sides;
//   AbsorbingModule  - Lysmer-Kuhlemeyer dashpots, traction -rho (c_p (v.n) n + c_s (v.t) t), lumped to nodes
//                      and integrated implicitly by the integrator;
//   FixedModule      - zero velocity on chosen components.
#include "fracas/Module.hpp"

#include <array>
#include <vector>

namespace fracas::boundaries {

// A boundary edge with what acts on it, in global edge order.
struct BoundaryEdge {
  Edge nodes;
  std::array<double, 2> normal;  // outward unit normal
  double length;
  std::array<double, 2> traction;  // dead traction [Pa]
};

class DeadLoadModule : public Module {
 public:
  explicit DeadLoadModule(std::vector<BoundaryEdge> edges) : edges_(std::move(edges)) {}
  std::string name() const override { return "boundary tractions"; }
  void setup(const SetupContext& context) override;
  void initialize(NodalView displacementOwned, NodalView velocityOwned) override;
  void addForces(const StepState& state, NodalView forceOwned) override;
  bool queuesLoops() const override { return true; }
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;

 private:
  double loadWork(const ConstNodalView& u) const;  // this rank's sum of f . u
  std::vector<BoundaryEdge> edges_;
  const Discretization* mesh_ = nullptr;
  Kokkos::View<int*, MemSpace> nodes_;  // owned nodes carrying a load
  Kokkos::View<double* [2], MemSpace> forces_;
  double referenceWork_ = 0.0;  // global f . u at the start: the work input is counted from there
};

// A traction that grows linearly from zero to its full value over `rampTime`, then stays (quasi-static loading
// of a test specimen). Its work is the trapezoidal sum of load times displacement increments.
class RampedLoadModule : public Module {
 public:
  RampedLoadModule(std::vector<BoundaryEdge> edges, double rampTime) : edges_(std::move(edges)), rampTime_(rampTime) {}
  std::string name() const override { return "ramped boundary tractions"; }
  void setup(const SetupContext& context) override;
  void initialize(NodalView displacementOwned, NodalView velocityOwned) override;
  void addForces(const StepState& state, NodalView forceOwned) override;
  bool queuesLoops() const override { return true; }
  void accumulate(const StepState& state) override;
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;
  double ramp(double time) const { return time >= rampTime_ ? 1.0 : time / rampTime_; }

 private:
  std::vector<BoundaryEdge> edges_;  // traction: the full ramped traction
  double rampTime_;
  const Discretization* mesh_ = nullptr;
  Kokkos::View<int*, MemSpace> nodes_;
  Kokkos::View<double* [2], MemSpace> forces_;    // at full load
  Kokkos::View<double* [2], MemSpace> previous_;  // displacement of the loaded nodes at the last accumulate
  Kokkos::View<double*, MemSpace> work_;          // work done at each loaded node since the start [J/m]
  double previousTime_ = 0.0;
};

class AbsorbingModule : public Module {
 public:
  AbsorbingModule(std::vector<BoundaryEdge> edges, double density, double cp, double cs)
      : edges_(std::move(edges)), density_(density), cp_(cp), cs_(cs) {}
  std::string name() const override { return "absorbing boundaries"; }
  void setup(const SetupContext& context) override;
  void addNodalDamping(Kokkos::View<double* [3], MemSpace> damping) const override;
  void addForces(const StepState&, NodalView) override {}
  bool queuesLoops() const override { return true; }
  void accumulate(const StepState& state) override;
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;

 private:
  std::vector<BoundaryEdge> edges_;
  double density_, cp_, cs_;
  Kokkos::View<int*, MemSpace> nodes_;
  Kokkos::View<double* [3], MemSpace> dashpots_;  // cxx, cyy, cxy per node [kg/s per m of thickness]
  Kokkos::View<double*, MemSpace> absorbed_;      // accumulated energy per node [J/m]
};

class FixedModule : public Module {
 public:
  FixedModule(std::vector<long long> xNodes, std::vector<long long> yNodes)
      : xGlobal_(std::move(xNodes)), yGlobal_(std::move(yNodes)) {}
  std::string name() const override { return "fixed boundaries"; }
  void setup(const SetupContext& context) override;
  void addForces(const StepState&, NodalView) override {}
  bool queuesLoops() const override { return true; }
  void constrain(NodalView velocityOwned, NodalView accelerationOwned) const override;

 private:
  std::vector<long long> xGlobal_, yGlobal_;
  Kokkos::View<int*, MemSpace> x_, y_;  // owned local ids with the component fixed
};

}  // namespace fracas::boundaries
