#include "fracas/interfaces/InterfaceSet.hpp"

#include "fracas/Errors.hpp"
#include "fracas/ViewHelpers.hpp"
#include "fracas/interfaces/InterfaceForces.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fracas::interfaces {

namespace {

// Stored energy of one end (half an edge of length h) on the current, damaged elastic curves [J/m]: normal
// (contact or cohesive opening), cohesive shear, friction spring.
struct EndEnergy {
  double normal = 0.0, shear = 0.0, friction = 0.0;
};

KOKKOS_INLINE_FUNCTION EndEnergy endEnergy(const InterfaceLaw& law, double h, double frictionPenalty, double opening,
                                           double slip, double damage, double stick) {
  const double w = 0.5 * h;
  EndEnergy e{0.0, 0.0, 0.25 * frictionPenalty * stick * stick};
  if (opening < 0.0) e.normal = 0.25 * law.cohesion.penalty * opening * opening;
  if (law.cohesive) {
    const CohesiveEnergy c = cohesiveEnergy(law.cohesion, h, opening, slip, damage);
    if (opening > 0.0) e.normal = w * c.normal;
    e.shear = w * c.shear;
  }
  return e;
}

std::string at(double x, double y) {
  std::ostringstream out;
  out << "(" << x << ", " << y << ") m";
  return out.str();
}

}  // namespace

double cohesiveFrictionPenalty(double staticFriction, double normalStress, const CohesiveParameters& cohesion) {
  const double peak = staticFriction * std::max(0.0, -normalStress);
  return std::max(peak / (2.0 * cohesion.cohesion), 0.01) * cohesion.penalty;
}

InterfaceSet::InterfaceSet(std::string label, std::vector<InterfaceLaw> laws, std::vector<InterfaceInput> interfaces,
                           const MeshData& mesh, double ruptureThreshold)
    : label_(std::move(label)), laws_(std::move(laws)), inputs_(std::move(interfaces)),
      ruptureThreshold_(ruptureThreshold) {
  smallestLength_ = inputs_.empty() ? 0.0 : INFINITY;
  for (const auto& in : inputs_) {
    const auto& tri = mesh.triangles.at(in.edge.elementA);
    int j = 0;
    while (j < 3 && !(tri[j] == in.edge.nodesA[0] && tri[(j + 1) % 3] == in.edge.nodesA[1])) ++j;
    if (j == 3) throw std::logic_error("interface nodes are not a side of its element A");
    edgeInA_.push_back(j);
    const auto& p = mesh.nodes[in.edge.nodesA[0]];
    const auto& q = mesh.nodes[in.edge.nodesA[1]];
    endPoints_.push_back({p, q});
    smallestLength_ = std::min(smallestLength_, edgeLength(endPoints_.size() - 1));
    const auto& law = laws_.at(in.law);
    largestStiffness_ = std::max(largestStiffness_, law.cohesive ? law.cohesion.penalty + in.frictionPenalty
                                                                 : std::max(law.cohesion.penalty, in.frictionPenalty));
  }
}

