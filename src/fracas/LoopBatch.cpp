#include "fracas/LoopBatch.hpp"

#include "fracas/Types.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define FRACAS_SPIN_PAUSE() _mm_pause()
#else
#define FRACAS_SPIN_PAUSE() ((void)0)
#endif

namespace fracas {
namespace {

// The threads of the launch wait for each other here between loops. Kokkos' team barrier hands a waiting thread
// back to the OS, which on two cores made each of the step's eight barriers cost 1-11 us (the step's wall time
// 2 % above its CPU time); this one spins, the launch's threads being the rank's own cores, and yields only after
// a long wait (more threads than cores). Its atomics only order the threads: no result is summed through them.
class SpinBarrier {
 public:
  explicit SpinBarrier(int threads) : threads_(threads) {}

  void wait() {
    const int generation = generation_.load(std::memory_order_acquire);
    // The last to arrive opens the next generation; its acq_rel RMW has seen every other thread's writes.
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(generation + 1, std::memory_order_release);
      return;
    }
    for (long spins = 0; generation_.load(std::memory_order_acquire) == generation; ++spins) {
      if (spins < kSpinsBeforeYield)
        FRACAS_SPIN_PAUSE();
      else
        std::this_thread::yield();
    }
  }

 private:
  static constexpr long kSpinsBeforeYield = 100000;  // some milliseconds
  const int threads_;
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<int> generation_{0};
};

// Thread `rank`'s contiguous share of a loop's items, begin .. end - 1, of `threads` threads.
struct Share {
  int begin, end;
  Share(long count, long rank, long threads)
      : begin(static_cast<int>(count * rank / threads)), end(static_cast<int>(count * (rank + 1) / threads)) {}
};

}  // namespace

void LoopBatch::push(const char* name, int count, Body body, bool oneThread) {
  if (count > 0) loops_.push_back({name, count, std::move(body), oneThread});
}

void LoopBatch::addOrRun(LoopBatch* loops, const char* name, int count, Body body) {
  LoopBatch now;
  (loops ? *loops : now).add(name, count, std::move(body));
  now.run();
}

void LoopBatch::addOrRunOnOneThread(LoopBatch* loops, const char* name, int count, Body body) {
  LoopBatch now;
  (loops ? *loops : now).addOnOneThread(name, count, std::move(body));
  now.run();
}

void LoopBatch::run() {
  static const bool apart = std::getenv("FRACAS_LOOPS_APART") != nullptr;
  if (apart) {
    runOneByOne();
    return;
  }
  if (loops_.empty()) return;
  if (std::all_of(loops_.begin(), loops_.end(), [](const Loop& loop) { return loop.oneThread; }))
    runHere();
  else
    runTogether();
  loops_.clear();
}

void LoopBatch::runHere() {
  for (const Loop& loop : loops_) loop.body(0, loop.count);
}

void LoopBatch::runOneByOne() {
  const int threads = ExecSpace::concurrency();
  for (const Loop& loop : loops_) {
    const Body& body = loop.body;
    if (loop.oneThread) {
      Kokkos::parallel_for(loop.name, Kokkos::RangePolicy<ExecSpace>(0, 1), [&](int) { body(0, loop.count); });
      continue;
    }
    // One index per thread, each the share it takes in runTogether.
    Kokkos::parallel_for(loop.name, Kokkos::RangePolicy<ExecSpace>(0, threads), [&](int rank) {
      const Share share(loop.count, rank, threads);
      if (share.begin < share.end) body(share.begin, share.end);
    });
  }
  loops_.clear();
}

void LoopBatch::runTogether() {
  using Team = Kokkos::TeamPolicy<ExecSpace>;
  const std::vector<Loop>& loops = loops_;
  const int threads = ExecSpace::concurrency();
  const Team team(1, threads);  // one team of all the threads, each of which the barrier waits for
  if (team.team_size() != threads) throw std::logic_error("LoopBatch: the team is not every thread");
  SpinBarrier barrier(threads);
  Kokkos::parallel_for("fracas::step_loops", team, [&](const typename Team::member_type& member) {
    const long rank = member.team_rank();
    for (size_t k = 0; k < loops.size(); ++k) {
      if (k > 0) barrier.wait();
      const Loop& loop = loops[k];
      if (loop.oneThread) {
        if (rank == 0) loop.body(0, loop.count);
        continue;
      }
      const Share share(loop.count, rank, threads);
      if (share.begin < share.end) loop.body(share.begin, share.end);
    }
  });
}

}  // namespace fracas
