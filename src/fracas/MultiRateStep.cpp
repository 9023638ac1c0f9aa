// ExplicitIntegrator's multi-rate step (the scheme is in ExplicitIntegrator.hpp).
#include "fracas/Errors.hpp"
#include "fracas/ExplicitIntegrator.hpp"
#include "fracas/VerletUpdates.hpp"

#include <Teuchos_CommHelpers.hpp>

namespace fracas {

namespace {

constexpr unsigned char kSlow = 0, kFast = 1;

// Per overlap node, 1 if the owned flag (column 0) is set on the rank that owns it.
Kokkos::View<char*, MemSpace> overlapFlags(const Discretization& mesh, MultiVector& owned) {
  MultiVector overlap(mesh.overlapNodeMap(), 2);
  mesh.importToOverlap(owned, overlap);
  const auto values = overlap.getLocalViewDevice(Tpetra::Access::ReadOnly);
  Kokkos::View<char*, MemSpace> flags("overlap node flags", values.extent(0));
  Kokkos::parallel_for(
      "fracas::overlap_flags", Kokkos::RangePolicy<ExecSpace>(0, values.extent(0)),
      KOKKOS_LAMBDA(const int i) { flags(i) = values(i, 0) > 0.0; });
  return flags;
}

}  // namespace

void ExplicitIntegrator::splitRates() {
  for (const auto& module : modules_)
    if (module->hasCouplingForces())
      throw InputError("multi-rate stepping (Scene->Time->Substeps) cannot take " + module->name() +
                       ": its forces answer the sum of all the others at one time step; use the fault's Method "
                       "penalty, or put it inside a Scene->Damage Zone (whose interfaces it then is), or Substeps = 1");
  multiRate_ = true;
  // The slow elements read the velocity of the last short step's drift after the fast update moved v.
  if (vOverlap_ == v_) vOverlap_ = Teuchos::rcp(new MultiVector(mesh_.overlapNodeMap(), 2));

  // Spring nodes: a non-zero row of the spring stiffness. Fast elements: those with a spring node. Fast nodes:
  // those of a fast element. Each flag is the owner's, ghosts included, so every rank sorts alike.
  const LO n = mesh_.numOwnedNodes();
  Kokkos::View<double*, MemSpace> rowSum("spring row sums", n);
  for (const auto& module : modules_) module->addSpringStiffness(rowSum);
  MultiVector owned(mesh_.ownedNodeMap(), 2);
  NodalView flags = nodal(owned);
  Kokkos::parallel_for(
      "fracas::spring_nodes", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int i) { flags(i, 0) = rowSum(i) > 0.0 ? 1.0 : 0.0; });
  const auto springNode = overlapFlags(mesh_, owned);
  const auto nodes = mesh_.elementNodes();
  const auto offsets = mesh_.elementCornerGather().offsets, slots = mesh_.elementCornerGather().slots;
  fastNodes_ = Kokkos::View<unsigned char*, MemSpace>("fast nodes", n);
  const auto fast = fastNodes_;
  flags = nodal(owned);
  Kokkos::parallel_for(
      "fracas::fast_nodes", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(const int i) {
        bool any = false;
        for (int k = offsets(i); k < offsets(i + 1); ++k) {
          const int e = slots(k) / 3;
          any = any || springNode(nodes(e, 0)) || springNode(nodes(e, 1)) || springNode(nodes(e, 2));
        }
        fast(i) = any ? kFast : kSlow;
        flags(i, 0) = any ? 1.0 : 0.0;
      });
  const auto fastOverlap = overlapFlags(mesh_, owned);
  for (const auto& module : modules_)
    if (module->stepRate() == StepRate::Split) module->splitRates(fastOverlap);
}

TimeStepLimit ExplicitIntegrator::slowStableTimeStep() const {
  TimeStepLimit smallest;
  for (const auto& m : modules_) {
    const StepRate rate = m->stepRate();
    if (rate == StepRate::Fast) continue;
    const TimeStepLimit limit = rate == StepRate::Split ? m->stableTimeStepAt(StepRate::Slow) : m->stableTimeStep();
    if (limit.dt < smallest.dt) smallest = limit;
  }
  return smallest;
}

