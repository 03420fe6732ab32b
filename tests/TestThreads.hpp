#pragma once
// Scoped OpenMP settings for tests: a thread count, and forcing every parallel
// loop onto its parallel path (below scene/Parallel.hpp's size thresholds the
// library runs loops serially, so 2 threads would not really split small scenes).
#include "scene/Parallel.hpp"

#include <omp.h>

namespace dsem::testing {

struct ScopedThreads {
  int saved = omp_get_max_threads();
  int savedDynamic = omp_get_dynamic();
  explicit ScopedThreads(int n) {
    omp_set_dynamic(0);
    omp_set_num_threads(n);
  }
  ~ScopedThreads() {
    omp_set_num_threads(saved);
    omp_set_dynamic(savedDynamic);
  }
  ScopedThreads(const ScopedThreads&) = delete;
  ScopedThreads& operator=(const ScopedThreads&) = delete;
};

struct ScopedForceParallel {
  ParallelThresholds saved = parallelThresholds;
  ScopedForceParallel() {
    parallelThresholds.bodies = 0;
    parallelThresholds.contacts = 0;
  }
  ~ScopedForceParallel() { parallelThresholds = saved; }
  ScopedForceParallel(const ScopedForceParallel&) = delete;
  ScopedForceParallel& operator=(const ScopedForceParallel&) = delete;
};

}  // namespace dsem::testing
