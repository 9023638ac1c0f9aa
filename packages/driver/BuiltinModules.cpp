#include "driver/BuiltinModules.hpp"

#include "boundaries/BoundaryFactory.hpp"
#include "elasticity/ElasticityFactory.hpp"
#include "faults/FaultFactory.hpp"

namespace fracas::driver {

ModuleRegistry builtinModules() {
  ModuleRegistry registry;
  elasticity::registerElasticityModules(registry);
  boundaries::registerBoundaryModules(registry);
  faults::registerFaultModules(registry);
  return registry;
}

}  // namespace fracas::driver
