#pragma once
// Inputs for the portability tests and benchmarks: every Fracas kernel that needs only Kokkos (element forces
// and the slot gather, interface tractions with the damage update, contact pairs), fed with the same seeded
// random data on any execution space, run on that space, and its outputs copied to host vectors to compare.
#include "fracas/contact/ContactKernel.hpp"
#include "fracas/elasticity/CstBlockKernel.hpp"
#include "fracas/SlotGather.hpp"
#include "fracas/interfaces/InterfaceBlockKernel.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace fracas::portability {

using Host = Kokkos::HostSpace;

template <class View>
std::vector<double> flatten(const View& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Host(), v);
  std::vector<double> out;
  for (size_t i = 0; i < h.extent(0); ++i) {
    if constexpr (View::rank == 1) {
      out.push_back(h(i));
    } else {
      for (size_t j = 0; j < h.extent(1); ++j) out.push_back(h(i, j));
    }
  }
  return out;
}

// How many values of a and b differ in their bytes (so -0.0 against 0.0 counts); a different size counts all.
inline size_t bitwiseDifferences(const std::vector<double>& a, const std::vector<double>& b) {
  size_t differ = a.size() == b.size() ? 0 : a.size() + b.size();
  for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) differ += std::memcmp(&a[k], &b[k], sizeof(double)) != 0;
  return differ;
}

// A perturbed structured grid of nx x ny cells (two triangles each), h = 1 m, with random displacements and
// velocities of about 1e-3: element corner forces with stiffness damping, then the per-node gather. With
// `ownNodes` every element has three nodes of its own, as in a damage zone: element e's are 3 e .. 3 e + 2, except
// that every third block of sixteen swaps the triples of its fourth and fifth elements.
template <class ExecSpace>
struct ElementCase {
  using Mem = typename ExecSpace::memory_space;
  using Nodal = Kokkos::View<double**, Kokkos::LayoutLeft, Mem>;
  int numNodes = 0, numElements = 0;
  Kokkos::View<int* [3], Mem> elementNodes;
  elasticity::GradientView<Mem> gradN;
  Kokkos::View<double*, Mem> area, viscousPower;
  Nodal u, v, force;
  Kokkos::View<double* [2], Mem> corners;
  Kokkos::View<int*, Mem> offsets, slots;
  Kokkos::View<double*, Mem> elementDamping;  // per element beta [s]; empty: the constants'
  bool each = false;                          // every element through CstForceKernel, not the blocks

  ElementCase(int nx, int ny, unsigned seed, bool ownNodes = false) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2), small(-1e-3, 1e-3);
    numElements = 2 * nx * ny;
    numNodes = ownNodes ? 3 * numElements : (nx + 1) * (ny + 1);
    std::vector<std::array<double, 2>> X((nx + 1) * (ny + 1));
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) X[j * (nx + 1) + i] = {i + jitter(random), j + jitter(random)};
    elementNodes = decltype(elementNodes)("element nodes", numElements);
    gradN = decltype(gradN)("gradN", numElements);
    area = decltype(area)("area", numElements);
    viscousPower = decltype(viscousPower)("viscous power", numElements);
    auto hn = Kokkos::create_mirror_view(elementNodes);
    auto hg = Kokkos::create_mirror_view(gradN);
    auto ha = Kokkos::create_mirror_view(area);
    int e = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
        for (auto t : {std::array<int, 3>{a, b, c}, std::array<int, 3>{a, c, d}}) {
          const auto &p = X[t[0]], &q = X[t[1]], &r = X[t[2]];
          const double twiceArea = (q[0] - p[0]) * (r[1] - p[1]) - (r[0] - p[0]) * (q[1] - p[1]);
          const double g[3][2] = {{q[1] - r[1], r[0] - q[0]}, {r[1] - p[1], p[0] - r[0]}, {p[1] - q[1], q[0] - p[0]}};
          const int swapped = e % 48 == 3 && e + 1 < numElements ? e + 1 : e % 48 == 4 ? e - 1 : e;
          for (int k = 0; k < 3; ++k) {
            hn(e, k) = ownNodes ? 3 * swapped + k : t[k];
            hg(e, k, 0) = g[k][0] / twiceArea;
            hg(e, k, 1) = g[k][1] / twiceArea;
          }
          ha(e) = 0.5 * twiceArea;
          ++e;
        }
      }
    Kokkos::deep_copy(elementNodes, hn);
    Kokkos::deep_copy(gradN, hg);
    Kokkos::deep_copy(area, ha);
    u = Nodal("u", numNodes, 2);
    v = Nodal("v", numNodes, 2);
    force = Nodal("force", numNodes, 2);
    auto hu = Kokkos::create_mirror_view(u);
    auto hv = Kokkos::create_mirror_view(v);
    for (int n = 0; n < numNodes; ++n)
      for (int d = 0; d < 2; ++d) {
        hu(n, d) = small(random);
        hv(n, d) = small(random);
      }
    Kokkos::deep_copy(u, hu);
    Kokkos::deep_copy(v, hv);
    corners = decltype(corners)("corner forces", 3 * numElements);
    // Each node's slots, ascending (the order the Discretization's gather lists use).
    std::vector<std::vector<int>> perNode(numNodes);
    for (int k = 0; k < numElements; ++k)
      for (int c = 0; c < 3; ++c) perNode[hn(k, c)].push_back(3 * k + c);
    offsets = decltype(offsets)("offsets", numNodes + 1);
    auto ho = Kokkos::create_mirror_view(offsets);
    std::vector<int> flat;
    for (int n = 0; n < numNodes; ++n) {
      ho(n) = static_cast<int>(flat.size());
      flat.insert(flat.end(), perNode[n].begin(), perNode[n].end());
    }
    ho(numNodes) = static_cast<int>(flat.size());
    Kokkos::deep_copy(offsets, ho);
    slots = decltype(slots)("slots", flat.size());
    auto hs = Kokkos::create_mirror_view(slots);
    for (size_t k = 0; k < flat.size(); ++k) hs(k) = flat[k];
    Kokkos::deep_copy(slots, hs);
  }

  // The kernel of the case: stiffness damping 2.75 ms, or elementDamping's where it is set.
  template <class NodalView = Nodal>
  elasticity::CstForceKernel<ExecSpace, Mem, NodalView> kernel() const {
    const elasticity::ElasticConstants constants{3.24e10, 3.24e10, -5e7, -6e7, 1e7, 2.75e-3};
    return {elementNodes, gradN, area, u, v, constants, corners, viscousPower, elementDamping};
  }
  void run() {
    if (each)
      kernel().run(numElements);
    else
      elasticity::BlockedCstForces<ExecSpace, Mem, Nodal>::run(kernel(), numElements);
    gatherSlotsOn<ExecSpace>(offsets, slots, corners, force);
    Kokkos::fence();
  }
};

