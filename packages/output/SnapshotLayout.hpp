#pragma once
// Where snapshots live in fields.h5 and what each holds, shared by the writer of the HDF5 file and of the XDMF
// description that lets ParaView open it:
//   /mesh/coordinates                  N x 2 double
//   /mesh/triangles                    M x 3 int64 (node ids, counter-clockwise)
//   /snapshots/NNNNNN                  group, attributes step (int64) and time (double)
//   /snapshots/NNNNNN/<field>          entities x components double, attributes unit, components, location
//   /snapshots/NNNNNN/paraview/...     copies in the shapes ParaView's XDMF readers all accept:
//       <field>              entities x 3, a planar vector field (components x, y) with z = 0
//       <field>_<component>  entities x 1, each component of any other field with several components
#include "fracas/StateRegistry.hpp"

#include <string>
#include <vector>

namespace fracas {

struct SnapshotField {
  std::string name;
  Location location = Location::Node;
  std::vector<std::string> components;
};

struct SnapshotRecord {
  long index = 0;  // position in the sequence, NNNNNN in the group name
  long step = 0;
  double time = 0;
  std::vector<SnapshotField> fields;
};

constexpr const char* resultsFileName = "fields.h5";
constexpr const char* resultsDescriptionName = "fields.xmf";

std::string snapshotGroupName(long index);  // "NNNNNN", the name below /snapshots
std::string snapshotGroupPath(long index);  // "/snapshots/NNNNNN"
// Planar vectors (components exactly x, y of a node or element field) are shown as ParaView vectors.
bool isPlanarVector(const SnapshotField& field);
// Other fields with several components are shown as one scalar per component, named <field>_<component>.
bool isSplitIntoComponents(const SnapshotField& field);
std::string componentName(const SnapshotField& field, int component);

// The names used for a field's location in the `location` attribute: "node", "element", "global".
std::string locationName(Location where);
Location locationFromName(const std::string& name);  // throws RunError for an unknown name

}  // namespace fracas
