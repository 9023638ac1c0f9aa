#include "fracas/faults/FaultFactory.hpp"

#include "fracas/faults/FaultNodes.hpp"
#include "fracas/faults/NucleationWeights.hpp"
#include "fracas/faults/FaultParameters.hpp"
#include "fracas/faults/InterfaceFault.hpp"
#include "fracas/faults/PenaltyFault.hpp"
#include "fracas/faults/RuptureScales.hpp"
#include "fracas/faults/SplitNodeFault.hpp"
#include "fracas/Errors.hpp"
#include "fracas/mesh/FaultSplit.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace fracas::faults {

namespace {

std::string at(const FaultNode& node) {
  std::ostringstream out;
  out << "(" << node.position[0] << ", " << node.position[1] << ") m";
  return out.str();
}

std::string number(double value, const std::string& unit) {
  std::ostringstream out;
  out.precision(5);
  out << value << " " << unit;
  return out.str();
}

// Resolved initial tractions at a fault node: shear along the tangent, normal (tension positive).
std::pair<double, double> resolved(const InitialStress& s, const FaultNode& node) {
  const auto& n = node.normal;
  const auto t = s.traction(n[0], n[1]);
  return {t[0] * node.tangent[0] + t[1] * node.tangent[1], t[0] * n[0] + t[1] * n[1]};
}

// The split line of a fault already cut by prepareMesh: plus ids from the line, minus ids from the ties.
SplitLine splitLineOf(const MeshData& mesh, const std::string& name) {
  std::map<long long, long long> minusOf;
  for (const auto& tie : mesh.tiedNodes) minusOf[tie[0]] = tie[1];
  SplitLine split;
  const auto& edges = mesh.lines.at(name);
  for (size_t k = 0; k <= edges.size(); ++k) {
    const long long node = k < edges.size() ? edges[k][0] : edges.back()[1];
    split.plus.push_back(node);
    split.minus.push_back(minusOf.count(node) ? minusOf[node] : node);
  }
  return split;
}

// Peak friction of every fault node: f_s, lowered inside the nucleation patch.
std::vector<double> peakFriction(const FaultSpec& spec, const std::vector<FaultNode>& nodes,
                                 const InitialStress& stress, const std::string& where) {
  std::vector<double> fs(nodes.size(), spec.staticFriction);
  const NucleationPatch& patch = spec.nucleation;
  std::vector<double> weights(nodes.size(), 0.0);
  if (patch.enabled) {
    const PointOnFault centre = projectOnFault(nodes, patch.centerX, patch.centerY);
    const double first = nodes.front().along - nodes.front().length, last = nodes.back().along + nodes.back().length;
    if (centre.distance > 0.5 * patch.length || centre.along - 0.5 * patch.length < first ||
        centre.along + 0.5 * patch.length > last)
      throw InputError("the nucleation patch of " + where + " (centre (" + std::to_string(patch.centerX) + ", " +
                       std::to_string(patch.centerY) + "), length " + std::to_string(patch.length) +
                       " m) does not lie on the fault");
    weights = nucleationWeights(nodes, patch, centre.along);
  }
  for (size_t k = 0; k < nodes.size(); ++k) {
    const auto [tau0, sigmaN] = resolved(stress, nodes[k]);
    if (!(sigmaN < 0.0))
      throw InputError(where + " is not in compression at " + at(nodes[k]) + ": sigma_n = " + number(sigmaN, "Pa"));
    const double ratio = std::abs(tau0) / -sigmaN;
    const double weight = weights[k];
    if (weight > 0.0) {
      // Automatic: a tenth of the dynamic stress drop below tau0, enough to nucleate promptly.
      const double nucleation =
          patch.peakFriction > 0.0 ? patch.peakFriction : ratio - 0.1 * (ratio - spec.dynamicFriction);
      if (!(nucleation < ratio))
        throw InputError("'Peak friction' of " + where + "->Nucleation (" + std::to_string(nucleation) +
                         ") is not below tau0 / sigma_n = " + std::to_string(ratio) + " at " + at(nodes[k]));
      fs[k] -= weight * (spec.staticFriction - nucleation);
    } else if (ratio >= spec.staticFriction) {
      throw InputError(where + " would slip at once at " + at(nodes[k]) + ": tau0 / sigma_n = " +
                       std::to_string(ratio) + " is not below 'Static friction' " +
                       std::to_string(spec.staticFriction) + " outside the nucleation patch");
    }
  }
  return fs;
}

// The --check lines of a fault held by `method`, whose `nodes` are its `what` (split nodes, points); also sets
// spec.scales, the same numbers for summary.json.
std::vector<std::pair<std::string, std::string>> derivedQuantities(FaultSpec& spec,
                                                                   const std::vector<FaultNode>& nodes,
                                                                   const FactoryContext& context,
                                                                   const std::string& method, const std::string& what) {
  const auto& m = context.material;
  // Scales from the tractions at the middle of the fault.
  const auto [tau0, sigmaN] = resolved(context.initialStress, nodes[nodes.size() / 2]);
  const RuptureScales s = ruptureScales(m.shearModulus(), m.poissonsRatio, spec.staticFriction, spec.dynamicFriction,
                                        spec.criticalSlip, -sigmaN, std::abs(tau0));
  double length = 0.0;
  for (const auto& n : nodes) length += n.length;
  const double ds = length / nodes.size();
  const double perR0 = s.processZone / ds;
  const double cs = m.sWaveSpeed();
  spec.scales = {{"R0_m", s.processZone}, {"L_c_m", s.nucleationLength}, {"L_trans_m", s.transitionLength},
                 {"S", s.sRatio}, {"c_s_m_per_s", cs}, {"c_R_m_per_s", rayleighRatio(m.poissonsRatio) * cs},
                 {"c_p_m_per_s", m.pWaveSpeed()}, {"ds_m", ds}};
  std::vector<std::pair<std::string, std::string>> d = {
      {"fault", spec.name + " (" + method + "), " + std::to_string(nodes.size()) + " " + what},
      {"  sigma_n, tau0", number(-sigmaN / 1e6, "MPa") + ", " + number(std::abs(tau0) / 1e6, "MPa")},
      {"  S", number(s.sRatio, "")},
      {"  R0", number(s.processZone, "m")},
      {"  L_c", number(s.nucleationLength, "m")},
      {"  L_trans", number(s.transitionLength, "m")},
      {"  c_s, c_R, c_p", number(cs, "m/s") + ", " + number(rayleighRatio(m.poissonsRatio) * cs, "m/s") + ", " +
                              number(m.pWaveSpeed(), "m/s")},
      {"  R0 / ds", number(perR0, "elements (ds = " + number(ds, "m") + ")")}};
  if (perR0 < 5.0)
    d.push_back({"  WARNING", "only " + number(perR0, "") + " elements resolve R0 (below 5): results will be "
                                                                 "mesh-dependent"});
  if (perR0 < 0.3)
    d.push_back({"  WARNING", "R0 below a third of an element: the front speed is set by the mesh, not by Dc "
                              "(measured up to 1.08 c_p over 2 km at R0 / ds = 0.01, docs/stability.md); a front "
                              "that beats the P wave from the nucleation patch stops the run"});
  return d;
}


// A fault whose line the damage zone has already turned into interfaces.
bool insideZone(const MeshData& mesh, const std::string& name) {
  return std::any_of(mesh.interfaces.begin(), mesh.interfaces.end(),
                     [&](const InterfaceEdge& e) { return e.line == name; });
}

// Marks the zone's interfaces on the line as the fault's; false if the line is not in a zone. A line only partly
// inside a zone cannot be a fault (its two halves would need two methods at once).
bool claimZoneInterfaces(MeshData& mesh, const std::string& name) {
  if (!insideZone(mesh, name)) return false;
  size_t claimed = 0;
  for (auto& e : mesh.interfaces)
    if (e.line == name) {
      e.fault = true;
      ++claimed;
    }
  if (claimed != mesh.lines.at(name).size())
    throw InputError("fault '" + name + "' lies partly inside Scene->Damage Zone (" + std::to_string(claimed) +
                     " of its " + std::to_string(mesh.lines.at(name).size()) +
                     " edges): widen the zone to cover the whole fault, or keep it off the fault");
  return true;
}

// The fault of a damage zone: the zone's interfaces on its line, each end mapped to its point of the line.
std::unique_ptr<Module> zoneFault(FaultSpec spec, const Teuchos::ParameterList& list, const FactoryContext& context) {
  const MeshData& mesh = context.mesh;
  const auto& edges = mesh.lines.at(spec.name);
  std::vector<long long> points;
  for (size_t k = 0; k <= edges.size(); ++k) points.push_back(k < edges.size() ? edges[k][0] : edges.back()[1]);
  auto vertices = lineVertices(mesh, points);
  const std::string where = "fault '" + spec.name + "'";
  auto fs = peakFriction(spec, vertices, context.initialStress, where);
  auto derived = derivedQuantities(spec, vertices, context, "interfaces of the damage zone", "points");

  // Each interface is one edge of the line: find which by its end positions (the copies share coordinates).
  std::map<std::array<double, 4>, size_t> edgeAt;
  for (size_t k = 0; k < edges.size(); ++k) {
    const auto& a = mesh.nodes[edges[k][0]];
    const auto& b = mesh.nodes[edges[k][1]];
    edgeAt[{a[0], a[1], b[0], b[1]}] = k;
    edgeAt[{b[0], b[1], a[0], a[1]}] = k;
  }
  interfaces::InterfaceLaw law;
  law.cohesive = false;
  const PenaltyParameters penalty = penaltyParameters(list, context.material);
  law.cohesion.penalty = penalty.normalPenalty;
  law.dynamicFriction = spec.dynamicFriction;
  law.criticalSlip = spec.criticalSlip;
  // The set keeps the zone's interface order (by element pair); vertexOf follows it.
  std::vector<interfaces::InterfaceInput> inputs;
  std::vector<std::array<int, 2>> vertexOf;
  for (const auto& e : mesh.interfaces) {
    if (e.line != spec.name) continue;
    const auto& a = mesh.nodes[e.nodesA[0]];
    const auto& b = mesh.nodes[e.nodesA[1]];
    const size_t k = edgeAt.at({a[0], a[1], b[0], b[1]});
    const bool forward = mesh.nodes[edges[k][0]] == a;
    const std::array<int, 2> ends = {static_cast<int>(forward ? k : k + 1), static_cast<int>(forward ? k + 1 : k)};
    inputs.push_back({e, 0, {fs[ends[0]], fs[ends[1]]}, penalty.frictionPenalty});
    vertexOf.push_back(ends);
  }
  interfaces::InterfaceSet set("fault " + spec.name, {law}, std::move(inputs), mesh, spec.ruptureThreshold);
  derived.push_back({"  p^c, p^f", number(penalty.normalPenalty / 1e9, "GPa") + ", " +
                                        number(penalty.frictionPenalty / 1e9, "GPa")});
  return std::make_unique<InterfaceFault>(std::move(spec), std::move(vertices), std::move(fs), std::move(derived),
                                          std::move(set), std::move(vertexOf));
}

class FaultFactory : public ModuleFactory {
 public:
  std::string key() const override { return "Faults"; }
  std::string description() const override {
    return "One sublist per fault, named after the mesh line (Scene->Mesh->Lines) it lies on. The mesh is split "
           "along the line (fault tips inside the domain stay joined); the two sides interact by contact and "
           "linear slip-weakening friction.";
  }
  Teuchos::ParameterList validParameters() const override { return faultValidParameters(); }
  std::string parameterPath() const override { return "Scene->Faults->(fault name)"; }
  std::vector<std::pair<std::string, Teuchos::ParameterList>> nestedParameters() const override {
    return {{"Scene->Faults->(fault name)->Nucleation", nucleationValidParameters()}};
  }

