#pragma once
#include "fracas/ModuleRegistry.hpp"

namespace fracas::boundaries {

// Registers the "Boundaries" factory: one sublist per named mesh boundary, each with a Type.
void registerBoundaryModules(ModuleRegistry& registry);

Teuchos::ParameterList boundaryValidParameters();

}  // namespace fracas::boundaries
