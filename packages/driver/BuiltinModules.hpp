#pragma once
#include "fracas/ModuleRegistry.hpp"

namespace fracas::driver {

// Every physics module shipped with Fracas, in the order their forces are summed.
ModuleRegistry builtinModules();

}  // namespace fracas::driver
