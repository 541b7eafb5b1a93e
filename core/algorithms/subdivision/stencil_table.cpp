#include "algorithms/subdivision/stencil_table.h"

#include <algorithm>
#include <thread>

#include "quadedge/big_arrays.h"

namespace slv::algo::subdiv {

void StencilTable::presize_terms(size_t n) {
  if (indices.size() >= n) return;
  if (indices.capacity() < n) {
    std::vector<uint32_t>().swap(indices);  // contents are not kept: call before writing
    qe::reserve_big(indices, n);
  }
  indices.resize(n);
}

void RowWriter::grow(size_t at_least) {
  std::vector<uint32_t>& v = t_.indices;
  const size_t want = std::max({v.size() + at_least, v.size() * 3 / 2, size_t(1024)});
  if (v.capacity() < want) {
    std::vector<uint32_t> bigger;
    qe::reserve_big(bigger, want);
    bigger.assign(v.begin(), v.begin() + (t_.offsets.back() + w_.size()));
    v.swap(bigger);
  }
  v.resize(want);
}

namespace {

// Points are packed xyz (not three arrays): each term then gathers one 24-byte record,
// one cache line, where split arrays would touch three lines at random places.
void sweep_rows(const StencilTable& t, const glm::dvec3* src, glm::dvec3* dst, uint32_t r0, uint32_t r1) {
  const uint32_t* off = t.offsets.data();
  const uint32_t* idx = t.indices.data();
  const uint32_t* ws = t.wstart.data();
  const double* pool = t.pool.data();
  for (uint32_t r = r0; r < r1; ++r) dst[r] = row_value(idx + off[r], pool + ws[r], off[r + 1] - off[r], src);
}

}  // namespace

void sweep(const StencilTable& t, const glm::dvec3* src, glm::dvec3* dst, int threads) {
  const uint32_t n = t.rows();
  constexpr uint32_t kMinRowsPerThread = 1u << 15;  // below this a thread costs more than it saves
  if (threads < 2 || n < 2 * kMinRowsPerThread) {
    sweep_rows(t, src, dst, 0, n);
    return;
  }
  // Split by terms, not rows, so both halves do the same work.
  const uint32_t half_terms = t.offsets[n] / 2;
  uint32_t lo = 0, hi = n;
  while (lo < hi) {  // first row whose offset reaches half the terms
    const uint32_t mid = (lo + hi) / 2;
    if (t.offsets[mid] < half_terms) lo = mid + 1; else hi = mid;
  }
  std::thread other(sweep_rows, std::cref(t), src, dst, lo, n);
  sweep_rows(t, src, dst, 0, lo);
  other.join();
}

void sweep(const LevelTable& t, const glm::dvec3* src, glm::dvec3* dst, int threads) {
  if (threads >= 2 && t.count == 2 && t.parts[0].rows() > 0 && t.parts[1].rows() > 0) {
    std::thread other([&] { sweep(t.parts[1], src, dst + t.first_row[1], 1); });
    sweep(t.parts[0], src, dst + t.first_row[0], 1);
    other.join();
    return;
  }
  for (size_t i = 0; i < t.count; ++i) sweep(t.parts[i], src, dst + t.first_row[i], threads);
}

}  // namespace slv::algo::subdiv
