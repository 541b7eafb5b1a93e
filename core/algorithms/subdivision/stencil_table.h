// Per-level evaluation tables: for each child vertex, its parent vertices and weights,
// in CSR form (offsets / indices) with the weights kept apart as shared patterns: row r
// reads its k-th weight at pool[wstart[r] + k]. Most rows of a level repeat a few weight
// sequences (every regular quad's face point is 1/4 x 4, every valence-4 vertex the same
// 9 weights), so a row usually points at a pattern already in the pool instead of
// storing 8 bytes per term: less than half the memory to write on a rebuild and to
// read on every position update. A position update runs the tables level by level
// (sweep).
// Rows are independent, so the rows of a big level are split between two threads;
// every row is summed in the same order whatever the split, so results do not depend
// on the thread count.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include <glm/vec3.hpp>

namespace slv::algo::subdiv {

struct StencilTable {
  std::vector<uint32_t> offsets{0};  // rows + 1, into indices
  std::vector<uint32_t> indices;     // parent vertex of each term; may be longer than offsets.back()
  std::vector<uint32_t> wstart;      // per row: where its weights start in pool
  std::vector<double> pool;          // weight patterns, shared between rows

  uint32_t rows() const { return static_cast<uint32_t>(offsets.size() - 1); }
  // Keeps the capacity, and the size of `indices` (the writer overwrites it in place):
  // a rebuild of the same node writes into warm memory and zeroes nothing first.
  void clear() { offsets.assign(1, 0); wstart.clear(); pool.clear(); }
  size_t terms() const { return offsets.back(); }
  // Makes room for about n terms up front (the writer grows the array otherwise).
  void presize_terms(size_t n);
  // The weight of term k (offsets[r] <= k < offsets[r + 1]) of row r.
  double weight(uint32_t r, uint32_t k) const { return pool[wstart[r] + (k - offsets[r])]; }
  size_t memory_bytes() const {
    return offsets.capacity() * 4 + indices.capacity() * 4 + wstart.capacity() * 4 + pool.capacity() * 8;
  }
};

// One row's value: sum over its terms of weight * src[index], in term order.
inline glm::dvec3 row_value(const uint32_t* idx, const double* w, uint32_t n, const glm::dvec3* src) {
  double x = 0, y = 0, z = 0;
  for (uint32_t k = 0; k < n; ++k) {
    const glm::dvec3& p = src[idx[k]];
    x += w[k] * p.x;
    y += w[k] * p.y;
    z += w[k] * p.z;
  }
  return glm::dvec3(x, y, z);
}

// Finds a row's weight sequence in the pool or appends it. It remembers the last
// pattern of each short length, which catches the runs of equal rows a refiner writes
// (all vertex rows of one valence, all face points, all smooth edges); a miss only
// costs pool space, never correctness.
class PatternCache {
 public:
  static constexpr uint32_t kMaxCached = 64;
  PatternCache() { std::memset(last_, 0xff, sizeof last_); }
  uint32_t intern(std::vector<double>& pool, const double* w, uint32_t n) {
    if (n < kMaxCached) {
      const uint32_t at = last_[n];
      if (at != kNone && same(pool.data() + at, w, n)) return at;
    }
    const uint32_t at = static_cast<uint32_t>(pool.size());
    pool.insert(pool.end(), w, w + n);
    if (n < kMaxCached) last_[n] = at;
    return at;
  }

 private:
  static bool same(const double* a, const double* b, uint32_t n) {
    for (uint32_t i = 0; i < n; ++i)
      if (a[i] != b[i]) return false;
    return true;
  }
  static constexpr uint32_t kNone = 0xffffffffu;
  uint32_t last_[kMaxCached];
};

// A row being written: indices go straight into the table (in place), weights into a
// small scratch row; adding a parent that is already in the row merges the weights
// (rows are short: a linear search). end_row() interns the weights. The writer
// remembers where its patterns are in the pool: the table must not be cleared once rows
// have been written through it (clearing before the first row, as every refiner does,
// is fine).
class RowWriter {
 public:
  explicit RowWriter(StencilTable& t) : t_(t) {
    w_.reserve(64);
    std::memset(fixed_, 0xff, sizeof fixed_);
  }
  void add(uint32_t parent, double w) {
    w *= scale_;
    const size_t b = t_.offsets.back();
    for (size_t k = 0; k < w_.size(); ++k)
      if (t_.indices[b + k] == parent) { w_[k] += w; return; }
    append(parent, w);
  }
  // Appends a term known not to be in the row yet (no search).
  void push(uint32_t parent, double w) { append(parent, w * scale_); }
  // Every weight added from now on is multiplied by s (to blend two rules:
  // set_scale(w), the sharp mask, set_scale(1 - w), the smooth mask).
  void set_scale(double s) { scale_ = s; }
  void end_row() {
    const uint32_t n = static_cast<uint32_t>(w_.size());
    t_.wstart.push_back(cache_.intern(t_.pool, w_.data(), n));
    t_.offsets.push_back(t_.offsets.back() + n);
    w_.clear();
    scale_ = 1.0;
  }

