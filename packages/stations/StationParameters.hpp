#pragma once
// Scene->Stations: named points where time series are recorded (SCEC benchmark style receivers).
//   Interval       [s] between records, at multiples of it (0: every step)
//   Points         name = {x, y}: a body station (displacement, velocity, stress)
//   Fault points   (fault name) -> name = {x, y}: a fault station, the point projected on that fault (slip, slip
//                  rate, shear and normal traction)
#include <Teuchos_ParameterList.hpp>

#include <array>
#include <string>
#include <vector>

namespace fracas::stations {

struct StationSpec {
  std::string name;
  std::array<double, 2> point{};
  std::string fault;  // empty: a body station
};

struct StationsSettings {
  double interval = 0.0;
  std::vector<StationSpec> stations;  // body stations first, then fault stations, each in the scene's order
};

Teuchos::ParameterList stationsValidParameters();
// Validates Scene->Stations (InputError naming the station for a bad point or name).
StationsSettings parseStations(Teuchos::ParameterList& list);

}  // namespace fracas::stations
