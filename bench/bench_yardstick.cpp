// The yardstick of docs/performance.md: what this machine does on the simplest version of an FDEM step, in the
// same process as Fracas' own step, so that every throughput can be quoted as a fraction of it.
//   Triad          - STREAM's a = b + s c over arrays far larger than the caches: the memory bandwidth.
//   PlainFdemStep  - a plain single-threaded loop, written for this purpose and not Fracas: constant-strain
//                    triangles with their own nodes (small strain), one penalty spring with linear softening at
//                    both ends of every shared edge, velocity Verlet. No Kokkos, no Tpetra, no energy budget.
//   FracasStep     - Fracas' whole step on input/planar_s1.0_damage.xml (the paper-size planar scene with its
//                    damage zone), Serial backend.
// Items are element + interface updates per second (bytes for the triad).
// Rerun: build/bench/bench_yardstick [--benchmark_filter=...]; quote ratios between rows of one run.
#include "fracas/driver/BuiltinModules.hpp"
#include "fracas/driver/Scene.hpp"
#include "fracas/faults/InterfaceFault.hpp"
#include "fracas/interfaces/DamageZoneModule.hpp"

#include <Tpetra_Core.hpp>
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

using namespace fracas;

namespace {

void Triad(benchmark::State& state) {
  const size_t n = static_cast<size_t>(state.range(0));
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  for (auto _ : state) {
    for (size_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * 3 * n * sizeof(double)));
}

// A structured block of cells x cells squares, two triangles each, every triangle with its own three nodes, and
// an interface (two node pairs) on every edge two triangles share.
struct PlainBlock {
  struct Element { std::array<int, 3> node; std::array<double, 3> b, c; double area; };
  struct Interface { std::array<int, 4> node; double nx, ny, h; };  // A0, A1, B0, B1; unit normal; length
  std::vector<Element> elements;
  std::vector<Interface> interfaces;
  std::vector<double> x, u, v, f, mass, damage;  // nodal (x, y) pairs; damage per interface end