void InterfaceSet::selectLocal(const Discretization& mesh) {
  const auto& overlap = *mesh.overlapNodeMap();
  const LO nOwned = mesh.numOwnedNodes();
  std::vector<LO> ownedIndex(mesh.numLocalElements(), -1);
  {
    auto owned = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.ownedElements());
    for (size_t k = 0; k < owned.extent(0); ++k) ownedIndex[owned(k)] = static_cast<LO>(k);
  }
  std::vector<std::array<int, 4>> lids;
  for (size_t g = 0; g < inputs_.size(); ++g) {
    const auto& e = inputs_[g].edge;
    const std::array<long long, 4> gids = {e.nodesA[0], e.nodesA[1], e.nodesB[0], e.nodesB[1]};
    std::array<int, 4> lid;
    bool touchesOwned = false;
    for (int c = 0; c < 4; ++c) {
      lid[c] = overlap.isNodeGlobalElement(gids[c]) ? overlap.getLocalElement(gids[c]) : -1;
      touchesOwned = touchesOwned || (lid[c] >= 0 && lid[c] < nOwned);
    }
    // Computed where it reaches an owned node, and by the owner of element A, which owns its state (traces,
    // energies, checkpoints; A's owner keeps A and the element coupled to it, so all four nodes are there).
    const LO a = mesh.localElement(e.elementA);
    if (!touchesOwned && !(a >= 0 && ownedIndex[a] >= 0)) continue;
    if (a < 0 || mesh.localElement(e.elementB) < 0 || *std::min_element(lid.begin(), lid.end()) < 0)
      throw std::logic_error("an interface this rank computes is not local (MeshData::coupledElements?)");
    localToGlobal_.push_back(g);
    localElementA_.push_back(a);
    ownedIndexA_.push_back(ownedIndex[a]);
    lids.push_back(lid);
  }
  const size_t n = localToGlobal_.size();
  nodes_ = Kokkos::View<int* [4], MemSpace>("interface nodes", n);
  auto h = Kokkos::create_mirror_view(nodes_);
  std::vector<std::vector<LO>> slots(nOwned);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 4; ++c) {
      h(i, c) = lids[i][c];
      // Slot 4 i + 2 k + side for node c = 2 side + k.
      const int side = c / 2, k = c % 2;
      if (lids[i][c] < nOwned) slots[lids[i][c]].push_back(static_cast<LO>(4 * i + 2 * k + side));
    }
  Kokkos::deep_copy(nodes_, h);
  for (auto& s : slots) std::sort(s.begin(), s.end());
  gather_ = gatherListsFromSlots(slots);
  std::vector<GO> owned;
  for (size_t i = 0; i < n; ++i)
    if (ownedIndexA_[i] >= 0) owned.push_back(static_cast<GO>(localToGlobal_[i]));
  ownedInterfaces_ = mesh.entityLayout(owned, static_cast<long long>(inputs_.size()));
}

