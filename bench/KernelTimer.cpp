// A Kokkos Tools library that times every parallel_for / reduce / scan by its name, to see which kernels of a step
// scale with threads: KOKKOS_PROFILE_LIBRARY=build/bench/libfracas_kernel_timer.so build/bench/bench_yardstick ...
// At exit it prints, to stderr, the total time and the launches of the 25 most expensive kernel names (set-up
// included: divide a step kernel's time by its launches per step). Profiling only: it changes no result.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Timer {
  std::map<std::string, std::pair<double, long>> perName;  // seconds, launches
  std::vector<std::pair<std::string, Clock::time_point>> open;  // the kernels begun and not ended, innermost last
};

Timer& timer() {
  static Timer t;
  return t;
}

void begin(const char* name, uint64_t* id) {
  Timer& t = timer();
  *id = t.open.size();
  t.open.emplace_back(name, Clock::now());
}

void end(uint64_t) {
  Timer& t = timer();
  const auto now = Clock::now();
  auto& entry = t.perName[t.open.back().first];
  entry.first += std::chrono::duration<double>(now - t.open.back().second).count();
  ++entry.second;
  t.open.pop_back();
}

}  // namespace

extern "C" {
void kokkosp_init_library(int, uint64_t, uint32_t, void*) {}
void kokkosp_begin_parallel_for(const char* name, uint32_t, uint64_t* id) { begin(name, id); }
void kokkosp_end_parallel_for(uint64_t id) { end(id); }
void kokkosp_begin_parallel_reduce(const char* name, uint32_t, uint64_t* id) { begin(name, id); }
void kokkosp_end_parallel_reduce(uint64_t id) { end(id); }
void kokkosp_begin_parallel_scan(const char* name, uint32_t, uint64_t* id) { begin(name, id); }
void kokkosp_end_parallel_scan(uint64_t id) { end(id); }
void kokkosp_finalize_library() {
  std::vector<std::pair<double, std::string>> rows;
  for (const auto& [name, entry] : timer().perName)
    rows.emplace_back(entry.first, name + " (" + std::to_string(entry.second) + " launches)");
  std::sort(rows.rbegin(), rows.rend());
  for (size_t i = 0; i < rows.size() && i < 25; ++i)
    std::fprintf(stderr, "kernel %10.3f ms  %s\n", rows[i].first * 1e3, rows[i].second.c_str());
}
}
