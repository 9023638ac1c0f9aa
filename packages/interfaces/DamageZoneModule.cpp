#include "fracas/interfaces/DamageZoneModule.hpp"

#include <cmath>
#include <sstream>

namespace fracas::interfaces {

DamageZoneModule::DamageZoneModule(InterfaceSet interfaces, DamageParameters parameters, double traceInterval,
                                   std::vector<std::pair<std::string, std::string>> derived)
    : interfaces_(std::move(interfaces)), parameters_(parameters), traceInterval_(traceInterval),
      derived_(std::move(derived)), records_(traceInterval, 1) {}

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

void DamageZoneModule::resumeOutput(const StepState& state, long step) {
  if (traceInterval_ > 0.0) records_.resume(step, state.time, state.dt, [&] { return interfaces_.rootTraceValues(); });
}

void DamageZoneModule::writeOutput(const StepState& state, long step, bool last) {
  auto write = [&](const RecordSchedule::Due& due, const std::vector<double>& blended,
                   const std::vector<double>& current) { writeTraces(blended, current, due.time, step); };
  if (traceInterval_ > 0.0)
    records_.offer(step, state.time, state.dt, last, [&] { return interfaces_.rootTraceValues(); }, write);
  else if (last)  // Trace interval 0: the final state only
    write({true, state.time, 1.0}, interfaces_.rootTraceValues(), interfaces_.rootTraceValues());
}

void DamageZoneModule::writeTraces(std::vector<double> values, const std::vector<double>& current, double time,
                                   long step) {
  if (values.empty()) return;  // not rank 0
  // At a trace time between two steps D and D^T are blended from the steps around it; the event times are the
  // step's own, and an interface that reached its strength or broke after the trace time had not yet.
  for (size_t g = 0; 4 * g < values.size(); ++g) {
    double* v = &values[4 * g];
    v[0] = current[4 * g];
    v[1] = current[4 * g + 1] > time ? -1.0 : current[4 * g + 1];
    if (v[0] > time) v[0] = -1.0, v[2] = 0.0, v[3] = 0.0;  // it weakened after the trace time
  }
  const auto& inputs = interfaces_.inputs();
  std::vector<Trace> traces;
  for (size_t g = 0; g < inputs.size(); ++g) {
    const double* v = &values[4 * g];
    if (!(v[2] > 0.0) && v[0] < 0.0) continue;  // never reached its strength
    traces.push_back({interfaces_.endPoint(g, 0), interfaces_.endPoint(g, 1), static_cast<long long>(g), v[0], v[1],
                      v[2], v[3]});
  }
  traces_->write(traces, time, step);
}

}  // namespace fracas::interfaces
