#pragma once
// Per-step loops over a few items (a boundary's nodes). Below kFewItems items the loop runs on one thread, the
// calling one where it runs at once (LoopBatch::run): waking the other threads and waiting for them costs more
// than such a loop does (about 4 us per launch at 2 threads against 2 us for the whole loop on one,
// docs/performance.md). Each item is independent of the others, so which thread runs it changes no result.
#include "fracas/LoopBatch.hpp"

namespace fracas {

constexpr int kFewItems = 4096;

// f(k) for k = 0 .. n - 1, each k independent of the others: queued in `loops` where given (LoopBatch.hpp), else
// run at once; on one thread below kFewItems items.
template <class Functor>
void forEachItem(LoopBatch* loops, const char* name, int n, const Functor& f) {
  const auto body = [f](int begin, int end) {
    for (int k = begin; k < end; ++k) f(k);
  };
  if (n < kFewItems)
    LoopBatch::addOrRunOnOneThread(loops, name, n, body);
  else
    LoopBatch::addOrRun(loops, name, n, body);
}

template <class Functor>
void forEachItem(const char* name, int n, const Functor& f) {
  forEachItem(nullptr, name, n, f);
}

}  // namespace fracas
