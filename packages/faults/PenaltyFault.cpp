#include "fracas/faults/PenaltyFault.hpp"

#include "fracas/Errors.hpp"
#include "fracas/ViewHelpers.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>

namespace fracas::faults {

namespace {

std::string number(double value, const std::string& unit) {
  std::ostringstream out;
  out.precision(5);
  out << value << (unit.empty() ? "" : " ") << unit;
  return out.str();
}

// Each pass carries half of a node's length: the two passes together make one spring per unit length.
constexpr double passWeight = 0.5;

// Where a slave node meets the other side's polyline.
struct Contact {
  int segment;
  double xi;    // position on the segment: the shape weights of the force (outside [0, 1] only past an end)
  double phi;   // 1 on the surface; past an end of the polyline it fades to 0 over the slave's length
  double gap;   // (plus point - minus point) . n: opening positive [m]
  double rel;   // plus relative to minus along the fault, in reference arc length [m]
  double n[2], t[2];  // the facing segment's current unit normal (towards the plus side) and tangent
};

// The friction law's answer for one contact.
struct Response {
  double tn, tt;  // traction on the plus side along n (compression positive) and t [Pa]
  double stick;   // the updated stick point
};

// Node-to-segment geometry and the law, shared by the force evaluation (which commits the state) and the
// energy and output (which do not).
struct Kernel {
  Kokkos::View<const double* [2], MemSpace> X;  // reference coordinates (overlap ids; owned ones first)
  ConstNodalView u;                             // owned displacement
  Kokkos::View<int*, MemSpace> linePlus, lineMinus, slaveLine, segment;
  Kokkos::View<double*, MemSpace> along, length, kn, kt, fs, stick, path;
  Kokkos::View<double* [2], MemSpace> tractionRef;
  int ns, nLine;
  double fd, dc;

  KOKKOS_INLINE_FUNCTION bool plusSlave(int q) const { return q < ns; }
  KOKKOS_INLINE_FUNCTION int slaveLid(int q) const {
    return plusSlave(q) ? linePlus(slaveLine(q)) : lineMinus(slaveLine(q));
  }
  KOKKOS_INLINE_FUNCTION int masterLid(int q, int j) const { return plusSlave(q) ? lineMinus(j) : linePlus(j); }
  KOKKOS_INLINE_FUNCTION void position(int lid, double x[2]) const {
    x[0] = X(lid, 0) + u(lid, 0);
    x[1] = X(lid, 1) + u(lid, 1);
  }

  // Squared distance from p to segment c of q's master polyline (clamped projection).
  KOKKOS_INLINE_FUNCTION double distance2(int q, int c, const double p[2]) const {
    double a[2], b[2];
    position(masterLid(q, c), a);
    position(masterLid(q, c + 1), b);
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    double xi = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy);
    xi = xi < 0.0 ? 0.0 : (xi > 1.0 ? 1.0 : xi);
    const double ex = p[0] - a[0] - xi * dx, ey = p[1] - a[1] - xi * dy;
    return ex * ex + ey * ey;
  }

