#include "fracas/elasticity/ElasticityModule.hpp"

#include "fracas/elasticity/CstBlockKernel.hpp"
#include "fracas/elasticity/ElementFrequency.hpp"
#include "fracas/Errors.hpp"
#include "fracas/Gather.hpp"
#include "fracas/Parameters.hpp"
#include "fracas/ViewHelpers.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace fracas::elasticity {

Teuchos::ParameterList elasticityValidParameters() {
  Teuchos::ParameterList valid("Elasticity");
  params::addDouble(valid, "Mass damping", 0.0, "1/s",
                    "Mass-proportional viscous damping alpha: nodal force -alpha m v (integrated implicitly).", 0.0);
  params::addDouble(valid, "Stiffness damping", 0.0, "s",
                    "Stiffness-proportional (Rayleigh) damping beta: element stress += beta C : dE/dt. Shortens "
                    "the stable time step.",
                    0.0);
  params::addDouble(valid, "Stiffness damping half width", 0.0, "m",
                    "0: the stiffness damping acts in every element; > 0: only in the elements whose centroid lies "
                    "within this distance of the mesh lines (Scene->Mesh->Lines, the faults), a layer along them; "
                    "only those elements then shorten the stable time step.",
                    0.0);
  return valid;
}

void ElasticityModule::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  displacement_ = context.displacementOverlap;
  density_ = context.material.density;
  constants_ = {context.material.lameLambda(),  context.material.shearModulus(), context.initialStress.xx,
                context.initialStress.yy,       context.initialStress.xy,     damping_.stiffnessProportional};

  const LO ne = mesh_->numLocalElements();
  geometry_.gradN = GradientView<MemSpace>("gradN", ne);
  geometry_.area = Kokkos::View<double*, MemSpace>("area", ne);
  auto g = Kokkos::create_mirror_view(geometry_.gradN);
  auto area = Kokkos::create_mirror_view(geometry_.area);
  auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->elementNodes());
  auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->coordinates());
  auto gids = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->elementGlobalIds());
  const bool layer = !damping_.stiffnessDampedElements.empty();
  elementDamping_ = Kokkos::View<double*, MemSpace>("element stiffness damping", layer ? ne : 0);
  auto beta = Kokkos::create_mirror_view(elementDamping_);
  elementOmega2_.assign(ne, 0.0);
  elementDamped_.assign(ne, 0);
  for (LO e = 0; e < ne; ++e) {
    const double x[3] = {X(nodes(e, 0), 0), X(nodes(e, 1), 0), X(nodes(e, 2), 0)};
    const double y[3] = {X(nodes(e, 0), 1), X(nodes(e, 1), 1), X(nodes(e, 2), 1)};
    const double twiceArea = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (!(twiceArea > 0.0)) {
      std::ostringstream msg;
      msg << "element " << gids(e) << " is inverted or degenerate (signed area " << 0.5 * twiceArea << " m^2)";
      throw InputError(msg.str());
    }
    double ge[3][2];
    for (int a = 0; a < 3; ++a) {
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      ge[a][0] = (y[b] - y[c]) / twiceArea;
      ge[a][1] = (x[c] - x[b]) / twiceArea;
      g(e, a, 0) = ge[a][0];
      g(e, a, 1) = ge[a][1];
    }
    area(e) = 0.5 * twiceArea;
    elementOmega2_[e] = maxElementOmegaSquared(ge, area(e), constants_.lambda, constants_.mu, density_);
    const bool damped = !layer || damping_.stiffnessDampedElements.at(gids(e));
    elementDamped_[e] = damped;
    if (layer) beta(e) = damped ? damping_.stiffnessProportional : 0.0;
  }
  Kokkos::deep_copy(elementDamping_, beta);
  Kokkos::deep_copy(geometry_.gradN, g);
  Kokkos::deep_copy(geometry_.area, area);
  cornerForces_ = Kokkos::View<double* [2], MemSpace>("corner forces", 3 * ne);
  direct_ = directCorners(*mesh_, kBlockElements);
  limit_ = elasticLimit(nullptr);

  const LO nOwned = mesh_->numOwnedNodes();
  mass_ = Kokkos::View<double*, MemSpace>("elastic nodal mass", nOwned);
  {
    const auto offsets = mesh_->elementCornerGather().offsets;
    const auto slots = mesh_->elementCornerGather().slots;
    const auto areas = geometry_.area;
    const double rho = density_;
    const auto mass = mass_;
    Kokkos::parallel_for(
        "fracas::lumped_mass", Kokkos::RangePolicy<ExecSpace>(0, nOwned), KOKKOS_LAMBDA(const int i) {
          double m = 0.0;
          for (int k = offsets(i); k < offsets(i + 1); ++k) m += rho * areas(slots(k) / 3) / 3.0;
          mass(i) = m;
        });
  }

  const auto owned = mesh_->ownedElements();
  auto& registry = context.registry;
  registry.add({"stress", Location::Element, {"xx", "yy", "xy"}, "Pa", true, false,
                [this](std::vector<double>& values) { values = ownedCauchyStress(displacement_); }, nullptr});
  if (damping_.stiffnessProportional > 0.0) {
    viscousPower_ = Kokkos::View<double*, MemSpace>("viscous power", ne);
    viscousDissipation_ = Kokkos::View<double*, MemSpace>("viscous dissipation", owned.extent(0));
    const auto ownedHost = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), owned);
    ownedAreLocal_ = static_cast<LO>(ownedHost.extent(0)) == ne;
    for (size_t k = 0; ownedAreLocal_ && k < ownedHost.extent(0); ++k)
      ownedAreLocal_ = ownedHost(k) == static_cast<LO>(k);
    registry.add(checkpointedField("stiffness damping dissipation", Location::Element, "J/m", viscousDissipation_));
  }
  if (damping_.massProportional > 0.0) {
    massDampingDissipation_ = Kokkos::View<double*, MemSpace>("mass damping dissipation", nOwned);
    registry.add(checkpointedField("mass damping dissipation", Location::Node, "J/m", massDampingDissipation_));
  }
}