void InterfaceSet::solveOffsets(const InitialStress& stress, std::vector<std::array<double, 5>>& offsets,
                                std::vector<std::array<double, 3>>& initialEnergy) const {
  // Every interface of the set, on every rank, from the reference end points: a refusal is the same everywhere.
  offsets.resize(inputs_.size());
  initialEnergy.resize(inputs_.size());
  for (size_t i = 0; i < inputs_.size(); ++i) {
    const auto& in = inputs_[i];
    const InterfaceLaw& law = laws_[in.law];
    const CohesiveParameters& c = law.cohesion;
    const double x0 = endPoints_[i][0][0], y0 = endPoints_[i][0][1];
    const double dx = endPoints_[i][1][0] - x0, dy = endPoints_[i][1][1] - y0;
    const double h = edgeLength(i), t[2] = {dx / h, dy / h}, n[2] = {t[1], -t[0]};
    const auto traction = stress.traction(n[0], n[1]);
    const double sigma = traction[0] * n[0] + traction[1] * n[1], tau = traction[0] * t[0] + traction[1] * t[1];
    const std::string where = "the interface at " + at(x0 + 0.5 * dx, y0 + 0.5 * dy) + " (" + label_ + ")";
    double opening, energyN;
    if (sigma <= 0.0) {
      opening = sigma * h / c.penalty;
      energyN = 0.25 * c.penalty * opening * opening;
    } else if (law.cohesive && sigma < c.tensileStrength) {
      const CohesiveMode mode = tensileMode(c, h);
      opening = (1.0 - std::sqrt(1.0 - sigma / c.tensileStrength)) * mode.elastic;
      energyN = 0.5 * h * undamagedEnergy(mode, opening);
    } else {
      throw InputError(where + " is in tension " + std::to_string(sigma / 1e6) +
                       " MPa under the initial stress, beyond what it can carry");
    }
    // Shear: cohesion (if any) plus the friction spring carry tau0 at rest.
    const double pressure = std::max(0.0, -sigma), strength = in.staticFriction[0] * pressure;
    const double pf = in.frictionPenalty, magnitude = std::abs(tau), sign = tau < 0.0 ? -1.0 : 1.0;
    double slip, stick, cohesiveShear = 0.0, energyS = 0.0;
    if (!law.cohesive) {
      slip = stick = tau * h / pf;  // a nucleation patch starts above its strength: the first step caps it
    } else {
      const double C = c.cohesion, elastic = shearMode(c, h).elastic;
      const double spring = pf * elastic / h;  // friction stress per unit x = slip / elastic
      if (!(magnitude < C + strength))
        throw InputError(where + " fails under the initial stress: tau0 = " + std::to_string(magnitude / 1e6) +
                         " MPa is not below C_II^p + f_s sigma_n = " + std::to_string((C + strength) / 1e6) +
                         " MPa (raise 'Cohesion' or lower 'Closeness to failure')");
      // C (2x - x^2) + spring x = |tau| while the spring is below its strength; else C (2x - x^2) + strength.
      const double b = 2.0 * C + spring;
      double x = (b - std::sqrt(b * b - 4.0 * C * magnitude)) / (2.0 * C);
      double frictionStress = spring * x;
      if (frictionStress > strength) {
        x = 1.0 - std::sqrt(1.0 - (magnitude - strength) / C);
        frictionStress = strength;
      }
      slip = sign * x * elastic;
      stick = sign * frictionStress * h / pf;
      cohesiveShear = sign * C * cohesiveShape(x);
      energyS = 0.5 * h * undamagedEnergy(shearMode(c, h), x * elastic);
    }
    offsets[i] = {opening, slip, stick, cohesiveShear, sigma};
    initialEnergy[i] = {energyN, energyS, 0.25 * pf * stick * stick};
  }
}

