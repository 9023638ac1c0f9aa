#include "fracas/contact/ContactModule.hpp"

#include "fracas/contact/TriangleSearch.hpp"
#include "fracas/Collectives.hpp"
#include "fracas/EnergyLedger.hpp"
#include "fracas/interfaces/InterfaceSet.hpp"

#include <algorithm>
#include <sstream>

namespace fracas::contact {

namespace {

// Each pass carries half of a node's length: the two passes together make one spring per unit length.
constexpr double kPassWeight = 0.5;

// The bookkeeping around the kernel (activation, search, scatter) runs on the host, on the same views.
static_assert(Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible,
              "the contact module's replicated state is host-side");

constexpr int kStateComponents = 6;  // previous x, y, stick, slip path, friction work, active

}  // namespace

ContactModule::ContactModule(ContactSurfaces surfaces, std::vector<const interfaces::InterfaceSet*> sets,
                             std::vector<std::string> surfaceNames, ContactFriction friction)
    : surfaces_(std::move(surfaces)), sets_(std::move(sets)), surfaceNames_(std::move(surfaceNames)),
      friction_(friction) {}

std::string ContactModule::name() const {
  std::string names;
  for (const auto& s : surfaceNames_) names += (names.empty() ? "" : ", ") + s;
  return "contact search (" + names + ")";
}

void ContactModule::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  const auto& nodes = surfaces_.nodes();
  const size_t n = nodes.size();
  const auto& owned = *mesh_->ownedNodeMap();
  ownedLocal_.resize(n);
  for (size_t q = 0; q < n; ++q)
    ownedLocal_[q] = owned.isNodeGlobalElement(nodes[q].gid) ? owned.getLocalElement(nodes[q].gid) : -1;
  reference_ = Kokkos::View<double* [2], MemSpace>("contact reference", n);
  displacement_ = Kokkos::View<double* [2], MemSpace>("contact displacement", n);
  previous_ = Kokkos::View<double* [2], MemSpace>("contact previous displacement", n);
  length_ = Kokkos::View<double*, MemSpace>("contact length", n);
  stiffness_ = Kokkos::View<double*, MemSpace>("contact stiffness", n);
  penalty_ = Kokkos::View<double*, MemSpace>("contact penalty", n);
  stick_ = Kokkos::View<double*, MemSpace>("contact stick", n);
  path_ = Kokkos::View<double*, MemSpace>("contact slip path", n);
  work_ = Kokkos::View<double*, MemSpace>("contact friction work", n);
  for (size_t q = 0; q < n; ++q) {
    reference_(q, 0) = nodes[q].reference[0];
    reference_(q, 1) = nodes[q].reference[1];
    length_(q) = nodes[q].length;
    stiffness_(q) = nodes[q].stiffness;
    penalty_(q) = nodes[q].penalty;
  }
  pairNodes_ = Kokkos::View<int* [3], MemSpace>("contact pairs", 0);
  pairForce_ = Kokkos::View<double* [2], MemSpace>("contact pair forces", 0);
  pairXi_ = Kokkos::View<double*, MemSpace>("contact pair xi", 0);
  pairEnergy_ = Kokkos::View<double*, MemSpace>("contact pair energy", 0);

  activeFace_.assign(surfaces_.faces().size(), 0);
  activeTriangle_.assign(surfaces_.triangles().size(), 0);
  activeNode_.assign(n, 0);
  isSlave_.assign(n, 0);
  fresh_.assign(n, 0);
  positions_.assign(n, {0.0, 0.0});
  inContact_.assign(n, 0);
  separated_.clear();
  for (const auto* set : sets_) separated_.emplace_back(set->numGlobal(), 0);
  for (size_t f = 0; f < surfaces_.faces().size(); ++f)
    if (surfaces_.faces()[f].set < 0) activateFace(static_cast<int>(f));
  rebuildActiveLists();
  registerState(context.registry);
}

void ContactModule::activateFace(int face) {
  if (activeFace_[face]) return;
  activeFace_[face] = 1;
  ++numActiveFaces_;
  const auto& f = surfaces_.faces()[face];
  const auto& tri = surfaces_.triangles()[f.triangle];
  activeTriangle_[f.triangle] = 1;
  for (int c = 0; c < 3; ++c) {
    const int q = tri.nodes[c];
    if (!activeNode_[q]) fresh_[q] = 1;  // its previous displacement is set at the next gather
    activeNode_[q] = 1;
  }
  isSlave_[tri.nodes[f.side]] = isSlave_[tri.nodes[(f.side + 1) % 3]] = 1;
}