TimeStepLimit ElasticityModule::elasticLimit(const std::vector<char>* among) const {
  const bool layer = !damping_.stiffnessDampedElements.empty();
  double omega2Max = 0.0, omega2MaxDamped = 0.0;  // over the elements, over the damped ones
  for (size_t e = 0; e < elementOmega2_.size(); ++e) {
    if (among && !(*among)[e]) continue;
    omega2Max = std::max(omega2Max, elementOmega2_[e]);
    if (elementDamped_[e]) omega2MaxDamped = std::max(omega2MaxDamped, elementOmega2_[e]);
  }
  // Every rank must agree on the step: take the global maximum frequencies. The step is the smaller of the
  // undamped limit 2 / w over all elements and the damped one over the damped elements (the same element set
  // without a layer); each is decreasing in w, so the highest frequency of each set bounds it.
  const double omegaMax[2] = {std::sqrt(omega2Max), std::sqrt(omega2MaxDamped)};
  double globalOmega[2] = {omegaMax[0], omegaMax[1]};
  Teuchos::reduceAll(*mesh_->comm(), Teuchos::REDUCE_MAX, 2, omegaMax, globalOmega);
  const double xi = 0.5 * damping_.stiffnessProportional * globalOmega[1];
  const double dampedLimit = globalOmega[1] > 0.0 ? 2.0 / globalOmega[1] * (std::sqrt(1.0 + xi * xi) - xi)
                                                  : std::numeric_limits<double>::infinity();
  TimeStepLimit limit;
  limit.dt = std::min(globalOmega[0] > 0.0 ? 2.0 / globalOmega[0] : std::numeric_limits<double>::infinity(),
                      dampedLimit);
  std::ostringstream why;
  why << (among ? "elastic, the elements of the slow nodes" : "elastic") << ": highest element frequency "
      << globalOmega[0] << " rad/s";
  if (xi > 0.0) {
    why << ", stiffness damping ratio " << xi << " at " << (layer ? "the damping layer's highest, " : "it");
    if (layer) why << globalOmega[1] << " rad/s";
  }
  if (layer) {
    long long dampedCount = 0, total = 0;
    const auto owned = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->ownedElements());
    for (size_t k = 0; k < owned.extent(0); ++k) dampedCount += elementDamped_[owned(k)];
    Teuchos::reduceAll(*mesh_->comm(), Teuchos::REDUCE_SUM, 1, &dampedCount, &total);
    why << "; stiffness damping in " << total << " elements of the layer";
  }
  limit.reason = why.str();
  return limit;
}

