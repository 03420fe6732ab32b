#pragma once
// Per-interaction results (a contact's or a bond's force and torques) added to
// per-body sums in parallel, in exactly the order a serial loop over the
// interactions would add them, so the sums have the same bits for any number of
// threads.
//
// Thread t of T takes a contiguous share of the interactions (threadShare), the
// same share it computed the results of, so it reads slots in its own cache.
// Floating-point sums depend on their order, so a body must receive its terms
// in interaction order: a body is owned by the first share that touches it;
// the owner adds its own share's terms at once (phase A, all threads at a
// time: no two threads write one body), and the terms other shares hold for
// it wait until every thread is done (phase B, one thread, share after share).
// With interactions sorted by their first body, as the contact list and the
// bond list are, the waiting terms are the few at the seams between shares.
#include "scene/Parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <utility>
#include <vector>

namespace dsem {

class OrderedReduction {
 public:
  // The plan for n interactions whose bodies are first(k) and second(k), among
  // `bodies` bodies, split among `threads` shares. `version` says which list
  // it is (a revision count): plan again when it changes.
  template <class First, class Second>
  void plan(long n, int threads, long bodies, std::uint64_t version, First first, Second second) {
    n_ = n;
    threads_ = threads;
    version_ = version;
    owner_.assign(bodies, INT_MAX);
    waiting_.assign(n, 0);
    waitingList_.clear();
    for (int t = 0; t < threads; ++t) {
      const auto [begin, end] = threadShare(n, t, threads);
      for (long k = begin; k < end; ++k) {
        if (owner_[first(k)] == INT_MAX) owner_[first(k)] = t;
        if (owner_[second(k)] == INT_MAX) owner_[second(k)] = t;
      }
    }
    for (int t = 0; t < threads; ++t) {
      const auto [begin, end] = threadShare(n, t, threads);
      for (long k = begin; k < end; ++k) {
        const std::uint8_t w = (owner_[first(k)] != t ? 1 : 0) | (owner_[second(k)] != t ? 2 : 0);
        waiting_[k] = w;
        if (w) waitingList_.push_back(k);
      }
    }
  }
  bool plannedFor(long n, int threads, std::uint64_t version) const {
    return n == n_ && threads == threads_ && version == version_;
  }
  // Phase A, thread t: add(k, side) for the terms of its share whose body it
  // owns (side 0: the first body, 1: the second), in interaction order.
  template <class Add>
  void addOwn(int t, Add add) const {
    const auto [begin, end] = threadShare(n_, t, threads_);
    for (long k = begin; k < end; ++k) {
      const std::uint8_t w = waiting_[k];
      if (!(w & 1)) add(k, 0);
      if (!(w & 2)) add(k, 1);
    }
  }
  // Phase B, one thread, after every thread's phase A: the waiting terms.
  template <class Add>
  void addWaiting(Add add) const {
    for (const long k : waitingList_) {
      const std::uint8_t w = waiting_[k];
      if (w & 1) add(k, 0);
      if (w & 2) add(k, 1);
    }
  }
  // Both phases, called by every thread of a parallel region of the planned
  // team: thread t calls measure(k, t) for each k of its share, in order, and
  // adds its own terms; after a barrier, thread 0 adds the waiting ones. A
  // smaller team than planned (nested, or limited): thread 0 does it all, in
  // order, as measure(k, 0).
  template <class Measure, class Add>
  void measureAndAdd(Measure measure, Add add) const {
    measureAndAdd(
        measure, [](int) {}, add);
  }
  // The same with finish(t) called after thread t's last measure and before
  // any of its adds: for a measure that holds back results to compute several
  // at once.
  template <class Measure, class Finish, class Add>
  void measureAndAdd(Measure measure, Finish finish, Add add) const {
    measureRangeAndAdd(
        [&](long begin, long end, int t) {
          for (long k = begin; k < end; ++k) measure(k, t);
          finish(t);
        },
        add);
  }
  // The same with the share measured in one call, measureRange(begin, end, t)
  // for a non-empty [begin, end): for a measure whose per-share setup is
  // worth doing once, or that must be one function to be compiled for
  // another instruction set.
  template <class MeasureRange, class Add>
  void measureRangeAndAdd(MeasureRange measureRange, Add add) const {
    const int t = omp_get_thread_num();
    const bool split = omp_get_num_threads() == threads_;
    const auto [begin, end] = split ? threadShare(n_, t, threads_) : std::pair<long, long>{0, t == 0 ? n_ : 0};
    if (begin < end) measureRange(begin, end, split ? t : 0);
    if (split) addOwn(t, add);
#pragma omp barrier
    if (t != 0) return;
    if (split) {
      addWaiting(add);
    } else {
      for (long k = 0; k < n_; ++k) add(k, 0), add(k, 1);
    }
  }

 private:
  long n_ = -1;
  int threads_ = 0;
  std::uint64_t version_ = 0;
  std::vector<int> owner_;             // per body: the first share touching it
  std::vector<std::uint8_t> waiting_;  // per interaction: bit 0, its first body's term waits; bit 1, its second's
  std::vector<long> waitingList_;      // interactions with a waiting term, in order
};

}  // namespace dsem
