#include "fracas/mesh/DamageZoneSplit.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/MeshTopology.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace fracas {

namespace {

using mesh::hasSide;
using mesh::sorted;
using mesh::Triangle;

// One side of one triangle: its undirected key and where it sits (side `corner` runs corner -> corner + 1).
struct Side {
  Edge key;
  long long triangle;
  int corner;
};

// Every side of every triangle, grouped by key and, within a key, by increasing triangle: a sorted vector rather
// than a hash map, so that the order (and the numbering built from it) does not depend on hashing.
std::vector<Side> sidesOf(const std::vector<Triangle>& triangles) {
  std::vector<Side> sides;
  sides.reserve(3 * triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      sides.push_back({sorted(triangles[t][k], triangles[t][(k + 1) % 3]), static_cast<long long>(t), k});
    }
  }
  std::sort(sides.begin(), sides.end(),
            [](const Side& a, const Side& b) { return std::tie(a.key, a.triangle) < std::tie(b.key, b.triangle); });
  return sides;
}

// The sides with key sorted(a, b): the triangles holding edge (a, b).
std::pair<std::vector<Side>::const_iterator, std::vector<Side>::const_iterator> sidesOn(const std::vector<Side>& sides,
                                                                                       const Edge& e) {
  const Edge key = sorted(e[0], e[1]);
  return std::equal_range(sides.begin(), sides.end(), Side{key, 0, 0},
                          [](const Side& a, const Side& b) { return a.key < b.key; });
}

// The new id, in triangle t, of the original node n (corners keep their positions in the split).
long long idIn(const Triangle& before, const Triangle& after, long long n) {
  for (int k = 0; k < 3; ++k) {
    if (before[k] == n) return after[k];
  }
  throw std::logic_error("splitDamageZone: node not in triangle");
}

double distanceToSegment(double x, double y, const std::array<double, 4>& s) {
  const double dx = s[2] - s[0], dy = s[3] - s[1], length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((x - s[0]) * dx + (y - s[1]) * dy) / length2 : 0;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(x - (s[0] + t * dx), y - (s[1] + t * dy));
}

// The segments binned in a uniform grid: each segment is listed in every cell its box, grown by the half-width,
// touches, so a point needs only the segments of its own cell. Cells at least as large as a segment and as the
// band keep that to a few cells per segment.
struct SegmentGrid {
  double halfWidth, cell;
  std::vector<std::array<double, 4>> segments;  // x0, y0, x1, y1
  std::map<std::pair<long long, long long>, std::vector<size_t>> cells;

  long long index(double v) const { return static_cast<long long>(std::floor(v / cell)); }
};

}  // namespace

DamageZone splitDamageZone(MeshData& mesh, const std::function<bool(double x, double y)>& inZone) {
  if (!mesh.tiedNodes.empty()) {
    throw std::logic_error("splitDamageZone must run before any fault split (the mesh already has tied nodes)");
  }
  const std::vector<Triangle> before = mesh.triangles;
  const size_t triangleCount = before.size();

  DamageZone zone;
  zone.inside.resize(triangleCount, 0);
  for (size_t t = 0; t < triangleCount; ++t) {
    const auto c = centroid(mesh, t);
    zone.inside[t] = inZone(c[0], c[1]) ? 1 : 0;
  }

  // Everything below is decided on the unchanged mesh, then applied.
  const std::vector<Side> sides = sidesOf(before);

  // Boundary and line edges remember the triangle whose ids they take: a boundary edge has one; a line edge takes
  // the one on its left (holding the directed side e[0] -> e[1]), or the only one where the line runs along the
  // outer boundary with the domain on its right.
  struct Follow {
    Edge* edge;
    long long triangle;
  };
  std::vector<Follow> follows;
  const auto follow = [&](std::vector<Edge>& set, const std::string& what, bool leftSide) {
    for (Edge& e : set) {
      const auto [first, last] = sidesOn(sides, e);
      if (first == last) {
        throw InputError("cannot split the damage zone: an edge of " + what + " is not a side of any triangle");
      }
      long long t = first->triangle;
      for (auto it = first; leftSide && it != last; ++it) {
        if (hasSide(before[it->triangle], e[0], e[1])) t = it->triangle;
      }
      follows.push_back({&e, t});
    }
  };
  for (auto& [name, set] : mesh.boundaries) follow(set, "boundary '" + name + "'", false);
  for (auto& [name, set] : mesh.lines) follow(set, "line '" + name + "'", true);

  // The line each edge lies on; map order makes the first name win where lines overlap.
  std::map<Edge, const std::string*> lineOf;
  for (const auto& [name, set] : mesh.lines) {
    for (const Edge& e : set) lineOf.emplace(sorted(e[0], e[1]), &name);
  }

  // New ids: a node already used (by any outside triangle, or by an earlier inside one) gets a copy for this
  // inside triangle; otherwise this triangle takes the original id.
  std::vector<char> used(mesh.nodes.size(), 0);
  for (size_t t = 0; t < triangleCount; ++t) {
    if (zone.inside[t]) continue;
    for (long long n : before[t]) used[n] = 1;
  }
  for (size_t t = 0; t < triangleCount; ++t) {
    if (!zone.inside[t]) continue;
    for (long long& n : mesh.triangles[t]) {
      if (!used[n]) {
        used[n] = 1;
        continue;
      }
      const std::array<double, 2> xy = mesh.nodes[n];
      n = static_cast<long long>(mesh.nodes.size());
      mesh.nodes.push_back(xy);
    }
  }
  const std::vector<Triangle>& after = mesh.triangles;

  // An interface for every side held by two triangles, one of them inside; A is the lower triangle index.
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    if (j - i > 2) {
      throw InputError("cannot split the damage zone: an edge is a side of more than two triangles");
    }
    if (j - i == 2) {
      const Side& a = sides[i];
      const long long b = sides[i + 1].triangle;
      if (zone.inside[a.triangle] || zone.inside[b]) {
        const long long p = before[a.triangle][a.corner], q = before[a.triangle][(a.corner + 1) % 3];
        InterfaceEdge edge{a.triangle, b, {idIn(before[a.triangle], after[a.triangle], p),
                                           idIn(before[a.triangle], after[a.triangle], q)},
                           {idIn(before[b], after[b], p), idIn(before[b], after[b], q)}, ""};
        const auto line = lineOf.find(a.key);
        if (line != lineOf.end()) edge.line = *line->second;
        zone.interfaces.push_back(std::move(edge));
      }
    }
    i = j;
  }
  std::sort(zone.interfaces.begin(), zone.interfaces.end(), [](const InterfaceEdge& x, const InterfaceEdge& y) {
    return std::tie(x.elementA, x.elementB) < std::tie(y.elementA, y.elementB);
  });

  for (const Follow& f : follows) {
    for (long long& n : *f.edge) n = idIn(before[f.triangle], after[f.triangle], n);
  }
  return zone;
}