  KOKKOS_INLINE_FUNCTION Contact contact(int q) const {
    double p[2];
    position(slaveLid(q), p);
    const int last = nLine - 2;  // the last segment
    // Walk from the segment faced at the previous step to the closest one, looking two segments each way: the
    // slip of one step is a small fraction of a segment, so this is a few distance evaluations. Ties keep the
    // current segment (a node over a vertex does not flip between its two segments).
    int s = segment(q);
    for (int iteration = 0; iteration <= last; ++iteration) {
      int best = s;
      double bestDistance = distance2(q, s, p);
      const int from = s - 2 < 0 ? 0 : s - 2, to = s + 2 > last ? last : s + 2;
      for (int c = from; c <= to; ++c) {
        const double d = distance2(q, c, p);
        if (d < bestDistance) {
          best = c;
          bestDistance = d;
        }
      }
      if (best == s) break;
      s = best;
    }
    Contact r;
    r.segment = s;
    double a[2], b[2];
    position(masterLid(q, s), a);
    position(masterLid(q, s + 1), b);
    const double dx = b[0] - a[0], dy = b[1] - a[1], len = Kokkos::Experimental::sqrt(dx * dx + dy * dy);
    const double xiFree = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (len * len);
    // Past an end of the polyline the end segment is extended: the slip keeps counting, the contact fades, and
    // the force goes to the end segment's nodes by the extrapolated (lever) weights, so that it stays the gradient
    // of the gap and exerts no spurious couple. Elsewhere the clamped point (a vertex on a bend).
    const bool beyond = (s == 0 && xiFree < 0.0) || (s == last && xiFree > 1.0);
    const double xi = beyond ? xiFree : (xiFree < 0.0 ? 0.0 : (xiFree > 1.0 ? 1.0 : xiFree));
    r.xi = xi;
    r.t[0] = dx / len;
    r.t[1] = dy / len;
    r.n[0] = -r.t[1];
    r.n[1] = r.t[0];
    const double sign = plusSlave(q) ? 1.0 : -1.0;
    const double cx = a[0] + xi * dx, cy = a[1] + xi * dy;
    r.gap = sign * ((p[0] - cx) * r.n[0] + (p[1] - cy) * r.n[1]);
    r.rel = sign * (along(s) + xi * (along(s + 1) - along(s)) - along(slaveLine(q)));
    const double overhang = xi < 0.0 ? -xi * len : (xi > 1.0 ? (xi - 1.0) * len : 0.0);
    r.phi = overhang < length(q) ? 1.0 - overhang / length(q) : 0.0;
    return r;
  }

  // Reference tractions resolved on the facing segment.
  KOKKOS_INLINE_FUNCTION void reference(int q, const Contact& c, double& tnRef, double& ttRef) const {
    tnRef = tractionRef(q, 0) * c.n[0] + tractionRef(q, 1) * c.n[1];
    ttRef = tractionRef(q, 0) * c.t[0] + tractionRef(q, 1) * c.t[1];
  }

  KOKKOS_INLINE_FUNCTION Response respond(int q, const Contact& c) const {
    double tnRef, ttRef;
    reference(q, c, tnRef, ttRef);
    Response r;
    // Normal: the preloaded penalty (the reference traction is the initial overlap), nothing in opening.
    r.tn = c.phi > 0.0 ? tnRef - kn(q) * c.gap : 0.0;
    if (r.tn < 0.0) r.tn = 0.0;
    // Tangential: elastic spring on the displacement since sticking, capped by slip-weakening friction; at the
    // cap the stick point follows (the sliding), which is what D accumulates.
    const double trial = ttRef - kt(q) * (c.rel - stick(q));
    const double weakening = path(q) < dc ? path(q) / dc : 1.0;
    const double strength = (fs(q) - (fs(q) - fd) * weakening) * r.tn;
    if (Kokkos::Experimental::fabs(trial) > strength) {
      r.tt = trial > 0.0 ? strength : -strength;
      r.stick = c.rel - (ttRef - r.tt) / kt(q);
    } else {
      r.tt = trial;
      r.stick = stick(q);
    }
    return r;
  }

  // Stored energy of q's springs relative to the initial state [J/m], given the response.
  KOKKOS_INLINE_FUNCTION double energy(int q, const Contact& c, const Response& r) const {
    double tnRef, ttRef;
    reference(q, c, tnRef, ttRef);
    // Normal: W(g) = -tnRef g + kn g^2 / 2 up to the opening gap tnRef / kn, constant beyond.
    const double open = tnRef / kn(q), g = c.gap < open ? c.gap : open;
    const double e = c.rel - r.stick;
    return passWeight * c.phi * length(q) *
           (-tnRef * g + 0.5 * kn(q) * g * g - ttRef * e + 0.5 * kt(q) * e * e);
  }
};

}  // namespace

PenaltyParameters penaltyParameters(const Teuchos::ParameterList& list, const Material& material) {
  PenaltyParameters p;
  p.normalPenalty = list.get<double>("Penalty factor") * material.youngsModulus;
  p.frictionPenalty = list.get<double>("Friction penalty factor") * p.normalPenalty;
  return p;
}

