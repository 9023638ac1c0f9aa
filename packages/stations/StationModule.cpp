#include "fracas/stations/StationModule.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <sstream>

namespace fracas::stations {

StationModule::StationModule(double interval, std::vector<BodyStation> body, std::vector<FaultStation> fault,
                             const elasticity::ElasticityModule* elasticity)
    : body_(std::move(body)), fault_(std::move(fault)), elasticity_(elasticity), records_(interval, 1) {}

std::string StationModule::name() const {
  return "stations (" + std::to_string(body_.size()) + " in the body, " + std::to_string(fault_.size()) +
         " on faults)";
}

void StationModule::setup(const SetupContext& context) {
  mesh_ = &context.mesh;
  const auto& nodes = *mesh_->ownedNodeMap();
  const auto& elements = *mesh_->ownedElementMap();
  const auto invalid = Teuchos::OrdinalTraits<LO>::invalid();
  for (const auto& station : body_) {
    std::array<int, 3> corners{};
    for (int a = 0; a < 3; ++a) {
      const LO lid = nodes.getLocalElement(station.where.nodes[a]);
      corners[a] = lid == invalid ? -1 : lid;
    }
    ownedCorner_.push_back(corners);
    const bool owned = elements.getLocalElement(station.where.element) != invalid;
    ownedElement_.push_back(owned ? mesh_->localElement(station.where.element) : -1);
  }
}

std::vector<double> StationModule::rootValues(const StepState& state) const {
  // Each corner's (u, v) and each element's stress from its one owner, the others adding -0.0, which leaves any
  // number unchanged: the sum over ranks is exact, so the records do not depend on the rank count.
  constexpr int perStation = 3 * 4 + 3;
  std::vector<double> local(perStation * body_.size(), -0.0), all(local.size());
  const auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state.displacementOwned);
  const auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), state.velocityOwned);
  for (size_t s = 0; s < body_.size(); ++s) {
    double* row = &local[perStation * s];
    for (int a = 0; a < 3; ++a) {
      const int i = ownedCorner_[s][a];
      if (i < 0) continue;
      row[4 * a + 0] = u(i, 0);
      row[4 * a + 1] = u(i, 1);
      row[4 * a + 2] = v(i, 0);
      row[4 * a + 3] = v(i, 1);
    }
    if (ownedElement_[s] >= 0) {
      const auto sigma = elasticity_->cauchyStress(ownedElement_[s]);
      std::copy(sigma.begin(), sigma.end(), row + 12);
    }
  }
  if (!local.empty())
    Teuchos::reduceAll(*mesh_->comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(), all.data());

  // Fault stations: each fault's whole record, once per fault (collective).
  std::vector<std::vector<double>> faultRecords(fault_.size());
  for (size_t s = 0; s < fault_.size(); ++s) {
    size_t same = 0;
    while (same < s && fault_[same].fault != fault_[s].fault) ++same;
    if (same < s) {
      faultRecords[s] = faultRecords[same];
      continue;
    }
    std::vector<double> rupture;
    fault_[s].fault->rootRecord(state, faultRecords[s], rupture);
  }
  if (mesh_->rank() != 0) return {};

  std::vector<double> values;
  for (size_t s = 0; s < body_.size(); ++s) {
    const double* row = &all[perStation * s];
    const auto& w = body_[s].where.weights;
    for (int c = 0; c < 4; ++c) values.push_back(w[0] * row[c] + w[1] * row[4 + c] + w[2] * row[8 + c]);
    values.insert(values.end(), row + 12, row + 15);
  }
  for (size_t s = 0; s < fault_.size(); ++s) {
    const auto& p = fault_[s].where;
    const double* lower = &faultRecords[s][4 * p.lower];
    const double* upper = &faultRecords[s][4 * p.upper];
    for (int c = 0; c < 4; ++c) values.push_back((1.0 - p.weight) * lower[c] + p.weight * upper[c]);
  }
  return values;
}

void StationModule::openOutput(const std::string& directory, long resumeAfterStep) {
  if (mesh_->rank() != 0) return;
  std::vector<StationLayout> layouts;
  for (const auto& s : body_) layouts.push_back(s.layout);
  for (const auto& s : fault_) layouts.push_back(s.layout);
  recorder_ = std::make_unique<StationRecorder>(directory + "/stations.h5", std::move(layouts), resumeAfterStep);
}

void StationModule::writeOutput(const StepState& state, long step, bool last) {
  records_.offer(step, state.time, state.dt, last, [&] { return rootValues(state); },
                 [&](const RecordSchedule::Due& due, const std::vector<double>& blended, const std::vector<double>&) {
                   if (!recorder_) return;  // not rank 0
                   recorder_->append(step, due.time, blended);
                   if (last) recorder_->flush();
                 });
}

void StationModule::resumeOutput(const StepState& state, long step) {
  records_.resume(step, state.time, state.dt, [&] { return rootValues(state); });
}

void StationModule::flushOutput() {
  if (recorder_) recorder_->flush();
}

std::vector<std::pair<std::string, std::string>> StationModule::derivedQuantities() const {
  std::vector<std::pair<std::string, std::string>> lines;
  for (const auto& s : body_) {
    std::ostringstream text;
    text << "body (" << s.layout.position[0] << ", " << s.layout.position[1] << ") m, element " << s.where.element;
    lines.push_back({"station " + s.layout.name, text.str()});
  }
  for (const auto& s : fault_) {
    std::ostringstream text;
    text << "fault '" << s.layout.faultName << "' at " << s.layout.along << " m along it, (" << s.layout.position[0]
         << ", " << s.layout.position[1] << ") m, " << s.layout.offset << " m from the point given";
    lines.push_back({"station " + s.layout.name, text.str()});
  }
  return lines;
}

}  // namespace fracas::stations