void InterfaceSet::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  selectLocal(context.mesh);
  const size_t n = numLocal();
  using IntView = Kokkos::View<int*, MemSpace>;
  using RealView = Kokkos::View<double*, MemSpace>;
  law_ = hostFilled<IntView>("interface law", n, [&](size_t i) { return inputs_[localToGlobal_[i]].law; });
  frictionPenalty_ = hostFilled<RealView>("interface p^f", n,
                                          [&](size_t i) { return inputs_[localToGlobal_[i]].frictionPenalty; });
  lawTable_ = Kokkos::View<InterfaceLaw*, MemSpace>("interface laws", laws_.size());
  {
    auto h = Kokkos::create_mirror_view(lawTable_);
    for (size_t k = 0; k < laws_.size(); ++k) h(k) = laws_[k];
    Kokkos::deep_copy(lawTable_, h);
  }
  handover_ = Kokkos::View<double* [2], MemSpace>("interface hand-over radius", n);
  if (!handoverRadius_.empty()) {
    auto h = Kokkos::create_mirror_view(handover_);
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 2; ++k) h(i, k) = handoverRadius_[localToGlobal_[i]][k];
    Kokkos::deep_copy(handover_, h);
  }
  staticFriction_ = Kokkos::View<double* [2], MemSpace>("interface f_s", n);
  {
    auto h = Kokkos::create_mirror_view(staticFriction_);
    for (size_t i = 0; i < n; ++i)
      for (int k = 0; k < 2; ++k) h(i, k) = inputs_[localToGlobal_[i]].staticFriction[k];
    Kokkos::deep_copy(staticFriction_, h);
  }
  length_ = hostFilled<RealView>("interface length", n, [&](size_t i) { return edgeLength(localToGlobal_[i]); });
  constants_ = InterfaceConstantsView<MemSpace>("interface constants", n);
  {
    auto c = Kokkos::create_mirror_view(constants_);
    for (size_t i = 0; i < n; ++i) {
      const auto& in = inputs_[localToGlobal_[i]];
      double values[kNumInterfaceConstants];
      interfaceConstants(laws_[in.law], edgeLength(localToGlobal_[i]), in.frictionPenalty, values);
      for (int k = 0; k < kNumInterfaceConstants; ++k) c(i, k) = values[k];
    }
    Kokkos::deep_copy(constants_, c);
  }

  std::vector<std::array<double, 5>> offsets;
  std::vector<std::array<double, 3>> energy0;
  solveOffsets(context.initialStress, offsets, energy0);
  offsetN_ = hostFilled<RealView>("interface offset n", n, [&](size_t i) { return offsets[localToGlobal_[i]][0]; });
  offsetT_ = hostFilled<RealView>("interface offset t", n, [&](size_t i) { return offsets[localToGlobal_[i]][1]; });
  initialEnergy_ = Kokkos::View<double* [3], MemSpace>("interface initial energy", n);
  endState_ = EndStateView<MemSpace>("interface end state", 2 * n, kNumEndFields);
  endRecord_ = Kokkos::View<double**, MemSpace>("interface end record", 2 * n, kNumEndRecordFields);
  interfaceState_ = Kokkos::View<double**, MemSpace>("interface state", n, kNumInterfaceFields);
  {
    auto e0 = Kokkos::create_mirror_view(initialEnergy_);
    auto s = Kokkos::create_mirror_view(endState_);
    auto r = Kokkos::create_mirror_view(endRecord_);
    auto f = Kokkos::create_mirror_view(interfaceState_);
    auto pf = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), frictionPenalty_);
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), length_);
    for (size_t i = 0; i < n; ++i) {
      const auto& o = offsets[localToGlobal_[i]];
      for (int c = 0; c < 3; ++c) e0(i, c) = energy0[localToGlobal_[i]][c];
      for (int k = 0; k < 2; ++k) {
        const size_t q = 2 * i + k;
        s(q, kStick) = o[2];
        s(q, kLastSlip) = o[1];
        s(q, kLastOpening) = o[0];
        s(q, kLastCohesiveShear) = o[3];
        s(q, kLastFriction) = pf(i) / h(i) * o[2];
        s(q, kLastNormal) = o[4];
        r(q, kRuptureTime) = -1.0;
      }
      f(i, kWeakeningTime) = f(i, kBreakTime) = -1.0;
    }
    Kokkos::deep_copy(initialEnergy_, e0);
    Kokkos::deep_copy(endState_, s);
    Kokkos::deep_copy(endRecord_, r);
    Kokkos::deep_copy(interfaceState_, f);
  }
  ownedA_ = hostFilled<Kokkos::View<int*, MemSpace>>("interface owned", n, [&](size_t i) { return ownedIndexA_[i] >= 0; });
  slotForce_ = Kokkos::View<double* [2], MemSpace>("interface slot forces", 4 * n);
  registerState(context.registry);
}

void InterfaceSet::addForces(const StepState& state, NodalView force) {
  const size_t n = numLocal();
  if (n > 0) {
    const Geometry<MemSpace, ConstNodalView> geo{mesh_->coordinates(), state.displacementOverlap, nodes_, offsetN_,
                                                 offsetT_};
    // The forces are asked for at the end of the step (u_{n+1}) before the integrator advances its clock.
    const double time = state.time + state.dt, dt = state.dt, threshold = ruptureThreshold_;
    const InterfaceForceKernel<MemSpace, ConstNodalView> kernel{
        geo,       law_, lawTable_, length_, frictionPenalty_, constants_, staticFriction_, handover_, endState_,
        endRecord_, interfaceState_, slotForce_, time, dt, threshold};
    computeInterfaceForces(kernel, static_cast<int>(n), state.loops);
  }
  gatherSlots(gather_, slotForce_, force, state.loops);
}

