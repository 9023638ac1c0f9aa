#include "fracas/boundaries/BoundaryModules.hpp"

#include "fracas/SmallLoops.hpp"
#include "fracas/ViewHelpers.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <map>

namespace fracas::boundaries {

namespace {

std::vector<Edge> nodesOf(const std::vector<BoundaryEdge>& edges) {
  std::vector<Edge> nodes;
  for (const auto& e : edges) nodes.push_back(e.nodes);
  return nodes;
}

// Sums a per-edge-end quantity into the owned nodes, edges in global order, so the sums do not depend on the
// partition. Returns the owned nodes touched, ascending, with their sums.
template <int N, class PerEnd>
std::map<LO, std::array<double, N>> sumOverOwnedEnds(const Discretization& mesh,
                                                     const std::vector<BoundaryEdge>& edges, PerEnd perEnd) {
  std::map<LO, std::array<double, N>> sums;
  const LO nOwned = mesh.numOwnedNodes();
  for (const auto& local : mesh.localEdges(nodesOf(edges))) {
    const auto contribution = perEnd(edges[local.globalIndex]);
    for (LO node : {local.a, local.b}) {
      if (node >= nOwned) continue;
      auto [it, inserted] = sums.try_emplace(node, std::array<double, N>{});
      for (int k = 0; k < N; ++k) it->second[k] += contribution[k];
    }
  }
  return sums;
}

template <int N>
void toViews(const std::map<LO, std::array<double, N>>& sums, Kokkos::View<int*, MemSpace>& nodes,
             Kokkos::View<double* [N], MemSpace>& values, const std::string& label) {
  nodes = Kokkos::View<int*, MemSpace>(label + " nodes", sums.size());
  values = Kokkos::View<double* [N], MemSpace>(label + " values", sums.size());
  auto n = Kokkos::create_mirror_view(nodes);
  auto v = Kokkos::create_mirror_view(values);
  size_t i = 0;
  for (const auto& [node, sum] : sums) {
    n(i) = node;
    for (int k = 0; k < N; ++k) v(i, k) = sum[k];
    ++i;
  }
  Kokkos::deep_copy(nodes, n);
  Kokkos::deep_copy(values, v);
}

}  // namespace

// ---- dead loads -------------------------------------------------------------------------------------------

void DeadLoadModule::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  const auto sums = sumOverOwnedEnds<2>(*mesh_, edges_, [](const BoundaryEdge& e) {
    return std::array<double, 2>{0.5 * e.length * e.traction[0], 0.5 * e.length * e.traction[1]};
  });
  toViews<2>(sums, nodes_, forces_, "dead load");
  context.registry.add({"boundary load reference work", Location::Global, {"value"}, "J/m", false, true,
                        [this](std::vector<double>& v) { v = {referenceWork_}; },
                        [this](const std::vector<double>& v) { referenceWork_ = v.at(0); }});
}

double DeadLoadModule::loadWork(const ConstNodalView& u) const {
  const auto nodes = nodes_;
  const auto f = forces_;
  double work = 0.0;
  Kokkos::parallel_reduce(
      "fracas::dead_load_work", Kokkos::RangePolicy<ExecSpace>(0, nodes.extent(0)),
      KOKKOS_LAMBDA(const int k, double& sum) { sum += f(k, 0) * u(nodes(k), 0) + f(k, 1) * u(nodes(k), 1); },
      work);
  return work;
}

void DeadLoadModule::initialize(NodalView displacementOwned, NodalView) {
  const double local = loadWork(displacementOwned);
  Teuchos::reduceAll(*mesh_->comm(), Teuchos::REDUCE_SUM, 1, &local, &referenceWork_);
}

void DeadLoadModule::addForces(const StepState& state, NodalView forceOwned) {
  const auto nodes = nodes_;
  const auto f = forces_;
  forEachItem(
      state.loops, "fracas::dead_loads", static_cast<int>(nodes.extent(0)), KOKKOS_LAMBDA(const int k) {
        forceOwned(nodes(k), 0) += f(k, 0);
        forceOwned(nodes(k), 1) += f(k, 1);
      });
}

void DeadLoadModule::addEnergy(const StepState& state, EnergyLedger& ledger) const {
  // Dead loads: the work done since the start is f . (u - u_start); rank 0 carries the reference share.
  const double reference = mesh_->rank() == 0 ? referenceWork_ : 0.0;
  ledger.add("boundary load work", EnergyKind::Input, loadWork(state.displacementOwned) - reference);
}