PenaltyFault::PenaltyFault(FaultSpec spec, PenaltyParameters penalty, SplitLine line, std::vector<FaultNode> nodes,
                           std::vector<double> peakFriction,
                           std::vector<std::pair<std::string, std::string>> derived)
    : FaultModule(std::move(spec), std::move(nodes), std::move(peakFriction), std::move(derived)),
      penalty_(penalty), line_(std::move(line)) {
  if (!(penalty_.normalPenalty > 0.0) || !(penalty_.frictionPenalty > 0.0))
    throw InputError("the penalties of fault '" + spec_.name + "' must be positive ('Penalty factor' and "
                     "'Friction penalty factor')");
}

void PenaltyFault::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  const auto& owned = *mesh_->ownedNodeMap();
  const size_t nLine = line_.plus.size(), ns = nodes_.size();
  // The pairings reach any node of the fault: all of it must be on one rank (FaultFactory ties it together).
  size_t ownedHere = 0;
  for (size_t j = 0; j < nLine; ++j)
    ownedHere += owned.isNodeGlobalElement(line_.plus[j]) + owned.isNodeGlobalElement(line_.minus[j]);
  if (ownedHere != 0 && ownedHere != 2 * nLine)
    throw std::logic_error("the nodes of penalty fault '" + spec_.name + "' are owned by several ranks");
  mine_ = ownedHere != 0;
  const size_t nl = mine_ ? nLine : 0, n = mine_ ? ns : 0;

  using IntView = Kokkos::View<int*, MemSpace>;
  using RealView = Kokkos::View<double*, MemSpace>;
  linePlus_ = hostFilled<IntView>("penalty line plus", nl, [&](size_t j) { return owned.getLocalElement(line_.plus[j]); });
  lineMinus_ = hostFilled<IntView>("penalty line minus", nl, [&](size_t j) { return owned.getLocalElement(line_.minus[j]); });
  // Reference geometry of the line from the node coordinates (the two sides coincide at rest).
  auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->coordinates());
  auto lp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linePlus_);
  std::vector<std::array<double, 2>> xy(nl);
  for (size_t j = 0; j < nl; ++j) xy[j] = {X(lp(j), 0), X(lp(j), 1)};
  std::vector<double> along(nl, 0.0);
  for (size_t j = 1; j < nl; ++j) along[j] = along[j - 1] + std::hypot(xy[j][0] - xy[j - 1][0], xy[j][1] - xy[j - 1][1]);
  along_ = hostFilled<RealView>("penalty line along", nl, [&](size_t j) { return along[j]; });

  // The line index of every split pair.
  std::vector<size_t> lineOf;
  for (size_t j = 0; j < nLine; ++j)
    if (line_.plus[j] != line_.minus[j]) lineOf.push_back(j);
  if (lineOf.size() != ns) throw std::logic_error("penalty fault: split pairs and line do not match");

  // Per slave (plus nodes, then minus nodes): element size h (mean of the adjacent segments), stiffness per unit
  // length p / h, friction, reference traction.
  std::vector<double> h(ns, 0.0);
  std::vector<std::array<double, 2>> tref(ns, {0.0, 0.0});
  for (size_t k = 0; k < n; ++k) {
    const size_t j = lineOf[k];
    double sum = 0.0, count = 0.0;
    std::array<double, 2> area = {0.0, 0.0};  // (l1 n1 + l2 n2) / 2 of the adjacent segments
    for (size_t a : {j - 1, j}) {
      if (a + 1 >= nLine || a >= nLine) continue;  // j - 1 wraps at j = 0
      const double dx = xy[a + 1][0] - xy[a][0], dy = xy[a + 1][1] - xy[a][1];
      sum += std::hypot(dx, dy);
      count += 1.0;
      area[0] += -0.5 * dy;
      area[1] += 0.5 * dx;
    }
    h[k] = sum / count;
    // The plus side needs -sigma0 . n from the fault to stay at rest (its outward normal is -n).
    const auto s = context.initialStress.traction(area[0], area[1]);
    tref[k] = {-s[0] / nodes_[k].length, -s[1] / nodes_[k].length};
  }
  const size_t nq = 2 * n;
  auto k0 = [&](size_t q) { return q % (ns ? ns : 1); };
  slaveLine_ = hostFilled<IntView>("penalty slave line", nq, [&](size_t q) { return static_cast<int>(lineOf[k0(q)]); });
  length_ = hostFilled<RealView>("penalty length", nq, [&](size_t q) { return nodes_[k0(q)].length; });
  kn_ = hostFilled<RealView>("penalty kn", nq, [&](size_t q) { return penalty_.normalPenalty / h[k0(q)]; });
  kt_ = hostFilled<RealView>("penalty kt", nq, [&](size_t q) { return penalty_.frictionPenalty / h[k0(q)]; });
  fs_ = hostFilled<RealView>("penalty peak friction", nq, [&](size_t q) { return peakFriction_[k0(q)]; });
  tractionRef_ = Kokkos::View<double* [2], MemSpace>("penalty reference traction", nq);
  {
    auto t = Kokkos::create_mirror_view(tractionRef_);
    for (size_t q = 0; q < nq; ++q)
      for (int d = 0; d < 2; ++d) t(q, d) = tref[k0(q)][d];
    Kokkos::deep_copy(tractionRef_, t);
  }
  // At rest each node faces the other side's copy of itself: segment j from its start (the last node: the end
  // of the last segment).
  segment_ = hostFilled<IntView>("penalty segment", nq, [&](size_t q) {
    return static_cast<int>(std::min(lineOf[k0(q)], nLine - 2));
  });
  for (auto* view : {&stick_, &path_, &work_, &xi_, &rel_, &tn_, &tt_}) *view = RealView("penalty state", nq);
  slaveForce_ = Kokkos::View<double* [2], MemSpace>("penalty slave force", nq);
  lineForce_ = Kokkos::View<double* [2], MemSpace>("penalty line force", 2 * nl);
  ruptureTime_ = RealView("penalty rupture time", n);
  Kokkos::deep_copy(ruptureTime_, -1.0);
  registerState(context.registry);
  computeSpringRows(context);
}

