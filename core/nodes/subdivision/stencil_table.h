// Per-level evaluation tables: for each child vertex, its parent vertices and weights,
// in CSR form (offsets / indices) with the weights kept apart as shared patterns: row r
// reads its k-th weight at pool[wstart[r] + k]. Most rows of a level repeat a few weight
// sequences (every regular quad's face point is 1/4 x 4, every valence-4 vertex the same
// 9 weights), so a row usually points at a pattern already in the pool instead of
// storing 8 bytes per term: a third of the memory to write on a rebuild and to read on
// every position update. A position update runs the tables level by level (sweep).
// Rows are independent, so the rows of a big level are split between two threads;
// every row is summed in the same order whatever the split, so results do not depend
// on the thread count.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include <glm/vec3.hpp>

namespace slv::nodes::subdiv {

struct StencilTable {
  std::vector<uint32_t> offsets{0};  // rows + 1, into indices
  std::vector<uint32_t> indices;     // parent vertex of each term
  std::vector<uint32_t> wstart;      // per row: where its weights start in pool
  std::vector<double> pool;          // weight patterns, shared between rows

  uint32_t rows() const { return static_cast<uint32_t>(offsets.size() - 1); }
  // Keeps the capacity: a rebuild of the same node writes into warm memory.
  void clear() { offsets.assign(1, 0); indices.clear(); wstart.clear(); pool.clear(); }
  size_t terms() const { return indices.size(); }
  // The weight of term k (offsets[r] <= k < offsets[r + 1]) of row r.
  double weight(uint32_t r, uint32_t k) const { return pool[wstart[r] + (k - offsets[r])]; }
  size_t memory_bytes() const {
    return offsets.capacity() * 4 + indices.capacity() * 4 + wstart.capacity() * 4 + pool.capacity() * 8;
  }
};

// Finds a row's weight sequence in the pool or appends it. It remembers the last
// pattern of each short length, which catches the runs of equal rows a refiner writes
// (all vertex rows of one valence, all face points, all smooth edges); a miss only
// costs pool space, never correctness.
class PatternCache {
 public:
  static constexpr uint32_t kMaxCached = 64;
  void reset() { std::memset(last_, 0xff, sizeof last_); }
  PatternCache() { reset(); }
  uint32_t intern(std::vector<double>& pool, const double* w, uint32_t n) {
    if (n < kMaxCached) {
      const uint32_t at = last_[n];
      if (at != kNone && std::memcmp(pool.data() + at, w, n * sizeof(double)) == 0) return at;
    }
    const uint32_t at = static_cast<uint32_t>(pool.size());
    pool.insert(pool.end(), w, w + n);
    if (n < kMaxCached) last_[n] = at;
    return at;
  }

 private:
  static constexpr uint32_t kNone = 0xffffffffu;
  uint32_t last_[kMaxCached];
};

// A row being written: terms collect in a small scratch row; adding a parent that is
// already in the row merges the weights (rows are short: a linear search). end_row()
// moves the indices into the table and interns the weights.
class RowWriter {
 public:
  explicit RowWriter(StencilTable& t) : t_(t) {
    idx_.reserve(64);
    w_.reserve(64);
  }
  void add(uint32_t parent, double w) {
    w *= scale_;
    for (size_t k = 0; k < idx_.size(); ++k)
      if (idx_[k] == parent) { w_[k] += w; return; }
    idx_.push_back(parent);
    w_.push_back(w);
  }
  // Appends a term known not to be in the row yet (no search).
  void push(uint32_t parent, double w) {
    idx_.push_back(parent);
    w_.push_back(w * scale_);
  }
  // Every weight added from now on is multiplied by s (to blend two rules:
  // set_scale(w), the sharp mask, set_scale(1 - w), the smooth mask).
  void set_scale(double s) { scale_ = s; }
  void end_row() {
    const uint32_t n = static_cast<uint32_t>(idx_.size());
    t_.indices.insert(t_.indices.end(), idx_.begin(), idx_.end());
    t_.wstart.push_back(cache_.intern(t_.pool, w_.data(), n));
    t_.offsets.push_back(static_cast<uint32_t>(t_.indices.size()));
    idx_.clear();
    w_.clear();
    scale_ = 1.0;
  }
  StencilTable& table() { return t_; }

 private:
  StencilTable& t_;
  std::vector<uint32_t> idx_;
  std::vector<double> w_;
  PatternCache cache_;
  double scale_ = 1.0;
};

// dst[r] = sum of weights * src[indices] for every row r; threads = 1 or 2.
void sweep(const StencilTable& table, const glm::dvec3* src, glm::dvec3* dst, int threads);

}  // namespace slv::nodes::subdiv