bool ContactModule::activateSeparatedInterfaces() {
  if (sets_.empty()) return false;
  // The owners of element A report the interfaces that lost their cohesion since the last step; every rank
  // activates the same faces.
  std::vector<long long> fresh;
  for (size_t s = 0; s < sets_.size(); ++s)
    for (size_t g : sets_[s]->ownedCohesionless())
      if (!separated_[s][g]) {
        fresh.push_back(static_cast<long long>(s));
        fresh.push_back(static_cast<long long>(g));
      }
  // One small collective per step; the list itself only on the steps where something broke.
  const std::vector<int> counts = allGatherCounts(*mesh_->comm(), static_cast<int>(fresh.size()));
  if (std::all_of(counts.begin(), counts.end(), [](int c) { return c == 0; })) return false;
  const std::vector<long long> all = allGatherV(*mesh_->comm(), fresh, counts);
  for (size_t k = 0; k + 1 < all.size(); k += 2) {
    const int s = static_cast<int>(all[k]);
    const long long g = all[k + 1];
    separated_[s][g] = 1;
    activateFace(surfaces_.interfaceFace(s, g, 0));
    activateFace(surfaces_.interfaceFace(s, g, 1));
  }
  return true;
}

void ContactModule::rebuildActiveLists() {
  activeTriangles_.clear();
  activeNodes_.clear();
  slaves_.clear();
  ownedActive_.clear();
  for (size_t t = 0; t < activeTriangle_.size(); ++t)
    if (activeTriangle_[t]) activeTriangles_.push_back(static_cast<int>(t));
  for (size_t q = 0; q < activeNode_.size(); ++q) {
    if (!activeNode_[q]) continue;
    activeNodes_.push_back(static_cast<int>(q));
    if (isSlave_[q]) slaves_.push_back(static_cast<int>(q));
    if (ownedLocal_[q] >= 0) ownedActive_.push_back(static_cast<int>(q));
  }
  const std::vector<long long> mine(ownedActive_.begin(), ownedActive_.end());
  gatherCounts_ = allGatherCounts(*mesh_->comm(), static_cast<int>(mine.size()));
  const std::vector<long long> order = allGatherV(*mesh_->comm(), mine, gatherCounts_);
  gatherOrder_.assign(order.begin(), order.end());
  for (int& c : gatherCounts_) c *= 2;  // displacements: x, y per node
}

void ContactModule::gatherDisplacements(const ConstNodalView& u) {
  std::vector<double> mine;
  mine.reserve(2 * ownedActive_.size());
  for (int q : ownedActive_) {
    mine.push_back(u(ownedLocal_[q], 0));
    mine.push_back(u(ownedLocal_[q], 1));
  }
  const std::vector<double> all = allGatherV(*mesh_->comm(), mine, gatherCounts_);
  for (size_t k = 0; k < gatherOrder_.size(); ++k) {
    displacement_(gatherOrder_[k], 0) = all[2 * k];
    displacement_(gatherOrder_[k], 1) = all[2 * k + 1];
  }
}

void ContactModule::replicateRestoredState() {
  // Each rank restored its owned nodes; the active ones are sent to all.
  std::vector<double> mine;
  for (int q : ownedActive_) {
    const double values[kStateComponents] = {previous_(q, 0), previous_(q, 1), stick_(q), path_(q), work_(q),
                                             restoredActive_[q]};
    mine.insert(mine.end(), values, values + kStateComponents);
  }
  const std::vector<double> all = allGatherV(*mesh_->comm(), mine);
  for (size_t k = 0; k < gatherOrder_.size(); ++k) {
    const int q = gatherOrder_[k];
    const double* v = &all[kStateComponents * k];
    if (v[5] == 0.0) continue;  // activated after the checkpoint: it starts afresh
    previous_(q, 0) = v[0];
    previous_(q, 1) = v[1];
    stick_(q) = v[2];
    path_(q) = v[3];
    work_(q) = v[4];
    fresh_[q] = 0;
  }
}

void ContactModule::registerState(StateRegistry& registry) {
  // Per owned contact node, on that node: displacement at the last evaluation, friction state, work, active.
  const LO nOwned = mesh_->numOwnedNodes();
  FieldEntry entry;
  entry.name = "contact state";
  entry.location = Location::Node;
  entry.components = {"previous x", "previous y", "stick", "slip path", "friction work", "active"};
  entry.checkpoint = true;
  entry.read = [this, nOwned](std::vector<double>& values) {
    values.assign(kStateComponents * nOwned, 0.0);
    for (size_t q = 0; q < ownedLocal_.size(); ++q) {
      if (ownedLocal_[q] < 0 || !activeNode_[q]) continue;
      double* row = &values[kStateComponents * ownedLocal_[q]];
      row[0] = previous_(q, 0);
      row[1] = previous_(q, 1);
      row[2] = stick_(q);
      row[3] = path_(q);
      row[4] = work_(q);
      row[5] = 1.0;
    }
  };
  entry.write = [this](const std::vector<double>& values) {
    restoredActive_.assign(ownedLocal_.size(), 0.0);
    for (size_t q = 0; q < ownedLocal_.size(); ++q) {
      if (ownedLocal_[q] < 0) continue;
      const double* row = &values.at(kStateComponents * ownedLocal_[q]);
      previous_(q, 0) = row[0];
      previous_(q, 1) = row[1];
      stick_(q) = row[2];
      path_(q) = row[3];
      work_(q) = row[4];
      restoredActive_[q] = row[5];
    }
    restored_ = true;
  };
  registry.add(entry);
}