void PenaltyFault::computeSpringRows(const SetupContext& context) {
  // Every pairing is a spring kappa c c^T (c = (1, -(1 - xi), -xi) on slave and segment nodes), kappa =
  // passWeight L max(kn, kt) bounding both directions. Gershgorin: row i is at most 2 (sum of kappa as a slave +
  // sum of kappa N_i as a master), since sum |c| = 2. As a master, the slaves facing node i's two segments give
  // sum L_s N_i(x_s): a trapezoid rule of the hat N_i on the slave spacing d, at most its integral (l1 + l2) / 2
  // plus d^2 / (8 l) at each foot. Past a polyline end, overhanging slaves fade out over their length but push the
  // end segment through lever weights (up to 1.19 times the in-segment row): 1.5 d more for the two nodes of each
  // end segment. The slip is arbitrary, so d and kappa / L are their largest along the fault. The integrator adds
  // these rows to the elastic bound (Module::addSpringStiffness).
  double kMax = 0.0, dMax = 0.0, minH = INFINITY;
  if (mine_) {
    auto kn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kn_);
    auto kt = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), kt_);
    auto length = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), length_);
    auto slaveLine = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), slaveLine_);
    auto along = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), along_);
    auto lp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linePlus_);
    auto lm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), lineMinus_);
    const size_t nLine = lp.extent(0), ns = nodes_.size();
    for (size_t q = 0; q < 2 * ns; ++q) kMax = std::max({kMax, kn(q), kt(q)});
    for (size_t j = 0; j + 1 < nLine; ++j) {
      dMax = std::max(dMax, along(j + 1) - along(j));
      minH = std::min(minH, along(j + 1) - along(j));
    }
    std::map<int, double> row;  // owned local id -> bound on sum kappa |c_i|
    for (size_t q = 0; q < 2 * ns; ++q) {
      const int j = slaveLine(q);
      row[q < ns ? lp(j) : lm(j)] += passWeight * length(q) * std::max(kn(q), kt(q));
    }
    for (int side = 0; side < 2; ++side)
      for (size_t j = 0; j < nLine; ++j) {
        double hat = 0.0;
        if (j > 0) {
          const double l = along(j) - along(j - 1);
          hat += 0.5 * l + dMax * dMax / (8.0 * l);
        }
        if (j + 1 < nLine) {
          const double l = along(j + 1) - along(j);
          hat += 0.5 * l + dMax * dMax / (8.0 * l);
        }
        if (j <= 1 || j + 2 >= nLine) hat += 1.5 * dMax;
        row[side == 0 ? lp(j) : lm(j)] += passWeight * kMax * hat;
      }
    for (const auto& [lid, sum] : row) springRows_.push_back({lid, 2.0 * sum});
  }
  double hGlobal = minH;
  Teuchos::reduceAll(*mesh_->comm(), Teuchos::REDUCE_MIN, 1, &minH, &hGlobal);
  std::ostringstream why;
  why << "penalty fault '" << spec_.name << "' (p^c = " << penalty_.normalPenalty / 1e9 << " GPa over h >= "
      << hGlobal << " m)";
  springReason_ = why.str();
  derived_.push_back({"  p^c, p^f", number(penalty_.normalPenalty / 1e9, "GPa") + ", " +
                                        number(penalty_.frictionPenalty / 1e9, "GPa") + " (" +
                                        number(penalty_.normalPenalty / context.material.youngsModulus, "E") +
                                        "); the stable dt line says what they cost"});
}

