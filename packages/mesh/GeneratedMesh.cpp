#include "fracas/mesh/GeneratedMesh.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/EdgePaths.hpp"
#include "fracas/mesh/GmshMesh.hpp"
#include "fracas/mesh/GmshSession.hpp"
#include "fracas/mesh/LineArrangement.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace fracas::mesh {

namespace {

namespace geo = gmsh::model::geo;

// The gmsh geometry built from an arrangement: a tag per point and per piece (a pair of point indices).
struct Geometry {
  std::vector<int> pointTags;
  std::map<std::pair<int, int>, int> pieceTags;  // (from, to) in the direction the curve was created
  std::vector<int> lineCurves;                   // every piece of every line
  int surface = 0;
};

int addPiece(Geometry& g, int from, int to) {
  const int tag = geo::addLine(g.pointTags[from], g.pointTags[to]);
  g.pieceTags[{from, to}] = tag;
  return tag;
}

Geometry buildGeometry(const Arrangement& a, double elementSize) {
  Geometry g;
  for (const Point& p : a.points) g.pointTags.push_back(geo::addPoint(p[0], p[1], 0.0, elementSize));
  // The outer loop runs counter-clockwise, so the surface's normal is +z and its triangles counter-clockwise.
  std::vector<int> loop;
  for (int side = 0; side < 4; ++side) {
    std::vector<int> path = a.sidePaths[side];
    if (side == top || side == left) std::reverse(path.begin(), path.end());
    for (size_t k = 0; k + 1 < path.size(); ++k) loop.push_back(addPiece(g, path[k], path[k + 1]));
  }
  g.surface = geo::addPlaneSurface({geo::addCurveLoop(loop)});
  for (const auto& path : a.linePaths) {
    for (size_t k = 0; k + 1 < path.size(); ++k) g.lineCurves.push_back(addPiece(g, path[k], path[k + 1]));
  }
  geo::synchronize();
  if (!g.lineCurves.empty()) gmsh::model::mesh::embed(1, g.lineCurves, 2, g.surface);
  return g;
}

// Distance to the lines, as gmsh measures it: to sample points on the curves, which must lie well within the
// fine size. gmsh samples every curve of a Distance field equally often, so curves are grouped by the
// sampling they need (powers of two) lest one long curve make every short one expensive.
int distanceToLinesField(const GenerateSettings& s, const Geometry& g, const Arrangement& a) {
  namespace field = gmsh::model::mesh::field;
  std::map<double, std::vector<double>> curvesBySampling;
  size_t curve = 0;
  for (const auto& path : a.linePaths) {
    for (size_t k = 0; k + 1 < path.size(); ++k, ++curve) {
      const Point &p = a.points[path[k]], &q = a.points[path[k + 1]];
      const double needed = 4 * std::hypot(q[0] - p[0], q[1] - p[1]) / s.fineSize + 2;
      curvesBySampling[std::exp2(std::ceil(std::log2(std::max(needed, 16.0))))].push_back(g.lineCurves[curve]);
    }
  }
  std::vector<double> fields;
  for (const auto& [samples, curves] : curvesBySampling) {
    const int distance = field::add("Distance");
    field::setNumbers(distance, "CurvesList", curves);
    field::setNumber(distance, "NumPointsPerCurve", samples);
    fields.push_back(distance);
  }
  if (fields.size() == 1) return static_cast<int>(fields.front());
  const int nearest = field::add("Min");
  field::setNumbers(nearest, "FieldsList", fields);
  return nearest;
}

// Size = fine size on the lines, growing linearly to the element size at the growth distance.
void setSizeField(const GenerateSettings& s, const Geometry& g, const Arrangement& a) {
  gmsh::option::setNumber("Mesh.MeshSizeMin", s.fineSize);
  gmsh::option::setNumber("Mesh.MeshSizeMax", s.elementSize);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  if (g.lineCurves.empty()) return;  // MeshSizeMax alone gives the uniform size
  namespace field = gmsh::model::mesh::field;
  const int threshold = field::add("Threshold");
  field::setNumber(threshold, "InField", distanceToLinesField(s, g, a));
  field::setNumber(threshold, "SizeMin", s.fineSize);
  field::setNumber(threshold, "SizeMax", s.elementSize);
  field::setNumber(threshold, "DistMin", 0);
  field::setNumber(threshold, "DistMax", s.growthDistance);
  field::setAsBackgroundMesh(threshold);
}

void setDeterministicMeshing() {
  gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay: good quality triangles
  gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
  gmsh::option::setNumber("Mesh.RandomSeed", 1);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::option::setNumber("Mesh.RecombineAll", 0);
}

// The mesh edges of a path of pieces, in path order and oriented along it.
std::vector<Edge> edgesAlong(const std::vector<int>& path, const Geometry& g, const GmshMesh& mesh,
                             const std::string& name) {
  std::vector<Edge> result;
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    auto tag = g.pieceTags.find({path[k], path[k + 1]});
    if (tag == g.pieceTags.end()) tag = g.pieceTags.find({path[k + 1], path[k]});
    const long long start = mesh.pointNode(g.pointTags[path[k]]);
    const long long end = mesh.pointNode(g.pointTags[path[k + 1]]);
    const auto piece = pathFrom(mesh.curveEdges(tag->second), start);
    if (!piece || piece->back()[1] != end) {
      throw RunError("internal error: gmsh's edges along '" + name + "' do not form a path");
    }
    result.insert(result.end(), piece->begin(), piece->end());
  }
  return result;
}

}  // namespace

MeshData generateMesh(const GenerateSettings& s) {
  const Arrangement arrangement = arrangeLines(s.domain, s.lines);
  GmshSession gmsh("fracas-generated");
  Geometry geometry;
  gmsh.run("building the mesh geometry", [&] {
    geometry = buildGeometry(arrangement, s.elementSize);
    setSizeField(s, geometry, arrangement);
    setDeterministicMeshing();
  });
  gmsh.run("meshing the rectangle", [&] { gmsh::model::mesh::generate(2); });
  MeshData result;
  gmsh.run("reading the generated mesh", [&] {
    GmshMesh mesh("the generated mesh");
    for (int side = 0; side < 4; ++side) {
      mesh.data().boundaries[sideName(side)] = edgesAlong(arrangement.sidePaths[side], geometry, mesh, sideName(side));
    }
    for (size_t l = 0; l < s.lines.size(); ++l) {
      mesh.data().lines[s.lines[l].name] = edgesAlong(arrangement.linePaths[l], geometry, mesh, s.lines[l].name);
    }
    result = std::move(mesh.data());
  });
  return result;
}

}  // namespace fracas::mesh
