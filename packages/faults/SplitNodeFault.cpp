#include "fracas/faults/SplitNodeFault.hpp"

#include "fracas/Errors.hpp"
#include "fracas/ViewHelpers.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <cmath>

namespace fracas::faults {

void SplitNodeFault::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  const auto& owned = *mesh_->ownedNodeMap();
  std::vector<size_t> mine;  // indices into nodes_ of the pairs this rank owns
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const bool plusOwned = owned.isNodeGlobalElement(nodes_[k].plus);
    if (plusOwned != owned.isNodeGlobalElement(nodes_[k].minus))
      throw std::logic_error("the two nodes of a fault pair are owned by different ranks");
    if (plusOwned) mine.push_back(k);
  }
  using IntView = Kokkos::View<int*, MemSpace>;
  using RealView = Kokkos::View<double*, MemSpace>;
  const size_t n = mine.size();
  plus_ = hostFilled<IntView>("fault plus", n, [&](size_t k) { return owned.getLocalElement(nodes_[mine[k]].plus); });
  minus_ = hostFilled<IntView>("fault minus", n, [&](size_t k) { return owned.getLocalElement(nodes_[mine[k]].minus); });
  length_ = hostFilled<RealView>("fault length", n, [&](size_t k) { return nodes_[mine[k]].length; });
  fs_ = hostFilled<RealView>("fault peak friction", n, [&](size_t k) { return peakFriction_[mine[k]]; });
  normal_ = Kokkos::View<double* [2], MemSpace>("fault normal", n);
  tangent_ = Kokkos::View<double* [2], MemSpace>("fault tangent", n);
  auto nh = Kokkos::create_mirror_view(normal_);
  auto th = Kokkos::create_mirror_view(tangent_);
  for (size_t k = 0; k < n; ++k)
    for (int d = 0; d < 2; ++d) {
      nh(k, d) = nodes_[mine[k]].normal[d];
      th(k, d) = nodes_[mine[k]].tangent[d];
    }
  Kokkos::deep_copy(normal_, nh);
  Kokkos::deep_copy(tangent_, th);
  for (auto* view : {&slipPath_, &lastSlip_, &tractionN_, &tractionT_, &work_, &lastRate_})
    *view = RealView("fault state", n);
  ruptureTime_ = RealView("fault rupture time", n);
  Kokkos::deep_copy(ruptureTime_, -1.0);
  registerState(context.registry);
}

void SplitNodeFault::registerState(StateRegistry& registry) {
  // Per-pair state on the plus nodes, as node fields: checkpoints are then in global order, any rank count.
  const LO nOwned = mesh_->numOwnedNodes();
  auto field = [&](const std::string& what, Kokkos::View<double*, MemSpace> view) {
    FieldEntry entry;
    entry.name = "fault " + spec_.name + " " + what;
    entry.location = Location::Node;
    entry.components = {"value"};
    entry.checkpoint = true;
    entry.read = [this, view, nOwned](std::vector<double>& values) {
      values.assign(nOwned, 0.0);
      auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plus_);
      auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
      for (size_t k = 0; k < p.extent(0); ++k) values[p(k)] = v(k);
    };
    entry.write = [this, view](const std::vector<double>& values) {
      auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plus_);
      auto v = Kokkos::create_mirror_view(view);
      for (size_t k = 0; k < p.extent(0); ++k) v(k) = values.at(p(k));
      Kokkos::deep_copy(view, v);
    };
    registry.add(entry);
  };
  field("slip path", slipPath_);
  field("last slip", lastSlip_);
  field("rupture time", ruptureTime_);
  field("friction work", work_);
  field("last slip rate", lastRate_);
  // What the fault's records read, as of the last force evaluation: a restarted run blends them into a record
  // that falls between its first two steps.
  field("shear traction", tractionT_);
  field("normal traction", tractionN_);
}