std::function<bool(double, double)> bandAroundLines(const MeshData& mesh, const std::vector<std::string>& lines,
                                                    double halfWidth) {
  if (!(halfWidth >= 0) || !std::isfinite(halfWidth)) {
    throw InputError("the damage zone's half-width must be a finite number >= 0");
  }
  auto grid = std::make_shared<SegmentGrid>();
  grid->halfWidth = halfWidth;
  double longest = 0;
  for (const std::string& name : lines) {
    const auto found = mesh.lines.find(name);
    if (found == mesh.lines.end()) {
      throw InputError("the damage zone is a band around line '" + name + "', but the mesh has no such line");
    }
    for (const Edge& e : found->second) {
      const auto &p = mesh.nodes.at(e[0]), &q = mesh.nodes.at(e[1]);
      grid->segments.push_back({p[0], p[1], q[0], q[1]});
      longest = std::max(longest, std::hypot(q[0] - p[0], q[1] - p[1]));
    }
  }
  grid->cell = std::max(2 * halfWidth, longest);
  if (!(grid->cell > 0)) grid->cell = 1;  // only degenerate segments and no width: any cell size works
  const double grow = halfWidth + 1e-9 * grid->cell;  // a point at distance exactly halfWidth is still listed
  for (size_t s = 0; s < grid->segments.size(); ++s) {
    const auto& g = grid->segments[s];
    const long long i0 = grid->index(std::min(g[0], g[2]) - grow), i1 = grid->index(std::max(g[0], g[2]) + grow);
    const long long j0 = grid->index(std::min(g[1], g[3]) - grow), j1 = grid->index(std::max(g[1], g[3]) + grow);
    for (long long i = i0; i <= i1; ++i) {
      for (long long j = j0; j <= j1; ++j) grid->cells[{i, j}].push_back(s);
    }
  }
  return [grid](double x, double y) {
    const auto found = grid->cells.find({grid->index(x), grid->index(y)});
    if (found == grid->cells.end()) return false;
    for (size_t s : found->second) {
      if (distanceToSegment(x, y, grid->segments[s]) <= grid->halfWidth) return true;
    }
    return false;
  };
}

std::function<bool(double, double)> insidePolygon(const std::vector<std::array<double, 2>>& polygon) {
  if (polygon.size() < 3) throw InputError("a damage-zone polygon needs at least 3 vertices");
  return [polygon](double x, double y) {
    // Count crossings of the ray to +x; an edge counts when it spans y half-open, so a vertex is counted once.
    bool inside = false;
    for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
      const auto &a = polygon[i], &b = polygon[j];
      if ((a[1] > y) != (b[1] > y) && x < a[0] + (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1])) inside = !inside;
    }
    return inside;
  };
}

}  // namespace fracas
