#pragma once
// The interface law of FDEM (Munjiza's combined single and smeared crack, PHYSICS-NOTES section 3), one
// interface at a time, written once for every Kokkos execution space. Three parts act together:
//   cohesion  - nonlinear elastic loading sigma = (2 x - x^2) C^p, x = delta / delta^{c,e},
//               delta^{c,e} = 2 h C^p / p^c (initial stiffness p^c / h), then linear softening over the softening
//               length w = delta^{c,c} - delta^{c,e}: D_i = (delta_i - delta_i^{c,e}) / w_i, D = sqrt(D_I^2 +
//               D_II^2) in [0, 1], irreversible; the resistance is (1 - D) times the elastic curve, so unloading
//               and reloading follow the damaged curve. Type D^T = D_I / D when D last grew.
//   contact   - in compression the normal response is a penalty p^c / h, never cohesion.
//   friction  - an elastic spring p^f / h up to tau_p = f_s (-sigma_n), then linear slip weakening to
//               f_d (-sigma_n) over D_c of slip path.
// The fracture energy of linear softening is G_iC = C_i^p w_i / 2 (what the softening branch dissipates).
#include <Kokkos_Core.hpp>

namespace fracas::interfaces {

struct CohesiveParameters {
  double tensileStrength;   // C_I^p [Pa]
  double cohesion;          // C_II^p [Pa]
  double tensileSoftening;  // w_I [m]
  double shearSoftening;    // w_II [m]
  double penalty;           // p^c [Pa]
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

// Elastic loading curve of cohesion: 2x - x^2 up to x = 1, then 1.
KOKKOS_INLINE_FUNCTION double cohesiveShape(double x) { return x >= 1.0 ? 1.0 : x * (2.0 - x); }

struct CohesiveTraction {
  double normal;  // tension positive; zero in compression (contact takes over)
  double shear;   // along the slip direction's sign
};

// Cohesive tractions for opening `opening` (> 0 opens) and slip `slip` of an interface of size h; updates D.
KOKKOS_INLINE_FUNCTION CohesiveTraction cohesiveTraction(const CohesiveParameters& p, double h, double opening,
                                                         double slip, CohesiveState& state) {
  const double elasticI = 2.0 * h * p.tensileStrength / p.penalty;
  const double elasticII = 2.0 * h * p.cohesion / p.penalty;
  const double magnitude = slip < 0.0 ? -slip : slip;
  const double dI = opening > elasticI ? (opening - elasticI) / p.tensileSoftening : 0.0;
  const double dII = magnitude > elasticII ? (magnitude - elasticII) / p.shearSoftening : 0.0;
  const double d = Kokkos::Experimental::sqrt(dI * dI + dII * dII);
  if (d > state.damage && state.damage < 1.0) {
    state.damage = d < 1.0 ? d : 1.0;
    state.damageType = dI / d;
  }
  const double remaining = 1.0 - state.damage;
  CohesiveTraction t;
  t.normal = opening > 0.0 ? remaining * p.tensileStrength * cohesiveShape(opening / elasticI) : 0.0;
  const double shear = remaining * p.cohesion * cohesiveShape(magnitude / elasticII);
  t.shear = slip < 0.0 ? -shear : shear;
  return t;
}

// Contact pressure (positive) for an interpenetration -opening > 0.
KOKKOS_INLINE_FUNCTION double contactPressure(double penalty, double h, double opening) {
  return opening < 0.0 ? -opening * penalty / h : 0.0;
}

KOKKOS_INLINE_FUNCTION double frictionCoefficient(const FrictionParameters& p, double path) {
  const double w = path < p.criticalSlip ? path / p.criticalSlip : 1.0;
  return p.staticFriction - (p.staticFriction - p.dynamicFriction) * w;
}

// Friction traction resisting the slip (same sign convention as the slip) under contact pressure `pressure`.
KOKKOS_INLINE_FUNCTION double frictionTraction(const FrictionParameters& p, double h, double slip, double pressure,
                                               FrictionState& state) {
  const double increment = slip - state.lastSlip;
  state.lastSlip = slip;
  const double stiffness = p.penalty / h;
  const double trial = stiffness * (state.stick + increment);
  const double strength = frictionCoefficient(p, state.path) * (pressure > 0.0 ? pressure : 0.0);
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

}  // namespace fracas::interfaces