// ---- ramped loads ------------------------------------------------------------------------------------------

void RampedLoadModule::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  const auto sums = sumOverOwnedEnds<2>(*mesh_, edges_, [](const BoundaryEdge& e) {
    return std::array<double, 2>{0.5 * e.length * e.traction[0], 0.5 * e.length * e.traction[1]};
  });
  toViews<2>(sums, nodes_, forces_, "ramped load");
  previous_ = Kokkos::View<double* [2], MemSpace>("ramped load previous displacement", nodes_.extent(0));
  const LO nOwned = mesh_->numOwnedNodes();
  work_ = Kokkos::View<double*, MemSpace>("ramped load work", nodes_.extent(0));
  context.registry.add({"ramped load time", Location::Global, {"value"}, "s", false, true,
                        [this](std::vector<double>& v) { v = {previousTime_}; },
                        [this](const std::vector<double>& v) { previousTime_ = v.at(0); }});
  // Per loaded node: the displacement at the last accumulate and the work done there so far.
  context.registry.add({"ramped load state", Location::Node, {"x", "y", "work"}, "m, J/m", false, true,
                        [this, nOwned](std::vector<double>& values) {
                          values.assign(3 * nOwned, 0.0);
                          auto n = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes_);
                          auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), previous_);
                          auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), work_);
                          for (size_t k = 0; k < n.extent(0); ++k) {
                            for (int d = 0; d < 2; ++d) values[3 * n(k) + d] = p(k, d);
                            values[3 * n(k) + 2] = w(k);
                          }
                        },
                        [this](const std::vector<double>& values) {
                          auto n = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes_);
                          auto p = Kokkos::create_mirror_view(previous_);
                          auto w = Kokkos::create_mirror_view(work_);
                          for (size_t k = 0; k < n.extent(0); ++k) {
                            for (int d = 0; d < 2; ++d) p(k, d) = values.at(3 * n(k) + d);
                            w(k) = values.at(3 * n(k) + 2);
                          }
                          Kokkos::deep_copy(previous_, p);
                          Kokkos::deep_copy(work_, w);
                        }});
}

void RampedLoadModule::initialize(NodalView u, NodalView) {
  const auto nodes = nodes_;
  const auto previous = previous_;
  Kokkos::parallel_for(
      "fracas::ramped_load_start", Kokkos::RangePolicy<ExecSpace>(0, nodes.extent(0)), KOKKOS_LAMBDA(const int k) {
        previous(k, 0) = u(nodes(k), 0);
        previous(k, 1) = u(nodes(k), 1);
      });
  Kokkos::deep_copy(work_, 0.0);
  previousTime_ = 0.0;
}

void RampedLoadModule::addForces(const StepState& state, NodalView forceOwned) {
  // Asked at the end of the step, before the integrator's clock moves on.
  const double r = ramp(state.time + state.dt);
  const auto nodes = nodes_;
  const auto f = forces_;
  forEachItem(
      state.loops, "fracas::ramped_loads", static_cast<int>(nodes.extent(0)), KOKKOS_LAMBDA(const int k) {
        forceOwned(nodes(k), 0) += r * f(k, 0);
        forceOwned(nodes(k), 1) += r * f(k, 1);
      });
}

void RampedLoadModule::accumulate(const StepState& state) {
  const double mean = 0.5 * (ramp(previousTime_) + ramp(state.time));
  const auto nodes = nodes_;
  const auto f = forces_;
  const auto previous = previous_;
  const auto u = state.displacementOwned;
  const auto work = work_;
  forEachItem(
      "fracas::ramped_load_work", static_cast<int>(nodes.extent(0)), KOKKOS_LAMBDA(const int k) {
        for (int d = 0; d < 2; ++d) {
          work(k) += mean * f(k, d) * (u(nodes(k), d) - previous(k, d));
          previous(k, d) = u(nodes(k), d);
        }
      });
  previousTime_ = state.time;
}

void RampedLoadModule::addEnergy(const StepState&, EnergyLedger& ledger) const {
  ledger.add("boundary load work", EnergyKind::Input, sumOf(work_));
}

// ---- absorbing boundaries ---------------------------------------------------------------------------------

