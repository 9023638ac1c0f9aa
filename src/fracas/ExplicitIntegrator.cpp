#include "fracas/ExplicitIntegrator.hpp"

#include "fracas/Errors.hpp"
#include "fracas/VerletUpdates.hpp"
#include "fracas/ViewHelpers.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_MultiVector.hpp>

#include <cmath>
#include <sstream>

namespace fracas {

namespace {

// A registry entry that saves and restores a nodal MultiVector.
FieldEntry nodalField(const std::string& name, const std::string& unit, bool output, MultiVector& mv) {
  auto read = [&mv](std::vector<double>& values) {
    auto h = mv.getLocalViewHost(Tpetra::Access::ReadOnly);
    values.resize(2 * h.extent(0));
    for (size_t i = 0; i < h.extent(0); ++i)
      for (int c = 0; c < 2; ++c) values[2 * i + c] = h(i, c);
  };
  auto write = [&mv](const std::vector<double>& values) {
    auto h = mv.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < h.extent(0); ++i)
      for (int c = 0; c < 2; ++c) h(i, c) = values.at(2 * i + c);
  };
  return {name, Location::Node, {"x", "y"}, unit, output, true, read, write};
}

}  // namespace

ExplicitIntegrator::ExplicitIntegrator(const Discretization& mesh, std::vector<std::unique_ptr<Module>> modules,
                                       StateRegistry& registry, const Material& material,
                                       const InitialStress& initialStress)
    : mesh_(mesh), modules_(std::move(modules)) {
  for (const auto& m : modules_) needOverlapVelocity_ = needOverlapVelocity_ || m->needsOverlapVelocity();
  u_ = Teuchos::rcp(new MultiVector(mesh.ownedNodeMap(), 2));
  v_ = Teuchos::rcp(new MultiVector(mesh.ownedNodeMap(), 2));
  a_ = Teuchos::rcp(new MultiVector(mesh.ownedNodeMap(), 2));
  f_ = Teuchos::rcp(new MultiVector(mesh.ownedNodeMap(), 2));
  // Where no rank has ghosts (one rank), the overlap vectors are the owned ones, not copies made every step: u
  // changes only in the drift, before the copy would be made, and v only in the velocity update, after the last
  // module read it (modules read the overlap velocity in addForces only). Multi-rate stepping reads it across
  // updates, so splitRates makes the velocity's a copy again.
  const bool overlapIsOwned = mesh.overlapNodeMap()->isSameAs(*mesh.ownedNodeMap());
  uOverlap_ = overlapIsOwned ? u_ : Teuchos::rcp(new MultiVector(mesh.overlapNodeMap(), 2));
  if (needOverlapVelocity_) vOverlap_ = overlapIsOwned ? v_ : Teuchos::rcp(new MultiVector(mesh.overlapNodeMap(), 2));

  registry.add(nodalField("displacement", "m", true, *u_));
  registry.add(nodalField("velocity", "m/s", true, *v_));
  registry.add(nodalField("acceleration", "m/s^2", true, *a_));
  registry.add({"time", Location::Global, {"value"}, "s", false, true,
                [this](std::vector<double>& v) { v = {time_}; },
                [this](const std::vector<double>& v) { time_ = v.at(0); }});
  registry.add({"step", Location::Global, {"value"}, "-", false, true,
                [this](std::vector<double>& v) { v = {static_cast<double>(step_)}; },
                [this](const std::vector<double>& v) { step_ = static_cast<long>(v.at(0)); }});

  const SetupContext context{mesh, registry, material, initialStress, nodal(*uOverlap_)};
  for (const auto& m : modules_) m->setup(context);

  const LO n = mesh.numOwnedNodes();
  mass_ = Kokkos::View<double*, MemSpace>("nodal mass", n);
  dashpots_ = Kokkos::View<double* [3], MemSpace>("nodal dashpots", n);
  for (const auto& m : modules_) {
    m->addLumpedMass(mass_);
    m->addNodalDamping(dashpots_);
  }
  double anyDashpot = 0.0;
  const auto dashpots = dashpots_;
  Kokkos::parallel_reduce(
      "fracas::any_dashpot", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int i, double& s) { s += std::abs(dashpots(i, 0)) + std::abs(dashpots(i, 1)); },
      anyDashpot);
  // One velocity update for all ranks: the damped formula rounds differently even where a node has no dashpot,
  // so a rank without dashpots must use it too, or results would depend on the partition.
  double anyDashpotGlobal = 0.0;
  Teuchos::reduceAll(*mesh.comm(), Teuchos::REDUCE_MAX, 1, &anyDashpot, &anyDashpotGlobal);
  hasDashpots_ = anyDashpotGlobal > 0.0;
  if (hasDashpots_) listDampedNodes();

  double minMass = std::numeric_limits<double>::infinity();
  const auto mass = mass_;
  Kokkos::parallel_reduce(
      "fracas::min_mass", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int i, double& m) { m = mass(i) < m ? mass(i) : m; }, Kokkos::Min<double>(minMass));
  if (n > 0 && !(minMass > 0.0)) throw InputError("a mesh node carries no mass (is it used by no element?)");
}

