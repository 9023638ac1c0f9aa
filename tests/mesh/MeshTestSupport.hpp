#pragma once
// Small geometric facts the mesh tests check against, computed here independently of the mesh package.
#include "fracas/Errors.hpp"
#include "fracas/MeshData.hpp"

#include <Teuchos_ParameterList.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace fracas::test {

using Point = std::array<double, 2>;

inline double signedArea(const MeshData& m, const std::array<long long, 3>& t) {
  const auto &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]];
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

inline double totalArea(const MeshData& m) {
  double sum = 0;
  for (const auto& t : m.triangles) sum += signedArea(m, t);
  return sum;
}

inline bool allCounterClockwise(const MeshData& m) {
  for (const auto& t : m.triangles) {
    if (!(signedArea(m, t) > 0)) return false;
  }
  return true;
}

inline double distance(const Point& p, const Point& q) { return std::hypot(p[0] - q[0], p[1] - q[1]); }

inline double edgeLength(const MeshData& m, const Edge& e) { return distance(m.nodes[e[0]], m.nodes[e[1]]); }

inline double totalLength(const MeshData& m, const std::vector<Edge>& edges) {
  double sum = 0;
  for (const auto& e : edges) sum += edgeLength(m, e);
  return sum;
}

inline double polylineLength(const std::vector<Point>& points) {
  double sum = 0;
  for (size_t i = 1; i < points.size(); ++i) sum += distance(points[i - 1], points[i]);
  return sum;
}

inline double distanceToSegment(const Point& p, const Point& a, const Point& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  double t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy);
  t = std::max(0.0, std::min(1.0, t));
  return distance(p, {a[0] + t * dx, a[1] + t * dy});
}

inline double distanceToPolyline(const Point& p, const std::vector<Point>& points) {
  double best = INFINITY;
  for (size_t i = 1; i < points.size(); ++i) best = std::min(best, distanceToSegment(p, points[i - 1], points[i]));
  return best;
}

// Consecutive edges share a node: edge i ends where edge i + 1 starts.
inline bool connectedInOrder(const std::vector<Edge>& edges) {
  for (size_t i = 1; i < edges.size(); ++i) {
    if (edges[i - 1][1] != edges[i][0]) return false;
  }
  return !edges.empty();
}

inline bool everyNodeUsed(const MeshData& m) {
  std::vector<bool> used(m.nodes.size(), false);
  for (const auto& t : m.triangles) {
    for (long long n : t) used.at(n) = true;
  }
  for (bool u : used) {
    if (!u) return false;
  }
  return true;
}

// How many triangles have edge e as a side.
inline int trianglesOnEdge(const MeshData& m, const Edge& e) {
  int n = 0;
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) {
      const long long a = t[k], b = t[(k + 1) % 3];
      if ((a == e[0] && b == e[1]) || (a == e[1] && b == e[0])) ++n;
    }
  }
  return n;
}

inline Teuchos::ParameterList rectangleList(const std::string& source, double xMax, double yMax, double size) {
  Teuchos::ParameterList list("Mesh");
  list.set("Source", source);
  list.set("x min", 0.0);
  list.set("x max", xMax);
  list.set("y min", 0.0);
  list.set("y max", yMax);
  list.set("Element size", size);
  return list;
}

inline void addLine(Teuchos::ParameterList& meshList, const std::string& name, const std::vector<Point>& points) {
  Teuchos::Array<double> xy;
  for (const auto& p : points) {
    xy.push_back(p[0]);
    xy.push_back(p[1]);
  }
  meshList.sublist("Lines").sublist(name).set("Points", xy);
}

// The message of the InputError that `run` throws ("" and a test failure if it throws none).
inline std::string inputErrorMessage(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, got none";
  return "";
}

// A fresh folder under /tmp, removed at the end of the test; unique per process, so ranks do not collide.
class TempDir {
 public:
  TempDir() {
    std::string pattern = "/tmp/fracas-mesh-test-XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace fracas::test
