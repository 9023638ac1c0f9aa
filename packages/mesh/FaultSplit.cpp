#include "fracas/mesh/FaultSplit.hpp"

#include "fracas/Errors.hpp"
#include "fracas/mesh/MeshTopology.hpp"

#include <algorithm>
#include <numeric>
#include <set>
#include <sstream>

namespace fracas {

namespace {

using mesh::hasSide;
using mesh::holds;
using mesh::sorted;

std::string at(const MeshData& mesh, long long node) {
  std::ostringstream s;
  s << "(" << mesh.nodes[node][0] << ", " << mesh.nodes[node][1] << ")";
  return s.str();
}

// A node is on the outer boundary when one of its sides (p, q) has a single triangle, i.e. its fan is open.
bool fanIsOpen(const MeshData& mesh, const std::vector<size_t>& fan, long long p) {
  std::vector<long long> neighbours;
  for (size_t t : fan) {
    for (long long q : mesh.triangles[t]) {
      if (q != p) neighbours.push_back(q);
    }
  }
  std::sort(neighbours.begin(), neighbours.end());
  for (size_t i = 0; i < neighbours.size();) {
    size_t j = i;
    while (j < neighbours.size() && neighbours[j] == neighbours[i]) ++j;
    if (j - i == 1) return true;
    i = j;
  }
  return false;
}

// Groups of the fan around p: two triangles are joined when they share a side (p, q) that is not a fault edge,
// so the fault edges at p cut the fan. Returns a group label per fan triangle (labels are representatives).
std::vector<size_t> fanGroups(const MeshData& mesh, const std::vector<size_t>& fan, long long p,
                              const std::set<Edge>& faultEdges) {
  std::vector<size_t> parent(fan.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < fan.size(); ++i) {
    for (size_t j = i + 1; j < fan.size(); ++j) {
      for (long long q : mesh.triangles[fan[i]]) {
        if (q == p || !holds(mesh.triangles[fan[j]], q) || faultEdges.count(sorted(p, q))) continue;
        parent[root(i)] = root(j);
      }
    }
  }
  std::vector<size_t> group(fan.size());
  for (size_t i = 0; i < fan.size(); ++i) group[i] = root(i);
  return group;
}

}  // namespace

SplitLine splitAlongLine(MeshData& mesh, const std::string& lineName) {
  const auto found = mesh.lines.find(lineName);
  if (found == mesh.lines.end()) {
    throw InputError("cannot split the mesh along line '" + lineName + "': the mesh has no such line");
  }
  const auto fail = [&](const std::string& why) {
    return InputError("cannot split the mesh along line '" + lineName + "': " + why);
  };
  const std::vector<Edge>& edges = found->second;
  const long long nodeCount = static_cast<long long>(mesh.nodes.size());

  // The line's nodes in order; a simple path visits each node once (which also refuses closed loops).
  if (edges.empty()) throw fail("it has no edges");
  std::vector<long long> path = {edges.front()[0]};
  for (const Edge& e : edges) {
    if (e[0] != path.back()) throw fail("it is not a simple path (an edge does not start where the previous ends)");
    path.push_back(e[1]);
  }
  std::vector<long long> position(nodeCount, -1);  // index along the path, -1 off the line
  for (size_t i = 0; i < path.size(); ++i) {
    if (path[i] < 0 || path[i] >= nodeCount) throw fail("it refers to a node that is not in the mesh");
    if (position[path[i]] >= 0) throw fail("it is not a simple path (it passes node " + at(mesh, path[i]) + " twice)");
    position[path[i]] = static_cast<long long>(i);
  }
  std::set<Edge> faultEdges;
  for (const Edge& e : edges) faultEdges.insert(sorted(e[0], e[1]));

  // The fan (triangles around) of every line node, from one pass over the triangles.
  std::vector<std::vector<size_t>> fans(path.size());
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (long long n : mesh.triangles[t]) {
      if (position[n] >= 0) fans[position[n]].push_back(t);
    }
  }

