#include "fracas/stations/StationRecorder.hpp"

#include "fracas/output/SeriesFile.hpp"

namespace fracas::stations {

namespace {

struct Series {
  const char* name;
  size_t columns;  // 0: one value per row
  const char* unit;
};
const Series bodySeries[] = {{"displacement", 2, "m"}, {"velocity", 2, "m/s"}, {"stress", 3, "Pa"}};
const Series faultSeries[] = {
    {"slip", 0, "m"}, {"slip_rate", 0, "m/s"}, {"shear_traction", 0, "Pa"}, {"normal_traction", 0, "Pa"}};

template <class F>
void forEachSeries(const StationLayout& station, F&& f) {
  if (station.fault)
    for (const auto& s : faultSeries) f(s);
  else
    for (const auto& s : bodySeries) f(s);
}

void create(const std::string& file, const StationLayout& station) {
  SeriesGroup g(file, station.name, true);
  g.createSeries("time", 0, "s");
  g.createSeries("step", 0, "1");
  forEachSeries(station, [&](const Series& s) { g.createSeries(s.name, s.columns, s.unit); });
  g.setAttribute("kind", std::string(station.fault ? "fault" : "body"));
  g.setAttribute("position", std::vector<double>{station.position[0], station.position[1]});
  if (station.fault) {
    g.setAttribute("fault", station.faultName);
    g.setAttribute("along", station.along);
    g.setAttribute("offset", station.offset);
  } else {
    g.setAttribute("element", static_cast<double>(station.element));
    g.setAttribute("weights", std::vector<double>(station.weights.begin(), station.weights.end()));
  }
}

}  // namespace

StationRecorder::StationRecorder(std::string file, std::vector<StationLayout> stations, long resumeAfterStep)
    : file_(std::move(file)), stations_(std::move(stations)) {
  for (const auto& station : stations_) {
    if (resumeAfterStep < 0 || !SeriesGroup::exists(file_, station.name)) {
      create(file_, station);
      continue;
    }
    SeriesGroup g(file_, station.name, false);
    const std::vector<double> steps = g.read("step");
    size_t keep = 0;
    while (keep < steps.size() && steps[keep] <= resumeAfterStep) ++keep;
    g.truncateRows("time", keep, 0);
    g.truncateRows("step", keep, 0);
    forEachSeries(station, [&](const Series& s) { g.truncateRows(s.name, keep, s.columns); });
  }
}

void StationRecorder::append(long step, double time, const std::vector<double>& values) {
  steps_.push_back(static_cast<double>(step));
  times_.push_back(time);
  rows_.push_back(values);
  flushPolicy_.recorded(rows_.size());
  if (flushPolicy_.due(rows_.size())) flush();
}

void StationRecorder::flush() {
  if (rows_.empty()) return;
  size_t at = 0;
  for (const auto& station : stations_) {
    SeriesGroup g(file_, station.name, false);
    for (size_t r = 0; r < rows_.size(); ++r) {
      g.appendRow("time", &times_[r], 0);
      g.appendRow("step", &steps_[r], 0);
    }
    size_t column = at;
    forEachSeries(station, [&](const Series& s) {
      for (const auto& row : rows_) g.appendRow(s.name, &row[column], s.columns);
      column += s.columns > 0 ? s.columns : 1;
    });
    at = column;
  }
  steps_.clear();
  times_.clear();
  rows_.clear();
}

}  // namespace fracas::stations
