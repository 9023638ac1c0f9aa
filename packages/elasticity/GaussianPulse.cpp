#include "fracas/elasticity/GaussianPulse.hpp"

#include "fracas/Parameters.hpp"

#include <cmath>

namespace fracas::elasticity {

Teuchos::ParameterList pulseValidParameters() {
  Teuchos::ParameterList valid("Initial Pulse");
  params::addString(valid, "Shape", "radial", "Distance measured from the centre point or from a line.",
                    {"radial", "plane x", "plane y"});
  params::addDouble(valid, "Center x", 0.0, "m", "Pulse centre, x.");
  params::addDouble(valid, "Center y", 0.0, "m", "Pulse centre, y.");
  params::addDouble(valid, "Width", 100.0, "m", "Gaussian width w (u falls to 1/e at distance w).", 0.0);
  params::addDouble(valid, "Amplitude x", 0.0, "m", "Displacement amplitude, x component.");
  params::addDouble(valid, "Amplitude y", 0.0, "m", "Displacement amplitude, y component.");
  return valid;
}

PulseParameters parsePulse(Teuchos::ParameterList& list) {
  params::validate(list, pulseValidParameters(), "Scene->Initial Pulse");
  PulseParameters p;
  const std::string shape = list.get<std::string>("Shape");
  p.shape = shape == "radial" ? PulseParameters::Shape::Radial
          : shape == "plane x" ? PulseParameters::Shape::PlaneX
                               : PulseParameters::Shape::PlaneY;
  p.center = {list.get<double>("Center x"), list.get<double>("Center y")};
  p.width = list.get<double>("Width");
  p.amplitude = {list.get<double>("Amplitude x"), list.get<double>("Amplitude y")};
  return p;
}

void GaussianPulseModule::initialize(NodalView u, NodalView) {
  auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh_->coordinates());
  auto uh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), u);
  for (LO i = 0; i < mesh_->numOwnedNodes(); ++i) {
    const double dx = X(i, 0) - pulse_.center[0], dy = X(i, 1) - pulse_.center[1];
    const double r2 = pulse_.shape == PulseParameters::Shape::Radial ? dx * dx + dy * dy
                    : pulse_.shape == PulseParameters::Shape::PlaneX ? dx * dx
                                                                     : dy * dy;
    const double g = std::exp(-r2 / (pulse_.width * pulse_.width));
    uh(i, 0) += pulse_.amplitude[0] * g;
    uh(i, 1) += pulse_.amplitude[1] * g;
  }
  Kokkos::deep_copy(u, uh);
}

}  // namespace fracas::elasticity
