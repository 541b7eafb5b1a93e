// Broad phase of the self-intersection count: facets are fan-triangulated, their
// bounding boxes binned into a uniform grid, and each candidate pair is reported once
// (in the cell holding the minimum corner of the two boxes' overlap).
#include "algorithms/offset/self_intersections.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/common.hpp>

namespace slv::algo {

using glm::dvec3;
using namespace offset_detail;

namespace {

struct Box {
  dvec3 lo, hi;
  bool overlaps(const Box& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y &&
           lo.z <= o.hi.z && o.lo.z <= hi.z;
  }
};

struct Triangles {
  std::vector<uint32_t> start;  // per facet: first triangle, then the end
  std::vector<uint32_t> id;     // 3 vertex ids per triangle
};

Triangles fan_triangulate(const qe::Mesh& mesh, std::vector<Box>& boxes) {
  Triangles t;
  std::vector<qe::Index> loop;
  for (qe::Index f = 0; f < mesh.face_count(); ++f) {
    if (mesh.is_hole(f) || mesh.face_edge(f) == qe::kNone) continue;
    loop.clear();
    const qe::QEdge s = mesh.face_edge(f);
    qe::QEdge e = s;
    do {
      loop.push_back(mesh.org(e));
      e = mesh.lnext(e);
    } while (e != s && loop.size() <= 2 * mesh.edge_capacity());
    // A facet with a non-finite coordinate cannot be placed in the grid: skip it.
    bool finite = true;
    Box b{mesh.position[loop[0]], mesh.position[loop[0]]};
    for (qe::Index v : loop) {
      const dvec3& p = mesh.position[v];
      finite = finite && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
      b.lo = glm::min(b.lo, p);
      b.hi = glm::max(b.hi, p);
    }
    if (!finite) continue;
    t.start.push_back(static_cast<uint32_t>(t.id.size() / 3));
    boxes.push_back(b);
    for (size_t i = 1; i + 1 < loop.size(); ++i) {
      const dvec3 &p0 = mesh.position[loop[0]], &p1 = mesh.position[loop[i]],
                  &p2 = mesh.position[loop[i + 1]];
      if (triangle_degenerate(p0, p1, p2)) continue;
      t.id.insert(t.id.end(), {loop[0], loop[i], loop[i + 1]});
    }
  }
  t.start.push_back(static_cast<uint32_t>(t.id.size() / 3));
  return t;
}

bool facets_intersect(const qe::Mesh& mesh, const Triangles& t, size_t f, size_t g) {
  for (uint32_t i = t.start[f]; i < t.start[f + 1]; ++i) {
    const uint32_t* ia = &t.id[3 * i];
    const dvec3 a[3] = {mesh.position[ia[0]], mesh.position[ia[1]], mesh.position[ia[2]]};
    const Box ba{glm::min(a[0], glm::min(a[1], a[2])), glm::max(a[0], glm::max(a[1], a[2]))};
    for (uint32_t j = t.start[g]; j < t.start[g + 1]; ++j) {
      const uint32_t* ib = &t.id[3 * j];
      const dvec3 b[3] = {mesh.position[ib[0]], mesh.position[ib[1]], mesh.position[ib[2]]};
      const Box bb{glm::min(b[0], glm::min(b[1], b[2])),
                   glm::max(b[0], glm::max(b[1], b[2]))};
      if (ba.overlaps(bb) && triangles_intersect(a, ia, b, ib)) return true;
    }
  }
  return false;
}

}  // namespace

size_t count_intersecting_facet_pairs(const qe::Mesh& mesh) {
  std::vector<Box> boxes;
  const Triangles tris = fan_triangulate(mesh, boxes);
  const size_t n = boxes.size();
  if (n < 2) return 0;
  Box all = boxes[0];
  double extent_sum = 0;
  for (const Box& b : boxes) {
    all.lo = glm::min(all.lo, b.lo);
    all.hi = glm::max(all.hi, b.hi);
    const dvec3 d = b.hi - b.lo;
    extent_sum += std::max(d.x, std::max(d.y, d.z));
  }
  // Cells about twice the mean facet size, but no more cells than about 4 per facet.
  const dvec3 size = glm::max(all.hi - all.lo, dvec3(1e-300));
  double cell = std::max(2 * extent_sum / n, 1e-300);
  auto cells_along = [&](double c, int axis) {
    return static_cast<size_t>(std::min(std::floor(size[axis] / c) + 1, 1e6));
  };
  for (int i = 0; i < 200 && cells_along(cell, 0) * cells_along(cell, 1) *
                                    cells_along(cell, 2) > 4 * n + 64; ++i)
    cell *= 1.5;
  const size_t nx = cells_along(cell, 0), ny = cells_along(cell, 1),
               nz = cells_along(cell, 2);
  auto coord = [&](double x, double lo, size_t count) {
    const double c = std::floor((x - lo) / cell);
    return static_cast<size_t>(std::clamp(c, 0.0, static_cast<double>(count - 1)));
  };
  auto cell_range = [&](const Box& b, size_t lo[3], size_t hi[3]) {
    const size_t counts[3] = {nx, ny, nz};
    for (int a = 0; a < 3; ++a) {
      lo[a] = coord(b.lo[a], all.lo[a], counts[a]);
      hi[a] = coord(b.hi[a], all.lo[a], counts[a]);
    }
  };
  // Bin facets into cells (counting sort into CSR arrays).
  const size_t ncells = nx * ny * nz;
  std::vector<uint32_t> cell_start(ncells + 1, 0);
  std::vector<uint32_t> members;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint32_t> fill;
    if (pass == 1) {
      for (size_t c = 0; c < ncells; ++c) cell_start[c + 1] += cell_start[c];
      members.resize(cell_start[ncells]);
      fill.assign(cell_start.begin(), cell_start.end() - 1);
    }
    for (uint32_t f = 0; f < n; ++f) {
      size_t lo[3], hi[3];
      cell_range(boxes[f], lo, hi);
      for (size_t z = lo[2]; z <= hi[2]; ++z)
        for (size_t y = lo[1]; y <= hi[1]; ++y)
          for (size_t x = lo[0]; x <= hi[0]; ++x) {
            const size_t c = (z * ny + y) * nx + x;
            if (pass == 0) ++cell_start[c + 1];
            else members[fill[c]++] = f;
          }
    }
  }
  size_t count = 0;
  for (size_t z = 0; z < nz; ++z)
    for (size_t y = 0; y < ny; ++y)
      for (size_t x = 0; x < nx; ++x) {
        const size_t c = (z * ny + y) * nx + x;
        for (uint32_t i = cell_start[c]; i < cell_start[c + 1]; ++i)
          for (uint32_t j = i + 1; j < cell_start[c + 1]; ++j) {
            const uint32_t f = members[i], g = members[j];
            const Box &bf = boxes[f], &bg = boxes[g];
            if (!bf.overlaps(bg)) continue;
            // Report the pair only in the cell of its overlap's minimum corner.
            const dvec3 corner = glm::max(bf.lo, bg.lo);
            if (coord(corner.x, all.lo.x, nx) != x || coord(corner.y, all.lo.y, ny) != y ||
                coord(corner.z, all.lo.z, nz) != z)
              continue;
            if (facets_intersect(mesh, tris, f, g)) ++count;
          }
      }
  return count;
}

}  // namespace slv::algo
