// A queue of loops run in one launch (LoopBatch.hpp) against the same loops written out one after the other on
// the host: each loop reads what the loops before it wrote at items of other threads' shares, so a loop begun
// before the one before it ended would read stale values. Run by the Serial build and, in the OpenMP build, on
// every thread it has. And the helpers' one path, LoopBatch::addOrRun: queued where given a queue, else at once.
#include "fracas/LoopBatch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace {

constexpr int kItems = 20011;  // prime: the threads' shares end at uneven items

struct Arrays {
  std::vector<double> a, b, c, d;
  Arrays() : a(kItems, -1.0), b(kItems, -1.0), c(kItems, -1.0), d(kItems, -1.0) {}
};

double source(int i) { return std::sin(0.001 * i) * (i + 1); }
int mirror(int i) { return kItems - 1 - i; }
int scattered(int i) { return static_cast<int>((7919LL * i) % kItems); }

// The four loops as plain host code: the expectation.
Arrays writtenOut() {
  Arrays x;
  for (int i = 0; i < kItems; ++i) x.a[i] = source(i);
  for (int i = 0; i < kItems; ++i) x.b[i] = x.a[mirror(i)] + x.a[scattered(i)];
  x.c[0] = x.b[0];
  for (int i = 1; i < kItems; ++i) x.c[i] = x.c[i - 1] + x.b[i];
  for (int i = 0; i < kItems; ++i) x.d[i] = 2.0 * x.c[mirror(i)] - x.b[scattered(i)];
  return x;
}

// The same loops queued: the running sum on one thread, the others split among the threads.
void queue(fracas::LoopBatch& loops, Arrays& x) {
  double *a = x.a.data(), *b = x.b.data(), *c = x.c.data(), *d = x.d.data();
  loops.add("test::source", kItems, [=](int begin, int end) {
    for (int i = begin; i < end; ++i) a[i] = source(i);
  });
  loops.add("test::nothing", 0, [](int, int) { ADD_FAILURE() << "a loop of no items ran"; });
  loops.add("test::mirror", kItems, [=](int begin, int end) {
    for (int i = begin; i < end; ++i) b[i] = a[mirror(i)] + a[scattered(i)];
  });
  loops.addOnOneThread("test::running_sum", kItems, [=](int begin, int end) {
    EXPECT_EQ(begin, 0);
    EXPECT_EQ(end, kItems);
    c[0] = b[0];
    for (int i = 1; i < end; ++i) c[i] = c[i - 1] + b[i];
  });
  loops.add("test::back", kItems, [=](int begin, int end) {
    for (int i = begin; i < end; ++i) d[i] = 2.0 * c[mirror(i)] - b[scattered(i)];
  });
}

bool sameBits(const std::vector<double>& x, const std::vector<double>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), sizeof(double) * x.size()) == 0;
}

void expectSameBits(const Arrays& got, const Arrays& expected) {
  EXPECT_TRUE(sameBits(got.a, expected.a));
  EXPECT_TRUE(sameBits(got.b, expected.b));
  EXPECT_TRUE(sameBits(got.c, expected.c));
  EXPECT_TRUE(sameBits(got.d, expected.d));
}

TEST(LoopBatch, RunsItsLoopsInOrderAsIfOneAfterTheOther) {
  const Arrays expected = writtenOut();
  fracas::LoopBatch loops;
  for (int round = 0; round < 3; ++round) {  // a queue is used again after each run, as in every step
    Arrays x;
    queue(loops, x);
    EXPECT_FALSE(loops.empty());
    loops.run();
    EXPECT_TRUE(loops.empty());
    expectSameBits(x, expected);
  }
}

TEST(LoopBatch, OneLaunchPerLoopGivesTheSameBits) {
  const Arrays expected = writtenOut();
  fracas::LoopBatch loops;
  Arrays x;
  queue(loops, x);
  loops.runOneByOne();
  EXPECT_TRUE(loops.empty());
  expectSameBits(x, expected);
}

TEST(LoopBatch, AddOrRunQueuesWhereGivenAQueueAndElseRunsAtOnce) {
  std::vector<int> now(kItems, 0), later(kItems, 0);
  int *n = now.data(), *l = later.data();
  const auto mark = [](int* x) {
    return [x](int begin, int end) {
      for (int i = begin; i < end; ++i) x[i] += i + 1;
    };
  };
  fracas::LoopBatch loops;
  fracas::LoopBatch::addOrRun(nullptr, "test::now", kItems, mark(n));
  fracas::LoopBatch::addOrRunOnOneThread(nullptr, "test::now_again", kItems, mark(n));
  fracas::LoopBatch::addOrRun(&loops, "test::later", kItems, mark(l));
  fracas::LoopBatch::addOrRunOnOneThread(&loops, "test::later_again", kItems, mark(l));
  for (int i = 0; i < kItems; ++i) ASSERT_EQ(now[i], 2 * (i + 1)) << i;
  for (int i = 0; i < kItems; ++i) ASSERT_EQ(later[i], 0) << i;
  loops.run();
  for (int i = 0; i < kItems; ++i) ASSERT_EQ(later[i], 2 * (i + 1)) << i;
}

TEST(LoopBatch, AnEmptyQueueRunsNothing) {
  fracas::LoopBatch loops;
  EXPECT_TRUE(loops.empty());
  loops.run();
  loops.add("test::nothing", 0, [](int, int) { ADD_FAILURE() << "a loop of no items ran"; });
  EXPECT_TRUE(loops.empty());
  loops.run();
}

}  // namespace
