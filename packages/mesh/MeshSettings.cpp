#include "fracas/mesh/MeshSettings.hpp"

#include "fracas/Errors.hpp"
#include "fracas/Parameters.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/PointText.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace fracas::mesh {

namespace {

using Teuchos::ParameterList;

// A generated mesh larger than this is almost certainly a unit mistake (km given as m), not a wish.
constexpr double maxTriangles = 1e8;

const std::set<std::string>& parametersUsedBy(const std::string& source) {
  static const std::map<std::string, std::set<std::string>> used = {
      {"generate",
       {"Source", "x min", "x max", "y min", "y max", "Element size", "Fine element size", "Growth distance", "Lines",
        "Realization", "Realization amplitude"}},
      {"structured", {"Source", "x min", "x max", "y min", "y max", "Element size"}},
      {"file", {"Source", "File"}},
  };
  return used.at(source);
}

// A parameter that the chosen Source ignores is a mistake the user would not notice otherwise.
void rejectUnusedParameters(const std::set<std::string>& given, const std::string& source) {
  for (const auto& name : given) {
    if (parametersUsedBy(source).count(name)) continue;
    if (name == "Lines") {
      throw InputError("Scene->Mesh->Lines need Source = generate (Source is '" + source + "')");
    }
    std::string users;
    for (const auto& other : {"generate", "structured", "file"}) {
      if (parametersUsedBy(other).count(name)) users += (users.empty() ? "" : " or ") + std::string(other);
    }
    throw InputError("parameter '" + name + "' in Scene->Mesh is not used with Source = " + source +
                     " (only with Source = " + users + "); remove it");
  }
}

void validateLines(ParameterList& lines) {
  const ParameterList valid = meshLineValidParameters();
  for (auto it = lines.begin(); it != lines.end(); ++it) {
    const std::string& name = lines.name(it);
    const std::string where = "Scene->Mesh->Lines->" + name;
    if (!lines.entry(it).isList()) {
      throw InputError(where + " must be a sublist holding 'Points' = {x0, y0, x1, y1, ...}");
    }
    params::validate(lines.sublist(name), valid, where);
  }
}

Rectangle readRectangle(const ParameterList& list) {
  const Rectangle r{list.get<double>("x min"), list.get<double>("x max"), list.get<double>("y min"),
                    list.get<double>("y max")};
  for (double v : {r.xMin, r.xMax, r.yMin, r.yMax}) {
    if (!std::isfinite(v)) throw InputError("Scene->Mesh: the rectangle's sides must be finite");
  }
  std::ostringstream msg;
  if (!(r.xMax > r.xMin)) msg << "'x max' (" << r.xMax << ") must be greater than 'x min' (" << r.xMin << ")";
  if (!(r.yMax > r.yMin)) msg << "'y max' (" << r.yMax << ") must be greater than 'y min' (" << r.yMin << ")";
  if (!msg.str().empty()) throw InputError("Scene->Mesh: " + msg.str());
  return r;
}

double readPositive(const ParameterList& list, const std::string& name) {
  const double v = list.get<double>(name);
  if (!(v > 0) || !std::isfinite(v)) {
    std::ostringstream msg;
    msg << "parameter '" << name << "' in Scene->Mesh = " << v << " must be positive and finite";
    throw InputError(msg.str());
  }
  return v;
}

Polyline readLine(const std::string& name, const ParameterList& lineList, const Rectangle& domain) {
  const std::string where = "line '" + name + "' (Scene->Mesh->Lines->" + name + ")";
  const auto& values = lineList.get<Teuchos::Array<double>>("Points");
  if (values.size() % 2 != 0) {
    throw InputError(where + ": 'Points' holds " + std::to_string(values.size()) + " numbers; it needs x, y pairs");
  }
  if (values.size() < 4) throw InputError(where + ": 'Points' needs at least 2 points (x0, y0, x1, y1)");
  const double tol = domain.tolerance();
  Polyline line{name, {}};
  for (long i = 0; i + 1 < values.size(); i += 2) {
    Point p{values[i], values[i + 1]};
    const std::string which = "point " + std::to_string(i / 2) + " " + pointText(p) + " of " + where;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) throw InputError(which + " is not finite");
    if (p[0] < domain.xMin - tol || p[0] > domain.xMax + tol || p[1] < domain.yMin - tol || p[1] > domain.yMax + tol) {
      std::ostringstream box;
      box.precision(12);
      box << "[" << domain.xMin << ", " << domain.xMax << "] x [" << domain.yMin << ", " << domain.yMax << "]";
      throw InputError(which + " lies outside the mesh rectangle " + box.str());
    }
    // Within rounding of a side counts as on it: put it exactly there so it splits that side.
    p[0] = std::min(std::max(p[0], domain.xMin), domain.xMax);
    p[1] = std::min(std::max(p[1], domain.yMin), domain.yMax);
    if (!line.points.empty() && std::hypot(p[0] - line.points.back()[0], p[1] - line.points.back()[1]) <= tol) {
      throw InputError(where + ": segment " + std::to_string(line.points.size() - 1) + " from " +
                       pointText(line.points.back()) + " to " + pointText(p) + " has zero length");
    }
    line.points.push_back(p);
  }
  return line;
}

