#include "fracas/output/XdmfDocument.hpp"

#include <charconv>
#include <sstream>

// How fields appear in ParaView (checked with ParaView 5.11's "XDMF Reader" and its two Xdmf3 readers):
// - a planar vector (x, y) is a Vector attribute read from the N x 3 copy in the snapshot's paraview/ group,
//   because ParaView's vectors have three components and no reader pads two;
// - any other field with several components gives one Scalar attribute per component, <field>_<component>,
//   read from its own N x 1 copy in paraview/: the Xdmf3 readers skip HyperSlab selections of the full
//   dataset, which would have saved the copy;
// - Global fields are Grid-centred and show up as field data.

namespace fracas {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// The shortest text that reads back as the same double.
std::string exactly(double value) {
  char text[40];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

const char* center(Location where) {
  switch (where) {
    case Location::Node: return "Node";
    case Location::Element: return "Cell";
    case Location::Global: return "Grid";
  }
  return "Node";
}

class Writer {
 public:
  Writer(const std::string& h5File, long long numNodes, long long numElements)
      : h5_(escaped(h5File)), numNodes_(numNodes), numElements_(numElements) {}

  std::string document(const std::vector<SnapshotRecord>& snapshots) {
    out_ << "<?xml version=\"1.0\" ?>\n"
         << "<Xdmf Version=\"3.0\">\n"
         << "  <Domain>\n"
         << "    <Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& snapshot : snapshots) grid(snapshot);
    out_ << "    </Grid>\n"
         << "  </Domain>\n"
         << "</Xdmf>\n";
    return out_.str();
  }

 private:
  void grid(const SnapshotRecord& snapshot) {
    const std::string group = snapshotGroupPath(snapshot.index);
    out_ << "      <Grid Name=\"snapshot_" << snapshotGroupName(snapshot.index) << "\" GridType=\"Uniform\">\n"
         << "        <Time Value=\"" << exactly(snapshot.time) << "\"/>\n"
         << "        <Topology TopologyType=\"Triangle\" NumberOfElements=\"" << numElements_ << "\">\n";
    heavyData("          ", dims(numElements_, 3), "Int", "/mesh/triangles");
    out_ << "        </Topology>\n"
         << "        <Geometry GeometryType=\"XY\">\n";
    heavyData("          ", dims(numNodes_, 2), "Float", "/mesh/coordinates");
    out_ << "        </Geometry>\n";
    for (const auto& field : snapshot.fields) attributes(group, field);
    out_ << "      </Grid>\n";
  }

  void attributes(const std::string& group, const SnapshotField& field) {
    const long long rows = entities(field.location);
    const int ncomp = static_cast<int>(field.components.size());
    const std::string dataset = group + "/" + field.name;
    if (isPlanarVector(field)) {
      attributeStart(field.name, "Vector", field.location);
      heavyData("          ", dims(rows, 3), "Float", group + "/paraview/" + field.name);
      out_ << "        </Attribute>\n";
    } else if (ncomp == 1) {
      attributeStart(field.name, "Scalar", field.location);
      heavyData("          ", dims(rows, 1), "Float", dataset);
      out_ << "        </Attribute>\n";
    } else {
      for (int c = 0; c < ncomp; ++c) {
        const std::string name = componentName(field, c);
        attributeStart(name, "Scalar", field.location);
        heavyData("          ", dims(rows, 1), "Float", group + "/paraview/" + name);
        out_ << "        </Attribute>\n";
      }
    }
  }

  void attributeStart(const std::string& name, const char* type, Location where) {
    out_ << "        <Attribute Name=\"" << escaped(name) << "\" AttributeType=\"" << type << "\" Center=\""
         << center(where) << "\">\n";
  }

  void heavyData(const char* indent, const std::string& dimensions, const char* numberType,
                 const std::string& path) {
    out_ << indent << "<DataItem Dimensions=\"" << dimensions << "\" NumberType=\"" << numberType
         << "\" Precision=\"8\" Format=\"HDF\">" << h5_ << ":" << escaped(path) << "</DataItem>\n";
  }

  long long entities(Location where) const {
    return where == Location::Node ? numNodes_ : where == Location::Element ? numElements_ : 1;
  }
  static std::string dims(long long rows, long long cols) { return std::to_string(rows) + " " + std::to_string(cols); }

  std::string h5_;
  long long numNodes_, numElements_;
  std::ostringstream out_;
};

}  // namespace

std::string xdmfDocument(const std::string& h5File, long long numNodes, long long numElements,
                         const std::vector<SnapshotRecord>& snapshots) {
  return Writer(h5File, numNodes, numElements).document(snapshots);
}

}  // namespace fracas
