#include "fracas/boundaries/BoundaryFactory.hpp"

#include "fracas/boundaries/BoundaryGeometry.hpp"
#include "fracas/boundaries/BoundaryModules.hpp"
#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"

#include <algorithm>
#include <set>

namespace fracas::boundaries {

Teuchos::ParameterList boundaryValidParameters() {
  Teuchos::ParameterList valid("boundary");
  params::addString(valid, "Type", "free",
                    "free: no traction beyond the initial stress sigma0 . n; fixed: zero velocity on the fixed "
                    "components; traction: sigma0 . n plus the given traction; absorbing: Lysmer-Kuhlemeyer "
                    "dashpots (plus sigma0 . n).",
                    {"free", "fixed", "traction", "absorbing"});
  params::addString(valid, "Fixed components", "xy", "Components held fixed (Type fixed only).", {"x", "y", "xy"});
  params::addDouble(valid, "Traction x", 0.0, "Pa", "Added traction, x component (Type traction only).");
  params::addDouble(valid, "Traction y", 0.0, "Pa", "Added traction, y component (Type traction only).");
  params::addDouble(valid, "Ramp time", 0.0, "s",
                    "Type traction only: the added traction grows linearly from 0 over this time (quasi-static "
                    "loading); 0: applied at once.", 0.0);
  return valid;
}

namespace {

class BoundaryFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Boundaries"; }
  std::string description() const override {
    return "One sublist per named mesh boundary (left, right, bottom, top for generated rectangles; physical "
           "group names for mesh files). Boundaries not named are free.";
  }
  bool alwaysPresent() const override { return true; }
  Teuchos::ParameterList validParameters() const override { return boundaryValidParameters(); }
  std::string parameterPath() const override { return "Scene->Boundaries->(boundary name)"; }

  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list,
                                              const FactoryContext& context) const override {
    const auto& mesh = context.mesh;
    std::string known;
    for (const auto& [name, edges] : mesh.boundaries) known += (known.empty() ? "" : ", ") + name;
    for (auto it = list.begin(); it != list.end(); ++it) {
      const std::string& name = list.name(it);
      if (!list.entry(it).isList() || !mesh.boundaries.count(name))
        throw InputError("'" + name + "' in Scene->Boundaries is not a boundary of the mesh; its boundaries are: " +
                         known);
    }

    std::vector<BoundaryEdge> loaded, absorbing;
    std::pair<std::vector<BoundaryEdge>, double> ramped{{}, 0.0};  // ramped tractions and their ramp time
    std::set<long long> fixedX, fixedY;
    for (const auto& [name, edges] : mesh.boundaries) {
      Teuchos::ParameterList& side = list.sublist(name);
      const std::string where = "Scene->Boundaries->" + name;
      const std::string type = side.get<std::string>("Type", "free");
      for (const char* p : {"Traction x", "Traction y", "Ramp time"})
        if (side.isParameter(p) && type != "traction")
          throw InputError("'" + std::string(p) + "' in " + where + " needs Type traction, not " + type);
      if (side.isParameter("Fixed components") && type != "fixed")
        throw InputError("'Fixed components' in " + where + " needs Type fixed, not " + type);
      params::validate(side, boundaryValidParameters(), where);

      if (type == "fixed") {
        const std::string components = side.get<std::string>("Fixed components");
        for (const auto& e : edges)
          for (long long n : e) {
            if (components.find('x') != std::string::npos) fixedX.insert(n);
            if (components.find('y') != std::string::npos) fixedY.insert(n);
          }
        continue;
      }
      const auto geometry = boundaryEdgeGeometry(mesh, edges, name);
      const double tx = side.get<double>("Traction x"), ty = side.get<double>("Traction y");
      const double rampTime = side.get<double>("Ramp time");
      if (rampTime > 0.0 && (tx != 0.0 || ty != 0.0)) {
        if (ramped.second > 0.0 && ramped.second != rampTime)
          throw InputError("'Ramp time' in " + where + " differs from another side's: one ramp per scene");
        ramped.second = rampTime;
      }
      for (size_t k = 0; k < edges.size(); ++k) {
        const auto s0n = context.initialStress.traction(geometry[k].normal[0], geometry[k].normal[1]);
        const bool ramp = rampTime > 0.0;
        BoundaryEdge edge{edges[k], geometry[k].normal, geometry[k].length,
                          {s0n[0] + (ramp ? 0.0 : tx), s0n[1] + (ramp ? 0.0 : ty)}};
        if (edge.traction[0] != 0.0 || edge.traction[1] != 0.0) loaded.push_back(edge);
        if (ramp && (tx != 0.0 || ty != 0.0))
          ramped.first.push_back({edges[k], geometry[k].normal, geometry[k].length, {tx, ty}});
        if (type == "absorbing") absorbing.push_back(edge);
      }
    }

    std::vector<std::unique_ptr<Module>> modules;
    if (!loaded.empty()) modules.push_back(std::make_unique<DeadLoadModule>(std::move(loaded)));
    if (!ramped.first.empty())
      modules.push_back(std::make_unique<RampedLoadModule>(std::move(ramped.first), ramped.second));
    if (!absorbing.empty()) {
      const auto& m = context.material;
      modules.push_back(
          std::make_unique<AbsorbingModule>(std::move(absorbing), m.density, m.pWaveSpeed(), m.sWaveSpeed()));
    }
    if (!fixedX.empty() || !fixedY.empty())
      modules.push_back(std::make_unique<FixedModule>(std::vector<long long>(fixedX.begin(), fixedX.end()),
                                                      std::vector<long long>(fixedY.begin(), fixedY.end())));
    return modules;
  }
};

}  // namespace

void registerBoundaryModules(ModuleRegistry& registry) { registry.add(std::make_unique<BoundaryFactory>()); }

}  // namespace fracas::boundaries
