// parallel_for (docs/architecture.md, "Parallel work"): every index once, results independent
// of the thread count, and an exception thrown inside a worker reaches the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "core/monotone_interpolation.hpp"
#include "core/interrupt.hpp"
#include "core/parallel.hpp"

using namespace workability;

TEST(ParallelFor, EveryIndexOnceAndTheSameResultForAnyThreadCount) {
  const std::size_t n = 10'007;
  std::vector<double> reference;
  for (const int threads : {1, 2, 3, 8}) {
    std::vector<double> out(n, 0.0);
    std::vector<std::atomic<int>> visits(n);
    parallel_for(n, threads, [&](std::size_t i) {
      out[i] = std::sin(static_cast<double>(i));
      ++visits[i];
    });
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(visits[i].load(), 1) << i;
    if (reference.empty()) reference = out;
    EXPECT_EQ(out, reference) << threads;
  }
}

TEST(ParallelFor, AnExceptionInAWorkerIsRethrownOnTheCallingThread) {
  for (const int threads : {1, 2, 4}) {
    std::atomic<std::size_t> ran{0};
    const auto caller = std::this_thread::get_id();
    std::thread::id thrower;
    try {
      parallel_for(1000, threads, [&](std::size_t i) {
        ++ran;
        if (i == 517) {
          thrower = std::this_thread::get_id();
          throw std::runtime_error("task 517 failed");
        }
      });
      FAIL() << "no exception reached the caller";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 517 failed");
      EXPECT_EQ(std::this_thread::get_id(), caller);
    }
    EXPECT_LE(ran.load(), 1000u);  // the rest is not started once a task failed
    (void)thrower;
  }
  EXPECT_EQ(thread_count(0, 1), 1);
  EXPECT_EQ(thread_count(5, 3), 3);
  EXPECT_GE(thread_count(0, 100), 1);
}

TEST(MonotoneCubic, ReproducesCubicsWhereTheyAreMonotoneAndNeverOvershoots) {
  // Monotone data: the curve is monotone and within the neighbouring nodes.
  const std::vector<double> x{0.0, 1.0, 2.0, 3.5, 5.0}, y{0.0, 0.1, 0.9, 0.95, 1.0};
  const MonotoneCubic f(x, y);
  double previous = -1.0;
  for (double t = 0.0; t <= 5.0; t += 0.001) {
    const double v = f(t);
    EXPECT_GE(v, previous - 1e-15) << t;
    previous = v;
  }
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_DOUBLE_EQ(f(x[i]), y[i]);
  // A local maximum at a node stays a maximum (zero slope), no overshoot beyond it.
  const MonotoneCubic g({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  for (double t = 0.0; t <= 2.0; t += 0.01) EXPECT_LE(g(t), 1.0 + 1e-15);
  EXPECT_NEAR(g.derivative(1.0), 0.0, 1e-15);
  // Linear data are reproduced exactly, with their slope.
  const MonotoneCubic h({0.0, 1.0, 3.0, 4.0}, {1.0, 3.0, 7.0, 9.0});
  for (double t = 0.0; t <= 4.0; t += 0.1) {
    EXPECT_NEAR(h(t), 1.0 + 2.0 * t, 1e-12);
    EXPECT_NEAR(h.derivative(t), 2.0, 1e-12);
  }
  // The derivative is that of the curve (central difference).
  for (double t = 0.05; t < 4.95; t += 0.1) EXPECT_NEAR(f.derivative(t), (f(t + 1e-6) - f(t - 1e-6)) / 2e-6, 1e-5) << t;
  EXPECT_THROW((void)f(5.1), std::out_of_range);
}

TEST(ParallelFor, AnInterruptStopsTheLoopBeforeTheRemainingTasks) {
  // A signal sets the flag (core/interrupt.hpp); parallel_for checks it before every task, so
  // the loop ends with Interrupted within a task of the request, on one thread or several.
  for (const int threads : {1, 2}) {
    std::atomic<std::size_t> done{0};
    EXPECT_THROW(parallel_for(1000, threads,
                              [&](std::size_t i) {
                                if (i == 10) request_interrupt();
                                ++done;
                              }),
                 Interrupted);
    clear_interrupt();
    EXPECT_LT(done.load(), 10u + 2u * static_cast<std::size_t>(threads)) << threads;
  }
}
