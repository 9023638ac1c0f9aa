#pragma once
#include "fracas/ModuleRegistry.hpp"

namespace fracas::elasticity {

// Registers "Elasticity" (always present: the triangles) and "Initial Pulse".
void registerElasticityModules(ModuleRegistry& registry);

}  // namespace fracas::elasticity
