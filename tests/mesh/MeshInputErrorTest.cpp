// Everything the user can get wrong in Scene->Mesh is an InputError whose message names the cause.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fracas::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string buildError(Teuchos::ParameterList list, const std::string& dir = "") {
  return inputErrorMessage([&] { buildMesh(list, dir); });
}

Teuchos::ParameterList fileList(const std::string& file) {
  Teuchos::ParameterList list("Mesh");
  list.set("Source", std::string("file"));
  list.set("File", file);
  return list;
}

TEST(MeshInputError, MissingFileIsNamed) {
  TempDir dir;
  const std::string message = buildError(fileList("no-such.msh"), dir.path());
  EXPECT_TRUE(contains(message, dir.file("no-such.msh"))) << message;
  EXPECT_TRUE(contains(message, "does not exist")) << message;
}

TEST(MeshInputError, TextThatIsNotAMeshIsRejected) {
  TempDir dir;
  std::ofstream(dir.file("notes.msh")) << "these are my notes, not a mesh\n";
  std::ofstream(dir.file("notes.txt")) << "these are my notes, not a mesh\n";
  for (const std::string name : {"notes.msh", "notes.txt"}) {
    const std::string message = buildError(fileList(dir.file(name)));
    EXPECT_TRUE(contains(message, dir.file(name))) << message;
    EXPECT_TRUE(contains(message, "not a gmsh mesh") || contains(message, "syntax error")) << message;
  }
}

TEST(MeshInputError, FileWithoutTrianglesIsRejected) {
  TempDir dir;
  std::ofstream(dir.file("segment.msh")) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n2 1 0 0\n"
                                            "$EndNodes\n$Elements\n1\n1 1 2 1 1 1 2\n$EndElements\n";
  std::ofstream(dir.file("zero.msh"));
  const std::string lineOnly = buildError(fileList(dir.file("segment.msh")));
  EXPECT_TRUE(contains(lineOnly, "no triangles")) << lineOnly;
  const std::string zero = buildError(fileList(dir.file("zero.msh")));
  EXPECT_TRUE(contains(zero, "is empty")) << zero;
  const std::string folder = buildError(fileList(dir.path()));
  EXPECT_TRUE(contains(folder, "not a regular file")) << folder;
}

TEST(MeshInputError, LineLeavingTheDomainNamesTheLineAndThePoint) {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  addLine(list, "long fault", {{5.0, 5.0}, {12.5, 5.0}});
  const std::string message = buildError(list);
  EXPECT_TRUE(contains(message, "long fault")) << message;
  EXPECT_TRUE(contains(message, "(12.5, 5)")) << message;
  EXPECT_TRUE(contains(message, "outside")) << message;
}

TEST(MeshInputError, UnknownParameterIsNamed) {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  list.set("Element sise", 2.0);
  const std::string message = buildError(list);
  EXPECT_TRUE(contains(message, "Element sise")) << message;
  EXPECT_TRUE(contains(message, "Scene->Mesh")) << message;
  EXPECT_TRUE(contains(message, "Element size")) << "suggests the right name: " << message;
}

TEST(MeshInputError, UnknownParameterInALineIsNamed) {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  addLine(list, "f", {{1.0, 1.0}, {2.0, 2.0}});
  list.sublist("Lines").sublist("f").set("Friction", 0.6);
  const std::string message = buildError(list);
  EXPECT_TRUE(contains(message, "Friction")) << message;
  EXPECT_TRUE(contains(message, "Scene->Mesh->Lines->f")) << message;
}

TEST(MeshInputError, LinesNeedTheGenerator) {
  auto list = rectangleList("structured", 10.0, 10.0, 1.0);
  addLine(list, "f", {{1.0, 1.0}, {2.0, 2.0}});
  const std::string message = buildError(list);
  EXPECT_TRUE(contains(message, "Source = generate")) << message;
}

TEST(MeshInputError, ParameterThatTheSourceIgnoresIsRejected) {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  list.set("File", std::string("mesh.msh"));
  const std::string message = buildError(list);
  EXPECT_TRUE(contains(message, "'File'")) << message;
}

TEST(MeshInputError, BadPolylinesAreRejected) {
  const std::vector<std::pair<std::vector<Point>, std::string>> cases = {
      {{{1.0, 1.0}}, "at least 2 points"},
      {{{1.0, 1.0}, {1.0, 1.0}, {2.0, 2.0}}, "zero length"},
      {{{0.0, 2.0}, {0.0, 6.0}}, "runs along the left side"},
  };
  for (const auto& [points, expected] : cases) {
    auto list = rectangleList("generate", 10.0, 10.0, 1.0);
    addLine(list, "bad", points);
    const std::string message = buildError(list);
    EXPECT_TRUE(contains(message, expected)) << message;
    EXPECT_TRUE(contains(message, "bad")) << message;
  }
  auto odd = rectangleList("generate", 10.0, 10.0, 1.0);
  odd.sublist("Lines").sublist("odd").set("Points", Teuchos::Array<double>(std::vector<double>{1.0, 2.0, 3.0}));
  EXPECT_TRUE(contains(buildError(odd), "x, y pairs"));
}

TEST(MeshInputError, OverlappingLinesAreRejected) {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  addLine(list, "one", {{1.0, 1.0}, {6.0, 1.0}});
  addLine(list, "two", {{4.0, 1.0}, {8.0, 1.0}});
  const std::string message = buildError(list);
  EXPECT_TRUE(contains(message, "overlap")) << message;
  EXPECT_TRUE(contains(message, "'one'") && contains(message, "'two'")) << message;
}

TEST(MeshInputError, InconsistentSizesAreRejected) {
  auto flipped = rectangleList("generate", 10.0, 10.0, 1.0);
  flipped.set("x min", 20.0);
  EXPECT_TRUE(contains(buildError(flipped), "'x max'"));
  auto zero = rectangleList("structured", 10.0, 10.0, 0.0);
  EXPECT_TRUE(contains(buildError(zero), "Element size"));
  auto fine = rectangleList("generate", 10.0, 10.0, 1.0);
  fine.set("Fine element size", 2.0);
  EXPECT_TRUE(contains(buildError(fine), "Fine element size"));
  auto huge = rectangleList("generate", 1e5, 1e5, 1.0);  // km meant, m given
  EXPECT_TRUE(contains(buildError(huge), "triangles"));
  auto negative = rectangleList("generate", 10.0, 10.0, -1.0);
  EXPECT_TRUE(contains(buildError(negative), "Element size"));
}

TEST(MeshInputError, FileSourceNeedsAFile) {
  Teuchos::ParameterList list("Mesh");
  list.set("Source", std::string("file"));
  EXPECT_TRUE(contains(buildError(list), "'File'"));
  list.set("Source", std::string("magic"));
  EXPECT_TRUE(contains(buildError(list), "Source"));
}

}  // namespace
}  // namespace fracas::test
