#include "fracas/stations/StationParameters.hpp"

#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"

#include <cmath>
#include <set>

namespace fracas::stations {

Teuchos::ParameterList stationsValidParameters() {
  Teuchos::ParameterList valid("Stations");
  params::addDouble(valid, "Interval", 0.0, "s",
                    "Simulated time between records, written at multiples of it (blended linearly from the two steps "
                    "around a time between steps); 0: every step.",
                    0.0);
  params::addSublist(valid, "Points",
                     "Body stations: one Array(double) parameter {x, y} [m] per station, named by the station; "
                     "each records displacement, velocity and stress of the element that holds the point.");
  params::addSublist(valid, "Fault points",
                     "Fault stations: one sublist per fault (by name), holding one Array(double) parameter {x, y} "
                     "[m] per station; the point is projected on the fault, and slip, slip rate, shear and normal "
                     "traction are interpolated there along the fault.");
  return valid;
}

namespace {

void checkName(const std::string& name, const std::string& where, std::set<std::string>& seen) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw InputError("station name '" + name + "' in " + where + " cannot name an HDF5 group (no '/', not empty)");
  if (!seen.insert(name).second) throw InputError("station '" + name + "' in " + where + " is named twice");
}

std::array<double, 2> pointOf(const Teuchos::ParameterList& list, const std::string& name, const std::string& where) {
  const auto& entry = list.getEntry(name);
  if (!entry.isType<Teuchos::Array<double>>())
    throw InputError("station '" + name + "' in " + where + " must be an Array(double) {x, y}");
  const auto& xy = Teuchos::getValue<Teuchos::Array<double>>(entry);
  if (xy.size() != 2 || !std::isfinite(xy[0]) || !std::isfinite(xy[1]))
    throw InputError("station '" + name + "' in " + where + " must be two finite numbers {x, y}, not " +
                     std::to_string(xy.size()) + " values");
  return {xy[0], xy[1]};
}

}  // namespace

StationsSettings parseStations(Teuchos::ParameterList& list) {
  params::validate(list, stationsValidParameters(), "Scene->Stations");
  StationsSettings settings;
  settings.interval = list.get<double>("Interval");
  std::set<std::string> seen;
  if (list.isSublist("Points")) {
    const auto& points = list.sublist("Points");
    for (auto it = points.begin(); it != points.end(); ++it) {
      const std::string& name = points.name(it);
      checkName(name, "Scene->Stations->Points", seen);
      settings.stations.push_back({name, pointOf(points, name, "Scene->Stations->Points"), ""});
    }
  }
  if (list.isSublist("Fault points")) {
    const auto& faults = list.sublist("Fault points");
    for (auto f = faults.begin(); f != faults.end(); ++f) {
      const std::string& fault = faults.name(f);
      const std::string where = "Scene->Stations->Fault points->" + fault;
      if (!faults.isSublist(fault)) throw InputError(where + " must be a sublist of stations on fault '" + fault + "'");
      const auto& points = faults.sublist(fault);
      for (auto it = points.begin(); it != points.end(); ++it) {
        const std::string& name = points.name(it);
        checkName(name, where, seen);
        settings.stations.push_back({name, pointOf(points, name, where), fault});
      }
    }
  }
  if (settings.stations.empty())
    throw InputError("Scene->Stations names no station: add Points or Fault points (or remove the sublist)");
  return settings;
}

}  // namespace fracas::stations
