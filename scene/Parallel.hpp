#pragma once
// Below these sizes a loop runs on one thread: forking costs more than it saves.
// Results never depend on them (every parallel loop writes disjoint slots and
// reductions run in a fixed order); tests set them to 0 to force the parallel path.
#include <omp.h>

#include <algorithm>
#include <utility>

namespace dsem {

struct ParallelThresholds {
  long bodies = 1024;
  long contacts = 256;
};
inline ParallelThresholds parallelThresholds;

// Thread t's share of [0, n) among T threads: contiguous, in order, sizes
// differing by at most one.
inline std::pair<long, long> threadShare(long n, int t, int threads) {
  const long q = n / threads, r = n % threads;
  const long begin = t * q + std::min<long>(t, r);
  return {begin, begin + q + (t < r ? 1 : 0)};
}

// Whether the engines' AVX2 code may run on this processor (x86-64 with
// AVX2). That code gives the bits of the baseline code it stands in for
// (ContactLaw::wideInstructions, BondStrainUpdater::wideInstructions).
inline bool processorHasAvx2() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

// How many threads a loop of n items runs on: all, or one below the fork threshold.
inline int teamFor(long n, long threshold) { return n >= threshold ? omp_get_max_threads() : 1; }

}  // namespace dsem
