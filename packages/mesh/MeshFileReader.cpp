#include "fracas/mesh/MeshFileReader.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/EdgePaths.hpp"
#include "fracas/mesh/GmshMesh.hpp"
#include "fracas/mesh/GmshSession.hpp"
#include "fracas/mesh/PointText.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace fracas::mesh {

namespace {

// Gmsh quietly opens a new, empty model for a path that does not exist: check the file ourselves first.
void requireReadableFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(what + " does not exist");
  if (!std::filesystem::is_regular_file(status)) throw InputError(what + " is not a regular file");
  if (!std::ifstream(path)) throw InputError(what + " cannot be opened for reading (check its permissions)");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(what + " is empty");
}

// gmsh hands a .msh file that does not start with '$' to its .geo script parser, which then reports a confusing
// syntax error and, in gmsh 4.8, stays broken for the rest of the process. Catch that case here.
void requireMshHeader(const std::string& path, const std::string& what) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension != ".msh") return;
  std::ifstream in(path, std::ios::binary);
  char first = 0;
  while (in.get(first) && std::isspace(static_cast<unsigned char>(first))) {
  }
  if (first != '$') throw InputError(what + " is not a gmsh mesh: a .msh file starts with '$MeshFormat'");
}

// How many triangles share each edge, to tell the outer boundary (one) from interior lines (two).
class EdgeUse {
 public:
  explicit EdgeUse(const MeshData& mesh) {
    for (const auto& t : mesh.triangles) {
      for (int k = 0; k < 3; ++k) sorted_.push_back(key({t[k], t[(k + 1) % 3]}));
    }
    std::sort(sorted_.begin(), sorted_.end());
  }
  long triangles(const Edge& e) const {
    const auto range = std::equal_range(sorted_.begin(), sorted_.end(), key(e));
    return static_cast<long>(range.second - range.first);
  }

 private:
  static Edge key(const Edge& e) { return {std::min(e[0], e[1]), std::max(e[0], e[1])}; }
  std::vector<Edge> sorted_;
};

void readPhysicalCurves(const GmshMesh& gmshMesh, MeshData& mesh, const std::string& what) {
  const EdgeUse use(mesh);
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) name = std::to_string(tag);
    const std::string group = "physical group '" + name + "' of " + what;
    if (mesh.boundaries.count(name) || mesh.lines.count(name)) {
      throw InputError(what + " has two 1-D physical groups named '" + name + "'");
    }
    std::vector<int> curves;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, curves);
    std::vector<Edge> edges;
    for (int curve : curves) {
      const auto more = gmshMesh.curveEdges(curve);
      edges.insert(edges.end(), more.begin(), more.end());
    }
    if (edges.empty()) throw InputError(group + " has no mesh edges");
    bool allOnBoundary = true;
    for (const auto& e : edges) {
      const long n = use.triangles(e);
      if (n == 0) {
        throw InputError("an edge of " + group + ", from " + pointText(mesh.nodes[e[0]]) + " to " +
                         pointText(mesh.nodes[e[1]]) + ", is not a side of any triangle");
      }
      allOnBoundary &= n == 1;
    }
    if (auto path = pathAlongFirstEdge(edges)) edges = std::move(*path);
    (allOnBoundary ? mesh.boundaries : mesh.lines)[name] = std::move(edges);
  }
}

}  // namespace

MeshData readMeshFile(const std::string& path) {
  const std::string what = "mesh file '" + path + "'";
  requireReadableFile(path, what);
  requireMshHeader(path, what);
  GmshSession gmsh("fracas-file");
  gmsh.run("cannot read " + what, [&] { gmsh::open(path); });
  MeshData result;
  gmsh.run("cannot use " + what, [&] {
    GmshMesh mesh(what);
    readPhysicalCurves(mesh, mesh.data(), what);
    result = std::move(mesh.data());
  });
  return result;
}

}  // namespace fracas::mesh