// The shares of InterfaceCase's draws. The defaults drive most ends beyond breaking; a small `rate` keeps most of
// them in the elastic range, the state of a damage zone at most steps.
struct InterfaceMix {
  double cohesive = 0.8;  // interfaces with cohesion (the others: friction and contact only, as a fault's)
  double damaged = 0.3;   // interfaces damaged at the start (0 < D < 1)
  double broken = 0.2;    // of the others, broken at the start (D = 1)
  double rate = 1.0;      // scale of the displacement rates
};

// n interfaces with random orientation, length 50-150 m, displacements from overlap to beyond breaking, part of
// them already damaged or broken, some handed over; evaluated `steps` times with the displacements growing, so
// damage, friction and the rupture and break times all evolve. `each`: every interface through the kernel's
// general path instead of the blocked one.
template <class ExecSpace>
struct InterfaceCase {
  using Mem = typename ExecSpace::memory_space;
  using Nodal = Kokkos::View<double**, Kokkos::LayoutLeft, Mem>;
  int n = 0;
  interfaces::Geometry<Mem, Nodal> geo;
  Nodal u;
  Kokkos::View<int*, Mem> law;
  Kokkos::View<interfaces::InterfaceLaw*, Mem> table;
  Kokkos::View<double*, Mem> length, pf;
  interfaces::InterfaceConstantsView<Mem> constants;
  Kokkos::View<double* [2], Mem> fs, handover, slot;
  interfaces::EndStateView<Mem> state;
  Kokkos::View<double**, Mem> record, times;
  std::vector<double> rate;  // displacement rate per node and direction [m/step]
  bool each = false;

