#include "fracas/faults/InterfaceFault.hpp"

#include <sstream>

namespace fracas::faults {

InterfaceFault::InterfaceFault(FaultSpec spec, std::vector<FaultNode> points, std::vector<double> peakFriction,
                               std::vector<std::pair<std::string, std::string>> derived,
                               interfaces::InterfaceSet interfaces, std::vector<std::array<int, 2>> vertexOfEnd)
    : FaultModule(std::move(spec), std::move(points), std::move(peakFriction), std::move(derived)),
      interfaces_(std::move(interfaces)), vertexOfEnd_(std::move(vertexOfEnd)) {}

void InterfaceFault::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  interfaces_.setup(context);
}

std::string InterfaceFault::springBoundReason() const {
  std::ostringstream why;
  why << "fault '" << spec_.name << "' interfaces (penalty up to " << interfaces_.largestStiffness() / 1e9
      << " GPa over h >= " << interfaces_.smallestLength() << " m)";
  return why.str();
}

void InterfaceFault::addEnergy(const StepState& state, EnergyLedger& ledger) const {
  // No cohesion here: the law's dissipation is friction; what its time quadrature leaves over is an error,
  // reported (and judged) as one, like the damage zone's.
  const interfaces::InterfaceEnergy e = interfaces_.energy(state);
  ledger.add("fault friction", EnergyKind::Dissipated, e.friction + e.tensile + e.shear);
  ledger.add("fault quadrature residual", EnergyKind::Residual, e.residual);
  ledger.add("fault penalty springs", EnergyKind::Stored, e.stored);
}

void InterfaceFault::rootRecord(const StepState&, std::vector<double>& values, std::vector<double>& rupture) const {
  const auto ends = interfaces_.rootEndDiagnostics();
  values.clear();
  rupture.clear();
  if (mesh_->rank() != 0) return;
  const size_t n = nodes_.size();
  constexpr int m = interfaces::InterfaceSet::kEndDiagnostics;
  std::vector<double> sum(4 * n, 0.0), count(n, 0.0);
  rupture.assign(n, -1.0);
  for (size_t g = 0; g < vertexOfEnd_.size(); ++g)
    for (int k = 0; k < 2; ++k) {
      const double* e = &ends[(2 * g + k) * m];
      const int v = vertexOfEnd_[g][k];
      // The interface's slip and shear are B relative to A along A's direction: the opposite of plus relative to
      // minus along the fault, whichever side A is on.
      sum[4 * v + 0] -= e[0];
      sum[4 * v + 1] -= e[2];
      sum[4 * v + 2] -= e[3];
      sum[4 * v + 3] += e[4];
      count[v] += 1.0;
      if (e[5] >= 0.0 && (rupture[v] < 0.0 || e[5] < rupture[v])) rupture[v] = e[5];
    }
  values.resize(4 * n);
  for (size_t v = 0; v < n; ++v)
    for (int c = 0; c < 4; ++c) values[4 * v + c] = count[v] > 0.0 ? sum[4 * v + c] / count[v] : 0.0;
}

}  // namespace fracas::faults