void PenaltyFault::addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const {
  auto rows = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rowSum);
  for (const auto& [lid, value] : springRows_) rows(lid) += value;
  Kokkos::deep_copy(rowSum, rows);
}

void PenaltyFault::registerState(StateRegistry& registry) {
  // Per-slave state on the slave node (plus nodes for pass A, minus nodes for pass B), as node fields, so
  // checkpoints are in global order at any rank count.
  const LO nOwned = mesh_->numOwnedNodes();
  const size_t ns = mine_ ? nodes_.size() : 0;
  std::vector<int> lid(2 * ns);
  {
    auto lp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linePlus_);
    auto lm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), lineMinus_);
    auto sl = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), slaveLine_);
    for (size_t q = 0; q < 2 * ns; ++q) lid[q] = q < ns ? lp(sl(q)) : lm(sl(q));
  }
  auto field = [&](const std::string& what, auto view, size_t count) {
    using View = decltype(view);
    FieldEntry entry;
    entry.name = "fault " + spec_.name + " " + what;
    entry.location = Location::Node;
    entry.components = {"value"};
    entry.checkpoint = true;
    entry.read = [view, lid, nOwned, count](std::vector<double>& values) {
      values.assign(nOwned, 0.0);
      auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
      for (size_t q = 0; q < count; ++q) values[lid[q]] = static_cast<double>(v(q));
    };
    entry.write = [view, lid, count](const std::vector<double>& values) {
      auto v = Kokkos::create_mirror_view(view);
      for (size_t q = 0; q < count; ++q) v(q) = static_cast<typename View::value_type>(values.at(lid[q]));
      Kokkos::deep_copy(view, v);
    };
    registry.add(entry);
  };
  field("segment", segment_, 2 * ns);
  field("stick point", stick_, 2 * ns);
  field("slip path", path_, 2 * ns);
  field("friction work", work_, 2 * ns);
  field("rupture time", ruptureTime_, ns);  // plus nodes
  // What the fault's records read (ownedDiagnostics), as of the last force evaluation: a restarted run blends
  // them into a record that falls between its first two steps.
  field("relative slip", rel_, 2 * ns);
  field("projection", xi_, 2 * ns);
  // The line forces per side: the two sides share their tip nodes, so each side is its own node field.
  const size_t nl = mine_ ? lineForce_.extent(0) / 2 : 0;
  for (int side = 0; side < 2; ++side) {
    std::vector<int> lineLid(nl);
    auto line = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), side == 0 ? linePlus_ : lineMinus_);
    for (size_t j = 0; j < nl; ++j) lineLid[j] = line(j);
    const size_t first = side * nl;
    FieldEntry force;
    force.name = "fault " + spec_.name + (side == 0 ? " plus" : " minus") + " line force";
    force.location = Location::Node;
    force.components = {"x", "y"};
    force.checkpoint = true;
    force.read = [this, lineLid, first, nOwned](std::vector<double>& values) {
      values.assign(2 * nOwned, 0.0);
      auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), lineForce_);
      for (size_t j = 0; j < lineLid.size(); ++j)
        for (int d = 0; d < 2; ++d) values[2 * lineLid[j] + d] = f(first + j, d);
    };
    force.write = [this, lineLid, first](const std::vector<double>& values) {
      auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), lineForce_);
      for (size_t j = 0; j < lineLid.size(); ++j)
        for (int d = 0; d < 2; ++d) f(first + j, d) = values.at(2 * lineLid[j] + d);
      Kokkos::deep_copy(lineForce_, f);
    };
    registry.add(force);
  }
}