double polylineLength(const Polyline& line) {
  double length = 0;
  for (size_t i = 1; i < line.points.size(); ++i) {
    length += std::hypot(line.points[i][0] - line.points[i - 1][0], line.points[i][1] - line.points[i - 1][1]);
  }
  return length;
}

void rejectHugeMesh(double estimatedTriangles, const std::string& why) {
  if (estimatedTriangles <= maxTriangles) return;
  std::ostringstream msg;
  msg.precision(3);
  msg << "Scene->Mesh would need about " << estimatedTriangles << " triangles (" << why << "); the limit is "
      << maxTriangles << ": check the sizes and their units (metres)";
  throw InputError(msg.str());
}

}  // namespace

std::string validateMeshList(ParameterList& meshList) {
  std::set<std::string> given;
  for (auto it = meshList.begin(); it != meshList.end(); ++it) given.insert(meshList.name(it));
  params::validate(meshList, meshValidParameters(), "Scene->Mesh");
  const std::string source = meshList.get<std::string>("Source");
  rejectUnusedParameters(given, source);
  if (meshList.isSublist("Lines")) validateLines(meshList.sublist("Lines"));
  return source;
}

GenerateSettings readGenerateSettings(const ParameterList& validated) {
  GenerateSettings s;
  s.domain = readRectangle(validated);
  s.elementSize = readPositive(validated, "Element size");
  s.fineSize = validated.get<double>("Fine element size");
  if (s.fineSize == 0) s.fineSize = s.elementSize;
  if (!(s.fineSize <= s.elementSize)) {
    std::ostringstream msg;
    msg << "'Fine element size' (" << s.fineSize << ") must not exceed 'Element size' (" << s.elementSize
        << ") in Scene->Mesh";
    throw InputError(msg.str());
  }
  s.growthDistance = validated.get<double>("Growth distance");
  if (s.growthDistance == 0) s.growthDistance = 3 * s.elementSize;
  if (!std::isfinite(s.growthDistance)) throw InputError("'Growth distance' in Scene->Mesh must be finite");
  s.realization = validated.get<int>("Realization");
  s.realizationAmplitude = validated.get<double>("Realization amplitude");
  if (validated.isSublist("Lines")) {
    const ParameterList& lines = validated.sublist("Lines");
    for (auto it = lines.begin(); it != lines.end(); ++it) {
      s.lines.push_back(readLine(lines.name(it), lines.sublist(lines.name(it)), s.domain));
    }
  }
  // Equilateral triangles of edge h cover sqrt(3)/4 h^2 each; near the lines, a band of half-width
  // Growth distance at no more than the fine size bounds the rest.
  const double perArea = 4 / std::sqrt(3.0);
  double estimate = perArea * s.domain.width() * s.domain.height() / (s.elementSize * s.elementSize);
  for (const auto& line : s.lines) {
    estimate += perArea * polylineLength(line) * 2 * s.growthDistance / (s.fineSize * s.fineSize);
  }
  rejectHugeMesh(estimate, "Element size " + std::to_string(s.elementSize) + " m, Fine element size " +
                               std::to_string(s.fineSize) + " m");
  return s;
}

StructuredSettings readStructuredSettings(const ParameterList& validated) {
  StructuredSettings s;
  s.domain = readRectangle(validated);
  const double h = readPositive(validated, "Element size");
  const auto cells = [h](double length) { return std::max(1.0, std::round(length / h)); };
  const double nx = cells(s.domain.width()), ny = cells(s.domain.height());
  rejectHugeMesh(2 * nx * ny, std::to_string(static_cast<long long>(std::min(nx, 1e18))) + " x " +
                                  std::to_string(static_cast<long long>(std::min(ny, 1e18))) + " cells");
  s.cellsX = static_cast<long long>(nx);
  s.cellsY = static_cast<long long>(ny);
  return s;
}

std::string readMeshFilePath(const ParameterList& validated, const std::string& sceneDirectory) {
  const std::string file = validated.get<std::string>("File");
  if (file.empty()) throw InputError("Scene->Mesh: Source = file needs 'File' (the mesh file's path)");
  std::filesystem::path path(file);
  if (path.is_relative() && !sceneDirectory.empty()) path = std::filesystem::path(sceneDirectory) / path;
  return path.lexically_normal().string();
}

}  // namespace fracas::mesh