void ElasticityModule::addLumpedMass(Kokkos::View<double*, MemSpace> mass) const {
  const auto own = mass_;
  Kokkos::parallel_for(
      "fracas::add_mass", Kokkos::RangePolicy<ExecSpace>(0, own.extent(0)),
      KOKKOS_LAMBDA(const int i) { mass(i) += own(i); });
}

void ElasticityModule::addNodalDamping(Kokkos::View<double* [3], MemSpace> damping) const {
  if (damping_.massProportional <= 0.0) return;
  const auto mass = mass_;
  const double alpha = damping_.massProportional;
  Kokkos::parallel_for(
      "fracas::mass_damping", Kokkos::RangePolicy<ExecSpace>(0, mass.extent(0)), KOKKOS_LAMBDA(const int i) {
        damping(i, 0) += alpha * mass(i);
        damping(i, 1) += alpha * mass(i);
      });
}

TimeStepLimit ElasticityModule::stableTimeStep() const { return limit_; }

HostCstKernel ElasticityModule::kernel(const StepState& state) const {
  return {mesh_->elementNodes(), geometry_.gradN, geometry_.area, state.displacementOverlap,
          state.velocityOverlap, constants_,      cornerForces_,  viscousPower_,  elementDamping_};
}

void ElasticityModule::addForces(const StepState& state, NodalView forceOwned) {
  HostCstKernel forces = kernel(state);
  forces.cornerTarget = direct_.target;
  forces.force = forceOwned;
  forces.blockFirstNode = direct_.blockFirstNode;
  forces.blockFirstTarget = direct_.blockFirstTarget;
  if (ownedAreLocal_) {  // the dissipation summed by the kernel itself (accumulate then has nothing to add)
    forces.dissipation = viscousDissipation_;
    forces.dissipationStep = state.dt;
  }
  computeElementForces(forces, mesh_->numLocalElements(), state.loops);
  gatherSlots(direct_.shared, cornerForces_, forceOwned, state.loops);
}

void ElasticityModule::accumulate(const StepState& state) {
  if (damping_.stiffnessProportional > 0.0 && !ownedAreLocal_) accumulateViscous(state.dt, nullptr);
  if (damping_.massProportional > 0.0) accumulateMassDamping(state, nullptr);
}

void ElasticityModule::splitRates(const Kokkos::View<const char*, MemSpace>& fastOverlapNodes) {
  rates_ = splitElementsByRate(*mesh_, fastOverlapNodes);
  slowLimit_ = elasticLimit(&rates_.slowElements);
}

void ElasticityModule::addForcesAt(StepRate rate, const StepState& state, NodalView forceOwned) {
  const RateElements& share = rate == StepRate::Fast ? rates_.fast : rates_.slow;
  // A block that holds elements of both rates is computed at both; each gather sums only its own rate's nodes.
  // So every corner goes to its slot here (no direct corners, which would write the other rate's nodes too).
  computeElementForces(kernel(state), mesh_->numLocalElements(), share.blocks);
  gatherSlots(share.gather, cornerForces_, forceOwned);
}

void ElasticityModule::accumulateAt(StepRate rate, const StepState& state) {
  const RateElements& share = rate == StepRate::Fast ? rates_.fast : rates_.slow;
  if (damping_.stiffnessProportional > 0.0) accumulateViscous(state.dt, &share.dissipating);
  if (damping_.massProportional > 0.0) accumulateMassDamping(state, &share.nodes);
}

void ElasticityModule::accumulateViscous(double dt, const Kokkos::View<int*, MemSpace>* positions) const {
  const auto owned = mesh_->ownedElements();
  const auto power = viscousPower_;
  const auto dissipation = viscousDissipation_;
  if (!positions) {
    Kokkos::parallel_for(
        "fracas::accumulate_viscous", Kokkos::RangePolicy<ExecSpace>(0, owned.extent(0)),
        KOKKOS_LAMBDA(const int k) { dissipation(k) += dt * power(owned(k)); });
    return;
  }
  const auto listed = *positions;
  Kokkos::parallel_for(
      "fracas::accumulate_viscous_listed", Kokkos::RangePolicy<ExecSpace>(0, listed.extent(0)),
      KOKKOS_LAMBDA(const int j) {
        const int k = listed(j);
        dissipation(k) += dt * power(owned(k));
      });
}

