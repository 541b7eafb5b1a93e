// The sweep (sweep.h): validation, the closing correction, the topology of a layout
// and the position writer shared by the one-shot and incremental paths.
#include "algorithms/sweep/sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include "algorithms/sweep/ring.h"
#include "util/parallel.h"


namespace slv::algo {

namespace {

using glm::dvec2;
using glm::dvec3;
using ring::kDeg;
using ring::scale_at;
using ring::rotation_at;

bool finite(double v) { return std::isfinite(v); }
bool finite(const dvec2& v) { return finite(v.x) && finite(v.y); }
bool finite(const dvec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }

template <class T>
bool all_finite(std::span<const T> v) {
  for (const T& x : v)
    if (!finite(x)) return false;
  return true;
}

// What the input says, checked, with the effective closedness and caps.
struct Prepared {
  SweepLayout layout;    // closing_shift and flip are set later
  int symmetry = 1;      // effective (divides the section's point count)
  double area = 0;       // of the (closed) section, signed; 0 for an open one
  double section_size = 0;  // the largest of the section's and the keys' extents
  // Caps: the area centroid (vertex mean when the area is zero) of the section the
  // first and the last ring carry.
  dvec2 begin_centroid{0}, end_centroid{0};
};

bool prepare(const SweepInput& in, const SweepOptions& o, Prepared& p, SweepResult& r) {
  const size_t ns = in.path.size(), nc = in.section.size();
  if (ns < 2) r.errors.push_back("the path has " + std::to_string(ns) + " samples (at least 2 are needed)");
  if (nc < 2)
    r.errors.push_back("the cross-section has " + std::to_string(nc) + " points (at least 2 are needed)");
  auto per_sample = [&](size_t size, const char* what) {
    if (size != 0 && size != ns)
      r.errors.push_back(std::string(what) + ": " + std::to_string(size) + " values for " +
                         std::to_string(ns) + " samples (give none or one per sample)");
  };
  per_sample(in.tangents.size(), "tangents");
  per_sample(in.scale.size(), "scale");
  per_sample(in.rotation.size(), "rotation");
  per_sample(in.tilt.size(), "tilt");
  const size_t keys = nc > 0 ? in.section_keys.size() / nc : 0;
  if (nc > 0 && in.section_keys.size() % nc != 0)
    r.errors.push_back("key sections: " + std::to_string(in.section_keys.size()) + " points are not whole sections of " +
                       std::to_string(nc));
  if (keys > 0 && in.section_at.size() != ns)
    r.errors.push_back("key sections: " + std::to_string(in.section_at.size()) + " section_at values for " +
                       std::to_string(ns) + " samples (give one per sample)");
  if (keys == 0 && !in.section_at.empty()) r.errors.push_back("section_at is given without key sections");
  if (!all_finite(in.path)) r.errors.push_back("a path sample is not finite");
  if (!all_finite(in.tilt)) r.errors.push_back("a tilt is not finite");
  if (!all_finite(in.section_keys)) r.errors.push_back("a key section point is not finite");
  if (keys > 0)
    for (double u : in.section_at)
      if (!(u >= 0 && u <= double(keys))) {
        r.errors.push_back("a section_at value is outside [0, " + std::to_string(keys) + "]");
        break;
      }
  if (!all_finite(in.tangents)) r.errors.push_back("a tangent is not finite");
  if (!all_finite(in.scale)) r.errors.push_back("a scale is not finite");
  if (!all_finite(in.rotation)) r.errors.push_back("a rotation is not finite");
  if (!all_finite(in.section)) r.errors.push_back("a cross-section point is not finite");
  if (!finite(o.azimuth)) r.errors.push_back("azimuth is not finite");
  if (!finite(o.twist)) r.errors.push_back("twist is not finite");
  if (!r.errors.empty()) {
    r.ok = false;
    return false;
  }

  SweepLayout& L = p.layout;
  L.samples = uint32_t(ns);
  L.section_points = uint32_t(nc);
  L.closed_path = in.closed_path;
  L.closed_section = in.closed_section;
  L.mesh_type = o.mesh_type;
  if (L.closed_path && ns < 3) {
    r.warnings.push_back("a closed path of 2 samples is swept as an open one");
    L.closed_path = false;
  }
  if (L.closed_section && nc < 3) {
    r.warnings.push_back("a closed cross-section of 2 points is swept as an open one");
    L.closed_section = false;
  }
  const bool caps_apply = !L.closed_path && L.closed_section;
  L.begin_cap = o.begin_cap && caps_apply;
  L.end_cap = o.end_cap && caps_apply;
  if ((o.begin_cap || o.end_cap) && !caps_apply)
    r.warnings.push_back(L.closed_path ? "caps do not apply to a closed path (ignored)"
                                       : "caps do not apply to an open cross-section (ignored)");

  // The section: size, repeated points, area; the keys' extents and winding.
  auto extent = [](std::span<const dvec2> pts) {
    dvec2 lo = pts[0], hi = pts[0];
    for (const dvec2& q : pts) {
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    return std::max(hi.x - lo.x, hi.y - lo.y);
  };
  p.section_size = extent(in.section);
  if (!(p.section_size > 0)) {
    r.warnings.push_back("the cross-section has zero size: every facet has zero area");
  } else {
    size_t repeated = 0;
    const size_t edges = L.closed_section ? nc : nc - 1;
    for (size_t j = 0; j < edges; ++j)
      if (glm::length(in.section[(j + 1) % nc] - in.section[j]) <= 1e-12 * p.section_size) ++repeated;
    if (repeated > 0)
      r.warnings.push_back("the cross-section has " + std::to_string(repeated) +
                           " zero-length edges (repeated points): their strips have zero area");
  }
  for (size_t k = 0; k < keys; ++k)
    p.section_size = std::max(p.section_size, extent(in.section_keys.subspan(k * nc, nc)));
  const double eps_area = 0.5e-12 * p.section_size * p.section_size;
  auto shape_of = [&](const ring::Section& sec) {
    return ring::shape(nc, [&](size_t j) { return sec.point(j); }, eps_area);
  };
  const ring::Section first = ring::section_of(in, 0), last = ring::section_of(in, ns - 1);
  if (L.closed_section) {
    p.area = ring::shape(nc, [&](size_t j) { return in.section[j]; }, eps_area).area;
    if (p.area == 0 && p.section_size > 0)
      r.warnings.push_back("the closed cross-section has zero area (its points are collinear)");
    size_t reversed = 0;
    for (size_t k = 0; k < keys && p.area != 0; ++k) {
      const dvec2* key = in.section_keys.data() + k * nc;
      if (ring::shape(nc, [&](size_t j) { return key[j]; }, eps_area).area * p.area < 0) ++reversed;
    }
    if (reversed > 0)
      r.warnings.push_back(std::to_string(reversed) +
                           " key cross-sections wind the other way from the sweep's: the tube turns inside out "
                           "where they apply");
  }
  p.begin_centroid = shape_of(first).centroid;
  p.end_centroid = shape_of(last).centroid;
  // A cap fans from its centroid: it folds where the section is not star-shaped about it.
  auto folds = [&](bool cap, const ring::Section& sec, const dvec2& centroid) {
    const double area = shape_of(sec).area;
    size_t folded = 0;
    if (!cap || area == 0) return folded;
    for (size_t j = 0; j < nc; ++j) {
      const dvec2 u = sec.point(j) - centroid, v = sec.point((j + 1) % nc) - centroid;
      if ((u.x * v.y - u.y * v.x) * area <= 0) ++folded;
    }
    return folded;
  };
  const size_t folded = folds(L.begin_cap, first, p.begin_centroid) + folds(L.end_cap, last, p.end_centroid);
  if (folded > 0)
    r.warnings.push_back("the cap fans fold at " + std::to_string(folded) +
                         " triangles: the cross-section is not star-shaped about its centroid");

  // Tilt: at 90 degrees or more the section's plane turns past the tangent.
  size_t tilted = 0;
  for (const dvec2& t : in.tilt)
    if (std::cos(t.x * kDeg) * std::cos(t.y * kDeg) <= 1e-12) ++tilted;
  if (tilted > 0)
    r.warnings.push_back("the controlpoints' rotate tilts the cross-section by 90 degrees or more at " +
                         std::to_string(tilted) + " samples: the tube folds over itself there");

  // Scale: zeros and mirrors.
  if (!in.scale.empty()) {
    size_t zero = 0, mirrored = 0;
    const double d0 = in.scale[0].x * in.scale[0].y;
    for (const dvec2& s : in.scale) {
      const double d = s.x * s.y;
      if (d == 0) ++zero;
      else if ((d < 0) != (d0 < 0)) ++mirrored;
    }
    if (zero > 0)
      r.warnings.push_back("the scale is zero at " + std::to_string(zero) + " samples: the section collapses there");
    if (mirrored > 0)
      r.warnings.push_back("the scale mirrors the section at " + std::to_string(mirrored) +
                           " samples but not at the first: the tube turns inside out there");
  }

  // Symmetry.
  p.symmetry = 1;
  if (o.symmetry > 1) {
    if (nc % size_t(o.symmetry) == 0) {
      p.symmetry = o.symmetry;
    } else {
      r.warnings.push_back("symmetry " + std::to_string(o.symmetry) + " does not divide the " +
                           std::to_string(nc) + " cross-section points (ignored)");
    }
  }
  return true;
}

// The closing correction, the twist applied, the closing shift and the orientation.
struct Plan {
  double total = 0;   // radians added from the start to the end of the path
  double base = 0;    // radians: azimuth
};

Plan plan(const SweepInput& in, const SweepOptions& o, const SweepFrames& f, Prepared& p, SweepResult& r) {
  SweepLayout& L = p.layout;
  const dvec2 s0 = scale_at(in, 0);
  const double mirror = s0.x * s0.y;
  L.flip = (o.reverse != (p.area < 0)) != (mirror < 0);
  Plan pl;
  pl.base = o.azimuth * kDeg;
  r.twist_applied = o.twist;
  if (!L.closed_path) {
    pl.total = o.twist * kDeg;
    return pl;
  }
  const double step = 360.0 / p.symmetry;
  const double phi = o.minimize_torsion ? f.closing_angle : 0.0;
  const long k = std::lround(phi / step);
  const long jt = std::lround(o.twist / step);
  r.closing_angle = phi;
  r.closing_correction = -phi + double(k) * step;
  r.twist_applied = double(jt) * step;
  if (std::abs(r.twist_applied - o.twist) > 1e-9)
    r.warnings.push_back("on a closed path the twist " + std::to_string(o.twist) + " is rounded to " +
                         std::to_string(r.twist_applied) + " (a multiple of " + std::to_string(step) +
                         " degrees), or the tube would not meet itself");
  pl.total = (r.twist_applied + r.closing_correction) * kDeg;
  // The section at the end of the loop is the first one turned by m * step: vertex j
  // lands on vertex j + m * (points / N), counted along the section's turning sense.
  const long m = k + jt;
  const long nc = long(L.section_points), q = nc / p.symmetry;
  const double sense = (p.area < 0) != (mirror < 0) ? -1.0 : 1.0;
  long shift = (long(sense) * m * q) % nc;
  if (shift < 0) shift += nc;
  L.closing_shift = uint32_t(shift);
  return pl;
}

double fraction_at(const SweepFrames& f, const SweepLayout& L, size_t i) {
  if (f.length > 0) return f.arc_length[i] / f.length;
  const double segs = L.closed_path ? double(L.samples) : double(std::max<uint32_t>(L.samples - 1, 1));
  return double(i) / segs;
}

void write_positions(const SweepInput& in, const SweepFrames& f, const Prepared& p, const Plan& pl,
                     SweepResult& r, dvec3* out) {
  const SweepLayout& L = p.layout;
  const size_t ns = L.samples, nc = L.section_points;
  auto theta_at = [&](size_t i) { return pl.base + rotation_at(in, i) * kDeg + pl.total * fraction_at(f, L, i); };
  // (Non-temporal stores were tried here and were about 40 % slower on the project's
  // VM: docs/bench/sweep.md.)
  const size_t min_rings = std::max<size_t>(1, 65536 / nc);
  util::parallel_halves(ns, min_rings, [&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) {
      dvec3 a, b;
      ring::axes(in, f.frames[i], theta_at(i), i, a, b);
      const dvec3 c = in.path[i];
      dvec3* dst = out + i * nc;
      const ring::Section sec = ring::section_of(in, i);
      if (sec.w == 0) {
        for (size_t j = 0; j < nc; ++j) dst[j] = c + sec.a[j].x * a + sec.a[j].y * b;
      } else {
        for (size_t j = 0; j < nc; ++j) {
          const dvec2 q = sec.point(j);
          dst[j] = c + q.x * a + q.y * b;
        }
      }
    }
  });
  if (L.begin_cap || L.end_cap) {
    auto centre = [&](size_t i, const dvec2& centroid) {
      dvec3 a, b;
      ring::axes(in, f.frames[i], theta_at(i), i, a, b);
      return in.path[i] + centroid.x * a + centroid.y * b;
    };
    if (L.begin_cap) out[L.begin_cap_vertex()] = centre(0, p.begin_centroid);
    if (L.end_cap) out[L.end_cap_vertex()] = centre(ns - 1, p.end_centroid);
  }
  if (L.closed_path) {
    // The first ring carried round the loop: frame 0 turned by phi, angle + total.
    const SweepFrame& f0 = f.frames[0];
    const double phi = r.closing_angle * kDeg;
    SweepFrame fl = f0;
    fl.n = std::cos(phi) * f0.n + std::sin(phi) * f0.b;
    fl.b = std::cos(phi) * f0.b - std::sin(phi) * f0.n;
    dvec3 a, b;
    ring::axes(in, fl, pl.base + rotation_at(in, 0) * kDeg + pl.total, 0, a, b);
    const ring::Section sec = ring::section_of(in, 0);
    double err = 0;
    for (size_t j = 0; j < nc; ++j) {
      const dvec2 q = sec.point(j);
      const dvec3 v = in.path[0] + q.x * a + q.y * b;
      err = std::max(err, glm::length(v - out[(j + L.closing_shift) % nc]));
    }
    r.closing_error = err;
    const dvec2 s0 = scale_at(in, 0);
    const double size = p.section_size * std::max(std::abs(s0.x), std::abs(s0.y));
    if (err > 1e-9 * std::max(size, 1e-300) && size > 0)
      r.warnings.push_back("the closed tube has a seam: the last ring misses the first by " + std::to_string(err) +
                           (p.symmetry > 1 ? " (the cross-section does not have symmetry " +
                                                 std::to_string(p.symmetry) + " at this scale)"
                                           : ""));
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void append(std::vector<std::string>& to, const std::vector<std::string>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

// ---- layout and topology -----------------------------------------------------------------

size_t SweepLayout::edge_count() const {
  if (samples == 0) return 0;
  const size_t rings = size_t(samples) * section_edges();
  const size_t along = size_t(strips()) * section_points;
  const size_t diagonals = mesh_type == SweepMeshType::Triangles ? size_t(strips()) * section_edges() : 0;
  return rings + along + diagonals + size_t(caps()) * section_points;
}

size_t SweepLayout::facet_count() const {
  if (samples == 0) return 0;
  const size_t quads = size_t(strips()) * section_edges();
  return (mesh_type == SweepMeshType::Triangles ? 2 * quads : quads) + size_t(caps()) * section_points;
}

SweepTopology::SweepTopology(const SweepLayout& L, const geom::TextureDomain& texture) : layout_(L) {
  const uint32_t ns = L.samples, nc = L.section_points;
  soup_.positions.assign(L.vertex_count(), dvec3(0));
  const size_t corners = L.facet_count() * 3 + (L.mesh_type == SweepMeshType::Quadrilaterals
                                                    ? size_t(L.strips()) * L.section_edges()
                                                    : 0);
  soup_.facet_vertices.reserve(corners);
  soup_.facet_start.reserve(L.facet_count() + 1);
  soup_.facet_start.push_back(0);
  // The (u, v) domain: u = section point / section edges (round the section), v = ring /
  // strips (along the path). Where a closed section or a closed path comes round, the
  // corners at u = 1 or v = 1 are seam corners of vertices at 0 (and the closing shift
  // of a closed path joins ring 0 at another section point: those corners keep the u
  // of the point they continue). A cap's centre is at u = 1/2, its corners in the
  // middle of their edge's u range.
  const double du = 1.0 / L.section_edges(), dv = 1.0 / L.strips();
  soup_.texcoords.resize(L.vertex_count());
  for (uint32_t i = 0; i < ns; ++i)
    for (uint32_t j = 0; j < nc; ++j) soup_.texcoords[size_t(i) * nc + j] = texture.map(j * du, i * dv);
  if (L.begin_cap) soup_.texcoords[L.begin_cap_vertex()] = texture.map(0.5, 0);
  if (L.end_cap) soup_.texcoords[L.end_cap_vertex()] = texture.map(0.5, (ns - 1) * dv);
  struct Corner {
    uint32_t vertex;
    double u, v;
  };
  auto emit = [&](std::initializer_list<Corner> cs) {
    const size_t n = cs.size();
    const Corner* c = cs.begin();
    for (size_t k = 0; k < n; ++k) {
      const Corner& x = c[L.flip && k > 0 ? n - k : k];  // reversed: a, then the rest backwards
      const dvec3 uv = texture.map(x.u, x.v);
      if (soup_.texcoords[x.vertex] != uv)
        soup_.corner_texcoords.emplace_back(uint32_t(soup_.facet_vertices.size()), uv);
      soup_.facet_vertices.push_back(x.vertex);
    }
    soup_.facet_start.push_back(uint32_t(soup_.facet_vertices.size()));
  };
  const bool tri = L.mesh_type == SweepMeshType::Triangles;
  // Only the quads where the section or the path comes round have seam corners; the
  // others go in without looking at their coordinates (3.2M of them at 10^5 samples).
  auto plain3 = [&](uint32_t a, uint32_t b, uint32_t c) {
    if (L.flip) soup_.add_facet({a, c, b});
    else soup_.add_facet({a, b, c});
  };
  for (uint32_t i = 0; i < L.strips(); ++i) {
    const uint32_t next = (i + 1) % ns, shift = (i + 1 == ns) ? L.closing_shift : 0;
    const uint32_t r0 = i * nc, r1 = next * nc;
    const double v0 = i * dv, v1 = (i + 1) * dv;
    for (uint32_t j = 0; j < L.section_edges(); ++j) {
      const uint32_t j1 = (j + 1) % nc;
      const uint32_t a = r0 + j, b = r0 + j1, c = r1 + (j1 + shift) % nc, d = r1 + (j + shift) % nc;
      if (j1 != 0 && next != 0) {
        if (tri) {
          plain3(a, b, c);
          plain3(a, c, d);
        } else if (L.flip) {
          soup_.add_facet({a, d, c, b});
        } else {
          soup_.add_facet({a, b, c, d});
        }
        continue;
      }
      const double u0 = j * du, u1 = (j + 1) * du;
      if (tri) {
        emit({{a, u0, v0}, {b, u1, v0}, {c, u1, v1}});
        emit({{a, u0, v0}, {c, u1, v1}, {d, u0, v1}});
      } else {
        emit({{a, u0, v0}, {b, u1, v0}, {c, u1, v1}, {d, u0, v1}});
      }
    }
  }
  // Caps: the begin cap faces back along the path (the ring runs counter-clockwise
  // about the tangent), the end cap forward.
  if (L.begin_cap)
    for (uint32_t j = 0; j < nc; ++j)
      emit({{L.begin_cap_vertex(), (j + 0.5) * du, 0}, {(j + 1) % nc, (j + 1) * du, 0}, {j, j * du, 0}});
  if (L.end_cap) {
    const uint32_t r = (ns - 1) * nc;
    const double v = (ns - 1) * dv;
    for (uint32_t j = 0; j < nc; ++j)
      emit({{L.end_cap_vertex(), (j + 0.5) * du, v}, {r + j, j * du, v}, {r + (j + 1) % nc, (j + 1) * du, v}});
  }
}

qe::BuildReport SweepTopology::build(std::vector<glm::dvec3>& positions, qe::Mesh& out) {
  // The positions are swapped into the soup for the build and back out (no copy).
  positions.resize(layout_.vertex_count(), dvec3(0));
  soup_.positions.swap(positions);
  qe::BuildReport rep = qe::build_mesh(soup_, out);
  soup_.positions.swap(positions);
  return rep;
}

// ---- one-shot ---------------------------------------------------------------------------

SweepResult sweep_geometry(const SweepInput& in, const SweepOptions& o, SweepLayout& layout,
                           std::vector<glm::dvec3>& positions) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult r;
  Prepared p;
  layout = {};
  positions.clear();
  if (!prepare(in, o, p, r)) return r;
  const SweepFrames f = sweep_frames(in.path, in.tangents, p.layout.closed_path, o.minimize_torsion);
  append(r.warnings, f.warnings);
  const Plan pl = plan(in, o, f, p, r);
  positions.resize(p.layout.vertex_count());
  write_positions(in, f, p, pl, r, positions.data());
  layout = p.layout;
  r.seconds = seconds_since(t0);
  return r;
}

SweepResult sweep(const SweepInput& in, const SweepOptions& o, qe::Mesh& out) {
  SweepLayout layout;
  std::vector<dvec3> pos;
  SweepResult r = sweep_geometry(in, o, layout, pos);
  r.topology_changed = true;
  if (!r.ok) {
    out.clear();
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  SweepTopology topo(layout);
  const qe::BuildReport rep = topo.build(pos, out);
  if (!rep.ok()) r.warnings.push_back("mesh builder: " + rep.summary());
  r.seconds += seconds_since(t0);
  return r;
}

// ---- the incremental sweeper ---------------------------------------------------------------

SweepResult Sweeper::rebuild(const SweepInput& in, const SweepOptions& o) { return evaluate(in, o, true); }
SweepResult Sweeper::update(const SweepInput& in, const SweepOptions& o) { return evaluate(in, o, false); }

SweepResult Sweeper::evaluate(const SweepInput& in, const SweepOptions& o, bool force_topology) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult r;
  Prepared p;
  if (!prepare(in, o, p, r)) {
    r.topology_changed = !topo_.empty() || mesh_.vertex_count() > 0;
    mesh_.clear();
    topo_ = SweepTopology();
    report_ = {};
    frames_valid_ = false;
    r.seconds = seconds_since(t0);
    return r;
  }
  const bool closed = p.layout.closed_path;
  const bool same_frames = frames_valid_ && frames_closed_ == closed && frames_rmf_ == o.minimize_torsion &&
                           std::equal(in.path.begin(), in.path.end(), frames_path_.begin(), frames_path_.end()) &&
                           std::equal(in.tangents.begin(), in.tangents.end(), frames_tangents_.begin(),
                                      frames_tangents_.end());
  if (!same_frames) {
    sweep_frames(in.path, in.tangents, closed, o.minimize_torsion, frames_);
    frames_path_.assign(in.path.begin(), in.path.end());
    frames_tangents_.assign(in.tangents.begin(), in.tangents.end());
    frames_closed_ = closed;
    frames_rmf_ = o.minimize_torsion;
    frames_valid_ = true;
    ++stats_.frame_computations;
  }
  append(r.warnings, frames_.warnings);
  const Plan pl = plan(in, o, frames_, p, r);

  if (force_topology || topo_.empty() || !(p.layout == topo_.layout()) || !report_.vertex_source.empty()) {
    scratch_.resize(p.layout.vertex_count());
    write_positions(in, frames_, p, pl, r, scratch_.data());
    topo_ = SweepTopology(p.layout, o.texture);
    report_ = topo_.build(scratch_, mesh_);
    if (!report_.ok()) r.warnings.push_back("mesh builder: " + report_.summary());
    r.topology_changed = true;
    ++stats_.topology_builds;
  } else {
    // The builder keeps soup vertex i as mesh vertex i (nothing is split in a sweep).
    write_positions(in, frames_, p, pl, r, mesh_.position.data());
    ++stats_.geometry_updates;
  }
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace slv::algo
