// The Subdivider: control mesh -> level 0, the scheme's refiner level by level
// (keeping the levels and the tables), each level's points, and the last level
// delivered as a qe::Mesh (level_mesh.h). Position updates sweep the tables; a scheme
// with a direct form (Catmull-Clark, Loop) evaluates a rebuild's points without them
// and leaves them to the first update.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "algorithms/subdivision/control_level.h"
#include "algorithms/subdivision/face_origin.h"
#include "algorithms/subdivision/level_mesh.h"
#include "algorithms/subdivision/limit_normals.h"
#include "algorithms/subdivision/other_refiners.h"
#include "algorithms/subdivision/primal_child_mesh.h"
#include "algorithms/subdivision/primal_scheme.h"
#include "algorithms/subdivision/subdivision.h"
#include "util/parallel.h"
#include "util/progress.h"

namespace slv::algo {

using subdiv::Level;
using subdiv::LevelTable;
using subdiv::StencilTable;

struct SubdivisionEngine {
  SubdivisionOptions options;
  size_t control_vertices = 0;
  std::vector<LevelTable> tables;                   // level l -> l + 1 (see LevelTable::pending)
  std::vector<uint32_t> level_rows;                 // child vertices of level l -> l + 1
  subdiv::StencilTable scratch;                     // rows of directly evaluated levels' leftovers
  std::unique_ptr<subdiv::PrimalScheme> primal;     // writes the pending tables
  std::vector<Level> levels;                        // 0 .. levels-1 (the last one is never built
                                                    // when its mesh is written from its parent)
  std::vector<std::vector<glm::dvec3>> buffers;     // positions of levels 1 .. levels-1
  std::vector<uint32_t> copy_sources;               // output vertices beyond the last level (bow-tie copies)
  size_t last_level_vertices = 0;
  bool passthrough = false;                         // levels == 0: the control mesh itself
  subdiv::LimitNormals normals;                     // prepared at rebuild (when wanted)
  // The control facets' surfaces, when any facet has one (then the levels track their
  // faces' origins, face_origin.h); the result's facets take their origin's.
  std::vector<int32_t> control_surface;
  std::vector<uint32_t> scratch_origin;             // the origins of a mesh written from its parent
  std::vector<int32_t> scratch_surface;             // per face of the last level
  bool normals_prepared = false;

