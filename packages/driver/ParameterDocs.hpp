#pragma once
#include "fracas/ModuleRegistry.hpp"

#include <ostream>

namespace fracas::driver {

// The whole input reference (docs/input.md), generated from the same declarations that validate scenes.
void writeParameterReference(std::ostream& out, const ModuleRegistry& modules);

}  // namespace fracas::driver
