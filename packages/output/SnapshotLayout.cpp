#include "fracas/output/SnapshotLayout.hpp"

#include "fracas/Errors.hpp"

#include <cstdio>

namespace fracas {

std::string snapshotGroupName(long index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06ld", index);
  return name;
}

std::string snapshotGroupPath(long index) { return "/snapshots/" + snapshotGroupName(index); }

bool isPlanarVector(const SnapshotField& field) {
  return field.location != Location::Global && field.components == std::vector<std::string>{"x", "y"};
}

bool isSplitIntoComponents(const SnapshotField& field) {
  return field.components.size() > 1 && !isPlanarVector(field);
}

std::string componentName(const SnapshotField& field, int component) {
  return field.name + "_" + field.components.at(component);
}

std::string locationName(Location where) {
  switch (where) {
    case Location::Node: return "node";
    case Location::Element: return "element";
    case Location::Global: return "global";
  }
  return "unknown";
}

Location locationFromName(const std::string& name) {
  if (name == "node") return Location::Node;
  if (name == "element") return Location::Element;
  if (name == "global") return Location::Global;
  throw RunError("unknown field location '" + name + "'");
}

}  // namespace fracas
