#include "elasticity/ElasticityFactory.hpp"

#include "elasticity/ElasticityModule.hpp"
#include "elasticity/GaussianPulse.hpp"
#include "fracas/Parameters.hpp"

namespace fracas::elasticity {

namespace {

class ElasticityFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Elasticity"; }
  std::string description() const override {
    return "Plane-strain elasticity of the triangles (material from Scene->Material) and its viscous damping.";
  }
  bool alwaysPresent() const override { return true; }
  Teuchos::ParameterList validParameters() const override { return elasticityValidParameters(); }
  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list, const FactoryContext&) const override {
    params::validate(list, elasticityValidParameters(), "Scene->Elasticity");
    DampingParameters damping{list.get<double>("Mass damping"), list.get<double>("Stiffness damping")};
    std::vector<std::unique_ptr<Module>> modules;
    modules.push_back(std::make_unique<ElasticityModule>(damping));
    return modules;
  }
};

class PulseFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Initial Pulse"; }
  std::string description() const override { return "A Gaussian initial displacement that sets waves going."; }
  Teuchos::ParameterList validParameters() const override { return pulseValidParameters(); }
  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list, const FactoryContext&) const override {
    std::vector<std::unique_ptr<Module>> modules;
    modules.push_back(std::make_unique<GaussianPulseModule>(parsePulse(list)));
    return modules;
  }
};

}  // namespace

void registerElasticityModules(ModuleRegistry& registry) {
  registry.add(std::make_unique<ElasticityFactory>());
  registry.add(std::make_unique<PulseFactory>());
}

}  // namespace fracas::elasticity
