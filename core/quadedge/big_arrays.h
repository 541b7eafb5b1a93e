// Large scratch and mesh arrays: reserve with transparent huge pages where the
// system offers them (Linux THP in "madvise" mode, Debian's default). A million-facet
// build touches a few hundred MB of fresh memory; with 4 KB pages the page faults
// alone cost more than the build itself on a virtual machine (docs/bench/kernel.md),
// with 2 MB pages they are negligible. Purely a hint: semantics unchanged.
#pragma once

#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace slv::qe {

template <class T>
void reserve_big(std::vector<T>& v, size_t n) {
  v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr size_t kHuge = size_t(2) << 20;
  const size_t bytes = v.capacity() * sizeof(T);
  if (bytes < 2 * kHuge) return;
  const uintptr_t b = reinterpret_cast<uintptr_t>(v.data());
  const uintptr_t lo = (b + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t hi = (b + bytes) & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#endif
}

// v resized to n, on huge pages when large: the storage is renewed (not grown in
// place) when it is too small, so a node's scratch array that is reused between
// rebuilds keeps its capacity and new capacity gets the hint.
template <class T>
void big_resize(std::vector<T>& v, size_t n) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);
    reserve_big(v, n);
  }
  v.resize(n);
}

// v = n copies of x, on huge pages when large.
template <class T>
void assign_big(std::vector<T>& v, size_t n, const T& x) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);
    reserve_big(v, n);
  }
  v.assign(n, x);
}

}  // namespace slv::qe
