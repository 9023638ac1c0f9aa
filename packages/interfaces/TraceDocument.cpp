#include "fracas/interfaces/TraceDocument.hpp"

#include "fracas/output/SnapshotLayout.hpp"

#include <charconv>
#include <sstream>

namespace fracas::interfaces {
namespace {

// The shortest text that reads back as the same double.
std::string exactly(double value) {
  char text[40];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  return std::string(text, end);
}

void heavyData(std::ostringstream& x, const std::string& h5File, long long rows, int cols, const char* type,
               const std::string& path) {
  x << "          <DataItem Dimensions=\"" << rows << " " << cols << "\" NumberType=\"" << type
    << "\" Precision=\"8\" Format=\"HDF\">" << h5File << ":" << path << "</DataItem>\n";
}

void grid(std::ostringstream& x, const std::string& h5File, const TraceSnapshot& snapshot) {
  const std::string group = snapshotGroupPath(snapshot.index);
  const long long n = snapshot.numTraces;
  x << "      <Grid Name=\"traces_" << snapshotGroupName(snapshot.index) << "\" GridType=\"Uniform\">\n"
    << "        <Time Value=\"" << exactly(snapshot.time) << "\"/>\n";
  if (n == 0) {
    // Nothing has weakened yet: zero cells. ParaView's Xdmf2 reader fails on any data item of zero rows ("Failed
    // to read data") and its Xdmf3 readers on an empty attribute, so the grid holds one point (the origin) in
    // line and no attributes: both readers then show an empty time step.
    x << "        <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"0\"/>\n"
      << "        <Geometry GeometryType=\"XY\">\n"
      << "          <DataItem Dimensions=\"1 2\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">0 0</DataItem>\n"
      << "        </Geometry>\n"
      << "      </Grid>\n";
    return;
  }
  x << "        <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << n << "\">\n";
  heavyData(x, h5File, n, 2, "Int", group + "/segments");
  x << "        </Topology>\n        <Geometry GeometryType=\"XY\">\n";
  heavyData(x, h5File, 2 * n, 2, "Float", group + "/points");
  x << "        </Geometry>\n";
  for (const char* name : {"weakening_time", "break_time", "damage", "damage_type"}) {
    x << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    heavyData(x, h5File, n, 1, "Float", group + "/" + name);
    x << "        </Attribute>\n";
  }
  x << "      </Grid>\n";
}

}  // namespace

std::string traceDocument(const std::string& h5File, const std::vector<TraceSnapshot>& snapshots) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
    << "    <Grid Name=\"traces\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const TraceSnapshot& snapshot : snapshots) grid(x, h5File, snapshot);
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace fracas::interfaces
