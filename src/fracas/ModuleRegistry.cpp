#include "fracas/ModuleRegistry.hpp"

#include <stdexcept>

namespace fracas {

void ModuleRegistry::add(std::unique_ptr<ModuleFactory> factory) {
  if (provides(factory->key())) throw std::logic_error("module key '" + factory->key() + "' registered twice");
  factories_.push_back(std::move(factory));
}

bool ModuleRegistry::provides(const std::string& key) const {
  for (const auto& f : factories_)
    if (f->key() == key) return true;
  return false;
}

const ModuleFactory& ModuleRegistry::factory(const std::string& key) const {
  for (const auto& f : factories_)
    if (f->key() == key) return *f;
  throw std::out_of_range("no module factory for '" + key + "'");
}

}  // namespace fracas
