#include "fracas/interfaces/DamageZoneFactory.hpp"

#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"
#include "fracas/interfaces/DamageParameters.hpp"
#include "fracas/interfaces/DamageZoneModule.hpp"
#include "fracas/mesh/DamageZoneSplit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fracas::interfaces {

namespace {

const char* kWhere = "Scene->Damage Zone";

Teuchos::ParameterList zoneValidParameters() {
  Teuchos::ParameterList valid("Damage Zone");
  params::addString(valid, "Shape", "band",
                    "band: triangles whose centroid lies within Half width of the Lines; polygon: inside Polygon; "
                    "everywhere: the whole mesh.",
                    {"band", "polygon", "everywhere"});
  params::addString(valid, "Lines", "", "Band only: comma-separated mesh lines (Scene->Mesh->Lines); empty: all.");
  params::addDouble(valid, "Half width", 0.0, "m", "Band only: distance from the lines (> 0).", 0.0);
  params::addDoubleArray(valid, "Polygon", "m", "Polygon only: vertices x0, y0, x1, y1, ... (at least 3).");
  params::addDouble(valid, "Trace interval", 0.0, "s",
                    "Simulated time between the snapshots of the fracture traces' time series (traces.h5, "
                    "traces.xmf), from t = 0, at its multiples: D blended from the steps around a time between steps, the "
                    "interfaces that weakened or broke after it left out; 0: at the end only.", 0.0);
  params::addSublist(valid, "Interface Law",
                     "Cohesion and friction of the zone's interfaces (Scene->Damage Zone->Interface Law below).");
  return valid;
}

std::function<bool(double, double)> zoneShape(Teuchos::ParameterList& list, const MeshData& mesh) {
  const std::string shape = list.get<std::string>("Shape");
  if (shape == "everywhere") return [](double, double) { return true; };
  if (shape == "polygon") {
    if (!list.isParameter("Polygon")) throw InputError("'Polygon' in " + std::string(kWhere) + " is missing");
    const auto values = list.get<Teuchos::Array<double>>("Polygon");
    if (values.size() % 2 != 0 || values.size() < 6)
      throw InputError("'Polygon' in " + std::string(kWhere) + " needs x, y pairs of at least 3 vertices");
    std::vector<std::array<double, 2>> polygon;
    for (long k = 0; k + 1 < values.size(); k += 2) polygon.push_back({values[k], values[k + 1]});
    return insidePolygon(polygon);
  }
  auto lines = params::commaSeparated(list.get<std::string>("Lines"));
  if (lines.empty())
    for (const auto& [name, edges] : mesh.lines) lines.push_back(name);
  if (lines.empty()) throw InputError(std::string(kWhere) + " is a band, but the mesh has no lines");
  const double halfWidth = list.get<double>("Half width");
  if (!(halfWidth > 0.0)) throw InputError("'Half width' in " + std::string(kWhere) + " must be positive");
  return bandAroundLines(mesh, lines, halfWidth);
}

std::string number(double value, const std::string& unit) {
  std::ostringstream out;
  out.precision(4);
  out << value << (unit.empty() ? "" : " ") << unit;
  return out.str();
}

class DamageZoneFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Damage Zone"; }
  std::string description() const override {
    return "Off-fault damage (FDEM): inside the zone every element edge is a cohesive interface (combined single "
           "and smeared crack, linear softening, mixed mode, Mohr-Coulomb with friction); outside, the mesh stays "
           "a continuum. 'Without damage' is the same zone with very high cohesion.";
  }
  Teuchos::ParameterList validParameters() const override { return zoneValidParameters(); }
  std::vector<std::pair<std::string, Teuchos::ParameterList>> nestedParameters() const override {
    return {{std::string(kWhere) + "->Interface Law", damageValidParameters()}};
  }

