#include "fracas/interfaces/DamageZoneModule.hpp"

#include <cmath>
#include <sstream>

namespace fracas::interfaces {

DamageZoneModule::DamageZoneModule(InterfaceSet interfaces, DamageParameters parameters, double traceInterval,
                                   std::vector<std::pair<std::string, std::string>> derived)
    : interfaces_(std::move(interfaces)), parameters_(parameters), traceInterval_(traceInterval),
      derived_(std::move(derived)) {}

std::string DamageZoneModule::name() const {
  return "damage zone (" + std::to_string(interfaces_.numGlobal()) + " cohesive interfaces)";
}

void DamageZoneModule::setup(const SetupContext& context) {
  interfaces_.setup(context);
  context.registry.add({"damage", Location::Element, {"value"}, "1", true, false,
                        [this](std::vector<double>& values) { values = interfaces_.ownedElementDamage(); }, nullptr});
}

std::string DamageZoneModule::springBoundReason() const {
  std::ostringstream why;
  why << "damage zone interfaces (p^c + p^f up to " << interfaces_.largestStiffness() / 1e9 << " GPa over h >= "
      << interfaces_.smallestLength() << " m)";
  return why.str();
}

void DamageZoneModule::addEnergy(const StepState& state, EnergyLedger& ledger) const {
  const InterfaceEnergy e = interfaces_.energy(state);
  ledger.add("off-fault cohesion tensile", EnergyKind::Dissipated, e.tensile);
  ledger.add("off-fault cohesion shear", EnergyKind::Dissipated, e.shear);
  ledger.add("off-fault friction", EnergyKind::Dissipated, e.friction);
  // Not a physical loss: the trapezoidal work's error, kept apart so that the entries above are the law's own.
  ledger.add("off-fault quadrature residual", EnergyKind::Residual, e.residual);
  ledger.add("interface springs", EnergyKind::Stored, e.stored);
}

void DamageZoneModule::openOutput(const std::string& directory, long resumeAfterStep) {
  traces_ = std::make_unique<TraceWriter>(directory, resumeAfterStep);
}

const RecordSchedule& DamageZoneModule::traceSchedule(double dt) {
  if (!traceSchedule_) traceSchedule_.emplace(traceInterval_, dt, 1);
  return *traceSchedule_;
}

void DamageZoneModule::keepTraces() { traceBlend_.keep(interfaces_.rootTraceValues()); }

void DamageZoneModule::resumeOutput(const StepState& state, long step) {
  if (traceInterval_ > 0.0 && traceSchedule(state.dt).keepForNext(step, state.time)) keepTraces();
}

void DamageZoneModule::writeOutput(const StepState& state, long step, bool last) {
  // Trace interval 0: the final state only.
  const RecordSchedule& when = traceSchedule(state.dt);
  const RecordSchedule::Due due = traceInterval_ > 0.0 ? when.due(step, state.time, last)
                                                       : RecordSchedule::Due{last, state.time, 1.0};
  if (due.record) writeTraces(interfaces_.rootTraceValues(), due, step);
  if (traceInterval_ > 0.0 && when.keepForNext(step, state.time)) keepTraces();
}

void DamageZoneModule::writeTraces(std::vector<double> values, const RecordSchedule::Due& due, long step) {
  if (values.empty()) return;  // not rank 0
  // At a trace time between two steps: D and D^T blended from the steps around it; an interface that reached its
  // strength or broke after that time had not yet.
  const std::vector<double> after = values;
  values = traceBlend_.blend(std::move(values), due.weight);
  for (size_t g = 0; 4 * g < values.size(); ++g) {
    double* v = &values[4 * g];
    v[0] = after[4 * g];
    v[1] = after[4 * g + 1] > due.time ? -1.0 : after[4 * g + 1];
    if (v[0] > due.time) v[0] = -1.0, v[2] = 0.0, v[3] = 0.0;  // it weakened after the trace time
  }
  const auto& inputs = interfaces_.inputs();
  std::vector<Trace> traces;
  for (size_t g = 0; g < inputs.size(); ++g) {
    const double* v = &values[4 * g];
    if (!(v[2] > 0.0) && v[0] < 0.0) continue;  // never reached its strength
    traces.push_back({interfaces_.endPoint(g, 0), interfaces_.endPoint(g, 1), static_cast<long long>(g), v[0], v[1],
                      v[2], v[3]});
  }
  traces_->write(traces, due.time, step);
}

}  // namespace fracas::interfaces