  explicit PlainBlock(int cells) {
    const double h = 100.0, rho = 2700.0;
    auto corner = [&](int i, int j) { return std::array<double, 2>{i * h, j * h}; };
    // Triangle t = 2 (j cells + i) + {0: lower right, 1: upper left}; its edges k: (node k, node k+1).
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i)
        for (int half = 0; half < 2; ++half) {
          const std::array<std::array<double, 2>, 3> p =
              half == 0 ? std::array<std::array<double, 2>, 3>{corner(i, j), corner(i + 1, j), corner(i + 1, j + 1)}
                        : std::array<std::array<double, 2>, 3>{corner(i, j), corner(i + 1, j + 1), corner(i, j + 1)};
          Element e;
          for (int k = 0; k < 3; ++k) {
            e.node[k] = static_cast<int>(x.size() / 2);
            x.push_back(p[k][0]);
            x.push_back(p[k][1]);
          }
          const double area = 0.5 * h * h;
          for (int k = 0; k < 3; ++k) {
            const auto& q = p[(k + 1) % 3];
            const auto& r = p[(k + 2) % 3];
            e.b[k] = (q[1] - r[1]) / (2.0 * area);
            e.c[k] = (r[0] - q[0]) / (2.0 * area);
          }
          e.area = area;
          elements.push_back(e);
        }
    const size_t nodes = x.size() / 2;
    u.assign(2 * nodes, 0.0);
    v.assign(2 * nodes, 0.0);
    f.assign(2 * nodes, 0.0);
    mass.assign(nodes, rho * 0.5 * h * h / 3.0);
    auto tri = [&](int i, int j, int half) { return elements[2 * (j * cells + i) + half].node; };
    auto add = [&](int a0, int a1, int b0, int b1) {
      const double dx = x[2 * a1] - x[2 * a0], dy = x[2 * a1 + 1] - x[2 * a0 + 1], len = std::hypot(dx, dy);
      interfaces.push_back({{a0, a1, b0, b1}, dy / len, -dx / len, len});
    };
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i) {
        const auto lo = tri(i, j, 0), up = tri(i, j, 1);
        add(lo[0], lo[2], up[0], up[1]);                                      // the diagonal
        if (i + 1 < cells) add(lo[1], lo[2], tri(i + 1, j, 1)[0], tri(i + 1, j, 1)[2]);  // the right side
        if (j + 1 < cells) add(up[1], up[2], tri(i, j + 1, 0)[2], tri(i, j + 1, 0)[1]);  // the top side
      }
    damage.assign(2 * interfaces.size(), 0.0);
    for (size_t k = 0; k < nodes; ++k) v[2 * k] = 1e-3 * std::sin(1e-3 * x[2 * k]);  // something to move
  }

  void step(double dt) {
    const double lambda = 30e9, mu = 30e9, penalty = 75e12, strength = 20e6, softening = 1e-3;
    std::fill(f.begin(), f.end(), 0.0);
    for (const Element& e : elements) {
      double exx = 0.0, eyy = 0.0, gxy = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double ux = u[2 * e.node[k]], uy = u[2 * e.node[k] + 1];
        exx += e.b[k] * ux;
        eyy += e.c[k] * uy;
        gxy += e.c[k] * ux + e.b[k] * uy;
      }
      const double tr = lambda * (exx + eyy);
      const double sxx = tr + 2.0 * mu * exx, syy = tr + 2.0 * mu * eyy, sxy = mu * gxy;
      for (int k = 0; k < 3; ++k) {
        f[2 * e.node[k]] -= e.area * (e.b[k] * sxx + e.c[k] * sxy);
        f[2 * e.node[k] + 1] -= e.area * (e.c[k] * syy + e.b[k] * sxy);
      }
    }
    for (size_t i = 0; i < interfaces.size(); ++i) {
      const Interface& s = interfaces[i];
      const double stiffness = penalty / s.h, elastic = strength / stiffness;
      for (int k = 0; k < 2; ++k) {
        const int a = s.node[k], b = s.node[2 + k];
        const double dx = u[2 * b] - u[2 * a], dy = u[2 * b + 1] - u[2 * a + 1];
        const double opening = dx * s.nx + dy * s.ny, slip = dy * s.nx - dx * s.ny;
        const double delta = std::sqrt(opening * opening + slip * slip);
        double& d = damage[2 * i + k];
        if (delta > elastic) d = std::max(d, std::min(1.0, (delta - elastic) / softening));
        const double k2 = 0.5 * s.h * (1.0 - d) * stiffness;
        const double fx = k2 * dx, fy = k2 * dy;
        f[2 * a] += fx;
        f[2 * a + 1] += fy;
        f[2 * b] -= fx;
        f[2 * b + 1] -= fy;
      }
    }
    for (size_t k = 0; k < mass.size(); ++k)
      for (int c = 0; c < 2; ++c) {
        v[2 * k + c] += dt * f[2 * k + c] / mass[k];
        u[2 * k + c] += dt * v[2 * k + c];
      }
  }
};

void PlainFdemStep(benchmark::State& state) {
  PlainBlock block(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    block.step(1e-5);
    benchmark::DoNotOptimize(block.u.data());
  }
  const double items = static_cast<double>(block.elements.size() + block.interfaces.size());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * items));
  state.counters["elements"] = static_cast<double>(block.elements.size());
  state.counters["interfaces"] = static_cast<double>(block.interfaces.size());
}

void FracasStep(benchmark::State& state) {
  static const auto modules = driver::builtinModules();
  driver::Scene scene(FRACAS_SOURCE_DIR "/input/planar_s1.0_damage.xml", modules, Tpetra::getDefaultComm());
  auto& integrator = scene.integrator();
  integrator.initialize();
  for (auto _ : state) integrator.step();
  double interfaces = 0.0;
  for (const auto& m : integrator.modules()) {
    if (auto* z = dynamic_cast<interfaces::DamageZoneModule*>(m.get())) interfaces += z->interfaces().numGlobal();
    if (auto* f = dynamic_cast<faults::InterfaceFault*>(m.get())) interfaces += f->interfaces().numGlobal();
  }
  const double elements = static_cast<double>(scene.mesh().numGlobalElements());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * (elements + interfaces)));
  state.counters["elements"] = elements;
  state.counters["interfaces"] = interfaces;
}

}  // namespace

BENCHMARK(Triad)->Arg(1 << 24)->Unit(benchmark::kMillisecond);
// 121 x 121 cells: 29 282 elements and 43 681 interfaces, the size of the paper-size damage scene.
BENCHMARK(PlainFdemStep)->Arg(121)->Arg(300)->Unit(benchmark::kMicrosecond);
BENCHMARK(FracasStep)->Unit(benchmark::kMicrosecond);