  void prepareMesh(Teuchos::ParameterList& list, MeshData& mesh) const override {
    for (auto it = list.begin(); it != list.end(); ++it) {
      const std::string& name = list.name(it);
      if (!list.entry(it).isList() || !mesh.lines.count(name)) {
        std::string lines;
        for (const auto& [line, edges] : mesh.lines) lines += (lines.empty() ? "" : ", ") + line;
        throw InputError("'" + name + "' in Scene->Faults is not a line of the mesh (Scene->Mesh->Lines); lines: " +
                         (lines.empty() ? "none" : lines));
      }
      if (claimZoneInterfaces(mesh, name)) continue;
      const SplitLine split = splitAlongLine(mesh, name);
      for (size_t k = 0; k < split.plus.size(); ++k)
        if (split.plus[k] != split.minus[k]) mesh.tiedNodes.push_back({split.plus[k], split.minus[k]});
      // A penalty fault pairs nodes anywhere along it as it slides: keep the whole fault (both sides, tips) on
      // one rank, tied to the first pair's minus node (a minus id, so splitLineOf's plus -> minus map holds).
      const auto* method = list.sublist(name).getPtr<std::string>("Method");
      size_t first = 0;
      while (first < split.plus.size() && split.plus[first] == split.minus[first]) ++first;
      if (method && *method == "penalty" && first < split.plus.size())
        for (size_t k = 0; k < split.plus.size(); ++k)
          if (k != first) mesh.tiedNodes.push_back({split.minus[first], split.plus[k]});
    }
  }

