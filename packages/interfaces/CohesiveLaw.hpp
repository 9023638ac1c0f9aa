#pragma once
// The interface law of FDEM (Munjiza's combined single and smeared crack, docs/physics.md), one interface at a
// time, written once for every Kokkos execution space. Three parts act together:
//   cohesion  - nonlinear elastic loading sigma = (2 x - x^2) C^p, x = delta / delta^{c,e},
//               delta^{c,e} = 2 h C^p / p^c (initial stiffness p^c / h), then linear softening over w:
//               D_i = (delta_i - delta_i^{c,e}) / w_i, D = sqrt(D_I^2 + D_II^2) in [0, 1], irreversible; the
//               resistance is (1 - D) times the elastic curve, so unloading and reloading follow the damaged
//               curve. Type D^T = D_I / D when D last grew.
//   contact   - in compression the normal response is a penalty p^c / h, never cohesion.
//   friction  - an elastic spring p^f / h up to tau_p = f_s (-sigma_n), then linear slip weakening to
//               f_d (-sigma_n) over D_c of slip path.
// Energy: the law has the free energy psi = (1 - D) psi0(delta), psi0 the integral of the undamaged curve, so it
// dissipates psi0 dD >= 0. Breaking in pure mode i dissipates the whole area under its curve, 2/3 C_i delta_i^{c,e}
// (the elastic branch) + C_i w_i / 2; the softening length w_i = 2 G_iC / C_i - 4/3 delta_i^{c,e} makes that
// G_iC at every h (the paper's w = 2 G / C is the limit h / p^c -> 0). Where the elastic branch alone exceeds
// G_iC (coarse h, low p^c, or the very high cohesion of "no damage") w_i = 0: the interface breaks at its peak.
#include <Kokkos_Core.hpp>

namespace fracas::interfaces {

struct CohesiveParameters {
  double tensileStrength;        // C_I^p [Pa]
  double cohesion;               // C_II^p [Pa]
  double tensileFractureEnergy;  // G_IC [J/m^2], what breaking in pure opening dissipates
  double shearFractureEnergy;    // G_IIC [J/m^2], in pure slip
  double penalty;                // p^c [Pa]
};

struct CohesiveState {
  double damage = 0.0;      // D, history maximum
  double damageType = 0.0;  // D^T when D last grew (1 tensile, 0 shear)
};

struct FrictionParameters {
  double staticFriction, dynamicFriction, criticalSlip;  // f_s, f_d, D_c [m]
  double penalty;                                        // p^f [Pa]
};

struct FrictionState {
  double stick = 0.0;      // stretch of the elastic friction spring [m]
  double path = 0.0;       // accumulated sliding [m]
  double lastSlip = 0.0;   // slip at the previous evaluation [m]
};

// One mode of cohesion on an interface of size h.
struct CohesiveMode {
  double strength;   // C^p [Pa]
  double elastic;    // delta^{c,e} [m]
  double softening;  // w [m], 0: brittle at the peak
};

KOKKOS_INLINE_FUNCTION CohesiveMode cohesiveMode(double strength, double fractureEnergy, double penalty, double h) {
  const double elastic = 2.0 * h * strength / penalty;
  const double w = 2.0 * fractureEnergy / strength - 4.0 / 3.0 * elastic;
  return {strength, elastic, w > 0.0 ? w : 0.0};
}
KOKKOS_INLINE_FUNCTION CohesiveMode tensileMode(const CohesiveParameters& p, double h) {
  return cohesiveMode(p.tensileStrength, p.tensileFractureEnergy, p.penalty, h);
}
KOKKOS_INLINE_FUNCTION CohesiveMode shearMode(const CohesiveParameters& p, double h) {
  return cohesiveMode(p.cohesion, p.shearFractureEnergy, p.penalty, h);
}

// D_i of separation delta (opening, or slip magnitude) >= 0, not clamped.
KOKKOS_INLINE_FUNCTION double modeDamage(const CohesiveMode& m, double delta) {
  if (!(delta > m.elastic)) return 0.0;
  return m.softening > 0.0 ? (delta - m.elastic) / m.softening : 1.0;
}

// Elastic loading curve of cohesion: 2x - x^2 up to x = 1, then 1.
KOKKOS_INLINE_FUNCTION double cohesiveShape(double x) { return x >= 1.0 ? 1.0 : x * (2.0 - x); }
// Its integral from 0 to x >= 0.
KOKKOS_INLINE_FUNCTION double shapeIntegral(double x) { return x <= 1.0 ? x * x - x * x * x / 3.0 : x - 1.0 / 3.0; }
// psi0 of one mode: the energy its undamaged curve stores at separation delta [J/m^2].
KOKKOS_INLINE_FUNCTION double undamagedEnergy(const CohesiveMode& m, double delta) {
  return delta > 0.0 ? m.strength * m.elastic * shapeIntegral(delta / m.elastic) : 0.0;
}

struct CohesiveTraction {
  double normal;  // tension positive; zero in compression (contact takes over)
  double shear;   // along the slip direction's sign
};

// The cohesive tractions at damage D (already updated): (1 - D) times the elastic curves. No branch but selects,
// so that the blocked kernel (InterfaceBlockKernel.hpp) vectorises it.
KOKKOS_INLINE_FUNCTION CohesiveTraction cohesiveTractionAt(const CohesiveMode& I, const CohesiveMode& II,
                                                           double opening, double slip, double damage) {
  const double magnitude = slip < 0.0 ? -slip : slip;
  const double remaining = 1.0 - damage;
  CohesiveTraction t;
  t.normal = opening > 0.0 ? remaining * I.strength * cohesiveShape(opening / I.elastic) : 0.0;
  const double shear = remaining * II.strength * cohesiveShape(magnitude / II.elastic);
  t.shear = slip < 0.0 ? -shear : shear;
  return t;
}

// Cohesive tractions for opening `opening` (> 0 opens) and slip `slip` of an interface whose modes are I and II
// (tensileMode, shearMode of its size h: an interface's constants, computed once); updates D.
KOKKOS_INLINE_FUNCTION CohesiveTraction cohesiveTraction(const CohesiveMode& I, const CohesiveMode& II,
                                                         double opening, double slip, CohesiveState& state) {
  const double magnitude = slip < 0.0 ? -slip : slip;
  const double dI = modeDamage(I, opening), dII = modeDamage(II, magnitude);
  const double d = dI == 0.0 && dII == 0.0 ? 0.0 : Kokkos::Experimental::sqrt(dI * dI + dII * dII);
  if (d > state.damage && state.damage < 1.0) {
    state.damage = d < 1.0 ? d : 1.0;
    state.damageType = dI / d;
  }
  return cohesiveTractionAt(I, II, opening, slip, state.damage);
}
// The same for an interface of size h.
KOKKOS_INLINE_FUNCTION CohesiveTraction cohesiveTraction(const CohesiveParameters& p, double h, double opening,
                                                         double slip, CohesiveState& state) {
  return cohesiveTraction(tensileMode(p, h), shearMode(p, h), opening, slip, state);
}

struct CohesiveEnergy {
  double normal = 0.0, shear = 0.0;  // [J/m^2]
};

// The free energy (1 - D) psi0 of each mode at (opening, slip) [J/m^2].
KOKKOS_INLINE_FUNCTION CohesiveEnergy cohesiveEnergy(const CohesiveParameters& p, double h, double opening,
                                                     double slip, double damage) {
  const double remaining = 1.0 - damage;
  return {remaining * undamagedEnergy(tensileMode(p, h), opening),
          remaining * undamagedEnergy(shearMode(p, h), slip < 0.0 ? -slip : slip)};
}

// One evaluation's path, taken straight from (opening0, slip0) to (opening1, slip1).
struct CohesivePath {
  CohesiveMode I, II;
  double opening0, slip0, opening1, slip1;