void InterfaceSet::enableHandover(std::vector<std::array<double, 2>> radius) {
  if (radius.size() != inputs_.size()) throw std::logic_error("enableHandover: one radius pair per interface");
  handoverRadius_ = std::move(radius);
}

std::vector<size_t> InterfaceSet::ownedCohesionless() const {
  std::vector<size_t> out;
  auto times = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), interfaceState_);
  for (size_t i = 0; i < numLocal(); ++i) {
    if (ownedIndexA_[i] < 0) continue;
    const size_t g = localToGlobal_[i];
    if (!laws_[inputs_[g].law].cohesive || times(i, kBreakTime) >= 0.0) out.push_back(g);
  }
  return out;
}

void InterfaceSet::addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const {
  // Each end couples an A node and a B node by a spring of stiffness (h / 2) k / h = k / 2 in its stiffest
  // direction (k = p^c + p^f in shear with cohesion; the larger of p^c and p^f without): row sum 2 x k / 2.
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nodes_);
  auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rowSum);
  const LO nOwned = mesh_->numOwnedNodes();
  for (size_t i = 0; i < numLocal(); ++i) {
    const auto& in = inputs_[localToGlobal_[i]];
    const auto& law = laws_[in.law];
    const double k = law.cohesive ? law.cohesion.penalty + in.frictionPenalty
                                  : std::max(law.cohesion.penalty, in.frictionPenalty);
    for (int c = 0; c < 4; ++c)
      if (nodes(i, c) < nOwned) rows(nodes(i, c)) += k;
  }
  Kokkos::deep_copy(rowSum, rows);
}

InterfaceEnergy InterfaceSet::energy(const StepState& state) const {
  InterfaceEnergy total;
  const size_t n = numLocal();
  if (n == 0) return total;
  const Geometry<MemSpace, ConstNodalView> geo{mesh_->coordinates(), state.displacementOverlap, nodes_, offsetN_,
                                               offsetT_};
  const auto law = law_;
  const auto table = lawTable_;
  const auto length = length_, pf = frictionPenalty_;
  const auto s = endState_;
  const auto r = endRecord_;
  const auto e0 = initialEnergy_;
  const auto owned = ownedA_;
  const auto handover = handover_;
  double stored = 0.0, tensile = 0.0, shear = 0.0, friction = 0.0, work = 0.0;
  Kokkos::parallel_reduce(
      "fracas::interface_energy", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int i, double& st, double& te, double& sh, double& fr, double& wk) {
        if (!owned(i)) return;
        double nrm[2], tan[2];
        geo.frame(i, nrm, tan);
        const InterfaceLaw L = table(law(i));
        for (int k = 0; k < 2; ++k) {
          const int q = 2 * i + k;
          double opening, slip;
          geo.relative(i, k, nrm, tan, opening, slip);
          const bool released = (!L.cohesive || s(q, kDamage) >= 1.0) && geo.handedOver(i, k, handover(i, k));
          const EndEnergy e =
              released ? EndEnergy{} : endEnergy(L, length(i), pf(i), opening, slip, s(q, kDamage), s(q, kStick));
          st += e.normal + e.shear + e.friction - e0(i, 0) - e0(i, 1) - e0(i, 2);
          te += r(q, kDissipatedTensile);
          sh += r(q, kDissipatedShear);
          fr += r(q, kDissipatedFriction);
          wk += s(q, kWorkNormal) + s(q, kWorkCohesiveShear) + s(q, kWorkFriction);
        }
      },
      stored, tensile, shear, friction, work);
  // What the work's quadrature put in beyond what the law stores and dissipates.
  total = {stored, tensile, shear, friction, work - stored - tensile - shear - friction};
  return total;
}

