#include "fracas/driver/BuiltinModules.hpp"

#include "fracas/boundaries/BoundaryFactory.hpp"
#include "fracas/contact/ContactFactory.hpp"
#include "fracas/elasticity/ElasticityFactory.hpp"
#include "fracas/faults/FaultFactory.hpp"
#include "fracas/interfaces/DamageZoneFactory.hpp"
#include "fracas/stations/StationsFactory.hpp"

namespace fracas::driver {

ModuleRegistry builtinModules() {
  ModuleRegistry registry;
  elasticity::registerElasticityModules(registry);
  boundaries::registerBoundaryModules(registry);
  // Before the faults: the zone splits the mesh first, and a fault inside it claims the interfaces on its line.
  interfaces::registerDamageZoneModules(registry);
  faults::registerFaultModules(registry);
  contact::registerContactModules(registry);
  // Last: stations read the elasticity and the faults.
  stations::registerStationModules(registry);
  return registry;
}

}  // namespace fracas::driver
