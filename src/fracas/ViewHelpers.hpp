#pragma once
// Small helpers for module state held in Kokkos views.
#include "fracas/StateRegistry.hpp"
#include "fracas/Types.hpp"

#include <Kokkos_Core.hpp>

#include <functional>
#include <string>

namespace fracas {

// A 1-D view of n values filled on the host by value(k).
template <class View>
View hostFilled(const std::string& label, size_t n, const std::function<typename View::value_type(size_t)>& value) {
  View view(label, n);
  auto h = Kokkos::create_mirror_view(view);
  for (size_t k = 0; k < n; ++k) h(k) = value(k);
  Kokkos::deep_copy(view, h);
  return view;
}

// The sum of a 1-D view (this rank's share of an accumulated quantity).
inline double sumOf(const Kokkos::View<double*, MemSpace>& view) {
  double total = 0.0;
  Kokkos::parallel_reduce(
      "fracas::sum_of", Kokkos::RangePolicy<ExecSpace>(0, view.extent(0)),
      KOKKOS_LAMBDA(const int i, double& s) { s += view(i); }, total);
  return total;
}

// A checkpointed one-value-per-owned-entity field backed by `view` (e.g. an accumulated dissipation).
inline FieldEntry checkpointedField(const std::string& name, Location location, const std::string& unit,
                                    Kokkos::View<double*, MemSpace> view) {
  FieldEntry entry;
  entry.name = name;
  entry.location = location;
  entry.components = {"value"};
  entry.unit = unit;
  entry.checkpoint = true;
  entry.read = [view](std::vector<double>& values) {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    values.assign(h.data(), h.data() + h.extent(0));
  };
  entry.write = [view](const std::vector<double>& values) {
    auto h = Kokkos::create_mirror_view(view);
    for (size_t i = 0; i < h.extent(0); ++i) h(i) = values.at(i);
    Kokkos::deep_copy(view, h);
  };
  return entry;
}

}  // namespace fracas
