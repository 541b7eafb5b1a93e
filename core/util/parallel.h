// Splitting a loop between two threads: the machine this viewer targets has few cores,
// and the per-frame loops (normals, offsets) are memory-bound, so two halves is all
// that pays. Below `min_items` a thread costs more than it saves (starting one is not
// free), and the loop runs on the caller's thread alone.
#pragma once

#include <cstddef>
#include <thread>
#include <vector>

namespace slv::util {

// Whether these helpers may use a second thread: by default when the machine has two
// cores or more. Set once at start-up (or by a test comparing one and two threads);
// not meant to change while a loop runs.
inline bool& second_thread_allowed() {
  static bool allowed = std::thread::hardware_concurrency() >= 2;
  return allowed;
}

// True if parallel_halves would use a second thread for n items.
inline bool use_two_threads(size_t n, size_t min_items) {
  return second_thread_allowed() && n >= min_items;
}

// Runs work() here, then joins `other`, also when work() throws (a cancelled evaluation,
// util/progress.h, unwinds from the calling thread's half): a std::thread destroyed
// while joinable ends the process.
template <class Work>
void joined_on_unwind(std::thread& other, Work&& work) {
  try {
    work();
  } catch (...) {
    other.join();
    throw;
  }
  other.join();
}

// Calls body(lo, hi) on [0, n/2) here and on [n/2, n) in a second thread (or body(0, n)
// once, when that does not pay). body must not write what the other half reads.
template <class Body>
void parallel_halves(size_t n, size_t min_items, Body&& body) {
  if (!use_two_threads(n, min_items)) {
    body(size_t(0), n);
    return;
  }
  std::thread other([&] { body(n / 2, n); });
  joined_on_unwind(other, [&] { body(size_t(0), n / 2); });
}

// Runs first() here and second() in another thread, and returns when both are done.
template <class First, class Second>
void run_both(First&& first, Second&& second) {
  std::thread other([&] { second(); });
  joined_on_unwind(other, first);
}

// Scatter sums (per-vertex normals from facets, say) over items [0, n): sum is resized
// to m and zeroed, and add(sum, lo, hi) adds the contributions of items [lo, hi) into
// it. With two threads the second half is summed into `scratch` (kept by the caller
// between frames, so it is not reallocated) and then added into `sum`.
template <class T, class Add>
void parallel_sum(size_t n, size_t min_items, size_t m, std::vector<T>& sum,
                  std::vector<T>& scratch, Add&& add) {
  auto sum_range = [&](std::vector<T>& into, size_t lo, size_t hi) {
    into.assign(m, T(0));
    add(into, lo, hi);
  };
  if (!use_two_threads(n, min_items)) {
    sum_range(sum, 0, n);
    return;
  }
  run_both([&] { sum_range(sum, 0, n / 2); }, [&] { sum_range(scratch, n / 2, n); });
  parallel_halves(m, 0, [&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) sum[i] += scratch[i];
  });
}

}  // namespace slv::util
