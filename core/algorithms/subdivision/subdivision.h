// The subdivision node's engine: seven schemes over one refiner, with OpenSubdiv's
// crease semantics and per-level evaluation tables for cheap position updates.
//
//   Subdivider s;
//   s.rebuild(control, {Scheme::CatmullClark, 3, BoundaryInterpolation::EdgeOnly});
//   draw(s.result());
//   s.update_positions(moved_control_positions);   // tables only, no topology work
//
// Catmull-Clark and Loop results carry limit normals (result().normal), recomputed
// after every rebuild and update; their cost is reported apart (stats().normals_ms).
//
// rebuild() refines the topology level by level (compact arrays per level, see
// level.h) and computes each level's points: Catmull-Clark and Loop evaluate their
// masks directly (scheme_*.cpp), the other schemes write every child vertex's mask as
// one CSR table per level (stencil_table.h) and sweep it. update_positions() runs only
// the tables; after a direct rebuild, the first update writes them. Masks, sharpness
// and boundary rules, evaluation: docs/nodes-subdivision.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "quadedge/mesh.h"

namespace slv::algo {

// Values are the SLF_SUBDIVISION_* flag values (spec section 11.1).
// The values are those of SLF_SUBDIVISION_* (slf/flags.cpp declares the names).
enum class Scheme { Triangle = 0, Butterfly = 1, Zorin = 2, Loop = 3, DooSabin = 4, CatmullClark = 5, Sqrt3 = 6 };

// OpenSubdiv's VtxBoundaryInterpolation. EdgeOnly: boundary edges are infinitely sharp
// creases. EdgeAndCorner: also pins vertices with a single incident face. None: as
// EdgeOnly, but faces touching the boundary are dropped (OpenSubdiv makes them holes).
enum class BoundaryInterpolation { None, EdgeOnly, EdgeAndCorner };

struct SubdivisionOptions {
  Scheme scheme = Scheme::CatmullClark;
  int levels = 0;  // 0 = the control mesh itself
  BoundaryInterpolation boundary = BoundaryInterpolation::EdgeOnly;
  // Catmull-Clark and Loop at levels >= 1: result().normal holds the limit surface's
  // normals (limit_normals.h), recomputed with every position update, when the
  // refined mesh has at most kLimitNormalMaxVertices vertices. Other schemes, larger
  // meshes, and this set to false leave result().normal empty (the renderer then
  // averages the facet normals).
  bool limit_normals = true;
};

// "Where cheap": the ring table limit normals need is built once per rebuild and read
// on every update (costs per vertex: docs/bench/subdivision.md), so up to this size
// they add a few milliseconds; beyond it the refined facets are small enough that
// averaged facet normals shade the same to the eye, and rebuilds (a sharpness slider)
// stay lean.
inline constexpr size_t kLimitNormalMaxVertices = 200'000;

// The most levels Subdivider::rebuild makes (more are capped there, with a warning):
// even one facet grows to 4^8 = 65536 quads.
inline constexpr int kMaxSubdivisionLevels = 8;
// Subdivider::rebuild also stops before the refined mesh would pass this many facets
// (refinement multiplies them by about 4 per level), to stay within memory.
inline constexpr size_t kMaxSubdivisionFacets = 8'000'000;

// The levels Subdivider::rebuild makes when `requested` are asked of `facets` control facets: at
// most kMaxSubdivisionLevels, and none past kMaxSubdivisionFacets. by_facets: the
// facet budget is what stopped it (for the warning's wording).
struct LevelCap {
  int levels = 0;
  bool by_facets = false;
};
LevelCap cap_subdivision_levels(size_t facets, int requested);

const char* scheme_name(Scheme s);

struct SubdivisionEngine;  // refined topology and tables (subdivider.cpp)
namespace subdiv {
struct Level;
}

class Subdivider {
 public:
  Subdivider();
  ~Subdivider();
  Subdivider(Subdivider&&) noexcept;
  Subdivider& operator=(Subdivider&&) noexcept;

  // Topology, type, level count or sharpness changed: rebuild refined topology + tables.
  void rebuild(const qe::Mesh& control, const SubdivisionOptions& options);
  // Only control positions changed: run the tables (no topology work). The vector is
  // indexed like control.position; a size mismatch is reported in warnings() and
  // ignored.
  void update_positions(const std::vector<glm::dvec3>& control_positions);

  const qe::Mesh& result() const { return result_; }  // refined mesh at `levels`
  // Warnings to report once, e.g. "triangulated 6 non-triangle facets for LOOP".
  const std::vector<std::string>& warnings() const { return warnings_; }

  struct Stats {
    uint64_t topology_builds = 0, geometry_updates = 0;
    double build_ms = 0, update_ms = 0;  // last rebuild / last update (normals excluded)
    // The last limit normals: vertices given the limit normal, vertices given the
    // averaged facet normal (interior creases and corners, see limit_normals.h), of
    // those the interior crease and corner vertices whose sectors also got their
    // one-sided limit normals (result().sector_normal), time.
    size_t limit_normals = 0, averaged_normals = 0, sector_normal_vertices = 0;
    double normals_ms = 0;
    int two_thread_levels = 0;  // levels of the last rebuild refined by two threads
    // Times the tables for position updates were written: by the rebuild for most
    // schemes, by the first update after it for those whose rebuild evaluates its points
    // directly (Catmull-Clark, Loop). tables_ms: the last writing by an update (part of
    // that update's update_ms).
    uint64_t table_builds = 0;
    double tables_ms = 0;
    // The last rebuild found the control topology of the one before (another scheme,
    // level count or sharpness) and kept the control level's edge pairing.
    bool control_topology_kept = false;
  };
  const Stats& stats() const { return stats_; }

  // 1 or 2 worker threads for the table sweep of large levels (0 = automatic: up to
  // two, as the machine allows). Results do not depend on the thread count.
  void set_threads(int threads) { threads_ = threads; }

  // Child vertex count of every level, 0..levels (level 0 = control vertices).
  std::vector<size_t> level_vertex_counts() const;

 private:
  void run_tables(const std::vector<glm::dvec3>& control_positions);
  // One level of a rebuild (subdivider.cpp): its points from src, returned.
  glm::dvec3* primal_level(int level, const glm::dvec3* src, int threads, bool& parent_closed);
  glm::dvec3* dual_level(int level, const glm::dvec3* src, int threads);
  void last_level_mesh(const subdiv::Level& level);
  void write_pending_tables(int threads);  // see LevelTable::pending
  void update_normals();  // result_.normal for the current positions (see limit_normals)

  std::unique_ptr<SubdivisionEngine> engine_;
  qe::Mesh result_;
  std::vector<std::string> warnings_;
  Stats stats_;
  int threads_ = 0;
};

}  // namespace slv::algo
