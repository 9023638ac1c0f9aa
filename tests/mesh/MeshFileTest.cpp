// Source = file: a mesh written by gmsh (formats 4.1 and 2.2) and hand-written files read back.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <gmsh.h>
#include <gtest/gtest.h>

#include <fstream>

namespace fracas::test {
namespace {

// What gmsh itself says about the mesh it wrote: the independent expectation.
struct Written {
  size_t triangles = 0, nodes = 0, bottomEdges = 0, faultEdges = 0;
};

// A 2 x 1 rectangle with an embedded fault from (0.5, 0.5) to (1.5, 0.5) and 1-D physical groups.
Written writeRectangleMesh(const std::string& path, double mshVersion) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("roundtrip");
  namespace geo = gmsh::model::geo;
  const int p1 = geo::addPoint(0, 0, 0, 0.2), p2 = geo::addPoint(2, 0, 0, 0.2), p3 = geo::addPoint(2, 1, 0, 0.2),
            p4 = geo::addPoint(0, 1, 0, 0.2), f1 = geo::addPoint(0.5, 0.5, 0, 0.1),
            f2 = geo::addPoint(1.5, 0.5, 0, 0.1);
  const int bottom = geo::addLine(p1, p2), right = geo::addLine(p2, p3), top = geo::addLine(p3, p4),
            left = geo::addLine(p4, p1), faultCurve = geo::addLine(f1, f2);
  const int surface = geo::addPlaneSurface({geo::addCurveLoop({bottom, right, top, left})});
  geo::synchronize();
  gmsh::model::mesh::embed(1, {faultCurve}, 2, surface);
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {bottom}), "bottom side");
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {faultCurve}), "fault");
  gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, {right, top, left}), "rest");
  gmsh::model::setPhysicalName(2, gmsh::model::addPhysicalGroup(2, {surface}), "rock");
  gmsh::model::mesh::generate(2);
  gmsh::option::setNumber("Mesh.MshFileVersion", mshVersion);
  gmsh::write(path);

  // Fresh vectors each time: gmsh 4.8 fills preallocated output vectors instead of replacing them.
  const auto elements = [](int type, int tag, std::vector<std::size_t>& nodes) {
    std::vector<std::size_t> tags;
    gmsh::model::mesh::getElementsByType(type, tags, nodes, tag);
    return tags.size();
  };
  Written w;
  std::vector<std::size_t> nodes, unused1, unused2;
  w.triangles = elements(2, -1, nodes);
  std::sort(nodes.begin(), nodes.end());
  w.nodes = std::unique(nodes.begin(), nodes.end()) - nodes.begin();
  w.bottomEdges = elements(1, bottom, unused1);
  w.faultEdges = elements(1, faultCurve, unused2);
  gmsh::finalize();
  return w;
}

Teuchos::ParameterList fileList(const std::string& file) {
  Teuchos::ParameterList list("Mesh");
  list.set("Source", std::string("file"));
  list.set("File", file);
  return list;
}

void expectRoundTrip(double mshVersion) {
  TempDir dir;
  const Written w = writeRectangleMesh(dir.file("rect.msh"), mshVersion);
  auto list = fileList("rect.msh");  // relative to the scene folder
  const MeshData mesh = buildMesh(list, dir.path());
  EXPECT_EQ(mesh.triangles.size(), w.triangles);
  EXPECT_EQ(mesh.nodes.size(), w.nodes);
  EXPECT_NEAR(totalArea(mesh), 2.0, 1e-12);
  EXPECT_TRUE(allCounterClockwise(mesh));
  EXPECT_TRUE(everyNodeUsed(mesh));
  ASSERT_EQ(mesh.boundaries.count("bottom side"), 1u);
  ASSERT_EQ(mesh.boundaries.count("rest"), 1u);
  ASSERT_EQ(mesh.lines.count("fault"), 1u);
  EXPECT_EQ(mesh.boundaries.at("bottom side").size(), w.bottomEdges);
  EXPECT_EQ(mesh.lines.at("fault").size(), w.faultEdges);
  EXPECT_TRUE(connectedInOrder(mesh.lines.at("fault")));
  EXPECT_TRUE(connectedInOrder(mesh.boundaries.at("rest")));
  EXPECT_NEAR(totalLength(mesh, mesh.lines.at("fault")), 1.0, 1e-12);
  EXPECT_NEAR(totalLength(mesh, mesh.boundaries.at("bottom side")), 2.0, 1e-12);
  EXPECT_NEAR(totalLength(mesh, mesh.boundaries.at("rest")), 4.0, 1e-12);
  for (const auto& e : mesh.lines.at("fault")) {
    EXPECT_NEAR(mesh.nodes[e[0]][1], 0.5, 1e-12);
    EXPECT_EQ(trianglesOnEdge(mesh, e), 2);
  }
}

TEST(MeshFile, RoundTripThroughGmshFormat4) { expectRoundTrip(4.1); }
TEST(MeshFile, RoundTripThroughGmshFormat2) { expectRoundTrip(2.2); }

// A unit square as two triangles, both listed clockwise (as a surface with normal -z gives them), with an
// unnamed physical group 7 on the bottom side and a named one on the diagonal.
const char* clockwiseSquare = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
1
1 8 "diagonal"
$EndPhysicalNames
$Nodes
5
10 0 0 0
20 1 0 0
30 1 1 0
40 0 1 0
50 9 9 0
$EndNodes
$Elements
4
1 1 2 7 1 10 20
2 1 2 8 2 10 30
3 2 2 1 1 10 30 20
4 2 2 1 1 10 40 30
$EndElements
)";

TEST(MeshFile, HandWrittenFileIsFlippedCounterClockwiseAndCompacted) {
  TempDir dir;
  std::ofstream(dir.file("square.msh")) << clockwiseSquare;
  auto list = fileList(dir.file("square.msh"));  // absolute path
  const MeshData mesh = buildMesh(list, "/nonexistent");
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.nodes.size(), 4u) << "node 50 belongs to no triangle";
  EXPECT_TRUE(allCounterClockwise(mesh));
  EXPECT_NEAR(totalArea(mesh), 1.0, 1e-15);
  // Node ids follow the file's node tags: 10, 20, 30, 40 -> 0, 1, 2, 3.
  EXPECT_EQ(mesh.nodes[1], (Point{1.0, 0.0}));
  EXPECT_EQ(mesh.nodes[3], (Point{0.0, 1.0}));
  ASSERT_EQ(mesh.boundaries.count("7"), 1u) << "an unnamed group is named by its number";
  EXPECT_EQ(mesh.boundaries.at("7"), (std::vector<Edge>{{0, 1}}));
  ASSERT_EQ(mesh.lines.count("diagonal"), 1u) << "the diagonal is shared by two triangles";
  EXPECT_EQ(mesh.lines.at("diagonal"), (std::vector<Edge>{{0, 2}}));
}

TEST(MeshFile, QuadrilateralsAreRejected) {
  TempDir dir;
  std::ofstream(dir.file("quad.msh")) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n"
                                         "3 1 1 0\n4 0 1 0\n$EndNodes\n$Elements\n1\n1 3 2 1 1 1 2 3 4\n"
                                         "$EndElements\n";
  auto list = fileList(dir.file("quad.msh"));
  const std::string message = inputErrorMessage([&] { buildMesh(list, ""); });
  EXPECT_NE(message.find("quad.msh"), std::string::npos) << message;
  EXPECT_NE(message.find("3-node triangles"), std::string::npos) << message;
}

}  // namespace
}  // namespace fracas::test
