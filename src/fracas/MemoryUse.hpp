#pragma once
// What a part of the simulation holds in memory on one rank, for --check (docs/performance.md).
#include <cstddef>
#include <string>

namespace fracas {

struct MemoryUse {
  size_t bytes = 0;      // of its arrays on this rank
  size_t entities = 0;   // how many things they describe (elements, interfaces, ...)
  std::string entity;    // what one of those is ("element", "interface"); empty: not per entity
};

// Bytes of Kokkos views (their spans).
inline size_t viewBytes() { return 0; }
template <class View, class... Views>
size_t viewBytes(const View& view, const Views&... views) {
  return view.span() * sizeof(typename View::value_type) + viewBytes(views...);
}

}  // namespace fracas
