#include "fracas/contact/ContactFactory.hpp"

#include "fracas/contact/ContactModule.hpp"
#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"
#include "fracas/faults/InterfaceFault.hpp"
#include "fracas/interfaces/DamageZoneModule.hpp"

#include <sstream>

namespace fracas::contact {

namespace {

const char* kWhere = "Scene->Contact";

Teuchos::ParameterList contactValidParameters() {
  Teuchos::ParameterList valid("Contact");
  params::addString(valid, "Surfaces", "",
                    "Comma-separated mesh boundaries (Scene->Mesh boundary names or physical groups of a mesh file) "
                    "whose nodes may touch each other's faces: none, or at least two.");
  params::addBool(valid, "Broken interfaces", false,
                  "Also search the faces of the damage zone's interfaces once they break, and of the faults inside "
                  "the zone, so broken pieces and fault sides meet any element they slide or move into (needs "
                  "Scene->Damage Zone). Each end's fixed pair hands over to the search once its two nodes are "
                  "further apart than half the shortest interface edge at that vertex.");
  params::addDouble(valid, "Penalty factor", 100.0, "-",
                    "Normal and tangential penalty p = factor x E (over h) of every contact the search finds (below "
                    "the interfaces' p^c, so the search barely shortens the stable step).", 0.0);
  params::addDouble(valid, "Static friction", 0.6, "-", "f_s of the contacts.", 0.0);
  params::addDouble(valid, "Dynamic friction", 0.6, "-", "f_d of the contacts (equal to f_s: constant friction).", 0.0);
  params::addDouble(valid, "Dc", 1e-3, "m", "Slip-weakening distance of the contacts (> 0).", 0.0);
  return valid;
}

std::vector<std::string> surfaceNames(const Teuchos::ParameterList& list, const MeshData& mesh) {
  const std::vector<std::string> names = params::commaSeparated(list.get<std::string>("Surfaces"));
  for (const auto& name : names)
    if (!mesh.boundaries.count(name)) {
      std::string known;
      for (const auto& [boundary, edges] : mesh.boundaries) known += (known.empty() ? "" : ", ") + boundary;
      throw InputError("'" + name + "' in 'Surfaces' of " + kWhere + " is not a boundary of the mesh; "
                       "boundaries: " + known);
    }
  if (names.size() == 1) throw InputError("'Surfaces' in " + std::string(kWhere) + " needs at least two boundaries");
  if (names.empty() && !list.get<bool>("Broken interfaces"))
    throw InputError(std::string(kWhere) + " searches nothing: name at least two 'Surfaces' or set 'Broken "
                     "interfaces'");
  return names;
}

// The interface sets whose faces join the search: the damage zone's and those of the faults inside it.
std::vector<interfaces::InterfaceSet*> brokenInterfaceSets(const FactoryContext& context) {
  std::vector<interfaces::InterfaceSet*> sets;
  if (context.created)
    for (const auto& module : *context.created) {
      if (auto* zone = dynamic_cast<interfaces::DamageZoneModule*>(module.get())) sets.push_back(&zone->interfaces());
      if (auto* fault = dynamic_cast<faults::InterfaceFault*>(module.get())) sets.push_back(&fault->interfaces());
    }
  if (sets.empty())
    throw InputError("'Broken interfaces' in " + std::string(kWhere) + " needs a Scene->Damage Zone");
  return sets;
}

class ContactFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Contact"; }
  std::string description() const override {
    return "Contact search for what the fixed interface pairs do not cover: separate bodies or fragments that meet "
           "after moving more than an element, and (Broken interfaces) broken damage-zone pieces and fault sides "
           "that slide past their partners (node-in-triangle search each step, penalty contact with friction). "
           "Not needed while every piece stays next to its interface partners (docs/contact.md).";
  }
  Teuchos::ParameterList validParameters() const override { return contactValidParameters(); }

  void prepareMesh(Teuchos::ParameterList& list, MeshData& mesh) const override {
    params::validate(list, contactValidParameters(), kWhere);
    surfaceNames(list, mesh);
  }

  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list,
                                              const FactoryContext& context) const override {
    params::validate(list, contactValidParameters(), kWhere);
    auto names = surfaceNames(list, context.mesh);
    const double penalty = list.get<double>("Penalty factor") * context.material.youngsModulus;
    const ContactFriction friction{list.get<double>("Static friction"), list.get<double>("Dynamic friction"),
                                   list.get<double>("Dc")};
    if (!(penalty > 0.0)) throw InputError("'Penalty factor' in " + std::string(kWhere) + " must be positive");
    if (!(friction.dynamicFriction <= friction.staticFriction))
      throw InputError("'Dynamic friction' exceeds 'Static friction' in " + std::string(kWhere));
    if (!(friction.criticalSlip > 0.0)) throw InputError("'Dc' in " + std::string(kWhere) + " must be positive");
    ContactSurfaces surfaces;
    for (size_t s = 0; s < names.size(); ++s)
      surfaces.addBoundary(context.mesh, context.mesh.boundaries.at(names[s]), static_cast<int>(s), penalty);
    std::vector<interfaces::InterfaceSet*> sets;
    if (list.get<bool>("Broken interfaces")) {
      sets = brokenInterfaceSets(context);
      for (size_t s = 0; s < sets.size(); ++s) {
        std::vector<InterfaceEdge> edges;
        for (const auto& input : sets[s]->inputs()) edges.push_back(input.edge);
        surfaces.addInterfaces(context.mesh, edges, static_cast<int>(s), penalty);
      }
      names.push_back("broken interfaces");
    }
    surfaces.finish();
    for (auto* set : sets) {
      std::vector<std::array<double, 2>> radius(set->numGlobal());
      for (size_t g = 0; g < radius.size(); ++g)
        for (int k = 0; k < 2; ++k) radius[g][k] = surfaces.twinRadiusAt(set->endPoint(g, k));
      set->enableHandover(std::move(radius));
    }
    std::vector<std::unique_ptr<Module>> modules;
    modules.push_back(std::make_unique<ContactModule>(
        std::move(surfaces), std::vector<const interfaces::InterfaceSet*>(sets.begin(), sets.end()), names, friction));
    return modules;
  }
};

}  // namespace

void registerContactModules(ModuleRegistry& registry) { registry.add(std::make_unique<ContactFactory>()); }

}  // namespace fracas::contact