  // A whole row whose weights are a fixed pattern of its kind and length (a regular
  // smooth vertex, edge or face), gathered straight into the table: fixed_begin(max)
  // gives room for up to `max` parents; fixed_end(kind, n, weights) keeps the first n,
  // with `weights` filling the pattern, called once per kind and length. A row given up
  // half-way is simply not ended (the room is reused).
  static constexpr uint32_t kFixedKinds = 3, kMaxFixed = 128;
  uint32_t* fixed_begin(uint32_t max) {
    const size_t b = t_.offsets.back();
    if (b + max > t_.indices.size()) grow(b + max - t_.indices.size());
    return t_.indices.data() + b;
  }
  template <class Weights>
  void fixed_end(uint32_t kind, uint32_t n, Weights&& weights) {
    uint32_t& pat = fixed_[kind][n];
    if (pat == kNone) {
      pat = static_cast<uint32_t>(t_.pool.size());
      t_.pool.resize(t_.pool.size() + n);
      weights(t_.pool.data() + pat);
    }
    t_.wstart.push_back(pat);
    t_.offsets.push_back(t_.offsets.back() + n);
  }
  template <class Weights>
  void fixed_row(uint32_t kind, const uint32_t* parents, uint32_t n, Weights&& weights) {
    uint32_t* out = fixed_begin(n);
    for (uint32_t i = 0; i < n; ++i) out[i] = parents[i];
    fixed_end(kind, n, weights);
  }
  StencilTable& table() { return t_; }

 private:
  static constexpr uint32_t kNone = 0xffffffffu;
  void append(uint32_t parent, double w) {
    const size_t k = t_.offsets.back() + w_.size();  // the row's terms so far are w_'s
    if (k == t_.indices.size()) grow(1);
    t_.indices[k] = parent;
    w_.push_back(w);
  }
  void grow(size_t at_least);

  StencilTable& t_;
  std::vector<double> w_;
  PatternCache cache_;
  double scale_ = 1.0;
  uint32_t fixed_[kFixedKinds][kMaxFixed];
};

// One level's table, possibly written in parts (contiguous row ranges, in order) by
// different threads; part i < count covers rows first_row[i] .. + parts[i].rows(). Parts
// beyond count are spare (kept with their memory for a later rebuild that uses them).
struct LevelTable {
  std::vector<StencilTable> parts;
  std::vector<uint32_t> first_row;
  size_t count = 0;
  // The level's points were evaluated without rows (PrimalScheme::evaluate_direct):
  // its rows are still to be written (no parts) before it can be swept.
  bool pending = false;

  uint32_t rows() const { return count == 0 ? 0 : first_row[count - 1] + parts[count - 1].rows(); }
  size_t terms() const {
    size_t n = 0;
    for (size_t i = 0; i < count; ++i) n += parts[i].terms();
    return n;
  }
  // n parts, all empty (their capacity kept).
  void reset(size_t n) {
    if (parts.size() < n) parts.resize(n);
    first_row.assign(parts.size(), 0);
    count = n;
    pending = false;
    for (size_t i = 0; i < n; ++i) parts[i].clear();
  }
};

// dst[r] = sum of weights * src[indices] for every row r; threads = 1 or 2.
void sweep(const StencilTable& table, const glm::dvec3* src, glm::dvec3* dst, int threads);
// The same over every part of a level (two parts on two threads: one each).
void sweep(const LevelTable& table, const glm::dvec3* src, glm::dvec3* dst, int threads);

}  // namespace slv::algo::subdiv