  InterfaceCase(int count, unsigned seed, const InterfaceMix& mix = {}) : n(count) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Kokkos::View<double* [2], Mem> X("X", 4 * n);
    Kokkos::View<int* [4], Mem> nodes("nodes", n);
    Kokkos::View<double*, Mem> offsetN("offset n", n), offsetT("offset t", n);
    u = Nodal("u", 4 * n, 2);
    law = decltype(law)("law", n);
    table = decltype(table)("laws", 2);
    length = decltype(length)("length", n);
    pf = decltype(pf)("pf", n);
    constants = decltype(constants)("constants", n);
    fs = decltype(fs)("fs", n);
    handover = decltype(handover)("handover", n);
    slot = decltype(slot)("slots", 4 * n);
    state = decltype(state)("end state", 2 * n, interfaces::kNumEndFields);
    record = decltype(record)("end record", 2 * n, interfaces::kNumEndRecordFields);
    times = decltype(times)("interface state", n, interfaces::kNumInterfaceFields);
    auto hX = Kokkos::create_mirror_view(X);
    auto hNodes = Kokkos::create_mirror_view(nodes);
    auto hON = Kokkos::create_mirror_view(offsetN);
    auto hOT = Kokkos::create_mirror_view(offsetT);
    auto hLaw = Kokkos::create_mirror_view(law);
    auto hTable = Kokkos::create_mirror_view(table);
    auto hLen = Kokkos::create_mirror_view(length);
    auto hPf = Kokkos::create_mirror_view(pf);
    auto hConstants = Kokkos::create_mirror_view(constants);
    auto hFs = Kokkos::create_mirror_view(fs);
    auto hHand = Kokkos::create_mirror_view(handover);
    auto hS = Kokkos::create_mirror_view(state);
    auto hR = Kokkos::create_mirror_view(record);
    auto hT = Kokkos::create_mirror_view(times);
    const double E = 8.1e10;
    hTable(0).cohesive = true;
    hTable(0).cohesion = {8e6, 10e6, 700.0, 5000.0, 1000 * E};  // G_IC, G_IIC [J/m^2]
    hTable(0).dynamicFriction = 0.2;
    hTable(0).criticalSlip = 1e-3;
    hTable(1).cohesive = false;
    hTable(1).cohesion = {0.0, 0.0, 1.0, 1.0, 1000 * E};
    hTable(1).dynamicFriction = 0.2;
    hTable(1).criticalSlip = 0.25;
    rate.resize(8 * n);
    for (int i = 0; i < n; ++i) {
      const double h = 50.0 + 100.0 * unit(random), angle = 6.283185307179586 * unit(random);
      const double x = 1e4 * unit(random), y = 1e4 * unit(random);
      for (int side = 0; side < 2; ++side) {
        hX(4 * i + 2 * side, 0) = x;
        hX(4 * i + 2 * side, 1) = y;
        hX(4 * i + 2 * side + 1, 0) = x + h * std::cos(angle);
        hX(4 * i + 2 * side + 1, 1) = y + h * std::sin(angle);
      }
      hNodes(i, 0) = 4 * i;
      hNodes(i, 1) = 4 * i + 1;
      hNodes(i, 2) = 4 * i + 2;
      hNodes(i, 3) = 4 * i + 3;
      hON(i) = -1e-5 * unit(random);
      hOT(i) = 1e-5 * (unit(random) - 0.5);
      hLaw(i) = unit(random) < mix.cohesive ? 0 : 1;
      hLen(i) = h;
      hPf(i) = (0.01 + unit(random)) * 1000 * E;
      double c[interfaces::kNumInterfaceConstants];
      interfaces::interfaceConstants(hTable(hLaw(i)), h, hPf(i), c);
      for (int k = 0; k < interfaces::kNumInterfaceConstants; ++k) hConstants(i, k) = c[k];
      const double damage = unit(random) < mix.damaged ? unit(random) : (unit(random) < mix.broken ? 1.0 : 0.0);
      for (int k = 0; k < 2; ++k) {
        hFs(i, k) = 0.5 + 0.2 * unit(random);
        hHand(i, k) = unit(random) < 0.3 ? 0.01 * unit(random) : 0.0;
        hS(2 * i + k, interfaces::kDamage) = damage;
        hR(2 * i + k, interfaces::kRuptureTime) = -1.0;
      }
      hT(i, interfaces::kWeakeningTime) = hT(i, interfaces::kBreakTime) = -1.0;
      for (int c = 0; c < 8; ++c) rate[8 * i + c] = mix.rate * 2e-5 * (unit(random) - 0.5);
    }
    Kokkos::deep_copy(X, hX);
    Kokkos::deep_copy(nodes, hNodes);
    Kokkos::deep_copy(offsetN, hON);
    Kokkos::deep_copy(offsetT, hOT);
    Kokkos::deep_copy(law, hLaw);
    Kokkos::deep_copy(table, hTable);
    Kokkos::deep_copy(length, hLen);
    Kokkos::deep_copy(pf, hPf);
    Kokkos::deep_copy(constants, hConstants);
    Kokkos::deep_copy(fs, hFs);
    Kokkos::deep_copy(handover, hHand);
    Kokkos::deep_copy(state, hS);
    Kokkos::deep_copy(record, hR);
    Kokkos::deep_copy(times, hT);
    geo = {X, u, nodes, offsetN, offsetT};
  }

  // Displacements of evaluation `step` (growing linearly), then the kernel.
  void advance(int step) {
    auto hu = Kokkos::create_mirror_view(u);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 8; ++c) hu(4 * i + c / 2, c % 2) = step * rate[8 * i + c] * 10.0;
    Kokkos::deep_copy(u, hu);
  }
  // The kernel of evaluation `step` (time 1e-3 step, dt 1e-3, rupture threshold 1e-3).
  template <class DisplacementView = Nodal>
  interfaces::InterfaceForceKernel<Mem, DisplacementView> kernelOf(int step) const {
    const interfaces::Geometry<Mem, DisplacementView> g{geo.X, geo.u, geo.nodes, geo.offsetN, geo.offsetT};
    return {g, law, table, length, pf, constants, fs, handover, state, record, times, slot, 1e-3 * step, 1e-3, 1e-3};
  }
  void evaluate(int step) {
    const auto kernel = kernelOf(step);
    if (each)
      kernel.template runEach<ExecSpace>(n);
    else
      interfaces::BlockedInterfaceForces<Mem, Nodal>::template run<ExecSpace>(kernel, n);
    Kokkos::fence();
  }
  void run(int steps) {
    for (int step = 1; step <= steps; ++step) {
      advance(step);
      evaluate(step);
    }
  }
};

