#pragma once
// The checked content of Scene->Mesh: validation against meshValidParameters() plus the checks a range cannot
// express (x max > x min, sizes > 0, parameters that only one Source uses, the Lines sublists).
#include <Teuchos_ParameterList.hpp>

#include <array>
#include <string>
#include <vector>

namespace fracas::mesh {

using Point = std::array<double, 2>;

struct Rectangle {
  double xMin, xMax, yMin, yMax;
  double width() const { return xMax - xMin; }
  double height() const { return yMax - yMin; }
  // Length scale for geometric tolerances.
  double tolerance() const { return 1e-9 * (width() > height() ? width() : height()); }
};

struct Polyline {
  std::string name;
  std::vector<Point> points;  // at least 2, no zero-length segment, inside the rectangle
};

struct GenerateSettings {
  Rectangle domain;
  double elementSize;     // far from the lines [m]
  double fineSize;        // on the lines [m]
  double growthDistance;  // distance over which the size grows from fineSize to elementSize [m]
  std::vector<Polyline> lines;
  int realization = 0;                // 0: gmsh's mesh; N > 0: realization N (MeshRealization.hpp)
  double realizationAmplitude = 0.2;  // its largest node offset over the shortest edge at the node
};

struct StructuredSettings {
  Rectangle domain;
  long long cellsX, cellsY;
};

// Validates the whole list (fills defaults, Lines sublists included) and returns its Source.
std::string validateMeshList(Teuchos::ParameterList& meshList);

GenerateSettings readGenerateSettings(const Teuchos::ParameterList& validated);
StructuredSettings readStructuredSettings(const Teuchos::ParameterList& validated);
// The mesh file path, resolved against the scene's directory unless absolute.
std::string readMeshFilePath(const Teuchos::ParameterList& validated, const std::string& sceneDirectory);

}  // namespace fracas::mesh