  KOKKOS_INLINE_FUNCTION double opening(double f) const { return opening0 + f * (opening1 - opening0); }
  KOKKOS_INLINE_FUNCTION double slip(double f) const {
    const double s = slip0 + f * (slip1 - slip0);
    return s < 0.0 ? -s : s;
  }
  // The damage measure sqrt(D_I^2 + D_II^2) at fraction f, not clamped: convex in f.
  KOKKOS_INLINE_FUNCTION double damage(double f) const {
    const double dI = modeDamage(I, opening(f)), dII = modeDamage(II, slip(f));
    return Kokkos::Experimental::sqrt(dI * dI + dII * dII);
  }
  // The first fraction where the measure exceeds `level` (or reaches it, `reach`): convexity makes the part
  // below the level an interval from the start, so bisection finds its end.
  KOKKOS_INLINE_FUNCTION double firstBeyond(double level, bool reach) const {
    double below = 0.0, beyond = 1.0;
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (below + beyond), d = damage(mid);
      ((reach ? d >= level : d > level) ? beyond : below) = mid;
    }
    return beyond;
  }
  KOKKOS_INLINE_FUNCTION CohesiveEnergy undamaged(double f) const {
    return {undamagedEnergy(I, opening(f)), undamagedEnergy(II, slip(f))};
  }
};

