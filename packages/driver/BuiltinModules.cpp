#include "driver/BuiltinModules.hpp"

#include "boundaries/BoundaryFactory.hpp"
#include "elasticity/ElasticityFactory.hpp"

namespace fracas::driver {

ModuleRegistry builtinModules() {
  ModuleRegistry registry;
  elasticity::registerElasticityModules(registry);
  boundaries::registerBoundaryModules(registry);
  return registry;
}

}  // namespace fracas::driver