void ExplicitIntegrator::listDampedNodes() {
  const auto c = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dashpots_);
  // A dashpot of -0 must take the general formula too: only +0 gives the bits of the zeros written in.
  auto plusZero = [](double x) { return x == 0.0 && !std::signbit(x); };
  std::vector<int> nodes;
  for (size_t i = 0; i < c.extent(0); ++i)
    if (!plusZero(c(i, 0)) || !plusZero(c(i, 1)) || !plusZero(c(i, 2))) nodes.push_back(static_cast<int>(i));
  if (nodes.size() * 8 > c.extent(0)) return;  // not few: every node reads its own
  dampedNodes_ =
      hostFilled<Kokkos::View<int*, MemSpace>>("damped nodes", nodes.size(), [&](size_t k) { return nodes[k]; });
}

TimeStepLimit ExplicitIntegrator::stableTimeStep() const {
  TimeStepLimit smallest;
  for (const auto& m : modules_) {
    const TimeStepLimit limit = m->stableTimeStep();
    if (limit.dt < smallest.dt) smallest = limit;
  }
  // Springs: omega^2 <= omega_others^2 + max_i(row_i / m_i), with omega_others = 2 / dt (conservative where the
  // other bound already includes damping).
  const LO n = mesh_.numOwnedNodes();
  Kokkos::View<double*, MemSpace> rowSum("spring row sums", n);
  std::string why;
  for (const auto& m : modules_) {
    m->addSpringStiffness(rowSum);
    const std::string reason = m->springBoundReason();
    if (!reason.empty()) why += (why.empty() ? "" : "; ") + reason;
  }
  if (why.empty()) return smallest;
  double omega2Local = 0.0;
  const auto mass = mass_;
  Kokkos::parallel_reduce(
      "fracas::spring_frequency", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int i, double& m) {
        const double w2 = rowSum(i) / mass(i);
        m = w2 > m ? w2 : m;
      },
      Kokkos::Max<double>(omega2Local));
  double omega2Springs = omega2Local;
  Teuchos::reduceAll(*mesh_.comm(), Teuchos::REDUCE_MAX, 1, &omega2Local, &omega2Springs);
  if (!(omega2Springs > 0.0)) return smallest;
  const double others = 2.0 / smallest.dt;
  TimeStepLimit limit;
  limit.dt = 2.0 / std::sqrt(others * others + omega2Springs);
  std::ostringstream reason;
  reason << why << ": spring frequency " << std::sqrt(omega2Springs) << " rad/s on top of " << others
         << " rad/s (" << smallest.reason << "), so dt is 1/" << smallest.dt / limit.dt << " of the step without them";
  limit.reason = reason.str();
  return limit;
}

StepState ExplicitIntegrator::currentState() const {
  StepState s;
  s.displacementOverlap = uOverlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  if (needOverlapVelocity_) s.velocityOverlap = vOverlap_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  s.displacementOwned = u_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  s.velocityOwned = v_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  s.time = time_;
  s.dt = dt_;
  return s;
}

void ExplicitIntegrator::refreshOverlap(LoopBatch* pending) {
  const bool copyU = uOverlap_ != u_, copyV = needOverlapVelocity_ && vOverlap_ != v_;
  if (pending && (copyU || copyV)) pending->run();  // the copies need the queued drift done
  if (copyU) mesh_.importToOverlap(*u_, *uOverlap_);
  if (copyV) mesh_.importToOverlap(*v_, *vOverlap_);
}