void SplitNodeFault::addCouplingForces(const StepState& state, NodalView force,
                                       Kokkos::View<const double*, MemSpace> mass,
                                       Kokkos::View<const double* [3], MemSpace> dashpots) {
  const auto plus = plus_, minus = minus_;
  const auto length = length_, fs = fs_, path = slipPath_, lastSlip = lastSlip_;
  const auto normal = normal_, tangent = tangent_;
  const auto tractionN = tractionN_, tractionT = tractionT_;
  const auto u = state.displacementOwned, v = state.velocityOwned;
  const double dt = state.dt, h = 0.5 * dt, fd = spec_.dynamicFriction, dc = spec_.criticalSlip;
  Kokkos::parallel_for(
      "fracas::split_node_fault", Kokkos::RangePolicy<ExecSpace>(0, plus.extent(0)), KOKKOS_LAMBDA(const int k) {
        const int i = plus(k), j = minus(k);
        // Next half-step velocity of each node without the fault traction: v' = g v + dt f / M~, where the
        // implicit dashpot c (isotropic part) gives M~ = M + h c and g = (M - h c) / M~.
        const double ci = 0.5 * (dashpots(i, 0) + dashpots(i, 1)), cj = 0.5 * (dashpots(j, 0) + dashpots(j, 1));
        const double Mi = mass(i) + h * ci, Mj = mass(j) + h * cj;
        const double gi = (mass(i) - h * ci) / Mi, gj = (mass(j) - h * cj) / Mj;
        double dv[2], da[2], du[2];
        for (int d = 0; d < 2; ++d) {
          dv[d] = gi * v(i, d) - gj * v(j, d);
          da[d] = force(i, d) / Mi - force(j, d) / Mj;
          du[d] = u(i, d) - u(j, d);
        }
        const double n0 = normal(k, 0), n1 = normal(k, 1), t0 = tangent(k, 0), t1 = tangent(k, 1);
        const double slip = du[0] * t0 + du[1] * t1;
        path(k) += Kokkos::Experimental::fabs(slip - lastSlip(k));
        lastSlip(k) = slip;
        // Tractions on the plus side that stop relative motion (and close any gap) by the next half step; at
        // dt = 0 (the initial accelerations) they cancel the relative acceleration.
        const double a = length(k), K = 1.0 / Mi + 1.0 / Mj;
        const double rateTerm = dt > 0.0 ? 1.0 / dt : 0.0;
        const double trialN = -((du[0] * n0 + du[1] * n1) * rateTerm * rateTerm + (dv[0] * n0 + dv[1] * n1) * rateTerm +
                                (da[0] * n0 + da[1] * n1)) / (a * K);
        const double trialT = -((dv[0] * t0 + dv[1] * t1) * rateTerm + (da[0] * t0 + da[1] * t1)) / (a * K);
        double tn = 0.0, tt = 0.0;
        if (trialN > 0.0) {  // in contact: friction acts; in tension the fault opens and is traction free
          tn = trialN;
          const double weakening = path(k) < dc ? path(k) / dc : 1.0;
          const double strength = (fs(k) - (fs(k) - fd) * weakening) * tn;
          tt = trialT > strength ? strength : (trialT < -strength ? -strength : trialT);
        }
        tractionN(k) = tn;
        tractionT(k) = tt;
        for (int d = 0; d < 2; ++d) {
          const double f = a * (tn * normal(k, d) + tt * tangent(k, d));
          force(i, d) += f;
          force(j, d) -= f;
        }
      });
}

void SplitNodeFault::accumulate(const StepState& state) {
  const auto plus = plus_, minus = minus_;
  const auto length = length_;
  const auto normal = normal_, tangent = tangent_;
  const auto tractionN = tractionN_, tractionT = tractionT_, rupture = ruptureTime_, work = work_;
  const auto lastRate = lastRate_;
  const auto v = state.velocityOwned;
  const double dt = state.dt, time = state.time, threshold = spec_.ruptureThreshold;
  Kokkos::parallel_for(
      "fracas::fault_accumulate", Kokkos::RangePolicy<ExecSpace>(0, plus.extent(0)), KOKKOS_LAMBDA(const int k) {
        const double dv0 = v(plus(k), 0) - v(minus(k), 0), dv1 = v(plus(k), 1) - v(minus(k), 1);
        const double rateN = dv0 * normal(k, 0) + dv1 * normal(k, 1);
        const double rateT = dv0 * tangent(k, 0) + dv1 * tangent(k, 1);
        // The rupture time is where the slip rate crosses the threshold, interpolated linearly within the step
        // (a step is 10 ms on the quick scenes, coarser than the differences worth measuring).
        const double rate = Kokkos::Experimental::fabs(rateT), before = lastRate(k);
        if (rupture(k) < 0.0 && rate > threshold) rupture(k) = time - dt * (rate - threshold) / (rate - before);
        lastRate(k) = rate;
        // The fault tractions do work a tau . dv on the two sides: friction takes it out.
        work(k) -= dt * length(k) * (tractionN(k) * rateN + tractionT(k) * rateT);
      });
}

void SplitNodeFault::addEnergy(const StepState&, EnergyLedger& ledger) const {
  ledger.add("fault friction", EnergyKind::Dissipated, sumOf(work_));
}

std::vector<double> SplitNodeFault::ownedDiagnostics(const StepState& state) const {
  constexpr int columns = diagnosticColumns;
  std::vector<double> values(columns * mesh_->numOwnedNodes(), 0.0);
  auto plus = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), plus_);
  auto minus = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), minus_);
  auto tangent = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tangent_);
  auto tn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tractionN_);
  auto tt = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), tractionT_);
  auto rupture = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ruptureTime_);
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state.displacementOwned);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state.velocityOwned);
  for (size_t k = 0; k < plus.extent(0); ++k) {
    const int i = plus(k), j = minus(k);
    double* row = &values[columns * i];
    row[0] = (u(i, 0) - u(j, 0)) * tangent(k, 0) + (u(i, 1) - u(j, 1)) * tangent(k, 1);
    row[1] = (v(i, 0) - v(j, 0)) * tangent(k, 0) + (v(i, 1) - v(j, 1)) * tangent(k, 1);
    row[2] = -tt(k);  // the shear stress the fault carries, sigma0 . n . t when locked
    row[3] = -tn(k);  // tension positive
    row[4] = rupture(k);
  }
  return values;
}

}  // namespace fracas::faults
