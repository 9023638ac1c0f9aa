#pragma once
// The loops of a step run in one parallel launch. On two OpenMP threads each launch (a fork and a join) costs
// about 3 us, a barrier between two loops inside one launch under 1 us, and a step has about ten loops
// (docs/performance.md). Queued loops run in the order queued, each finished by every thread before the next
// begins, so a queue gives the results of launching its loops one by one, bit for bit: every item of a loop is
// independent of the others, and which thread runs it changes nothing.
//
// A loop is body(begin, end) over its items 0 .. count - 1; each thread takes one contiguous share of every loop,
// as a static schedule would. Bodies are host code that launches nothing (inside the launch, a Kokkos
// parallel_for would run on every thread at once).
#include <functional>
#include <vector>

namespace fracas {

class LoopBatch {
 public:
  using Body = std::function<void(int begin, int end)>;

  // Queues a loop over count items, split among the threads.
  void add(const char* name, int count, Body body) { push(name, count, std::move(body), false); }
  // Queues a loop over a few items (a boundary's nodes), run by one thread while the others wait: splitting it
  // would cost more than it saves.
  void addOnOneThread(const char* name, int count, Body body) { push(name, count, std::move(body), true); }

  // The same into `loops` where given, else run at once (a queue of one): the one path of every loop helper.
  static void addOrRun(LoopBatch* loops, const char* name, int count, Body body);
  static void addOrRunOnOneThread(LoopBatch* loops, const char* name, int count, Body body);

  // Runs the queued loops and empties the queue: in one launch, or on the calling thread where every loop is
  // for one thread (waking the others would cost more than such loops do); FRACAS_LOOPS_APART in the
  // environment makes it runOneByOne, for a profiler's per-kernel times.
  void run();
  // The same, one launch per loop under the loop's name.
  void runOneByOne();
  bool empty() const { return loops_.empty(); }

 private:
  struct Loop {
    const char* name;
    int count;
    Body body;
    bool oneThread;
  };
  void push(const char* name, int count, Body body, bool oneThread);
  void runTogether();
  void runHere();

  std::vector<Loop> loops_;
};

}  // namespace fracas
