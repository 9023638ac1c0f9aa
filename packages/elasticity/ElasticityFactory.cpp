#include "fracas/elasticity/ElasticityFactory.hpp"

#include "fracas/elasticity/ElasticityModule.hpp"
#include "fracas/elasticity/GaussianPulse.hpp"
#include "fracas/Errors.hpp"
#include "fracas/MeshData.hpp"
#include "fracas/Parameters.hpp"
#include "fracas/mesh/DamageZoneSplit.hpp"

#include <string>
#include <vector>

namespace fracas::elasticity {

namespace {

// Per global element: whether its centroid lies within halfWidth of any mesh line (the stiffness damping layer).
std::vector<char> layer(const MeshData& mesh, double halfWidth) {
  std::vector<std::string> lines;
  for (const auto& entry : mesh.lines) lines.push_back(entry.first);
  if (lines.empty())
    throw InputError("'Stiffness damping half width' in Scene->Elasticity needs lines (Scene->Mesh->Lines) to "
                     "lay the damping along");
  const auto inside = bandAroundLines(mesh, lines, halfWidth);
  std::vector<char> damped(mesh.triangles.size(), 0);
  bool any = false;
  for (size_t e = 0; e < damped.size(); ++e) {
    const auto c = centroid(mesh, e);
    damped[e] = inside(c[0], c[1]);
    any = any || damped[e];
  }
  if (!any)
    throw InputError("'Stiffness damping half width' in Scene->Elasticity: no element centroid lies within it of "
                     "the mesh lines");
  return damped;
}

class ElasticityFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Elasticity"; }
  std::string description() const override {
    return "Plane-strain elasticity of the triangles (material from Scene->Material) and its viscous damping.";
  }
  bool alwaysPresent() const override { return true; }
  Teuchos::ParameterList validParameters() const override { return elasticityValidParameters(); }
  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list,
                                              const FactoryContext& context) const override {
    params::validate(list, elasticityValidParameters(), "Scene->Elasticity");
    DampingParameters damping{list.get<double>("Mass damping"), list.get<double>("Stiffness damping"), {}};
    const double halfWidth = list.get<double>("Stiffness damping half width");
    if (halfWidth > 0.0 && damping.stiffnessProportional > 0.0)
      damping.stiffnessDampedElements = layer(context.mesh, halfWidth);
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