// n contact pairs (distinct slaves) between random faces and nodes slightly inside them, with a friction state
// that sticks for some and slides for others.
template <class ExecSpace>
struct ContactCase {
  using Mem = typename ExecSpace::memory_space;
  int pairs = 0;
  Kokkos::View<double* [2], Mem> reference, displacement, previous, force;
  Kokkos::View<double*, Mem> length, stiffness, penalty, stick, path, work, xi, energy;
  Kokkos::View<int* [3], Mem> pairNodes;

  ContactCase(int count, unsigned seed) : pairs(count) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int nodes = 3 * pairs;
    reference = decltype(reference)("reference", nodes);
    displacement = decltype(displacement)("displacement", nodes);
    previous = decltype(previous)("previous", nodes);
    length = decltype(length)("length", nodes);
    stiffness = decltype(stiffness)("stiffness", nodes);
    penalty = decltype(penalty)("penalty", nodes);
    stick = decltype(stick)("stick", nodes);
    path = decltype(path)("path", nodes);
    work = decltype(work)("work", nodes);
    pairNodes = decltype(pairNodes)("pairs", pairs);
    force = decltype(force)("force", pairs);
    xi = decltype(xi)("xi", pairs);
    energy = decltype(energy)("energy", pairs);
    auto hR = Kokkos::create_mirror_view(reference);
    auto hD = Kokkos::create_mirror_view(displacement);
    auto hP = Kokkos::create_mirror_view(previous);
    auto hL = Kokkos::create_mirror_view(length);
    auto hK = Kokkos::create_mirror_view(stiffness);
    auto hPen = Kokkos::create_mirror_view(penalty);
    auto hStick = Kokkos::create_mirror_view(stick);
    auto hPairs = Kokkos::create_mirror_view(pairNodes);
    for (int p = 0; p < pairs; ++p) {
      const double h = 1.0 + unit(random), angle = 6.283185307179586 * unit(random);
      const double x = 100 * unit(random), y = 100 * unit(random), s = unit(random);
      const double t[2] = {std::cos(angle), std::sin(angle)}, nrm[2] = {t[1], -t[0]};
      const int q = 3 * p, a = 3 * p + 1, b = 3 * p + 2;
      hR(a, 0) = x;
      hR(a, 1) = y;
      hR(b, 0) = x + h * t[0];
      hR(b, 1) = y + h * t[1];
      const double depth = -1e-4 * unit(random);  // inside: behind the outward normal
      hR(q, 0) = x + s * h * t[0] + depth * nrm[0];
      hR(q, 1) = y + s * h * t[1] + depth * nrm[1];
      for (int c : {q, a, b}) {
        for (int d = 0; d < 2; ++d) {
          hP(c, d) = 1e-3 * (unit(random) - 0.5);
          hD(c, d) = hP(c, d) + 1e-5 * (unit(random) - 0.5);
        }
        hL(c) = 0.5 * h;
        hPen(c) = 8.1e12;
        hK(c) = hPen(c) / h;
      }
      hStick(q) = 1e-6 * (unit(random) - 0.5);
      hPairs(p, 0) = q;
      hPairs(p, 1) = a;
      hPairs(p, 2) = b;
    }
    Kokkos::deep_copy(reference, hR);
    Kokkos::deep_copy(displacement, hD);
    Kokkos::deep_copy(previous, hP);
    Kokkos::deep_copy(length, hL);
    Kokkos::deep_copy(stiffness, hK);
    Kokkos::deep_copy(penalty, hPen);
    Kokkos::deep_copy(stick, hStick);
    Kokkos::deep_copy(pairNodes, hPairs);
  }

  void run() {
    const contact::ContactPairKernel<Mem> kernel{reference, displacement, previous, length, stiffness, penalty,
                                                 stick,     path,         work,     pairNodes, force,   xi,
                                                 energy,    {0.6, 0.2, 1e-5}, 0.5};
    contact::computeContactPairs<ExecSpace>(kernel, pairs);
    Kokkos::fence();
  }
};

}  // namespace fracas::portability