void PenaltyFault::addForces(const StepState& state, NodalView force) {
  if (!mine_) return;
  Kernel kernel{mesh_->coordinates(), state.displacementOwned, linePlus_, lineMinus_, slaveLine_, segment_,
                along_, length_, kn_, kt_, fs_, stick_, path_, tractionRef_,
                static_cast<int>(nodes_.size()), static_cast<int>(linePlus_.extent(0)), spec_.dynamicFriction,
                spec_.criticalSlip};
  const auto segment = segment_;
  const auto stick = stick_, path = path_, work = work_;
  const auto xiView = xi_, rel = rel_, tn = tn_, tt = tt_, length = length_;
  const auto slaveForce = slaveForce_;
  // Each slave independently: find the facing point, apply the law, commit the state.
  Kokkos::parallel_for(
      "fracas::penalty_fault_contact", Kokkos::RangePolicy<ExecSpace>(0, 2 * kernel.ns), KOKKOS_LAMBDA(const int q) {
        const Contact c = kernel.contact(q);
        const Response r = kernel.respond(q, c);
        const double slid = r.stick - stick(q);
        // Friction dissipates -tt dslip (tt opposes the sliding); the elastic part is stored (addEnergy).
        work(q) -= passWeight * c.phi * length(q) * r.tt * slid;
        path(q) += Kokkos::Experimental::fabs(slid);
        stick(q) = r.stick;
        segment(q) = c.segment;
        xiView(q) = c.xi;
        rel(q) = c.rel;
        tn(q) = r.tn;
        tt(q) = r.tt;
        const double w = passWeight * c.phi * length(q);
        for (int d = 0; d < 2; ++d) slaveForce(q, d) = w * (r.tn * c.n[d] + r.tt * c.t[d]);
      });
  // Scatter in a fixed order on one thread: several slaves share segment nodes, and the sum must be the same
  // on every backend (the fault is a few thousand nodes at most).
  const auto linePlus = linePlus_, lineMinus = lineMinus_, slaveLine = slaveLine_;
  const auto lineForce = lineForce_;
  const int ns = kernel.ns, nLine = kernel.nLine;
  Kokkos::parallel_for(
      "fracas::penalty_fault_scatter", Kokkos::RangePolicy<ExecSpace>(0, 1), KOKKOS_LAMBDA(const int) {
        for (int i = 0; i < 2 * nLine; ++i) lineForce(i, 0) = lineForce(i, 1) = 0.0;
        for (int q = 0; q < 2 * ns; ++q) {
          // Force on the plus side F: plus slave +F, minus segment -F; minus slave -F, plus segment +F.
          const bool plusSlave = q < ns;
          const int slave = plusSlave ? slaveLine(q) : nLine + slaveLine(q);
          const int master = (plusSlave ? nLine : 0) + segment(q);
          const double sign = plusSlave ? 1.0 : -1.0, xi = xiView(q);
          for (int d = 0; d < 2; ++d) {
            const double f = sign * slaveForce(q, d);
            lineForce(slave, d) += f;
            lineForce(master, d) -= (1.0 - xi) * f;
            lineForce(master + 1, d) -= xi * f;
          }
        }
        for (int j = 0; j < nLine; ++j)
          for (int d = 0; d < 2; ++d) {
            force(linePlus(j), d) += lineForce(j, d);
            force(lineMinus(j), d) += lineForce(nLine + j, d);
          }
      });
}

