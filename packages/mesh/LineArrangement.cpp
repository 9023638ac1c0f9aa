#include "fracas/mesh/LineArrangement.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/PointText.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace fracas::mesh {

namespace {

struct Segment {
  int line, index;
  Point a, b;
};

// Where a segment is cut: its parameter t in [0, 1] and the point there.
struct Cut {
  double t;
  int point;
  bool operator<(const Cut& o) const { return t < o.t || (t == o.t && point < o.point); }
};

Point minus(const Point& p, const Point& q) { return {p[0] - q[0], p[1] - q[1]}; }
double cross(const Point& u, const Point& v) { return u[0] * v[1] - u[1] * v[0]; }
double dot(const Point& u, const Point& v) { return u[0] * v[0] + u[1] * v[1]; }
double norm(const Point& u) { return std::hypot(u[0], u[1]); }

// Points closer than the tolerance are one point: that is how lines meet each other and the sides.
class PointSet {
 public:
  explicit PointSet(double tolerance) : tolerance_(tolerance) {}
  int add(const Point& p) {
    for (size_t i = 0; i < points_.size(); ++i) {
      if (norm(minus(points_[i], p)) <= tolerance_) return static_cast<int>(i);
    }
    points_.push_back(p);
    return static_cast<int>(points_.size() - 1);
  }
  std::vector<Point> take() { return std::move(points_); }

 private:
  double tolerance_;
  std::vector<Point> points_;
};

std::string segmentText(const Segment& s, const std::vector<Polyline>& lines) {
  return "segment " + std::to_string(s.index) + " of line '" + lines[s.line].name + "' (" + pointText(s.a) + " to " +
         pointText(s.b) + ")";
}

// Adds the cuts where segments p and q touch or cross; rejects collinear overlaps.
void cutAtIntersection(const Segment& p, const Segment& q, int ip, int iq, double tol, PointSet& points,
                       std::vector<std::vector<Cut>>& cuts, const std::vector<Polyline>& lines) {
  const Point dp = minus(p.b, p.a), dq = minus(q.b, q.a);
  const double lp = norm(dp), lq = norm(dq);
  const double denom = cross(dp, dq);
  const Point offset = minus(q.a, p.a);
  if (std::abs(denom) <= 1e-12 * lp * lq) {
    if (std::abs(cross(offset, dp)) / lp > tol) return;  // parallel, apart
    const double t0 = dot(offset, dp) / (lp * lp), t1 = dot(minus(q.b, p.a), dp) / (lp * lp);
    const double overlap = (std::min(1.0, std::max(t0, t1)) - std::max(0.0, std::min(t0, t1))) * lp;
    if (overlap > tol) {
      throw InputError("lines may not overlap: " + segmentText(p, lines) + " and " + segmentText(q, lines) +
                       " run along each other");
    }
    return;  // collinear, touching at most at shared end points, which the point set already merges
  }
  const double t = cross(offset, dq) / denom, u = cross(offset, dp) / denom;
  const double et = tol / lp, eu = tol / lq;
  if (t < -et || t > 1 + et || u < -eu || u > 1 + eu) return;
  // Prefer an existing end point to a computed intersection: it is exact.
  const Point at = u <= eu       ? q.a
                   : u >= 1 - eu ? q.b
                   : t <= et     ? p.a
                   : t >= 1 - et ? p.b
                                 : Point{p.a[0] + t * dp[0], p.a[1] + t * dp[1]};
  const int point = points.add(at);
  cuts[ip].push_back({std::clamp(t, 0.0, 1.0), point});
  cuts[iq].push_back({std::clamp(u, 0.0, 1.0), point});
}

bool onSide(const Point& p, int side, const Rectangle& d, double tol) {
  switch (side) {
    case bottom: return std::abs(p[1] - d.yMin) <= tol;
    case right: return std::abs(p[0] - d.xMax) <= tol;
    case top: return std::abs(p[1] - d.yMax) <= tol;
    default: return std::abs(p[0] - d.xMin) <= tol;
  }
}

void rejectPiecesAlongSides(const Arrangement& a, const Rectangle& domain, double tol,
                            const std::vector<Polyline>& lines) {
  for (size_t l = 0; l < a.linePaths.size(); ++l) {
    const auto& path = a.linePaths[l];
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const Point &p = a.points[path[k]], &q = a.points[path[k + 1]];
      for (int side = 0; side < 4; ++side) {
        if (onSide(p, side, domain, tol) && onSide(q, side, domain, tol)) {
          throw InputError("line '" + lines[l].name + "' runs along the " + sideName(side) +
                           " side of the mesh rectangle from " + pointText(p) + " to " + pointText(q) +
                           "; lines may touch the sides but not follow them");
        }
      }
    }
  }
}

}  // namespace

Arrangement arrangeLines(const Rectangle& domain, const std::vector<Polyline>& lines) {
  const double tol = domain.tolerance();
  PointSet points(tol);
  for (const Point& corner : {Point{domain.xMin, domain.yMin}, Point{domain.xMax, domain.yMin},
                              Point{domain.xMax, domain.yMax}, Point{domain.xMin, domain.yMax}}) {
    points.add(corner);
  }

  std::vector<Segment> segments;
  for (size_t l = 0; l < lines.size(); ++l) {
    for (size_t k = 0; k + 1 < lines[l].points.size(); ++k) {
      segments.push_back({static_cast<int>(l), static_cast<int>(k), lines[l].points[k], lines[l].points[k + 1]});
    }
  }
  std::vector<std::vector<Cut>> cuts(segments.size());
  for (size_t s = 0; s < segments.size(); ++s) {
    cuts[s].push_back({0.0, points.add(segments[s].a)});
    cuts[s].push_back({1.0, points.add(segments[s].b)});
  }
  for (size_t i = 0; i < segments.size(); ++i) {
    for (size_t j = i + 1; j < segments.size(); ++j) {
      cutAtIntersection(segments[i], segments[j], static_cast<int>(i), static_cast<int>(j), tol, points, cuts, lines);
    }
  }

  Arrangement result;
  result.linePaths.resize(lines.size());
  for (size_t s = 0; s < segments.size(); ++s) {
    std::sort(cuts[s].begin(), cuts[s].end());
    auto& path = result.linePaths[segments[s].line];
    for (const Cut& cut : cuts[s]) {
      if (path.empty() || path.back() != cut.point) path.push_back(cut.point);
    }
  }
  result.points = points.take();

  for (int side = 0; side < 4; ++side) {
    const int along = (side == bottom || side == top) ? 0 : 1;
    std::vector<std::pair<double, int>> onThisSide;
    for (size_t i = 0; i < result.points.size(); ++i) {
      if (onSide(result.points[i], side, domain, tol)) {
        onThisSide.push_back({result.points[i][along], static_cast<int>(i)});
      }
    }
    std::sort(onThisSide.begin(), onThisSide.end());
    for (const auto& entry : onThisSide) result.sidePaths[side].push_back(entry.second);
  }

  rejectPiecesAlongSides(result, domain, tol, lines);
  std::set<std::pair<int, int>> pieces;
  for (size_t l = 0; l < result.linePaths.size(); ++l) {
    const auto& path = result.linePaths[l];
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      if (!pieces.insert(std::minmax(path[k], path[k + 1])).second) {
        throw InputError("lines may not overlap: line '" + lines[l].name + "' repeats the piece from " +
                         pointText(result.points[path[k]]) + " to " + pointText(result.points[path[k + 1]]) +
                         " of an earlier line");
      }
    }
  }
  return result;
}

}  // namespace fracas::mesh
