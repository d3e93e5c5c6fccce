// An exception thrown inside an OpenMP region must reach the caller as that exception: left
// to escape the region it would call std::terminate and take Blender down.
#include <gtest/gtest.h>

#include <omp.h>

#include <atomic>
#include <new>

#include "core/parallel_exceptions.h"
#include "input_error_message.h"

using namespace spheremesh;

TEST(ParallelExceptions, FirstThrowInsideARegionSurfacesAfterIt) {
  std::atomic<int> ran{0};
  const std::string message = test::input_error_message([&] {
    ParallelExceptions errors;
#pragma omp parallel for num_threads(2) schedule(static, 1)
    for (int i = 0; i < 1000; ++i) {
      errors.run([&] {
        ++ran;
        if (i == 0) throw InputError("iteration 0 failed");
      });
    }
    errors.rethrow();
  });
  EXPECT_EQ(message, "iteration 0 failed");
  EXPECT_GE(ran.load(), 1);
  EXPECT_LT(ran.load(), 1000);  // the work left after the failure is skipped
}

TEST(ParallelExceptions, BadAllocInThreadSetupKeepsTheBarrier) {
  // A thread whose setup throws still takes part in the worksharing loop (no deadlock), and
  // the allocation failure is what the caller sees.
  ParallelExceptions errors;
#pragma omp parallel num_threads(2)
  {
    const bool ready = errors.run([&] {
      if (omp_get_thread_num() == 1 || omp_get_num_threads() == 1) throw std::bad_alloc();
    });
#pragma omp for
    for (int i = 0; i < 100; ++i) {
      if (ready) errors.run([] {});
    }
  }
  EXPECT_THROW(errors.rethrow(), std::bad_alloc);
}

TEST(ParallelExceptions, NothingThrownNothingRethrown) {
  ParallelExceptions errors;
  int sum = 0;
#pragma omp parallel for reduction(+ : sum)
  for (int i = 0; i < 100; ++i) errors.run([&] { sum += i; });
  EXPECT_NO_THROW(errors.rethrow());
  EXPECT_EQ(sum, 4950);
}