  std::vector<std::unique_ptr<Module>> create(Teuchos::ParameterList& list,
                                              const FactoryContext& context) const override {
    std::vector<std::unique_ptr<Module>> modules;
    for (auto it = list.begin(); it != list.end(); ++it) {
      const std::string& name = list.name(it);
      FaultSpec spec = parseFault(name, list.sublist(name));
      if (insideZone(context.mesh, name)) {
        modules.push_back(zoneFault(std::move(spec), list.sublist(name), context));
        continue;
      }
      auto nodes = faultNodes(context.mesh, splitLineOf(context.mesh, name));
      if (nodes.empty()) throw InputError("fault '" + name + "' has no node to split (is it one element long?)");
      auto fs = peakFriction(spec, nodes, context.initialStress, "fault '" + name + "'");
      auto derived = derivedQuantities(spec, nodes, context, spec.method, "split nodes");
      if (spec.method == "penalty") {
        const auto penalty = penaltyParameters(list.sublist(name), context.material);
        modules.push_back(std::make_unique<PenaltyFault>(std::move(spec), penalty, splitLineOf(context.mesh, name),
                                                         std::move(nodes), std::move(fs), std::move(derived)));
        continue;
      }
      modules.push_back(std::make_unique<SplitNodeFault>(std::move(spec), std::move(nodes), std::move(fs),
                                                         std::move(derived)));
    }
    return modules;
  }
};

}  // namespace

void registerFaultModules(ModuleRegistry& registry) { registry.add(std::make_unique<FaultFactory>()); }

}  // namespace fracas::faults
