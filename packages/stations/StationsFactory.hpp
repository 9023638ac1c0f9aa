#pragma once
// Scene->Stations (StationParameters.hpp): builds the one station module, after the faults it may name.
#include "fracas/ModuleRegistry.hpp"

namespace fracas::stations {

void registerStationModules(ModuleRegistry& registry);

}  // namespace fracas::stations