long long ExplicitIntegrator::fastNodeCount() const {
  long long local = 0, global = 0;
  const auto fast = fastNodes_;
  Kokkos::parallel_reduce(
      "fracas::count_fast_nodes", Kokkos::RangePolicy<ExecSpace>(0, fast.extent(0)),
      KOKKOS_LAMBDA(const int i, long long& n) { n += fast(i) == kFast; }, local);
  Teuchos::reduceAll(*mesh_.comm(), Teuchos::REDUCE_SUM, 1, &local, &global);
  return global;
}

void ExplicitIntegrator::setSubsteps(int m) {
  if (!multiRate_) throw std::logic_error("setSubsteps needs splitRates first");
  if (m < 1) throw std::logic_error("setSubsteps needs at least one substep");
  substeps_ = m;
}

void ExplicitIntegrator::addRateForces(StepRate rate, const StepState& state) {
  const NodalView f = nodal(*f_);
  forEachNodeChunk("fracas::clear_forces", ClearForces(f));
  forcesCleared_ = false;
  // In module order, as in the single-rate step, so that a node's sum rounds alike. Slow modules (loads) act on
  // nodes of both rates, so they add their forces in both passes; each pass keeps its own nodes' sums.
  for (const auto& m : modules_) {
    const StepRate own = m->stepRate();
    if (own == StepRate::Split)
      m->addForcesAt(rate, state, f);
    else if (own == StepRate::Slow || rate == StepRate::Fast)
      m->addForces(state, f);
  }
}

void ExplicitIntegrator::updateRateVelocity(StepRate rate, double halfStep) {
  const NodalView v = nodal(*v_), a = nodal(*a_);
  const unsigned char which = rate == StepRate::Fast ? kFast : kSlow;
  forEachNodeChunk("fracas::velocity_update", VelocityUpdate(v, a, nodal(*f_), mass_, dashpots_, hasDashpots_,
                                                            halfStep, fastNodes_.data(), which));
  for (const auto& m : modules_) m->constrain(v, a);
}

void ExplicitIntegrator::accumulateRate(StepRate rate, const StepState& end) {
  for (const auto& m : modules_) {
    const StepRate own = m->stepRate();
    if (own == StepRate::Split)
      m->accumulateAt(rate, end);
    else if (own == rate)
      m->accumulate(end);
  }
}

void ExplicitIntegrator::multiRateStep() {
  const double dt = dt_, h = dt_ / substeps_, start = time_;
  const unsigned char* rate = fastNodes_.data();
  // Slow nodes: their first half kick, after which they move at v + dt/2 a through the short steps.
  forEachNodeChunk("fracas::kick", Kick(nodal(*v_), nodal(*a_), 0.5 * dt, rate, kSlow));
  for (int k = 0; k < substeps_; ++k) {
    forEachNodeChunk("fracas::drift", Drift(nodal(*u_), nodal(*v_), nodal(*a_), h, rate));
    refreshOverlap();
    StepState state = currentState();
    state.time = start + k * h;
    state.dt = h;
    addRateForces(StepRate::Fast, state);
    updateRateVelocity(StepRate::Fast, 0.5 * h);
    StepState end = currentState();
    end.time = k + 1 == substeps_ ? start + dt : start + (k + 1) * h;
    end.dt = h;
    accumulateRate(StepRate::Fast, end);
  }
  // The positions are those of the end of the step (the last short step refreshed the overlap).
  StepState state = currentState();
  state.time = start;
  addRateForces(StepRate::Slow, state);
  updateRateVelocity(StepRate::Slow, 0.5 * dt);
  time_ = start + dt;
  ++step_;
  accumulateRate(StepRate::Slow, currentState());
}

}  // namespace fracas
