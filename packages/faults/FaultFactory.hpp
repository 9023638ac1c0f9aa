#pragma once
#include "fracas/ModuleRegistry.hpp"

namespace fracas::faults {

// Registers "Faults": one sublist per fault, named after the mesh line it lies on.
void registerFaultModules(ModuleRegistry& registry);

}  // namespace fracas::faults