// What one evaluation dissipated, psi0 dD of each mode [J/m^2], as D went from `before` to `after` along the
// evaluation's path: psi0 where the path enters the damage surface D = before and where it leaves it at
// D = after, averaged (trapezoidal in D: exact in pure mode, where psi0 is linear in D on the surface). The
// energy of the curve beyond D = 1 or inside the surface is never counted, so the result is non-negative and,
// over a whole history, at most G_iC (psi0_i <= 2/3 C_i delta_i^{c,e} + 2 (G_iC - 2/3 C_i delta_i^{c,e}) D on
// the surface, linear in D) or the elastic branch where that exceeds G_iC.
KOKKOS_INLINE_FUNCTION CohesiveEnergy cohesiveDissipation(const CohesiveMode& I, const CohesiveMode& II,
                                                          double opening0, double slip0, double opening1,
                                                          double slip1, double before, double after) {
  CohesiveEnergy e;
  const double dD = after - before;
  if (!(dD > 0.0)) return e;
  const CohesivePath path{I, II, opening0, slip0, opening1, slip1};
  // An undamaged end enters where the path leaves the elastic range, not where it started.
  const double enter = before > 0.0 && path.damage(0.0) >= before ? 0.0 : path.firstBeyond(before, false);
  const double leave = path.damage(1.0) > after || after >= 1.0 ? path.firstBeyond(after, true) : 1.0;
  const CohesiveEnergy a = path.undamaged(enter), b = path.undamaged(leave);
  e.normal = 0.5 * (a.normal + b.normal) * dD;
  e.shear = 0.5 * (a.shear + b.shear) * dD;
  return e;
}
// The same for an interface of size h.
KOKKOS_INLINE_FUNCTION CohesiveEnergy cohesiveDissipation(const CohesiveParameters& p, double h, double opening0,
                                                          double slip0, double opening1, double slip1, double before,
                                                          double after) {
  return cohesiveDissipation(tensileMode(p, h), shearMode(p, h), opening0, slip0, opening1, slip1, before, after);
}

// Contact pressure (positive) for an interpenetration -opening > 0.
KOKKOS_INLINE_FUNCTION double contactPressure(double penalty, double h, double opening) {
  return opening < 0.0 ? -opening * penalty / h : 0.0;
}

KOKKOS_INLINE_FUNCTION double frictionCoefficient(const FrictionParameters& p, double path) {
  const double w = path < p.criticalSlip ? path / p.criticalSlip : 1.0;
  return p.staticFriction - (p.staticFriction - p.dynamicFriction) * w;
}

// Friction traction resisting the slip (same sign convention as the slip) under contact pressure `pressure`,
// for a spring of `stiffness` p^f / h; `strength` returns the strength mu(path) p it started from. What it
// dissipates is |traction| times the growth of state.path.
KOKKOS_INLINE_FUNCTION double frictionTraction(const FrictionParameters& p, double stiffness, double slip,
                                               double pressure, FrictionState& state, double& strength) {
  const double increment = slip - state.lastSlip;
  state.lastSlip = slip;
  const double trial = stiffness * (state.stick + increment);
  strength = frictionCoefficient(p, state.path) * (pressure > 0.0 ? pressure : 0.0);
  if ((trial < 0.0 ? -trial : trial) <= strength) {
    state.stick += increment;
    return trial;
  }
  // Sliding: the spring stays at the strength, the rest of the increment is slip path.
  const double capped = trial < 0.0 ? -strength : strength;
  const double newStick = capped / stiffness;
  const double slid = state.stick + increment - newStick;
  state.path += slid < 0.0 ? -slid : slid;
  state.stick = newStick;
  return frictionCoefficient(p, state.path) * (pressure > 0.0 ? pressure : 0.0) * (trial < 0.0 ? -1.0 : 1.0);
}
// The same for an interface of size h.
KOKKOS_INLINE_FUNCTION double frictionTraction(const FrictionParameters& p, double h, double slip, double pressure,
                                               FrictionState& state) {
  double strength;
  return frictionTraction(p, p.penalty / h, slip, pressure, state, strength);
}

// What friction dissipated in one evaluation [J/m^2]: the slip path it added times the mean of the traction
// where sliding began and where it ended (trapezoidal in the path, as the work is in the slip). Sliding begins
// at the strength mu(path0) p, or at the previous traction where that was higher in the same direction (the
// pressure or mu fell: the spring lets go of the difference as slip).
// `strength` is mu(path0) p, as frictionTraction returns it.
KOKKOS_INLINE_FUNCTION double frictionHeat(double strength, double path0, double path1, double previousTraction,
                                           double traction) {
  const double slid = path1 - path0;
  if (!(slid > 0.0)) return 0.0;
  const double before = previousTraction * traction >= 0.0 ? Kokkos::Experimental::fabs(previousTraction) : 0.0;
  const double start = before > strength ? before : strength;
  return 0.5 * (start + Kokkos::Experimental::fabs(traction)) * slid;
}
KOKKOS_INLINE_FUNCTION double frictionHeat(const FrictionParameters& p, double path0, double path1,
                                           double previousTraction, double traction, double pressure) {
  return frictionHeat(frictionCoefficient(p, path0) * (pressure > 0.0 ? pressure : 0.0), path0, path1,
                      previousTraction, traction);
}

}  // namespace fracas::interfaces