std::vector<double> InterfaceSet::rootCohesionDissipation() const {
  const auto s = hostEndState();
  std::vector<double> perLocal(numLocal() * 2);
  for (size_t i = 0; i < numLocal(); ++i)
    for (int k = 0; k < 2; ++k) {
      perLocal[2 * i] += s[(2 * i + k) * kEndRowWidth + endRowColumn(kDissipatedTensile)];
      perLocal[2 * i + 1] += s[(2 * i + k) * kEndRowWidth + endRowColumn(kDissipatedShear)];
    }
  return rootPerInterface(2, perLocal);
}

std::vector<double> InterfaceSet::ownedElementLayout(int ncomp, const std::vector<double>& perLocal) const {
  const size_t nOwned = mesh_->ownedElements().extent(0);
  std::vector<double> values(nOwned * 3 * ncomp, 0.0);
  for (size_t i = 0; i < numLocal(); ++i) {
    if (ownedIndexA_[i] < 0) continue;
    const size_t row = (static_cast<size_t>(ownedIndexA_[i]) * 3 + edgeInA_[localToGlobal_[i]]) * ncomp;
    std::copy(perLocal.begin() + i * ncomp, perLocal.begin() + (i + 1) * ncomp, values.begin() + row);
  }
  return values;
}

std::vector<double> InterfaceSet::rootPerInterface(int ncomp, const std::vector<double>& perLocal) const {
  std::vector<double> owned;
  for (size_t i = 0; i < numLocal(); ++i)
    if (ownedIndexA_[i] >= 0) owned.insert(owned.end(), perLocal.begin() + i * ncomp, perLocal.begin() + (i + 1) * ncomp);
  return mesh_->gatherToRoot(ownedInterfaces_, ncomp, owned);
}

std::vector<double> InterfaceSet::hostEndState() const {
  auto s = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), endState_);
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), endRecord_);
  std::vector<double> values(s.extent(0) * kEndRowWidth);
  for (size_t q = 0; q < s.extent(0); ++q) {
    for (int f = 0; f < kNumEndFields; ++f) values[q * kEndRowWidth + f] = s(q, f);
    for (int f = 0; f < kNumEndRecordFields; ++f) values[q * kEndRowWidth + kNumEndFields + f] = r(q, f);
  }
  return values;
}

std::vector<double> InterfaceSet::rootEndDiagnostics() const {
  const auto s = hostEndState();
  auto offN = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), offsetN_);
  auto offT = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), offsetT_);
  constexpr int m = kEndDiagnostics;
  std::vector<double> perLocal(numLocal() * 2 * m);
  for (size_t i = 0; i < numLocal(); ++i)
    for (int k = 0; k < 2; ++k) {
      const double* e = &s[(2 * i + k) * kEndRowWidth];
      double* out = &perLocal[(2 * i + k) * m];
      out[0] = e[kLastSlip] - offT(i);
      out[1] = e[kLastOpening] - offN(i);
      out[2] = e[kSlipRate];
      out[3] = e[kLastCohesiveShear] + e[kLastFriction];
      out[4] = e[kLastNormal];
      out[5] = e[endRowColumn(kRuptureTime)];
    }
  return rootPerInterface(2 * m, perLocal);
}

std::vector<double> InterfaceSet::rootTraceValues() const {
  const auto s = hostEndState();
  auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), interfaceState_);
  std::vector<double> perLocal(numLocal() * 4);
  for (size_t i = 0; i < numLocal(); ++i) {
    const double d0 = s[2 * i * kEndRowWidth + kDamage], d1 = s[(2 * i + 1) * kEndRowWidth + kDamage];
    const double t0 = s[2 * i * kEndRowWidth + endRowColumn(kDamageType)];
    const double t1 = s[(2 * i + 1) * kEndRowWidth + endRowColumn(kDamageType)];
    perLocal[4 * i + 0] = f(i, kWeakeningTime);
    perLocal[4 * i + 1] = f(i, kBreakTime);
    perLocal[4 * i + 2] = 0.5 * (d0 + d1);
    perLocal[4 * i + 3] = d0 + d1 > 0.0 ? (d0 * t0 + d1 * t1) / (d0 + d1) : 0.0;
  }
  return rootPerInterface(4, perLocal);
}