  void prepareMesh(Teuchos::ParameterList& list, MeshData& mesh) const override {
    params::validate(list, zoneValidParameters(), kWhere);
    const DamageZone zone = splitDamageZone(mesh, zoneShape(list, mesh));
    if (zone.interfaces.empty())
      throw InputError(std::string(kWhere) + " holds no interface: no triangle of the mesh lies inside it");
    for (const auto& edge : zone.interfaces) mesh.coupledElements.push_back({edge.elementA, edge.elementB});
    mesh.interfaces = zone.interfaces;
  }

  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list,
                                              const FactoryContext& context) const override {
    const DamageParameters p = parseDamageParameters(list.sublist("Interface Law"),
                                                     std::string(kWhere) + "->Interface Law", context.material,
                                                     context.initialStress);
    InterfaceLaw law;
    law.cohesive = true;
    law.cohesion = p.cohesion;
    law.dynamicFriction = p.friction.dynamicFriction;
    law.criticalSlip = p.friction.criticalSlip;
    std::vector<InterfaceInput> inputs;
    double pfMin = INFINITY, pfMax = 0.0;
    std::vector<double> lengths;
    for (const auto& edge : context.mesh.interfaces) {
      if (edge.fault) continue;
      const auto& a = context.mesh.nodes[edge.nodesA[0]];
      const auto& b = context.mesh.nodes[edge.nodesA[1]];
      const double h = std::hypot(b[0] - a[0], b[1] - a[1]);
      const double n[2] = {(b[1] - a[1]) / h, -(b[0] - a[0]) / h};
      const auto t = context.initialStress.traction(n[0], n[1]);
      const double pf = cohesiveFrictionPenalty(p.friction.staticFriction, t[0] * n[0] + t[1] * n[1], p.cohesion);
      pfMin = std::min(pfMin, pf);
      pfMax = std::max(pfMax, pf);
      lengths.push_back(h);
      inputs.push_back({edge, 0, {p.friction.staticFriction, p.friction.staticFriction}, pf});
    }
    std::sort(lengths.begin(), lengths.end());
    const double h = lengths.empty() ? 0.0 : lengths[lengths.size() / 2];
    const auto& c = p.cohesion;
    const CohesiveMode I = tensileMode(c, h), II = shearMode(c, h);
    std::vector<std::pair<std::string, std::string>> derived = {
        {"damage zone", std::to_string(inputs.size()) + " cohesive interfaces, median h " + number(h, "m")},
        {"  C_I^p, C_II^p", number(c.tensileStrength / 1e6, "MPa") + ", " + number(c.cohesion / 1e6, "MPa")},
        {"  G_IC, G_IIC", number(c.tensileFractureEnergy, "J/m^2") + ", " + number(c.shearFractureEnergy, "J/m^2")},
        {"  p^c", number(c.penalty / 1e9, "GPa") + " (" + number(c.penalty / context.material.youngsModulus, "E") +
                      "), delta^{c,e} at median h: " + number(I.elastic * 1e3, "mm") + " (I), " +
                      number(II.elastic * 1e3, "mm") + " (II)"},
        {"  w_I, w_II", number(I.softening * 1e3, "mm") + ", " + number(II.softening * 1e3, "mm") +
                            " at median h (2 G / C^p - 4/3 delta^{c,e}: the elastic branch is part of G)"},
        {"  p^f", number(pfMin / 1e9, "GPa") + " .. " + number(pfMax / 1e9, "GPa") + " (tau_p / (2 C_II^p) p^c)"},
        {"  f_s, f_d, D_c", number(p.friction.staticFriction, "") + ", " + number(p.friction.dynamicFriction, "") +
                                ", " + number(p.friction.criticalSlip, "m")}};
    // Where the elastic branch alone stores more than G (h > 3 G p^c / (4 C^2)) the law breaks at the peak and
    // dissipates that branch, more than G: say so (the very high cohesion of "no damage" does, harmlessly).
    const double hMax = lengths.empty() ? 0.0 : lengths.back();
    auto brittleFrom = [&](double strength, double g) { return 0.75 * g * c.penalty / (strength * strength); };
    const double hI = brittleFrom(c.tensileStrength, c.tensileFractureEnergy);
    const double hII = brittleFrom(c.cohesion, c.shearFractureEnergy);
    if (hMax > std::min(hI, hII))
      derived.push_back({"  brittle", "interfaces longer than " + number(hI, "m") + " (I), " + number(hII, "m") +
                                          " (II) break at their peak and dissipate 4/3 C^2 h / p^c > G"});
    InterfaceSet set("damage zone", {law}, std::move(inputs), context.mesh);
    std::vector<std::unique_ptr<Module>> modules;
    modules.push_back(std::make_unique<DamageZoneModule>(std::move(set), p, list.get<double>("Trace interval"),
                                                         std::move(derived)));
    return modules;
  }
};

}  // namespace

void registerDamageZoneModules(ModuleRegistry& registry) { registry.add(std::make_unique<DamageZoneFactory>()); }

}  // namespace fracas::interfaces
