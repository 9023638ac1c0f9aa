#include "fracas/stations/StationsFactory.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/PointText.hpp"
#include "fracas/stations/StationModule.hpp"
#include "fracas/stations/StationParameters.hpp"

#include <algorithm>

namespace fracas::stations {

namespace {

template <class T>
std::vector<const T*> createdOfType(const FactoryContext& context) {
  std::vector<const T*> found;
  if (context.created)
    for (const auto& m : *context.created)
      if (const auto* t = dynamic_cast<const T*>(m.get())) found.push_back(t);
  return found;
}

BodyStation placeInBody(const StationSpec& spec, const MeshData& mesh) {
  const auto where = locateInMesh(mesh, spec.point);
  if (!where)
    throw InputError("station '" + spec.name + "' at " + mesh::pointText(spec.point) +
                     " in Scene->Stations->Points lies outside the mesh");
  StationLayout layout;
  layout.name = spec.name;
  layout.position = spec.point;
  layout.element = where->element;
  layout.weights = where->weights;
  return {layout, *where};
}

FaultStation placeOnFault(const StationSpec& spec, const std::vector<const faults::FaultModule*>& faults) {
  const auto fault = std::find_if(faults.begin(), faults.end(),
                                  [&](const faults::FaultModule* f) { return f->faultName() == spec.fault; });
  if (fault == faults.end()) {
    std::string names;
    for (const auto* f : faults) names += (names.empty() ? "" : ", ") + f->faultName();
    throw InputError("Scene->Stations->Fault points->" + spec.fault + ": the scene has no fault '" + spec.fault +
                     "' (faults: " + (names.empty() ? "none" : names) + ")");
  }
  const auto& points = (*fault)->points();
  const FaultPoint where = projectOnFault(points, spec.point);
  // Further off than the fault's elements are long, the point is not on this fault.
  const double reach = std::max(points[where.lower].length, points[where.upper].length);
  if (where.offset > reach)
    throw InputError("fault station '" + spec.name + "' at " + mesh::pointText(spec.point) + " lies " +
                     std::to_string(where.offset) + " m from fault '" + spec.fault +
                     "', more than its element length there (" + std::to_string(reach) + " m)");
  StationLayout layout;
  layout.name = spec.name;
  layout.fault = true;
  const auto& p = points[where.lower].position;
  const auto& q = points[where.upper].position;
  layout.position = {(1 - where.weight) * p[0] + where.weight * q[0], (1 - where.weight) * p[1] + where.weight * q[1]};
  layout.faultName = spec.fault;
  layout.along = where.along;
  layout.offset = where.offset;
  return {layout, *fault, where};
}

class StationsFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Stations"; }
  std::string description() const override {
    return "Time series at named points (stations.h5): displacement, velocity and stress in the body; slip, slip "
           "rate and tractions on a fault. `scripts/stations_to_text.py` writes them as text files in the SCEC "
           "benchmark layout.";
  }
  Teuchos::ParameterList validParameters() const override { return stationsValidParameters(); }
  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list,
                                              const FactoryContext& context) const override {
    const StationsSettings settings = parseStations(list);
    const auto elasticity = createdOfType<elasticity::ElasticityModule>(context);
    if (elasticity.empty()) throw InputError("Scene->Stations needs the elasticity of the scene");
    const auto faults = createdOfType<faults::FaultModule>(context);
    std::vector<BodyStation> body;
    std::vector<FaultStation> fault;
    for (const auto& spec : settings.stations) {
      if (spec.fault.empty()) body.push_back(placeInBody(spec, context.mesh));
      else fault.push_back(placeOnFault(spec, faults));
    }
    std::vector<std::unique_ptr<Module>> modules;
    modules.push_back(std::make_unique<StationModule>(settings.interval, std::move(body), std::move(fault),
                                                      elasticity.front()));
    return modules;
  }
};

}  // namespace

void registerStationModules(ModuleRegistry& registry) { registry.add(std::make_unique<StationsFactory>()); }

}  // namespace fracas::stations