void PenaltyFault::accumulate(const StepState& state) {
  if (!mine_) return;
  const auto linePlus = linePlus_, lineMinus = lineMinus_, slaveLine = slaveLine_, segment = segment_;
  const auto xiView = xi_, rupture = ruptureTime_;
  const auto X = mesh_->coordinates();
  const auto u = state.displacementOwned, v = state.velocityOwned;
  const double time = state.time, threshold = spec_.ruptureThreshold;
  Kokkos::parallel_for(
      "fracas::penalty_fault_accumulate", Kokkos::RangePolicy<ExecSpace>(0, rupture.extent(0)),
      KOKKOS_LAMBDA(const int k) {
        // Slip rate of the plus node over the minus point it faces, along that segment.
        const int i = linePlus(slaveLine(k)), a = lineMinus(segment(k)), b = lineMinus(segment(k) + 1);
        const double xi = xiView(k);
        const double tx = X(b, 0) + u(b, 0) - X(a, 0) - u(a, 0), ty = X(b, 1) + u(b, 1) - X(a, 1) - u(a, 1);
        const double len = Kokkos::Experimental::sqrt(tx * tx + ty * ty);
        double rate = 0.0;
        for (int d = 0; d < 2; ++d)
          rate += (v(i, d) - (1.0 - xi) * v(a, d) - xi * v(b, d)) * (d == 0 ? tx : ty) / len;
        if (rupture(k) < 0.0 && Kokkos::Experimental::fabs(rate) > threshold) rupture(k) = time;
      });
}

void PenaltyFault::addEnergy(const StepState& state, EnergyLedger& ledger) const {
  double stored = 0.0, dissipated = 0.0;
  if (mine_) {
    Kernel kernel{mesh_->coordinates(), state.displacementOwned, linePlus_, lineMinus_, slaveLine_, segment_,
                  along_, length_, kn_, kt_, fs_, stick_, path_, tractionRef_,
                  static_cast<int>(nodes_.size()), static_cast<int>(linePlus_.extent(0)), spec_.dynamicFriction,
                  spec_.criticalSlip};
    Kokkos::parallel_reduce(
        "fracas::penalty_fault_energy", Kokkos::RangePolicy<ExecSpace>(0, 2 * kernel.ns),
        KOKKOS_LAMBDA(const int q, double& s) {
          const Contact c = kernel.contact(q);
          s += kernel.energy(q, c, kernel.respond(q, c));
        },
        stored);
    const auto work = work_;
    Kokkos::parallel_reduce(
        "fracas::penalty_fault_work", Kokkos::RangePolicy<ExecSpace>(0, work.extent(0)),
        KOKKOS_LAMBDA(const int q, double& s) { s += work(q); }, dissipated);
  }
  ledger.add("fault friction", EnergyKind::Dissipated, dissipated);
  ledger.add("fault penalty springs", EnergyKind::Stored, stored);
}

std::vector<double> PenaltyFault::ownedDiagnostics(const StepState& state) const {
  constexpr int columns = diagnosticColumns;
  std::vector<double> values(columns * mesh_->numOwnedNodes(), 0.0);
  if (!mine_) return values;
  auto lp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), linePlus_);
  auto lm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), lineMinus_);
  auto sl = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), slaveLine_);
  auto seg = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), segment_);
  auto xi = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), xi_);
  auto rel = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), rel_);
  auto lf = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), lineForce_);
  auto rupture = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ruptureTime_);
  auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->coordinates());
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state.displacementOwned);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state.velocityOwned);
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const int j = sl(k), i = lp(j), a = lm(seg(k)), b = lm(seg(k) + 1);
    const double tx = X(b, 0) + u(b, 0) - X(a, 0) - u(a, 0), ty = X(b, 1) + u(b, 1) - X(a, 1) - u(a, 1);
    const double len = std::hypot(tx, ty);
    double rate = 0.0;
    for (int d = 0; d < 2; ++d) rate += (v(i, d) - (1.0 - xi(k)) * v(a, d) - xi(k) * v(b, d)) * (d ? ty : tx) / len;
    const auto& node = nodes_[k];
    double* row = &values[columns * i];
    row[0] = rel(k);
    row[1] = rate;
    // The fault force on the plus node over its length, both passes; signs as SplitNodeFault (the shear stress
    // the fault carries, normal traction tension positive).
    row[2] = -(lf(j, 0) * node.tangent[0] + lf(j, 1) * node.tangent[1]) / node.length;
    row[3] = -(lf(j, 0) * node.normal[0] + lf(j, 1) * node.normal[1]) / node.length;
    row[4] = rupture(k);
  }
  return values;
}

}  // namespace fracas::faults
