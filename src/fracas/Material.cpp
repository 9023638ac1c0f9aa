#include "fracas/Material.hpp"

#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"

#include <algorithm>
#include <cmath>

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
  params::addString(valid, "Type", "tensor",
                    "tensor: Sxx, Syy, Sxy given; depth: from Depth, S ratio, Psi and the friction coefficients "
                    "(docs/physics.md).",
                    {"tensor", "depth"});
  params::addDouble(valid, "Sxx", 0.0, "Pa", "Initial stress sigma_xx, tension positive (tensor).");
  params::addDouble(valid, "Syy", 0.0, "Pa", "Initial stress sigma_yy, tension positive (tensor).");
  params::addDouble(valid, "Sxy", 0.0, "Pa", "Initial shear stress sigma_xy (tensor).");
  params::addDouble(valid, "Depth", 2000.0, "m", "Depth z of the model plane (depth).", 0.0);
  params::addDouble(valid, "S ratio", 1.0, "-", "S = (tau_p - tau_0) / (tau_0 - tau_r) on a fault along x (depth).",
                    0.0);
  params::addDouble(valid, "Psi", 60.0, "deg", "Angle of the most compressive stress sigma_1 to the x axis (depth).",
                    0.0, 90.0);
  params::addDouble(valid, "Static friction", 0.6, "-", "f_s used to define S (depth).", 0.0);
  params::addDouble(valid, "Dynamic friction", 0.2, "-", "f_d used to define S (depth).", 0.0);
  params::addDouble(valid, "Water density", 1000.0, "kg/m^3", "Pore-fluid density rho_w (depth).", 0.0);
  params::addDouble(valid, "Gravity", 9.8, "m/s^2", "Gravitational acceleration g (depth).", 0.0);
  return valid;
}

InitialStress stressFromDepth(double depth, double sRatio, double psiDegrees, double staticFriction,
                              double dynamicFriction, double rockDensity, double waterDensity, double gravity) {
  const double syy = -(rockDensity - waterDensity) * gravity * depth;
  const double sxy = (staticFriction + sRatio * dynamicFriction) / (1.0 + sRatio) * (-syy);
  const double psi = psiDegrees * M_PI / 180.0;
  const double sxx = (1.0 - 2.0 * sxy / (std::tan(2.0 * psi) * syy)) * syy;
  return {sxx, syy, sxy};
}

InitialStress parseInitialStress(Teuchos::ParameterList& list, const Material& material) {
  const std::string type = list.get<std::string>("Type", "tensor");
  const std::vector<std::string> tensorOnly{"Sxx", "Syy", "Sxy"};
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const bool isTensorParameter = std::find(tensorOnly.begin(), tensorOnly.end(), name) != tensorOnly.end();
    if (name != "Type" && isTensorParameter != (type == "tensor"))
      throw InputError("'" + name + "' in Scene->Initial Stress does not apply to Type " + type);
  }
  params::validate(list, initialStressValidParameters(), "Scene->Initial Stress");
  if (type == "tensor") return {list.get<double>("Sxx"), list.get<double>("Syy"), list.get<double>("Sxy")};
  const double fs = list.get<double>("Static friction"), fd = list.get<double>("Dynamic friction");
  if (!(fd < fs))
    throw InputError("'Dynamic friction' must be below 'Static friction' in Scene->Initial Stress");
  const double psi = list.get<double>("Psi");
  if (psi == 45.0 || psi == 0.0 || psi == 90.0)
    throw InputError("'Psi' in Scene->Initial Stress must not be 0, 45 or 90 degrees (tan(2 psi) is 0 or infinite)");
  return stressFromDepth(list.get<double>("Depth"), list.get<double>("S ratio"), psi, fs, fd, material.density,
                         list.get<double>("Water density"), list.get<double>("Gravity"));
}

}  // namespace fracas
