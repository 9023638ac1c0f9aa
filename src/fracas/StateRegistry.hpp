#pragma once
// Every module registers the state it owns here. Output reads the fields marked `output`; checkpoints save and
// restore those marked `checkpoint`. A new module's state is thereby written and restarted without new plumbing.
#include <functional>
#include <string>
#include <vector>

namespace fracas {

enum class Location {
  Node,     // one value set per mesh node (owned nodes on each rank)
  Element,  // one value set per triangle (owned elements on each rank)
  Global    // one value set for the whole run, identical on every rank (time, accumulated energies)
};

struct FieldEntry {
  std::string name;
  Location location = Location::Node;
  std::vector<std::string> components;  // e.g. {"x", "y"}; its size is the number of components
  std::string unit;
  bool output = false;      // may be written in snapshots
  bool checkpoint = false;  // part of the restart state
  // Fills `values` with this rank's owned entities, entity-major (values[i * ncomp + c]).
  std::function<void(std::vector<double>& values)> read;
  // Restores from the same layout (checkpoint fields only).
  std::function<void(const std::vector<double>& values)> write;

  int numComponents() const { return static_cast<int>(components.size()); }
};

class StateRegistry {
 public:
  void add(FieldEntry entry);  // throws if the name is taken
  const std::vector<FieldEntry>& fields() const { return fields_; }
  const FieldEntry* find(const std::string& name) const;
  std::vector<std::string> outputNames() const;

 private:
  std::vector<FieldEntry> fields_;
};

}  // namespace fracas
