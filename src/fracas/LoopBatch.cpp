#include "fracas/LoopBatch.hpp"

#include "fracas/Types.hpp"

#include <Kokkos_Core.hpp>

#include <cstdlib>

namespace fracas {

void LoopBatch::push(const char* name, int count, Body body, bool oneThread) {
  if (count > 0) loops_.push_back({name, count, std::move(body), oneThread});
}

void LoopBatch::run() {
  static const bool apart = std::getenv("FRACAS_LOOPS_APART") != nullptr;
  if (apart) {
    runOneByOne();
    return;
  }
  if (!loops_.empty()) runTogether();
  loops_.clear();
}

void LoopBatch::runOneByOne() {
  for (const Loop& loop : loops_) {
    const Body& body = loop.body;
    if (loop.oneThread) {
      Kokkos::parallel_for(loop.name, Kokkos::RangePolicy<ExecSpace>(0, 1), [&](int) { body(0, loop.count); });
    } else {
      Kokkos::parallel_for(loop.name, Kokkos::RangePolicy<ExecSpace>(0, loop.count),
                           [&](int item) { body(item, item + 1); });
    }
  }
  loops_.clear();
}

void LoopBatch::runTogether() {
  using Team = Kokkos::TeamPolicy<ExecSpace>;
  const std::vector<Loop>& loops = loops_;
  Kokkos::parallel_for(
      "fracas::step_loops", Team(1, ExecSpace::concurrency()), [&](const typename Team::member_type& team) {
        const long threads = team.team_size(), rank = team.team_rank();
        for (size_t k = 0; k < loops.size(); ++k) {
          if (k > 0) team.team_barrier();
          const Loop& loop = loops[k];
          if (loop.oneThread) {
            if (rank == 0) loop.body(0, loop.count);
            continue;
          }
          const int begin = static_cast<int>(loop.count * rank / threads);
          const int end = static_cast<int>(loop.count * (rank + 1) / threads);
          if (begin < end) loop.body(begin, end);
        }
      });
}

}  // namespace fracas
