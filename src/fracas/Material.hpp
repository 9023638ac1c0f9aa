#pragma once
// The scene's rock and its initial stress: shared by every physics module of a scene.
#include <Teuchos_ParameterList.hpp>

#include <array>
#include <cmath>

namespace fracas {

struct Material {
  double density = 2700.0;      // [kg/m^3]
  double youngsModulus = 75e9;  // [Pa]
  double poissonsRatio = 0.25;  // [-]

  double shearModulus() const { return youngsModulus / (2.0 * (1.0 + poissonsRatio)); }
  double lameLambda() const {
    return youngsModulus * poissonsRatio / ((1.0 + poissonsRatio) * (1.0 - 2.0 * poissonsRatio));
  }
  // Plane-strain wave speeds.
  double pWaveSpeed() const { return std::sqrt((lameLambda() + 2.0 * shearModulus()) / density); }
  double sWaveSpeed() const { return std::sqrt(shearModulus() / density); }
};

// In-plane initial (reference) stress, tension positive [Pa]: the state of the body at rest. Elements carry it
// in their stress, and free or absorbing outer boundaries are loaded by sigma0 . n, so a body with nothing to
// set it off stays exactly at rest.
struct InitialStress {
  double xx = 0.0, yy = 0.0, xy = 0.0;
  bool isZero() const { return xx == 0.0 && yy == 0.0 && xy == 0.0; }
  std::array<double, 2> traction(double nx, double ny) const { return {xx * nx + xy * ny, xy * nx + yy * ny}; }
};

Teuchos::ParameterList materialValidParameters();
Material parseMaterial(Teuchos::ParameterList& list);  // validates "Scene->Material"

// The initial stress is given as a tensor, or from depth as in the paper (docs/physics.md):
//   sigma_yy = -(rho - rho_w) g z,  sigma_xy = (f_s + S f_d) / (1 + S) (-sigma_yy),
//   sigma_xx = (1 - 2 sigma_xy / (tan(2 psi) sigma_yy)) sigma_yy,
// with rho the material density and psi the angle of the most compressive principal stress to the x axis.
Teuchos::ParameterList initialStressValidParameters();
InitialStress parseInitialStress(Teuchos::ParameterList& list, const Material& material);  // "Scene->Initial Stress"
InitialStress stressFromDepth(double depth, double sRatio, double psiDegrees, double staticFriction,
                              double dynamicFriction, double rockDensity, double waterDensity, double gravity);

}  // namespace fracas