  // Decide, on the unchanged mesh, which triangles of each split node's fan go to the minus side.
  std::vector<bool> split(path.size(), false);
  std::vector<std::vector<size_t>> minusTriangles(path.size());
  const size_t last = path.size() - 1;
  for (size_t i = 0; i <= last; ++i) {
    const long long p = path[i];
    const bool end = i == 0 || i == last;
    if (end && !fanIsOpen(mesh, fans[i], p)) continue;  // a tip inside the domain stays joined
    split[i] = true;

    const std::vector<size_t>& fan = fans[i];
    const std::vector<size_t> group = fanGroups(mesh, fan, p, faultEdges);
    std::set<size_t> leftGroups, rightGroups;
    for (size_t k : {i - 1, i}) {  // the fault edges path[k] -> path[k + 1] at p
      if (k >= last) continue;     // before the first node (wrapped) or past the last
      const long long a = path[k], b = path[k + 1];
      bool left = false, right = false;
      for (size_t f = 0; f < fan.size(); ++f) {
        if (hasSide(mesh.triangles[fan[f]], a, b)) left = true, leftGroups.insert(group[f]);
        if (hasSide(mesh.triangles[fan[f]], b, a)) right = true, rightGroups.insert(group[f]);
      }
      if (!left || !right) {
        throw fail("its edge from " + at(mesh, a) + " to " + at(mesh, b) +
                   " does not have a triangle on each side (does the line run along the outer boundary?)");
      }
    }
    const std::set<size_t> all(group.begin(), group.end());
    if (all.size() != 2 || leftGroups.size() != 1 || rightGroups.size() != 1 || leftGroups == rightGroups) {
      throw fail("the triangles around node " + at(mesh, p) + " do not fall into exactly two sides of the line");
    }
    for (size_t f = 0; f < fan.size(); ++f) {
      if (group[f] == *rightGroups.begin()) minusTriangles[i].push_back(fan[f]);
    }
  }

  // Other edge sets touching a split node: remember the triangle each edge belongs to, to follow it after the
  // renumbering. Edges along the fault itself keep the plus ids, like the line.
  struct Follow {
    Edge* edge;
    size_t triangle;
  };
  std::vector<Follow> follows;
  const auto collect = [&](std::vector<Edge>& set) {
    for (Edge& e : set) {
      const long long pa = position[e[0]], pb = position[e[1]];
      const long long p = (pa >= 0 && split[pa]) ? pa : (pb >= 0 && split[pb]) ? pb : -1;
      if (p < 0 || faultEdges.count(sorted(e[0], e[1]))) continue;
      for (size_t t : fans[p]) {
        if (holds(mesh.triangles[t], e[0]) && holds(mesh.triangles[t], e[1])) {
          follows.push_back({&e, t});
          break;
        }
      }
    }
  };
  for (auto& [name, set] : mesh.boundaries) collect(set);
  for (auto& [name, set] : mesh.lines) {
    if (name != lineName) collect(set);
  }

  // Duplicate the split nodes in line order and hand the duplicates to the minus-side triangles.
  SplitLine result{path, path};
  for (size_t i = 0; i <= last; ++i) {
    if (!split[i]) continue;
    const long long p = path[i], duplicate = static_cast<long long>(mesh.nodes.size());
    const std::array<double, 2> xy = mesh.nodes[p];
    mesh.nodes.push_back(xy);
    result.minus[i] = duplicate;
    for (size_t t : minusTriangles[i]) std::replace(mesh.triangles[t].begin(), mesh.triangles[t].end(), p, duplicate);
  }
  for (const Follow& f : follows) {
    for (long long& n : *f.edge) {
      const long long i = position[n];
      if (i >= 0 && split[i] && holds(mesh.triangles[f.triangle], result.minus[i])) n = result.minus[i];
    }
  }
  return result;
}

}  // namespace fracas
