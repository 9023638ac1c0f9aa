#pragma once
// An initial displacement pulse, u = A exp(-(r / w)^2), to set waves going in an elastic scene. r is the
// distance to the centre ("radial") or to the line x = centre x ("plane x") or y = centre y ("plane y").
// A plane pulse splits into two waves running in opposite directions, at c_p for an amplitude along the
// propagation direction and at c_s across it.
#include "fracas/Module.hpp"

#include <array>

namespace fracas::elasticity {

struct PulseParameters {
  enum class Shape { Radial, PlaneX, PlaneY } shape = Shape::Radial;
  std::array<double, 2> center{0.0, 0.0};
  double width = 1.0;
  std::array<double, 2> amplitude{0.0, 0.0};
};

Teuchos::ParameterList pulseValidParameters();
PulseParameters parsePulse(Teuchos::ParameterList& list);

class GaussianPulseModule : public Module {
 public:
  explicit GaussianPulseModule(const PulseParameters& p) : pulse_(p) {}
  std::string name() const override { return "initial pulse"; }
  void setup(const SetupContext& context) override { mesh_ = &context.mesh; }
  void initialize(NodalView displacementOwned, NodalView velocityOwned) override;
  bool disturbsEverywhere() const override { return true; }
  void addForces(const StepState&, NodalView) override {}
  bool queuesLoops() const override { return true; }

 private:
  PulseParameters pulse_;
  const Discretization* mesh_ = nullptr;
};

}  // namespace fracas::elasticity