void AbsorbingModule::setup(const SetupContext& context) {
  const double rho = density_, cp = cp_, cs = cs_;
  const auto sums = sumOverOwnedEnds<3>(context.mesh, edges_, [=](const BoundaryEdge& e) {
    // C = rho L/2 (c_p n n^T + c_s t t^T), t = (-n_y, n_x)
    const double w = 0.5 * rho * e.length, nx = e.normal[0], ny = e.normal[1];
    return std::array<double, 3>{w * (cp * nx * nx + cs * ny * ny), w * (cp * ny * ny + cs * nx * nx),
                                 w * (cp - cs) * nx * ny};
  });
  toViews<3>(sums, nodes_, dashpots_, "absorbing");
  absorbed_ = Kokkos::View<double*, MemSpace>("absorbed energy", nodes_.extent(0));
  const LO nOwned = context.mesh.numOwnedNodes();
  context.registry.add(
      {"absorbed energy", Location::Node, {"value"}, "J/m", false, true,
       [this, nOwned](std::vector<double>& values) {
         values.assign(nOwned, 0.0);
         auto n = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes_);
         auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), absorbed_);
         for (size_t k = 0; k < n.extent(0); ++k) values[n(k)] = a(k);
       },
       [this](const std::vector<double>& values) {
         auto n = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes_);
         auto a = Kokkos::create_mirror_view(absorbed_);
         for (size_t k = 0; k < n.extent(0); ++k) a(k) = values.at(n(k));
         Kokkos::deep_copy(absorbed_, a);
       }});
}

void AbsorbingModule::addNodalDamping(Kokkos::View<double* [3], MemSpace> damping) const {
  const auto nodes = nodes_;
  const auto c = dashpots_;
  Kokkos::parallel_for(
      "fracas::absorbing_dashpots", Kokkos::RangePolicy<ExecSpace>(0, nodes.extent(0)), KOKKOS_LAMBDA(const int k) {
        for (int j = 0; j < 3; ++j) damping(nodes(k), j) += c(k, j);
      });
}

void AbsorbingModule::accumulate(const StepState& state) {
  const auto nodes = nodes_;
  const auto c = dashpots_;
  const auto absorbed = absorbed_;
  const auto v = state.velocityOwned;
  const double dt = state.dt;
  forEachItem(
      "fracas::absorbed_energy", static_cast<int>(nodes.extent(0)), KOKKOS_LAMBDA(const int k) {
        const double vx = v(nodes(k), 0), vy = v(nodes(k), 1);
        absorbed(k) += dt * (c(k, 0) * vx * vx + c(k, 1) * vy * vy + 2.0 * c(k, 2) * vx * vy);
      });
}

void AbsorbingModule::addEnergy(const StepState&, EnergyLedger& ledger) const {
  ledger.add("absorbed at boundaries", EnergyKind::Dissipated, sumOf(absorbed_));
}

// ---- fixed boundaries -------------------------------------------------------------------------------------

namespace {
Kokkos::View<int*, MemSpace> ownedLocalIds(const Discretization& mesh, const std::vector<long long>& gids) {
  std::vector<int> lids;
  const auto& map = *mesh.ownedNodeMap();
  for (long long g : gids)
    if (map.isNodeGlobalElement(g)) lids.push_back(map.getLocalElement(g));
  Kokkos::View<int*, MemSpace> view("fixed nodes", lids.size());
  auto h = Kokkos::create_mirror_view(view);
  for (size_t i = 0; i < lids.size(); ++i) h(i) = lids[i];
  Kokkos::deep_copy(view, h);
  return view;
}
}  // namespace

void FixedModule::setup(const SetupContext& context) {
  x_ = ownedLocalIds(context.mesh, xGlobal_);
  y_ = ownedLocalIds(context.mesh, yGlobal_);
}

void FixedModule::constrain(NodalView v, NodalView a) const {
  for (const auto& [nodes, component] : {std::pair{x_, 0}, std::pair{y_, 1}}) {
    const int c = component;
    const auto ids = nodes;
    forEachItem(
        "fracas::fix", static_cast<int>(ids.extent(0)), KOKKOS_LAMBDA(const int k) {
          v(ids(k), c) = 0.0;
          a(ids(k), c) = 0.0;
        });
  }
}

}  // namespace fracas::boundaries