std::vector<double> InterfaceSet::ownedElementDamage() const {
  // On rank 0, over the interfaces in global order: each element sums its sides in the same order on any rank count.
  const auto traces = rootTraceValues();
  std::vector<double> root;
  if (mesh_->rank() == 0) {
    root.assign(mesh_->numGlobalElements(), 0.0);
    for (size_t g = 0; g < inputs_.size(); ++g) {
      const double share = traces[4 * g + 2] / 3.0;
      root[inputs_[g].edge.elementA] += share;
      root[inputs_[g].edge.elementB] += share;
    }
  }
  return mesh_->scatterFromRoot(Location::Element, 1, root);
}

void InterfaceSet::registerState(StateRegistry& registry) {
  // One element field: for each side j of element A, the end fields of both ends and the interface fields.
  static const char* endNames[kEndRowWidth] = {
      "damage", "stick", "slip path", "last slip", "last opening", "last normal traction", "last cohesive shear",
      "last friction", "work normal", "work cohesive shear", "work friction", "slip rate",  // EndField
      "damage type", "dissipated tensile", "dissipated shear", "dissipated friction", "rupture time"};
  static const char* interfaceNames[kNumInterfaceFields] = {"weakening time", "break time"};
  constexpr int perInterface = 2 * kEndRowWidth + kNumInterfaceFields;
  FieldEntry entry;
  entry.name = "interfaces " + label_ + " state";
  entry.location = Location::Element;
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 2; ++k)
      for (int f = 0; f < kEndRowWidth; ++f)
        entry.components.push_back("side " + std::to_string(j) + " end " + std::to_string(k) + " " + endNames[f]);
    for (int f = 0; f < kNumInterfaceFields; ++f)
      entry.components.push_back("side " + std::to_string(j) + " " + interfaceNames[f]);
  }
  entry.checkpoint = true;
  entry.read = [this](std::vector<double>& values) {
    const auto s = hostEndState();
    auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), interfaceState_);
    std::vector<double> perLocal(numLocal() * perInterface);
    for (size_t i = 0; i < numLocal(); ++i) {
      double* out = &perLocal[i * perInterface];
      std::copy(s.begin() + 2 * i * kEndRowWidth, s.begin() + (2 * i + 2) * kEndRowWidth, out);
      for (int c = 0; c < kNumInterfaceFields; ++c) out[2 * kEndRowWidth + c] = f(i, c);
    }
    values = ownedElementLayout(perInterface, perLocal);
  };
  entry.write = [this](const std::vector<double>& values) {
    // Ghost copies of A (interfaces this rank computes for its owned nodes) get their owners' values.
    const auto local = mesh_->ownedToLocalElements(3 * perInterface, values);
    auto s = Kokkos::create_mirror_view(endState_);
    auto r = Kokkos::create_mirror_view(endRecord_);
    auto f = Kokkos::create_mirror_view(interfaceState_);
    for (size_t i = 0; i < numLocal(); ++i) {
      const double* in =
          &local[(static_cast<size_t>(localElementA_[i]) * 3 + edgeInA_[localToGlobal_[i]]) * perInterface];
      for (int k = 0; k < 2; ++k) {
        const double* row = in + k * kEndRowWidth;
        for (int c = 0; c < kNumEndFields; ++c) s(2 * i + k, c) = row[c];
        for (int c = 0; c < kNumEndRecordFields; ++c) r(2 * i + k, c) = row[kNumEndFields + c];
      }
      for (int c = 0; c < kNumInterfaceFields; ++c) f(i, c) = in[2 * kEndRowWidth + c];
    }
    Kokkos::deep_copy(endState_, s);
    Kokkos::deep_copy(endRecord_, r);
    Kokkos::deep_copy(interfaceState_, f);
  };
  registry.add(entry);
}

}  // namespace fracas::interfaces
