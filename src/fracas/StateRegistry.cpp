#include "fracas/StateRegistry.hpp"

#include <stdexcept>

namespace fracas {

void StateRegistry::add(FieldEntry entry) {
  if (find(entry.name)) throw std::logic_error("state field '" + entry.name + "' registered twice");
  if (entry.checkpoint && !entry.write)
    throw std::logic_error("checkpoint field '" + entry.name + "' has no way to be restored");
  fields_.push_back(std::move(entry));
}

const FieldEntry* StateRegistry::find(const std::string& name) const {
  for (const auto& f : fields_)
    if (f.name == name) return &f;
  return nullptr;
}

std::vector<std::string> StateRegistry::outputNames() const {
  std::vector<std::string> names;
  for (const auto& f : fields_)
    if (f.output) names.push_back(f.name);
  return names;
}

}  // namespace fracas