void ContactModule::addForces(const StepState& state, NodalView force) {
  if (activateSeparatedInterfaces()) rebuildActiveLists();
  if (activeNodes_.empty()) return;  // the same on every rank
  gatherDisplacements(state.displacementOwned);
  if (restored_) {  // before the fresh nodes below: it keeps the restored ones from being reset
    replicateRestoredState();
    restored_ = false;
  }
  for (int q : activeNodes_)
    if (fresh_[q]) {
      previous_(q, 0) = displacement_(q, 0);
      previous_(q, 1) = displacement_(q, 1);
    }
  std::fill(fresh_.begin(), fresh_.end(), 0);

  auto& x = positions_;  // only the active nodes' rows are read
  for (int q : activeNodes_) x[q] = {reference_(q, 0) + displacement_(q, 0), reference_(q, 1) + displacement_(q, 1)};
  const std::vector<ContactPair> pairs = TriangleSearch(surfaces_).find(x, slaves_, activeTriangles_, activeFace_);
  numPairs_ = pairs.size();
  if (numPairs_ > pairNodes_.extent(0)) {
    const size_t capacity = std::max<size_t>(2 * numPairs_, 16);
    Kokkos::realloc(pairNodes_, capacity);
    Kokkos::realloc(pairForce_, capacity);
    Kokkos::realloc(pairXi_, capacity);
    Kokkos::realloc(pairEnergy_, capacity);
  }
  auto& inContact = inContact_;
  for (int q : slaves_) inContact[q] = 0;
  for (size_t p = 0; p < numPairs_; ++p) {
    const auto& face = surfaces_.faces()[pairs[p].face];
    const auto& tri = surfaces_.triangles()[face.triangle];
    pairNodes_(p, 0) = pairs[p].slave;
    pairNodes_(p, 1) = tri.nodes[face.side];
    pairNodes_(p, 2) = tri.nodes[(face.side + 1) % 3];
    inContact[pairs[p].slave] = 1;
  }
  // Out of contact: the friction spring lets go, and what it held counts as friction's.
  for (int q : slaves_)
    if (!inContact[q]) {
      work_(q) += kPassWeight * length_(q) * 0.5 * stiffness_(q) * stick_(q) * stick_(q);
      stick_(q) = path_(q) = 0.0;
    }
  const ContactPairKernel<MemSpace> kernel{reference_, displacement_, previous_, length_, stiffness_, penalty_,
                                           stick_,     path_,         work_,     pairNodes_, pairForce_, pairXi_,
                                           pairEnergy_, friction_,    kPassWeight};
  computeContactPairs<ExecSpace>(kernel, static_cast<int>(numPairs_));
  Kokkos::fence();
  // Every rank has every pair's force; each adds those on its owned nodes, in pair order.
  for (size_t p = 0; p < numPairs_; ++p) {
    const double xi = pairXi_(p);
    const double weights[3] = {1.0, -(1.0 - xi), -xi};
    for (int c = 0; c < 3; ++c) {
      const int local = ownedLocal_[pairNodes_(p, c)];
      if (local < 0) continue;
      for (int d = 0; d < 2; ++d) force(local, d) += weights[c] * pairForce_(p, d);
    }
  }
  for (int q : activeNodes_) {
    previous_(q, 0) = displacement_(q, 0);
    previous_(q, 1) = displacement_(q, 1);
  }
}

void ContactModule::addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const {
  // As a slave: a spring w k in its stiffer direction, |c| summing to 2. As a face node: the slaves inside its
  // faces' triangles, at most their length plus an edge beyond each end, with the largest k. Every node that
  // may join the search counts from the start: the step does not change when interfaces break.
  double kMax = 0.0;
  for (const auto& node : surfaces_.nodes()) kMax = std::max(kMax, node.stiffness);
  const double edge = surfaces_.largestEdge();
  auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rowSum);
  const auto& nodes = surfaces_.nodes();
  for (size_t q = 0; q < nodes.size(); ++q) {
    if (ownedLocal_[q] < 0 || nodes[q].length == 0.0) continue;
    rows(ownedLocal_[q]) +=
        2.0 * kPassWeight * (nodes[q].stiffness * nodes[q].length + kMax * (2.0 * nodes[q].length + 2.0 * edge));
  }
  Kokkos::deep_copy(rowSum, rows);
}

std::string ContactModule::springBoundReason() const {
  double pMax = 0.0;
  for (const auto& node : surfaces_.nodes()) pMax = std::max(pMax, node.penalty);
  std::ostringstream why;
  why << "contact (p = " << pMax / 1e9 << " GPa)";
  return why.str();
}

void ContactModule::addEnergy(const StepState&, EnergyLedger& ledger) const {
  // The state is replicated: rank 0 reports it.
  double springs = 0.0, work = 0.0;
  if (mesh_->comm()->getRank() == 0) {
    for (size_t p = 0; p < numPairs_; ++p) springs += pairEnergy_(p);
    for (size_t q = 0; q < work_.extent(0); ++q) work += work_(q);
  }
  ledger.add("contact springs", EnergyKind::Stored, springs);
  ledger.add("contact friction", EnergyKind::Dissipated, work);
}

}  // namespace fracas::contact
