#include "fracas/mesh/MeshBuilder.hpp"

#include "fracas/Parameters.hpp"
#include "fracas/mesh/GeneratedMesh.hpp"
#include "fracas/mesh/MeshFileReader.hpp"
#include "fracas/mesh/MeshOrder.hpp"
#include "fracas/mesh/MeshRealization.hpp"
#include "fracas/mesh/MeshQuality.hpp"
#include "fracas/mesh/MeshSettings.hpp"
#include "fracas/mesh/StructuredMesh.hpp"

namespace fracas {

Teuchos::ParameterList meshValidParameters() {
  Teuchos::ParameterList valid("Mesh");
  params::addString(valid, "Source", "generate",
                    "where the mesh comes from: 'generate' (gmsh, unstructured, refined along Lines), "
                    "'structured' (regular grid of right triangles) or 'file' (any mesh file gmsh reads)",
                    {"generate", "structured", "file"});
  params::addDouble(valid, "x min", 0.0, "m", "left side of the rectangle (generate, structured)");
  params::addDouble(valid, "x max", 1.0, "m", "right side of the rectangle, > x min (generate, structured)");
  params::addDouble(valid, "y min", 0.0, "m", "bottom side of the rectangle (generate, structured)");
  params::addDouble(valid, "y max", 1.0, "m", "top side of the rectangle, > y min (generate, structured)");
  params::addDouble(valid, "Element size", 0.1, "m",
                    "edge length far from the lines (generate); cell size of the grid, rounded so that a whole "
                    "number of cells fits each side (structured); > 0",
                    0.0);
  params::addDouble(valid, "Fine element size", 0.0, "m",
                    "edge length on the lines, <= Element size; 0 means Element size (generate)", 0.0);
  params::addDouble(valid, "Growth distance", 0.0, "m",
                    "distance from the lines over which the edge length grows linearly from Fine element size "
                    "to Element size; 0 means 3 x Element size; steeper grading gives poorer triangles (generate)",
                    0.0);
  params::addInt(valid, "Realization", 0,
                 "0: the mesh as gmsh makes it; N > 0: realization N, a statistically equivalent mesh whose nodes "
                 "off the boundaries and lines move by random offsets (seed N) of up to Realization amplitude x "
                 "their shortest edge, so the faults and boundaries stay exactly where they were (generate)",
                 0);
  params::addDouble(valid, "Realization amplitude", 0.2, "-",
                    "largest offset of a realization's nodes, as a fraction of their shortest edge (generate)", 0.0,
                    0.4);
  params::addString(valid, "File", "",
                    "mesh file (any format gmsh reads, e.g. .msh 2 or 4), relative to the scene file's folder "
                    "unless absolute; its 2-D elements must be 3-node triangles, its 1-D physical groups become "
                    "boundaries (if on the outer boundary) or lines (file)");
  params::addSublist(valid, "Lines",
                     "embedded polylines the mesh edges follow exactly (generate): one sublist per line, named "
                     "after it, holding 'Points' = {x0, y0, x1, y1, ...} [m], at least 2 points; checked by the "
                     "mesh package");
  return valid;
}

Teuchos::ParameterList meshLineValidParameters() {
  Teuchos::ParameterList valid("Line");
  params::addDoubleArray(valid, "Points", "m",
                         "x0, y0, x1, y1, ...: the polyline's points in order, at least 2, inside the rectangle "
                         "(touching its sides is allowed)");
  return valid;
}

MeshData buildMesh(Teuchos::ParameterList& meshList, const std::string& sceneDirectory) {
  const std::string source = mesh::validateMeshList(meshList);
  MeshData result;
  if (source == "generate") {
    const mesh::GenerateSettings settings = mesh::readGenerateSettings(meshList);
    result = mesh::generateMesh(settings);
    if (settings.realization > 0) perturbFreeNodes(result, settings.realization, settings.realizationAmplitude);
    // gmsh's element order wanders over the domain; a mesh file keeps the user's numbering.
    orderElementsAlongCurve(result);
  } else if (source == "structured") {
    result = mesh::structuredMesh(mesh::readStructuredSettings(meshList));
  } else {
    result = mesh::readMeshFile(mesh::readMeshFilePath(meshList, sceneDirectory));
  }
  checkMesh(result);
  return result;
}

}  // namespace fracas
