#include "fracas/mesh/GmshMesh.hpp"

#include "fracas/Errors.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>

namespace fracas::mesh {

namespace {

constexpr int gmshLine2 = 1, gmshTriangle3 = 2;

std::string elementTypeName(int type) {
  std::string name;
  int dim = 0, order = 0, numNodes = 0, numPrimary = 0;
  std::vector<double> localCoords;
  gmsh::model::mesh::getElementProperties(type, name, dim, order, numNodes, localCoords, numPrimary);
  return name;
}

struct SurfaceTriangles {
  int surface;
  std::vector<std::size_t> nodeTags;  // 3 per triangle
};

std::vector<SurfaceTriangles> readTriangles(const std::string& what) {
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  for (const auto& [dim, tag] : volumes) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elements, nodes;
    gmsh::model::mesh::getElements(types, elements, nodes, dim, tag);
    if (!types.empty()) throw InputError(what + " holds 3-D elements; Fracas meshes are 2-D");
  }
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::vector<SurfaceTriangles> result;
  for (const auto& [dim, tag] : surfaces) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> elements, nodes;
    gmsh::model::mesh::getElements(types, elements, nodes, dim, tag);
    for (size_t k = 0; k < types.size(); ++k) {
      if (types[k] != gmshTriangle3) {
        throw InputError(what + " holds " + std::to_string(elements[k].size()) + " 2-D elements of type '" +
                         elementTypeName(types[k]) + "' (surface " + std::to_string(tag) +
                         "); only 3-node triangles are supported");
      }
      result.push_back({tag, std::move(nodes[k])});
    }
  }
  return result;
}

double signedDoubleArea(const MeshData& m, const std::array<long long, 3>& t) {
  const auto &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

}  // namespace

GmshMesh::GmshMesh(const std::string& what) : what_(what) {
  const auto surfaces = readTriangles(what);
  std::vector<std::size_t> used;
  for (const auto& s : surfaces) used.insert(used.end(), s.nodeTags.begin(), s.nodeTags.end());
  if (used.empty()) {
    throw InputError(what + " holds no triangles (a .geo geometry must be meshed first, e.g. gmsh -2)");
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());

  std::vector<std::size_t> tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(tags, coords, parametric, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> position;
  position.reserve(tags.size());
  for (size_t i = 0; i < tags.size(); ++i) position[tags[i]] = i;

  mesh_.nodes.reserve(used.size());
  ids_.reserve(used.size());
  std::vector<double> z;
  z.reserve(used.size());
  for (std::size_t tag : used) {
    const auto at = position.find(tag);
    if (at == position.end()) {
      throw InputError(what + ": a triangle uses node " + std::to_string(tag) + ", which is not defined");
    }
    ids_[tag] = static_cast<long long>(mesh_.nodes.size());
    mesh_.nodes.push_back({coords[3 * at->second], coords[3 * at->second + 1]});
    z.push_back(coords[3 * at->second + 2]);
  }
  // The mesh must lie in a plane z = constant: we drop z.
  double extent = 0;
  for (const auto& p : mesh_.nodes) extent = std::max({extent, std::abs(p[0]), std::abs(p[1])});
  const auto [zLow, zHigh] = std::minmax_element(z.begin(), z.end());
  if (*zHigh - *zLow > 1e-9 * std::max(extent, 1e-300)) {
    throw InputError(what + " is not flat: its nodes span z = " + std::to_string(*zLow) + " to " +
                     std::to_string(*zHigh) + "; a 2-D mesh must lie in the x-y plane");
  }

  for (const auto& s : surfaces) {
    const size_t first = mesh_.triangles.size();
    for (size_t i = 0; i + 2 < s.nodeTags.size(); i += 3) {
      const std::string where = "triangle on surface " + std::to_string(s.surface);
      mesh_.triangles.push_back(
          {nodeId(s.nodeTags[i], where), nodeId(s.nodeTags[i + 1], where), nodeId(s.nodeTags[i + 2], where)});
    }
    // A surface whose normal is -z gives clockwise triangles, all of them: turn it over.
    bool anyCounterClockwise = false, anyClockwise = false;
    for (size_t t = first; t < mesh_.triangles.size(); ++t) {
      const double a = signedDoubleArea(mesh_, mesh_.triangles[t]);
      anyCounterClockwise |= a > 0;
      anyClockwise |= a < 0;
    }
    if (anyClockwise && !anyCounterClockwise) {
      for (size_t t = first; t < mesh_.triangles.size(); ++t) std::swap(mesh_.triangles[t][1], mesh_.triangles[t][2]);
    }
  }
}

long long GmshMesh::nodeId(std::size_t gmshTag, const std::string& where) const {
  const auto at = ids_.find(gmshTag);
  if (at == ids_.end()) {
    throw InputError(what_ + ": node " + std::to_string(gmshTag) + " of a " + where + " is not a node of any triangle");
  }
  return at->second;
}

std::vector<Edge> GmshMesh::curveEdges(int curveTag) const {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> elements, nodes;
  gmsh::model::mesh::getElements(types, elements, nodes, 1, curveTag);
  std::vector<Edge> edges;
  const std::string where = "line element on curve " + std::to_string(curveTag);
  for (size_t k = 0; k < types.size(); ++k) {
    if (types[k] != gmshLine2) {
      throw InputError(what_ + " holds 1-D elements of type '" + elementTypeName(types[k]) + "' (curve " +
                       std::to_string(curveTag) + "); only 2-node lines are supported");
    }
    for (size_t i = 0; i + 1 < nodes[k].size(); i += 2) {
      edges.push_back({nodeId(nodes[k][i], where), nodeId(nodes[k][i + 1], where)});
    }
  }
  return edges;
}

long long GmshMesh::pointNode(int pointTag) const {
  std::vector<std::size_t> tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(tags, coords, parametric, 0, pointTag, false, false);
  if (tags.size() != 1) throw RunError("internal error: gmsh point " + std::to_string(pointTag) + " has no node");
  return nodeId(tags[0], "geometry point");
}

}  // namespace fracas::mesh
