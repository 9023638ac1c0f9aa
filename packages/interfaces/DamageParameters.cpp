#include "fracas/interfaces/DamageParameters.hpp"

#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"

#include <cmath>
#include <sstream>

namespace fracas::interfaces {

Teuchos::ParameterList damageValidParameters() {
  Teuchos::ParameterList valid("damage");
  params::addDouble(valid, "Tensile strength", 8e6, "Pa", "Peak tensile cohesion C_I^p.", 0.0);
  params::addDouble(valid, "Cohesion", 0.0, "Pa",
                    "Peak shear cohesion C_II^p; 0: derived from Closeness to failure and the initial stress.", 0.0);
  params::addDouble(valid, "Closeness to failure", 0.45, "-",
                    "d_MC, used when Cohesion is 0 (docs/physics.md).", 0.0, 1.0);
  params::addDouble(valid, "Tensile softening", 0.0, "m",
                    "The paper's delta_I^{c,c} - delta_I^{c,e}, i.e. G_IC = C_I^p w / 2; 0: Tensile fracture energy.",
                    0.0);
  params::addDouble(valid, "Shear softening", 0.0, "m",
                    "The paper's delta_II^{c,c} - delta_II^{c,e}, i.e. G_IIC = C_II^p w / 2; 0: Shear fracture "
                    "energy.",
                    0.0);
  params::addDouble(valid, "Tensile fracture energy", 700.0, "J/m^2",
                    "G_IC, what breaking an interface in pure opening dissipates (elastic branch included), used "
                    "when Tensile softening is 0.",
                    0.0);
  params::addDouble(valid, "Shear fracture energy", 5000.0, "J/m^2",
                    "G_IIC, the same in pure slip, used when Shear softening is 0.", 0.0);
  params::addDouble(valid, "Penalty factor", 1000.0, "-", "p^c = factor x Young's modulus.", 0.0);
  params::addDouble(valid, "Static friction", 0.6, "-", "Off-fault f_s.", 0.0);
  params::addDouble(valid, "Dynamic friction", 0.2, "-", "Off-fault f_d (below f_s).", 0.0);
  params::addDouble(valid, "Dc", 1e-3, "m", "Off-fault slip-weakening distance D_c (> 0).", 0.0);
  return valid;
}

double cohesionFromClosenessToFailure(double dMC, double staticFriction, const InitialStress& s) {
  const double mean = 0.5 * (s.xx + s.yy), radius = std::hypot(0.5 * (s.xx - s.yy), s.xy);
  const double sigma1 = mean - radius, sigma2 = mean + radius;  // sigma_1 the most compressive
  const double phi = std::atan(staticFriction);
  return (sigma2 - sigma1 + dMC * (sigma1 + sigma2) * std::sin(phi)) / (2.0 * dMC * std::cos(phi));
}

DamageParameters parseDamageParameters(Teuchos::ParameterList& list, const std::string& where,
                                       const Material& material, const InitialStress& stress) {
  params::validate(list, damageValidParameters(), where);
  auto given = [&](const char* name) { return list.get<double>(name); };
  DamageParameters p;
  p.cohesion.tensileStrength = given("Tensile strength");
  p.friction = {given("Static friction"), given("Dynamic friction"), given("Dc"), 0.0};
  if (!(p.cohesion.tensileStrength > 0.0)) throw InputError("'Tensile strength' in " + where + " must be positive");
  if (!(p.friction.dynamicFriction <= p.friction.staticFriction))
    throw InputError("'Dynamic friction' exceeds 'Static friction' in " + where);
  if (!(p.friction.criticalSlip > 0.0)) throw InputError("'Dc' in " + where + " must be positive");

  p.cohesion.cohesion = given("Cohesion");
  if (p.cohesion.cohesion == 0.0) {
    const double dMC = given("Closeness to failure");
    if (!(dMC > 0.0)) throw InputError("'Closeness to failure' in " + where + " must be positive");
    p.cohesion.cohesion = cohesionFromClosenessToFailure(dMC, p.friction.staticFriction, stress);
    if (!(p.cohesion.cohesion > 0.0)) {
      std::ostringstream msg;
      msg << "the cohesion C_II^p derived in " << where << " is " << p.cohesion.cohesion / 1e6
          << " MPa, not positive: 'Closeness to failure' = " << dMC << " with 'Static friction' = "
          << p.friction.staticFriction << " and the initial stress (Sxx, Syy, Sxy) = (" << stress.xx / 1e6 << ", "
          << stress.yy / 1e6 << ", " << stress.xy / 1e6 << ") MPa; give 'Cohesion' or change them";
      throw InputError(msg.str());
    }
  }
  auto fractureEnergy = [&](const char* length, const char* energy, double strength) {
    const double w = given(length);
    if (w > 0.0) return 0.5 * strength * w;
    const double g = given(energy);
    if (!(g > 0.0)) throw InputError("'" + std::string(energy) + "' in " + where + " must be positive when '" +
                                     length + "' is 0");
    return g;
  };
  p.cohesion.tensileFractureEnergy =
      fractureEnergy("Tensile softening", "Tensile fracture energy", p.cohesion.tensileStrength);
  p.cohesion.shearFractureEnergy = fractureEnergy("Shear softening", "Shear fracture energy", p.cohesion.cohesion);
  const double factor = given("Penalty factor");
  if (!(factor > 0.0)) throw InputError("'Penalty factor' in " + where + " must be positive");
  p.cohesion.penalty = factor * material.youngsModulus;
  return p;
}

}  // namespace fracas::interfaces
