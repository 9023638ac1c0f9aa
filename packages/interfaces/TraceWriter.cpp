#include "fracas/interfaces/TraceWriter.hpp"

#include "fracas/output/AtomicFile.hpp"
#include "fracas/output/Hdf5Io.hpp"

#include <filesystem>
#include <sstream>

namespace fracas::interfaces {

namespace {

std::string xdmf(size_t n, double time) {
  std::ostringstream x;
  auto item = [&](const std::string& dims, const std::string& type, const std::string& path) {
    x << "        <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type
      << "\" Precision=\"8\" Format=\"HDF\">traces.h5:" << path << "</DataItem>\n";
  };
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n    <Grid Name=\"traces\" GridType=\"Uniform\">\n"
    << "      <Time Value=\"" << time << "\"/>\n"
    << "      <Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << n << "\">\n";
  item(std::to_string(n) + " 2", "Int", "/segments");
  x << "      </Topology>\n      <Geometry GeometryType=\"XY\">\n";
  item(std::to_string(2 * n) + " 2", "Float", "/points");
  x << "      </Geometry>\n";
  for (const char* name : {"weakening_time", "break_time", "damage", "damage_type"}) {
    x << "      <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    item(std::to_string(n) + " 1", "Float", std::string("/") + name);
    x << "      </Attribute>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace

void writeTraces(const std::string& directory, const std::vector<Trace>& traces, double time, long step) {
  const size_t n = traces.size();
  std::vector<double> points, weakening, broken, damage, type;
  std::vector<long long> segments, index;
  for (size_t k = 0; k < n; ++k) {
    const Trace& t = traces[k];
    points.insert(points.end(), {t.from[0], t.from[1], t.to[0], t.to[1]});
    segments.insert(segments.end(), {static_cast<long long>(2 * k), static_cast<long long>(2 * k + 1)});
    index.push_back(t.interface);
    weakening.push_back(t.weakeningTime);
    broken.push_back(t.breakTime);
    damage.push_back(t.damage);
    type.push_back(t.damageType);
  }
  const std::string file = directory + "/traces.h5", temporary = file + ".writing";
  {
    hdf5::File h5(temporary, hdf5::File::Mode::Create);
    const auto& root = h5.root();
    root.setAttribute("time", time);
    root.setAttribute("step", static_cast<long long>(step));
    root.writeMatrix("points", points, 2 * n, 2);
    root.writeMatrix("segments", segments, n, 2);
    root.writeMatrix("interface", index, n, 1);
    root.writeMatrix("weakening_time", weakening, n, 1);
    root.writeMatrix("break_time", broken, n, 1);
    root.writeMatrix("damage", damage, n, 1);
    root.writeMatrix("damage_type", type, n, 1);
    h5.close();
  }
  renameDurably(temporary, file);
  writeFileAtomically(directory + "/traces.xmf", xdmf(n, time));
}

}  // namespace fracas::interfaces
