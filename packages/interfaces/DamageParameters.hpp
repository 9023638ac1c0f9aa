#pragma once
// The cohesive and frictional parameters of a damage zone, as the paper gives them (docs/physics.md, sections
// 2-3): C_I^p directly; C_II^p directly or from the closeness to failure d_MC and the initial stress,
//   C_II^p = (sigma_2 - sigma_1 + d_MC (sigma_1 + sigma_2) sin phi) / (2 d_MC cos phi), phi = atan(f_s)
// (signed, tension-positive principal stresses, sigma_1 the most compressive); the fracture energies directly or
// from the paper's softening lengths, G_iC = C_i^p w_i / 2 (the law sets its softening per h from G_iC,
// CohesiveLaw.hpp); the penalty p^c = factor x E; off-fault friction f_s, f_d, D_c.
#include "fracas/Material.hpp"
#include "fracas/interfaces/CohesiveLaw.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>

namespace fracas::interfaces {

struct DamageParameters {
  CohesiveParameters cohesion;
  FrictionParameters friction;  // friction.penalty = p^f = tau_p / (2 C_II^p) p^c needs sigma_n: set per interface
};

Teuchos::ParameterList damageValidParameters();

// Validates `list` (at path `where`) and derives the parameters; inconsistent or negative derived values are an
// InputError naming the inputs that caused them.
DamageParameters parseDamageParameters(Teuchos::ParameterList& list, const std::string& where,
                                       const Material& material, const InitialStress& stress);

// C_II^p from d_MC, f_s and the initial stress.
double cohesionFromClosenessToFailure(double dMC, double staticFriction, const InitialStress& stress);

}  // namespace fracas::interfaces