void ElasticityModule::accumulateMassDamping(const StepState& state, const Kokkos::View<int*, MemSpace>* nodes) const {
  const double dt = state.dt, alpha = damping_.massProportional;
  const auto mass = mass_;
  const auto v = state.velocityOwned;
  const auto dissipation = massDampingDissipation_;
  const auto add = KOKKOS_LAMBDA(const int i) {
    dissipation(i) += dt * alpha * mass(i) * (v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1));
  };
  if (!nodes) {
    Kokkos::parallel_for("fracas::accumulate_mass_damping", Kokkos::RangePolicy<ExecSpace>(0, mass.extent(0)), add);
    return;
  }
  const auto listed = *nodes;
  Kokkos::parallel_for(
      "fracas::accumulate_mass_damping_listed", Kokkos::RangePolicy<ExecSpace>(0, listed.extent(0)),
      KOKKOS_LAMBDA(const int j) { add(listed(j)); });
}

void ElasticityModule::addEnergy(const StepState& state, EnergyLedger& ledger) const {
  const auto owned = mesh_->ownedElements();
  const auto nodes = mesh_->elementNodes();
  const auto gradN = geometry_.gradN;
  const auto area = geometry_.area;
  const auto u = state.displacementOverlap;
  const ElasticConstants c = constants_;
  double strain = 0.0;
  Kokkos::parallel_reduce(
      "fracas::strain_energy", Kokkos::RangePolicy<ExecSpace>(0, owned.extent(0)),
      KOKKOS_LAMBDA(const int k, double& sum) {
        const int e = owned(k);
        double g[3][2];
        int n[3];
        loadElement(e, nodes, gradN, n, g);
        const ElementStrain s = elementStrain(g, n, u);
        const double tr = s.E[0] + s.E[1];
        const double EE = s.E[0] * s.E[0] + s.E[1] * s.E[1] + 2.0 * s.E[2] * s.E[2];
        const double prestressWork = c.s0xx * s.E[0] + c.s0yy * s.E[1] + 2.0 * c.s0xy * s.E[2];
        sum += area(e) * (prestressWork + 0.5 * c.lambda * tr * tr + c.mu * EE);
      },
      strain);
  ledger.add("strain", EnergyKind::Stored, strain);
  if (damping_.stiffnessProportional > 0.0)
    ledger.add("stiffness damping", EnergyKind::Dissipated, sumOf(viscousDissipation_));
  if (damping_.massProportional > 0.0)
    ledger.add("mass damping", EnergyKind::Dissipated, sumOf(massDampingDissipation_));
}

namespace {

// sigma = F S F^T / det F of element e for the displacement u (host views).
template <class Nodes, class Gradients, class Displacement>
std::array<double, 3> elementCauchyStress(int e, const Nodes& nodes, const Gradients& gradN, const Displacement& u,
                                          const ElasticConstants& constants) {
  double g[3][2];
  int n[3];
  loadElement(e, nodes, gradN, n, g);
  const ElementStrain s = elementStrain(g, n, u);
  double S[3], FS[2][2];
  referenceStateStress(constants, s.E, S);
  firstPiola(s.F, S, FS);
  const auto& F = s.F;
  const double J = F[0][0] * F[1][1] - F[0][1] * F[1][0];
  return {(FS[0][0] * F[0][0] + FS[0][1] * F[0][1]) / J, (FS[1][0] * F[1][0] + FS[1][1] * F[1][1]) / J,
          (FS[0][0] * F[1][0] + FS[0][1] * F[1][1]) / J};
}

}  // namespace

std::vector<double> ElasticityModule::ownedCauchyStress(const ConstNodalView& u) const {
  const auto owned = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->ownedElements());
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->elementNodes());
  const auto gradN = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), geometry_.gradN);
  const auto uh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  std::vector<double> values(3 * owned.extent(0));
  for (size_t k = 0; k < owned.extent(0); ++k) {
    const auto sigma = elementCauchyStress(owned(k), nodes, gradN, uh, constants_);
    std::copy(sigma.begin(), sigma.end(), values.begin() + 3 * k);
  }
  return values;
}

std::array<double, 3> ElasticityModule::cauchyStress(int localElement) const {
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->elementNodes());
  const auto gradN = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), geometry_.gradN);
  const auto uh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), displacement_);
  return elementCauchyStress(localElement, nodes, gradN, uh, constants_);
}

}  // namespace fracas::elasticity
