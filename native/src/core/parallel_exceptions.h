#pragma once
// An exception may not leave an OpenMP region: it would call std::terminate (and take Blender
// down with it). Code in a region that can throw (InputError, std::bad_alloc from a vector or
// an Eigen matrix growing) runs through run(); the first exception is kept, the work left is
// skipped, and rethrow() raises it on the calling thread after the region.
//
//   ParallelExceptions errors;
//   #pragma omp parallel for
//   for (int i = 0; i < n; ++i) errors.run([&] { work(i); });
//   errors.rethrow();
//
// run() sits inside a worksharing loop's body, never around the loop: every thread still
// reaches the loop's barrier.
#include <atomic>
#include <exception>
#include <mutex>

namespace spheremesh {

class ParallelExceptions {
 public:
  /// Runs body() unless an earlier call threw; returns false if this or an earlier call threw.
  template <typename Body>
  bool run(const Body& body) noexcept {
    if (failed_.load(std::memory_order_relaxed)) return false;
    try {
      body();
      return true;
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!first_) first_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
      return false;
    }
  }

  /// Throws the first exception caught, if any. Call after the region, on one thread.
  void rethrow() const {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  std::exception_ptr first_;
};

}  // namespace spheremesh
