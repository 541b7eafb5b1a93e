// Per-level evaluation tables: for each child vertex, its parent vertices and weights
// in CSR arrays (offsets / indices / weights, three separate arrays). A position
// update runs the tables level by level (sweep). Rows are independent, so the rows of
// a big level are split between two threads; every row is summed in the same order
// whatever the split, so results do not depend on the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace slv::nodes::subdiv {

struct StencilTable {
  std::vector<uint32_t> offsets{0};  // rows + 1
  std::vector<uint32_t> indices;     // parent vertex of each term
  std::vector<double> weights;       // weight of each term

  uint32_t rows() const { return static_cast<uint32_t>(offsets.size() - 1); }
  void clear() { offsets.assign(1, 0); indices.clear(); weights.clear(); }
  size_t memory_bytes() const {
    return offsets.capacity() * 4 + indices.capacity() * 4 + weights.capacity() * 8;
  }
};

// A row being written: terms go straight into the table's arrays; adding a parent that
// is already in the row merges the weights (rows are short: a linear search).
class RowWriter {
 public:
  explicit RowWriter(StencilTable& t) : t_(t) {}
  void add(uint32_t parent, double w) {
    w *= scale_;
    const size_t b = t_.offsets.back();
    for (size_t k = b; k < t_.indices.size(); ++k)
      if (t_.indices[k] == parent) { t_.weights[k] += w; return; }
    t_.indices.push_back(parent);
    t_.weights.push_back(w);
  }
  // Appends a term known not to be in the row yet (no search).
  void push(uint32_t parent, double w) {
    t_.indices.push_back(parent);
    t_.weights.push_back(w * scale_);
  }
  // Every weight added from now on is multiplied by s (to blend two rules:
  // set_scale(w), the sharp mask, set_scale(1 - w), the smooth mask).
  void set_scale(double s) { scale_ = s; }
  void end_row() {
    t_.offsets.push_back(static_cast<uint32_t>(t_.indices.size()));
    scale_ = 1.0;
  }
  StencilTable& table() { return t_; }

 private:
  StencilTable& t_;
  double scale_ = 1.0;
};

// dst[r] = sum of weights * src[indices] for every row r; threads = 1 or 2.
void sweep(const StencilTable& table, const glm::dvec3* src, glm::dvec3* dst, int threads);

}  // namespace slv::nodes::subdiv
