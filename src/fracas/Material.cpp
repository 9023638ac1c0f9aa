#include "fracas/Material.hpp"

#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"

namespace fracas {

Teuchos::ParameterList materialValidParameters() {
  Teuchos::ParameterList valid("Material");
  params::addDouble(valid, "Density", 2700.0, "kg/m^3", "Mass density of the rock.", 0.0);
  params::addDouble(valid, "Young's modulus", 75e9, "Pa", "Young's modulus E.", 0.0);
  params::addDouble(valid, "Poisson's ratio", 0.25, "-", "Poisson's ratio nu (plane strain).", -1.0, 0.5);
  return valid;
}

Material parseMaterial(Teuchos::ParameterList& list) {
  params::validate(list, materialValidParameters(), "Scene->Material");
  Material m;
  m.density = list.get<double>("Density");
  m.youngsModulus = list.get<double>("Young's modulus");
  m.poissonsRatio = list.get<double>("Poisson's ratio");
  if (!(m.density > 0.0)) throw InputError("'Density' in Scene->Material must be positive");
  if (!(m.youngsModulus > 0.0)) throw InputError("'Young's modulus' in Scene->Material must be positive");
  if (!(m.poissonsRatio > -1.0 && m.poissonsRatio < 0.5))
    throw InputError("'Poisson's ratio' in Scene->Material must lie strictly between -1 and 0.5");
  return m;
}

Teuchos::ParameterList initialStressValidParameters() {
  Teuchos::ParameterList valid("Initial Stress");
  params::addDouble(valid, "Sxx", 0.0, "Pa", "Initial stress sigma_xx (tension positive).");
  params::addDouble(valid, "Syy", 0.0, "Pa", "Initial stress sigma_yy (tension positive).");
  params::addDouble(valid, "Sxy", 0.0, "Pa", "Initial shear stress sigma_xy.");
  return valid;
}

InitialStress parseInitialStress(Teuchos::ParameterList& list) {
  params::validate(list, initialStressValidParameters(), "Scene->Initial Stress");
  return {list.get<double>("Sxx"), list.get<double>("Syy"), list.get<double>("Sxy")};
}

}  // namespace fracas