void ExplicitIntegrator::computeAccelerations(const StepState& state, LoopBatch* loops) {
  const NodalView f = nodal(*f_);
  if (!forcesCleared_) forEachNodeChunk("fracas::clear_forces", ClearForces(f), loops);
  forcesCleared_ = false;
  StepState queuing = state;
  queuing.loops = loops;
  // The state for module m's call: with the queue where m queues; else the queue is run first, for m launches
  // its loops at once and must find the loops queued before it done.
  const auto runQueueUnlessQueuing = [&](const Module& m) -> const StepState& {
    if (m.queuesLoops()) return queuing;
    if (loops) loops->run();
    return state;
  };
  for (const auto& m : modules_) m->addForces(runQueueUnlessQueuing(*m), f);
  for (const auto& m : modules_)
    if (m->hasCouplingForces()) m->addCouplingForces(runQueueUnlessQueuing(*m), f, mass_, dashpots_);
  const NodalView v = nodal(*v_), a = nodal(*a_);
  VelocityUpdate update(v, a, f, mass_, dashpots_, hasDashpots_, 0.5 * dt_);
  if (dampedNodes_.extent(0) > 0) {
    update.dampedNodes = dampedNodes_.data();
    update.numDamped = static_cast<int>(dampedNodes_.extent(0));
  }
  forEachNodeChunk("fracas::velocity_update", update, loops);
  if (loops) loops->run();
  forcesCleared_ = true;  // the full update leaves f at zero (nothing reads it after the update)
  for (const auto& m : modules_) m->constrain(v, a);
}

void ExplicitIntegrator::initialize() {
  const NodalView u = nodal(*u_), v = nodal(*v_);
  for (const auto& m : modules_) m->initialize(u, v);
  refreshOverlap();
  // a(0) from the initial state: the velocity update of computeAccelerations must not move v, so use h = 0.
  const double dt = dt_;
  dt_ = 0.0;
  computeAccelerations(currentState());
  dt_ = dt;
  time_ = 0.0;
  step_ = 0;
}

void ExplicitIntegrator::restored() { refreshOverlap(); }

size_t ExplicitIntegrator::nodalStateBytes() const {
  size_t bytes = viewBytes(mass_, dashpots_, dampedNodes_, fastNodes_);
  for (const auto& vector : {u_, v_, a_, f_, uOverlap_ == u_ ? Teuchos::null : uOverlap_,
                              vOverlap_ == v_ ? Teuchos::null : vOverlap_})
    if (!vector.is_null()) bytes += vector->getLocalLength() * vector->getNumVectors() * sizeof(double);
  return bytes;
}

void ExplicitIntegrator::step() {
  if (multiRate_) {
    multiRateStep();
    return;
  }
  const double dt = dt_;
  forEachNodeChunk("fracas::drift", Drift(nodal(*u_), nodal(*v_), nodal(*a_), dt), &stepLoops_);
  refreshOverlap(&stepLoops_);
  computeAccelerations(currentState(), &stepLoops_);
  time_ += dt;
  ++step_;
  const StepState end = currentState();
  for (const auto& m : modules_) m->accumulate(end);
}

EnergyLedger ExplicitIntegrator::energy() const {
  EnergyLedger ledger;
  const auto v = v_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  const auto mass = mass_;
  double kinetic = 0.0;
  Kokkos::parallel_reduce(
      "fracas::kinetic_energy", Kokkos::RangePolicy<ExecSpace>(0, mesh_.numOwnedNodes()),
      KOKKOS_LAMBDA(const int i, double& s) { s += 0.5 * mass(i) * (v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1)); },
      kinetic);
  ledger.add("kinetic", EnergyKind::Stored, kinetic);
  const StepState state = currentState();
  for (const auto& m : modules_) m->addEnergy(state, ledger);
  ledger.sumOverRanks(*mesh_.comm());
  return ledger;
}

bool ExplicitIntegrator::allFinite() const {
  const auto u = u_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  const auto v = v_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  int bad = 0;
  Kokkos::parallel_reduce(
      "fracas::finite_check", Kokkos::RangePolicy<ExecSpace>(0, mesh_.numOwnedNodes()),
      KOKKOS_LAMBDA(const int i, int& s) {
        for (int d = 0; d < 2; ++d)
          if (!(u(i, d) - u(i, d) == 0.0) || !(v(i, d) - v(i, d) == 0.0)) s += 1;  // false for NaN and inf
      },
      bad);
  int anyBad = 0;
  Teuchos::reduceAll(*mesh_.comm(), Teuchos::REDUCE_SUM, 1, &bad, &anyBad);
  return anyBad == 0;
}

double ExplicitIntegrator::maxSpeed() const {
  const auto v = v_->getLocalViewDevice(Tpetra::Access::ReadOnly);
  double local = 0.0;
  Kokkos::parallel_reduce(
      "fracas::max_speed", Kokkos::RangePolicy<ExecSpace>(0, mesh_.numOwnedNodes()),
      KOKKOS_LAMBDA(const int i, double& m) {
        const double s = std::sqrt(v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1));
        m = s > m ? s : m;
      },
      Kokkos::Max<double>(local));
  double global = 0.0;
  Teuchos::reduceAll(*mesh_.comm(), Teuchos::REDUCE_MAX, 1, &local, &global);
  return global;
}

}  // namespace fracas