  // The bow-tie copies take the position of the vertex they copy.
  void copy_split_vertices(std::vector<glm::dvec3>& position) const {
    for (size_t i = 0; i < copy_sources.size(); ++i) position[last_level_vertices + i] = position[copy_sources[i]];
  }
};

const char* scheme_name(Scheme s) {
  switch (s) {
    case Scheme::Triangle: return "TRIANGLE";
    case Scheme::Butterfly: return "BUTTERFLY";
    case Scheme::Zorin: return "ZORIN";
    case Scheme::Loop: return "LOOP";
    case Scheme::DooSabin: return "DOO_SABIN";
    case Scheme::CatmullClark: return "CATMULL_CLARK";
    case Scheme::Sqrt3: return "SQRT_3";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool triangle_only(Scheme s) {
  return s == Scheme::Triangle || s == Scheme::Butterfly || s == Scheme::Zorin || s == Scheme::Loop || s == Scheme::Sqrt3;
}

std::unique_ptr<subdiv::PrimalScheme> primal_scheme(Scheme s) {
  switch (s) {
    case Scheme::Triangle: return subdiv::make_linear_triangle();
    case Scheme::Butterfly: return subdiv::make_butterfly();
    case Scheme::Zorin: return subdiv::make_zorin();
    case Scheme::Loop: return subdiv::make_loop();
    case Scheme::CatmullClark: return subdiv::make_catmull_clark();
    default: return nullptr;
  }
}

// No sharp or boundary edge, sharp vertex, hole or isolated vertex: every vertex of the
// level and of its children follows the smooth rules.
bool smooth_closed(const Level& level) {
  for (uint32_t e = 0; e < level.edge_count(); ++e)
    if (level.edge_sharpness[e] != 0.0f || level.is_boundary_edge(e)) return false;
  for (uint32_t v = 0; v < level.vertex_count; ++v)
    if (level.vertex_sharpness[v] != 0.0f || level.valence(v) == 0) return false;
  return !level.has_holes();
}

// Levels with fewer child vertices stay on one thread (a thread costs more than it saves).
constexpr uint32_t kParallelRows = 1u << 16;

int thread_count(int requested) {
  if (requested > 0) return std::min(requested, 2);
  return util::second_thread_allowed() ? 2 : 1;  // the same policy as every per-frame loop
}

}  // namespace

Subdivider::Subdivider() = default;
Subdivider::~Subdivider() = default;
Subdivider::Subdivider(Subdivider&&) noexcept = default;
Subdivider& Subdivider::operator=(Subdivider&&) noexcept = default;

LevelCap cap_subdivision_levels(size_t facets, int requested) {
  int fit = 0;
  for (size_t f = std::max<size_t>(1, facets); fit < kMaxSubdivisionLevels && f * 4 <= kMaxSubdivisionFacets; f *= 4)
    ++fit;
  LevelCap c;
  c.levels = std::clamp(requested, 0, fit);
  c.by_facets = requested > fit && fit < kMaxSubdivisionLevels;
  return c;
}

void Subdivider::rebuild(const qe::Mesh& control, const SubdivisionOptions& options_in) {
  const auto t0 = Clock::now();
  warnings_.clear();
  SubdivisionOptions options = options_in;
  // The one level cap: at most kMaxSubdivisionLevels, and none past the facet budget.
  const size_t facets = control.facet_count();
  const LevelCap cap = cap_subdivision_levels(facets, std::max(0, options.levels));
  if (options.levels < 0) {
    warnings_.push_back("subdivisions " + std::to_string(options.levels) + " is negative; using 0");
  } else if (cap.levels < options.levels) {
    warnings_.push_back(std::to_string(options.levels) + " subdivisions " +
                        (cap.by_facets ? "of " + std::to_string(facets) + " facets would exceed " +
                                             std::to_string(kMaxSubdivisionFacets / 1'000'000) + "M facets"
                                       : "are more than the " + std::to_string(cap.levels) + " slideview makes") +
                        "; using " + std::to_string(cap.levels) +
                        (cap.by_facets ? "" : " (each level makes about 4 times the facets: more are too many)"));
  }
  options.levels = cap.levels;
  // The engine is reused: its tables and buffers keep their capacity, so rebuilding the
  // same node (a sharpness slider, a topology edit) does not fault in fresh memory.
  if (!engine_) engine_ = std::make_unique<SubdivisionEngine>();
  SubdivisionEngine& E = *engine_;
  E.options = options;
  E.control_vertices = control.vertex_count();
  E.passthrough = false;
  E.normals_prepared = false;  // the topology (or sharpness) may have changed
  E.copy_sources.clear();
  E.last_level_vertices = 0;
  ++stats_.topology_builds;
  stats_.two_thread_levels = 0;

  if (options.levels == 0) {
    E.tables.clear();
    E.level_rows.clear();
    E.buffers.clear();
    E.passthrough = true;
    result_ = control;
    stats_.build_ms = ms_since(t0);
    update_normals();  // (the control mesh keeps its own normals)
    return;
  }

  subdiv::ControlLevelReport rep;
  // Levels are kept in the engine between rebuilds (like the tables) so that a rebuild
  // of the same node writes into memory it already has.
  if (E.levels.size() < size_t(options.levels) + 1) E.levels.resize(options.levels + 1);
  subdiv::control_level(control, options.boundary, triangle_only(options.scheme), rep, E.levels[0]);
  if (E.levels[0].face_origin.empty()) E.control_surface.clear();
  else E.control_surface = control.face_surface;
  stats_.control_topology_kept = rep.topology_reused;
  if (rep.triangulated_facets)
    warnings_.push_back("triangulated " + std::to_string(rep.triangulated_facets) + " non-triangle facet" +
                        (rep.triangulated_facets == 1 ? "" : "s") + " for " + scheme_name(options.scheme));
  if (rep.broken_faces)
    warnings_.push_back(std::to_string(rep.broken_faces) + " control faces with an unclosed edge loop were skipped");
  if (rep.unpaired_edges)
    warnings_.push_back(std::to_string(rep.unpaired_edges) + " control edges are non-manifold and were cut open");

  E.primal = primal_scheme(options.scheme);
  const subdiv::PrimalScheme* primal = E.primal.get();
  const int threads = thread_count(threads_);
  E.tables.resize(options.levels);
  E.level_rows.resize(options.levels);
  E.buffers.resize(options.levels - 1);
  // Positions are computed level by level, each level's points the next level's
  // sources: directly where the scheme can (its tables then wait for the first
  // position update), else by sweeping each table (part) right after it is written.
  // (Evaluating each row as it is written was measured slower: the gathers then stall
  // the row writing.)
  const glm::dvec3* src = control.position.data();
  bool parent_closed = false;  // known to have no boundary (set by the level above)
  progress::Stage stage("subdivision: refining level by level", size_t(options.levels));
  for (int l = 0; l < options.levels; ++l) {
    stage.advance(size_t(l));
    progress::poll();  // a level is long work: check at each (outside its two-thread spans)
    Level& cur = E.levels[l];
    // A primal split leaves its child with incidence; the control level and the other
    // refiners' levels get it here.
    // (The control level keeps its incidence when its topology was reused.)
    const bool kept = l == 0 && rep.topology_reused && cur.vedge_begin.size() == size_t(cur.vertex_count) + 1 &&
                      cur.vface_begin.size() == size_t(cur.vertex_count) + 1;
    if ((l == 0 && !kept) || (l > 0 && !primal)) subdiv::build_incidence(cur);
    src = primal ? primal_level(l, src, threads, parent_closed) : dual_level(l, src, threads);
  }
  E.last_level_vertices = E.level_rows.back();
  if (!E.tables.front().pending) ++stats_.table_builds;  // written with the rebuild
  E.copy_split_vertices(result_.position);
  stats_.build_ms = ms_since(t0);
  update_normals();
}

// The last level through its Level arrays (not from its parent): holes, bow-ties.
void Subdivider::last_level_mesh(const Level& level) {
  std::string repair;
  SubdivisionEngine& E = *engine_;
  E.scratch_surface.clear();
  if (!level.face_origin.empty()) subdiv::surfaces_of_origins(level.face_origin, E.control_surface, E.scratch_surface);
  E.copy_sources = subdiv::level_to_mesh(level, result_, repair, E.scratch_surface);
  if (!repair.empty()) warnings_.push_back("refined mesh: " + repair);
}

// Level l -> l + 1 of a primal scheme: the child's points from src (returned), and its
// topology (the next level, or the output mesh for the last one). parent_closed: in,
// whether level l is known to have no boundary; out, the same for level l + 1.
glm::dvec3* Subdivider::primal_level(int l, const glm::dvec3* src, int threads, bool& parent_closed) {
  SubdivisionEngine& E = *engine_;
  const SubdivisionOptions& options = E.options;
  const subdiv::PrimalScheme* primal = E.primal.get();
  Level& cur = E.levels[l];
  Level& next = E.levels[l + 1];
  LevelTable& T = E.tables[l];
  const bool last = l + 1 == options.levels;
  glm::dvec3* dst = nullptr;
  const subdiv::Split split = primal->split();
  const uint32_t cv = subdiv::primal_child_vertices(cur, split);
  // The last level goes straight into the output mesh when it can.
  subdiv::ChildMeshWriter mesh(cur, split, result_);
  const bool mesh_direct = last && mesh.prepare(parent_closed);
  if (last && !mesh_direct) {
    if (cur.partial_incidence) subdiv::complete_incidence(E.levels[l - 1], split, cur);
    subdiv::split_primal(cur, split, next);
    last_level_mesh(next);
  }
  if (last) {
    if (mesh_direct) subdiv::big_resize(result_.position, cv);
    dst = result_.position.data();
  } else {
    subdiv::big_resize(E.buffers[l], cv);
    dst = E.buffers[l].data();
  }
  E.level_rows[l] = cv;
  // The level's topology beside its points: the next level's arrays, or the output
  // mesh. The mesh is written in kMeshParts parts taken in turn by whichever thread
  // is free (each part's entries are its own), so a thread that is done with the
  // points helps with the mesh: how the two compare differs by scheme and model.
  constexpr uint32_t kMeshParts = 16;
  std::atomic<uint32_t> next_part{0};
  // The last level's parent, when evaluated directly and smooth and closed, reads
  // no incidence list in this rebuild: it gets them at the first update
  // (write_pending_tables), or never. (Smoothness and closedness are inherited, so
  // none of its child vertices needs its rows now.)
  const bool lists = !(l + 2 == options.levels && primal->direct_form() && smooth_closed(cur));
  parent_closed = !lists;  // (the next level's: a child of a closed level is closed)
  auto topology = [&] {
    if (mesh_direct)
      for (uint32_t i; (i = next_part.fetch_add(1)) < kMeshParts;) mesh.write(i, kMeshParts);
    else if (!last)
      subdiv::split_primal(cur, split, next, lists);
  };
  const bool two = threads >= 2 && cv >= kParallelRows && (mesh_direct || !last);
  if (two) ++stats_.two_thread_levels;
  if (primal->direct_form()) {
    // Points without rows (the table is written by the first update that needs it);
    // on two threads, one thread evaluates them while the other builds the topology.
    T.reset(0);
    T.pending = true;
    auto points = [&, src, dst] { subdiv::primal_points(cur, *primal, src, dst, E.scratch); };
    if (two) {
      std::thread other(topology);
      points();
      if (mesh_direct) topology();  // the parts left
      other.join();
    } else {
      points();
      topology();
    }
  } else {
    // Rows, swept as they are written. Two threads: on the last level each writes
    // and sweeps half of the rows and writes half of the mesh; above it one writes
    // and sweeps the rows while the other splits the topology (about the same work).
    const uint32_t parts = two && mesh_direct ? 2 : 1;
    const uint32_t mid = parts == 2 ? subdiv::primal_middle_row(cur, split) : cv;
    T.reset(parts);
    if (parts == 2) T.first_row[1] = mid;
    auto rows = [&, src, dst](uint32_t part) {
      const uint32_t r0 = part == 0 ? 0 : mid, r1 = part == 0 ? mid : cv;
      subdiv::primal_rows(cur, *primal, T.parts[part], r0, r1);
      subdiv::sweep(T.parts[part], src, dst + r0, 1);
      if (mesh_direct) mesh.write(part, parts);
    };
    if (two) {
      std::thread other([&] {
        if (mesh_direct) rows(1);
        else topology();
      });
      rows(0);
      other.join();
    } else {
      rows(0);
      if (!mesh_direct) topology();
    }
  }
  if (mesh_direct) {
    mesh.finish();
    // The writer leaves every facet inheriting; the facets of parent face f are
    // numbered as split_primal numbers them, so the origins follow from the parent.
    subdiv::primal_child_origins(cur, split, E.scratch_origin);
    if (!E.scratch_origin.empty()) subdiv::surfaces_of_origins(E.scratch_origin, E.control_surface, result_.face_surface);
  }
  return dst;
}

// Level l -> l + 1 of Doo-Sabin or sqrt3: topology and table together, then the sweep.
glm::dvec3* Subdivider::dual_level(int l, const glm::dvec3* src, int threads) {
  SubdivisionEngine& E = *engine_;
  Level& cur = E.levels[l];
  Level& next = E.levels[l + 1];
  LevelTable& T = E.tables[l];
  const SubdivisionOptions& options = E.options;
  const bool last = l + 1 == options.levels;
  glm::dvec3* dst = nullptr;
  T.reset(1);
  if (options.scheme == Scheme::DooSabin) subdiv::refine_doo_sabin(cur, next, T.parts[0]);
  else subdiv::refine_sqrt3(cur, next, T.parts[0]);
  E.level_rows[l] = T.rows();
  if (last) {
    last_level_mesh(next);
    dst = result_.position.data();
  } else {
    subdiv::big_resize(E.buffers[l], T.rows());
    dst = E.buffers[l].data();
  }
  subdiv::sweep(T, src, dst, threads);
  return dst;
}

void Subdivider::update_positions(const std::vector<glm::dvec3>& control_positions) {
  const auto t0 = Clock::now();
  if (!engine_) return;
  if (control_positions.size() != engine_->control_vertices) {
    const std::string msg = "update_positions: " + std::to_string(control_positions.size()) + " positions for " +
                            std::to_string(engine_->control_vertices) + " control vertices; ignored";
    if (std::find(warnings_.begin(), warnings_.end(), msg) == warnings_.end()) warnings_.push_back(msg);  // once
    return;
  }
  ++stats_.geometry_updates;
  run_tables(control_positions);
  stats_.update_ms = ms_since(t0);
  update_normals();
}

void Subdivider::update_normals() {
  SubdivisionEngine& E = *engine_;
  const Scheme s = E.options.scheme;
  if (E.passthrough || !E.options.limit_normals || (s != Scheme::CatmullClark && s != Scheme::Loop) ||
      result_.vertex_count() > kLimitNormalMaxVertices) {
    if (!E.passthrough) {
      result_.normal.clear();
      result_.sector_normal.clear();
    }
    stats_.limit_normals = stats_.averaged_normals = stats_.sector_normal_vertices = 0;
    stats_.normals_ms = 0;
    return;
  }
  const auto t0 = Clock::now();
  if (!E.normals_prepared) {
    E.normals.prepare(result_, s == Scheme::CatmullClark);
    E.normals_prepared = true;
  }
  const subdiv::LimitNormalCounts c = E.normals.evaluate(result_, result_.normal, &result_.sector_normal);
  stats_.limit_normals = c.limit;
  stats_.averaged_normals = c.averaged;
  stats_.sector_normal_vertices = c.sector_vertices;
  stats_.normals_ms = ms_since(t0);
}

void Subdivider::run_tables(const std::vector<glm::dvec3>& control_positions) {
  SubdivisionEngine& E = *engine_;
  if (E.passthrough) {
    result_.position = control_positions;
    return;
  }
  const int threads = thread_count(threads_);
  write_pending_tables(threads);
  const glm::dvec3* src = control_positions.data();
  const size_t L = E.tables.size();
  for (size_t l = 0; l < L; ++l) {
    glm::dvec3* dst = l + 1 < L ? E.buffers[l].data() : result_.position.data();
    subdiv::sweep(E.tables[l], src, dst, threads);
    src = dst;
  }
  E.copy_split_vertices(result_.position);
}

// The tables of the levels whose points the last rebuild evaluated directly, from the
// levels it kept (level l's rows need only levels[l]). A big level is written in two
// parts on two threads (its sweeps then run one part per thread).
void Subdivider::write_pending_tables(int threads) {
  SubdivisionEngine& E = *engine_;
  // A rebuild leaves every level's table pending (a scheme with a direct form) or none.
  if (E.tables.empty() || !E.tables.front().pending) return;
  const auto t0 = Clock::now();
  for (size_t l = 0; l < E.tables.size(); ++l) {
    LevelTable& T = E.tables[l];
    Level& parent = E.levels[l];
    const subdiv::PrimalScheme& primal = *E.primal;
    if (parent.partial_incidence) subdiv::complete_incidence(E.levels[l - 1], primal.split(), parent);
    const uint32_t cv = E.level_rows[l];
    if (threads < 2 || cv < kParallelRows) {
      T.reset(1);
      subdiv::primal_rows(parent, primal, T.parts[0]);
      continue;
    }
    const uint32_t mid = subdiv::primal_middle_row(parent, primal.split());
    T.reset(2);
    T.first_row[1] = mid;
    std::thread other([&] { subdiv::primal_rows(parent, primal, T.parts[1], mid, cv); });
    subdiv::primal_rows(parent, primal, T.parts[0], 0, mid);
    other.join();
  }
  ++stats_.table_builds;
  stats_.tables_ms = ms_since(t0);
}

std::vector<size_t> Subdivider::level_vertex_counts() const {
  std::vector<size_t> out;
  if (!engine_) return out;
  out.push_back(engine_->control_vertices);
  for (uint32_t rows : engine_->level_rows) out.push_back(rows);
  return out;
}

}  // namespace slv::algo
