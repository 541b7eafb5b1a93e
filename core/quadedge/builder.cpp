// build_mesh: polygon soup -> quad-edge mesh, with the repairs described in builder.h.
#include "quadedge/builder.h"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "quadedge/mesh_access.h"
#include "util/progress.h"

namespace slv::qe {

void PolygonSoup::add_facet(const uint32_t* vs, size_t n) {
  if (facet_start.empty()) facet_start.push_back(static_cast<uint32_t>(facet_vertices.size()));
  facet_vertices.insert(facet_vertices.end(), vs, vs + n);
  facet_start.push_back(static_cast<uint32_t>(facet_vertices.size()));
}

void PolygonSoup::add_facet(std::initializer_list<uint32_t> vs) { add_facet(vs.begin(), vs.size()); }

void PolygonSoup::clear() { *this = PolygonSoup{}; }

bool BuildReport::ok() const {
  return degenerate_facets.empty() && invalid_facets.empty() && flipped_facets.empty() &&
         orientation_conflicts.empty() && nonmanifold_edges.empty() && vertex_source.empty() &&
         unknown_edge_tags.empty();
}

namespace {

void append_list(std::ostringstream& os, const char* what, const std::vector<uint32_t>& list) {
  constexpr size_t kShown = 8;
  os << " (" << what << (list.size() == 1 ? " " : "s ");
  for (size_t i = 0; i < list.size() && i < kShown; ++i) os << (i ? ", " : "") << list[i];
  if (list.size() > kShown) os << ", ... " << list.size() - kShown << " more";
  os << ")";
}

void item(std::ostringstream& os, size_t n, const char* singular, const char* plural) {
  if (os.tellp() > 0) os << "; ";
  os << n << " " << (n == 1 ? singular : plural);
}

}  // namespace

std::string BuildReport::summary() const {
  std::ostringstream os;
  if (boundary_edges) {
    item(os, boundary_edges, "boundary edge", "boundary edges");
    append_list(os, "facet", boundary_facets);
  }
  if (!degenerate_facets.empty()) {
    item(os, degenerate_facets.size(), "degenerate facet dropped", "degenerate facets dropped");
    append_list(os, "facet", degenerate_facets);
  }
  if (!invalid_facets.empty()) {
    item(os, invalid_facets.size(), "facet with a vertex index out of range dropped",
         "facets with vertex indices out of range dropped");
    append_list(os, "facet", invalid_facets);
  }
  if (!flipped_facets.empty()) {
    item(os, flipped_facets.size(), "facet flipped to match its neighbours",
         "facets flipped to match their neighbours");
    append_list(os, "facet", flipped_facets);
  }
  if (!orientation_conflicts.empty()) {
    item(os, orientation_conflicts.size(), "facet on a non-orientable seam (cut open)",
         "facets on non-orientable seams (cut open)");
    append_list(os, "facet", orientation_conflicts);
  }
  for (const NonManifoldEdge& e : nonmanifold_edges) {
    if (os.tellp() > 0) os << "; ";
    os << "edge (" << e.v0 << " " << e.v1 << ") has " << e.facets.size() << " facets";
    append_list(os, "detached facet", e.detached);
  }
  if (!vertex_source.empty()) {
    item(os, vertex_source.size(), "bow-tie vertex copy made", "bow-tie vertex copies made");
    append_list(os, "of vertex", vertex_source);
  }
  if (!unknown_edge_tags.empty()) {
    item(os, unknown_edge_tags.size(), "tagged edge is not an edge of the mesh",
         "tagged edges are not edges of the mesh");
  }
  return os.str();
}

BuildReport build_mesh(const PolygonSoup& soup, Mesh& out, const BuildOptions& options) {
  BuildReport rep;
  out.clear();
  const size_t nv = soup.positions.size();
  const size_t nf = soup.facet_count();

  // ---- 1. keep the valid facets; half-edge h runs from hv[h] to hv[next(h)] --------
  // Only five arrays per half-edge live through the build (hv, hface, order, twin, q):
  // next/prev are computed from the facet ranges, which matters at a million facets.
  std::vector<uint32_t> fstart;      // per kept facet, into the half-edge arrays
  std::vector<uint32_t> fsource;     // kept facet -> soup facet
  std::vector<uint32_t> hv;          // origin vertex (soup index)
  std::vector<uint32_t> hface;       // kept facet
  const bool corners = !soup.corner_texcoords.empty() && soup.texcoords.size() == nv && nf > 0;
  fstart.reserve(nf + 1);
  fsource.reserve(nf);
  reserve_big(hv, soup.facet_vertices.size());
  reserve_big(hface, soup.facet_vertices.size());
  {
    std::vector<uint32_t> stamp(nv, kNone);  // last facet that used each vertex
    const size_t fv_size = soup.facet_vertices.size();
    progress::Stage stage("building the mesh", nf);
    for (uint32_t f = 0; f < nf; ++f) {
      stage.advance(f);
      const uint32_t b = soup.facet_start[f], e = soup.facet_start[f + 1];
      if (b > e || e > fv_size) { rep.invalid_facets.push_back(f); continue; }
      bool bad_index = false, repeated = false;
      for (uint32_t i = b; i < e; ++i) {
        const uint32_t v = soup.facet_vertices[i];
        if (v >= nv) { bad_index = true; break; }
        if (stamp[v] == f) repeated = true;
        stamp[v] = f;
      }
      if (bad_index) { rep.invalid_facets.push_back(f); continue; }
      if (repeated || e - b < 3) { rep.degenerate_facets.push_back(f); continue; }
      const uint32_t kf = static_cast<uint32_t>(fsource.size());
      fstart.push_back(static_cast<uint32_t>(hv.size()));
      fsource.push_back(f);
      hv.insert(hv.end(), soup.facet_vertices.begin() + b, soup.facet_vertices.begin() + e);
      hface.insert(hface.end(), e - b, kf);
    }
  }
  const uint32_t nk = static_cast<uint32_t>(fsource.size());
  fstart.push_back(static_cast<uint32_t>(hv.size()));
  const uint32_t nh = static_cast<uint32_t>(hv.size());
  std::vector<uint8_t> flip(nk, 0);  // facets walked backwards (orientation repair)
  auto next = [&](uint32_t h) {
    const uint32_t f = hface[h];
    if (flip[f]) return h > fstart[f] ? h - 1 : fstart[f + 1] - 1;
    return h + 1 < fstart[f + 1] ? h + 1 : fstart[f];
  };
  auto prev = [&](uint32_t h) {
    const uint32_t f = hface[h];
    if (!flip[f]) return h > fstart[f] ? h - 1 : fstart[f + 1] - 1;
    return h + 1 < fstart[f + 1] ? h + 1 : fstart[f];
  };
  auto dest = [&](uint32_t h) { return hv[next(h)]; };

  // ---- 2. group half-edges by undirected edge (counting sort on the lower vertex) ---
  // twin[h] first holds the other half-edge of a two-facet edge whatever its direction
  // (the "mate"); the orientation pass then keeps only opposite ones.
  std::vector<uint32_t> bucket(nv + 1, 0);
  for (uint32_t h = 0; h < nh; ++h) ++bucket[std::min(hv[h], dest(h)) + 1];
  for (size_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  std::vector<uint32_t> order;
  assign_big(order, nh, 0u);
  {
    std::vector<uint32_t> fill(bucket.begin(), bucket.end() - 1);
    for (uint32_t h = 0; h < nh; ++h) order[fill[std::min(hv[h], dest(h))]++] = h;
  }
  std::vector<uint32_t> twin;
  assign_big(twin, nh, kNone);
  std::vector<std::pair<uint32_t, uint32_t>> multi;  // ranges of `order`: 3+ facets on one edge
  {
    std::vector<std::pair<uint32_t, uint32_t>> keyed;  // (higher vertex, half-edge)
    for (size_t v = 0; v < nv; ++v) {
      const uint32_t b = bucket[v], e = bucket[v + 1];
      if (e == b) continue;
      keyed.clear();
      for (uint32_t i = b; i < e; ++i) keyed.push_back({std::max(hv[order[i]], dest(order[i])), order[i]});
      if (keyed.size() <= 16) {  // insertion sort: buckets are about a vertex's valence
        for (size_t i = 1; i < keyed.size(); ++i)
          for (size_t j = i; j > 0 && keyed[j] < keyed[j - 1]; --j) std::swap(keyed[j], keyed[j - 1]);
      } else {
        std::sort(keyed.begin(), keyed.end());
      }
      for (size_t i = 0; i < keyed.size(); ++i) order[b + i] = keyed[i].second;
      for (size_t i = 0; i < keyed.size();) {
        size_t j = i + 1;
        while (j < keyed.size() && keyed[j].first == keyed[i].first) ++j;
        if (j - i == 2) {
          const uint32_t x = keyed[i].second, y = keyed[i + 1].second;
          if (hface[x] != hface[y]) {
            twin[x] = y;
            twin[y] = x;
          }
        } else if (j - i > 2) {
          multi.push_back({uint32_t(b + i), uint32_t(b + j)});
        }
        i = j;
      }
    }
  }

  // ---- 3. orientation: BFS across two-facet edges (skipped when already consistent) -
  bool consistent = true;
  for (uint32_t h = 0; h < nh && consistent; ++h)
    if (twin[h] != kNone && hv[twin[h]] == hv[h]) consistent = false;
  if (options.repair_orientation && !consistent) {
    std::vector<uint8_t> seen(nk, 0);
    std::vector<uint32_t> component;
    for (uint32_t s = 0; s < nk; ++s) {
      if (seen[s]) continue;
      component.clear();
      component.push_back(s);
      seen[s] = 1;
      size_t flips = 0;
      for (size_t qi = 0; qi < component.size(); ++qi) {
        const uint32_t f = component[qi];
        for (uint32_t h = fstart[f]; h < fstart[f + 1]; ++h) {
          const uint32_t o = twin[h];
          if (o == kNone) continue;
          const uint32_t f2 = hface[o];
          if (seen[f2]) continue;  // conflicts are found when pairing
          flip[f2] = flip[f] ^ (hv[h] == hv[o] ? 1 : 0);
          flips += flip[f2];
          seen[f2] = 1;
          component.push_back(f2);
        }
      }
      if (2 * flips > component.size())
        for (uint32_t f : component) flip[f] ^= 1;
    }
    // Reverse the flipped loops: each half-edge keeps its undirected edge and now
    // starts at its old destination (next/prev read `flip` and trade places).
    for (uint32_t f = 0; f < nk; ++f)
      if (flip[f]) {
        rep.flipped_facets.push_back(fsource[f]);
        const uint32_t b = fstart[f], e = fstart[f + 1];
        const uint32_t first = hv[b];
        for (uint32_t h = b; h + 1 < e; ++h) hv[h] = hv[h + 1];
        hv[e - 1] = first;
      }
  }

  // ---- 4. pairing: keep opposite mates; 3+ facets: the first opposite pair ---------
  {
    std::vector<uint8_t> conflict_facet;
    for (uint32_t h = 0; h < nh; ++h) {
      const uint32_t o = twin[h];
      if (o == kNone || o < h || hv[o] != hv[h]) continue;
      if (conflict_facet.empty()) conflict_facet.assign(nk, 0);
      conflict_facet[hface[h]] = conflict_facet[hface[o]] = 1;
      twin[h] = twin[o] = kNone;
    }
    for (uint32_t f = 0; f < conflict_facet.size(); ++f)
      if (conflict_facet[f]) rep.orientation_conflicts.push_back(fsource[f]);
  }
  for (auto [b, e] : multi) {
    NonManifoldEdge nm;
    const uint32_t x = order[b];
    nm.v0 = std::min(hv[x], dest(x));
    nm.v1 = std::max(hv[x], dest(x));
    for (uint32_t i = b + 1; i < e && twin[x] == kNone; ++i) {
      const uint32_t y = order[i];
      if (hv[y] != hv[x] && hface[y] != hface[x]) {
        twin[x] = y;
        twin[y] = x;
      }
    }
    for (uint32_t i = b; i < e; ++i) {
      const uint32_t h = order[i];
      nm.facets.push_back(fsource[hface[h]]);
      if (twin[h] == kNone) nm.detached.push_back(fsource[hface[h]]);
    }
    rep.nonmanifold_edges.push_back(std::move(nm));
  }

  // ---- 5. quad-edge records ---------------------------------------------------------
  std::vector<QEdge> q;
  assign_big(q, nh, 0u);
  uint32_t ne = 0;
  for (uint32_t h = 0; h < nh; ++h) {
    if (twin[h] == kNone) {
      q[h] = primal(ne++);
    } else if (twin[h] > h) {
      q[h] = primal(ne);
      q[twin[h]] = sym(primal(ne));
      ++ne;
    }
  }
  MeshAccess::allocate_edges(out, ne);
  auto& onext = MeshAccess::onext(out);
  auto& org = MeshAccess::org(out);
  auto& vedge = MeshAccess::vertex_edge(out);
  reserve_big(out.position, nv + 16);
  out.position.assign(soup.positions.begin(), soup.positions.end());
  assign_big(vedge, nv, kNone);

  // ---- 6. one vertex per fan -------------------------------------------------------
  // The corners around a vertex, joined across paired edges, form chains (a boundary
  // vertex) or cycles (an interior one); each gets its own vertex. The corner after
  // the one leaving along c is the one leaving along next(twin(c)).
  {
    std::vector<uint8_t> used(nv, 0);
    for (uint32_t h = 0; h < nh; ++h) {
      if (org[q[h]] != kNone) continue;  // corner already placed in a fan
      uint32_t start = h;
      bool cycle = false;
      for (;;) {  // back to the start of the chain
        const uint32_t t = twin[prev(start)];
        if (t == kNone) break;
        start = t;
        if (start == h) { cycle = true; break; }
      }
      const uint32_t sv = hv[start];
      Index vertex = sv;
      if (used[sv]) {
        vertex = static_cast<Index>(out.position.size());
        out.position.push_back(soup.positions[sv]);
        vedge.push_back(kNone);
        rep.vertex_source.push_back(sv);
      }
      used[sv] = 1;
      vedge[vertex] = q[start];
      uint32_t c = start;
      for (;;) {
        org[q[c]] = vertex;
        const uint32_t t = twin[c];
        if (t == kNone) break;  // chain end: the out edge has the hole on its right
        c = next(t);
        if (c == start) break;
      }
      if (!cycle) {
        // The unpaired in-edge's reverse leaves this vertex with the hole on its left;
        // counterclockwise after it, across the hole, comes the unpaired out-edge.
        const QEdge in_rev = sym(q[prev(start)]);
        org[in_rev] = vertex;
        onext[in_rev] = q[c];
      }
    }
  }
  for (uint32_t h = 0; h < nh; ++h) onext[q[h]] = sym(q[prev(h)]);  // Lprev(e) = Sym(Onext(e))
  MeshAccess::derive_dual_onext(out);
  reserve_big(out.vertex_corner, out.position.size());
  reserve_big(out.vertex_sharpness, out.position.size());
  MeshAccess::size_vertices(out);
  auto copy_attr = [&](auto& dst, const auto& src) {
    if (src.size() != nv) return;
    dst.assign(src.begin(), src.end());
    for (uint32_t v : rep.vertex_source) dst.push_back(src[v]);
  };
  copy_attr(out.normal, soup.normals);
  copy_attr(out.texcoord, soup.texcoords);
  copy_attr(out.vertex_corner, soup.vertex_corner);
  copy_attr(out.vertex_sharpness, soup.vertex_sharpness);
  if (corners) {
    // A seam corner's value goes to the quarter-edge of the half-edge that leaves its
    // vertex in its facet (the corner's vertex is the origin, its facet on the left,
    // whatever was flipped or split). Only the seam corners are looked up: the soup
    // facet by binary search, the kept facet likewise (fsource is increasing), and the
    // vertex among its few half-edges (a kept facet repeats no vertex).
    const size_t fv_size = soup.facet_vertices.size();
    for (const auto& [c, uv] : soup.corner_texcoords) {
      if (c >= fv_size) continue;
      const uint32_t f = static_cast<uint32_t>(
          std::upper_bound(soup.facet_start.begin(), soup.facet_start.end() - 1, c) - soup.facet_start.begin() - 1);
      const auto kept = std::lower_bound(fsource.begin(), fsource.end(), f);
      if (kept == fsource.end() || *kept != f) continue;  // a dropped facet
      const uint32_t kf = static_cast<uint32_t>(kept - fsource.begin()), v = soup.facet_vertices[c];
      for (uint32_t h = fstart[kf]; h < fstart[kf + 1]; ++h)
        if (hv[h] == v) {
          if (uv != out.texcoord[org[q[h]]]) out.corner_texcoord.emplace_back(q[h], uv);
          break;
        }
    }
    sort_corner_texcoords(out.corner_texcoord);  // (a corner listed twice keeps its first value)
    auto& ct = out.corner_texcoord;
    ct.erase(std::unique(ct.begin(), ct.end(), [](const auto& a, const auto& b) { return a.first == b.first; }), ct.end());
  }

  // ---- 7. faces: facets first (face index = kept facet index), then holes ----------
  auto& fedge = MeshAccess::face_edge(out);
  const bool surfaces = soup.facet_surface.size() == nf;
  reserve_big(out.face_hole, nk + 16);
  reserve_big(out.face_surface, nk + 16);
  reserve_big(fedge, nk + 16);
  out.face_hole.assign(nk, 0);
  out.face_surface.assign(nk, -1);
  fedge.assign(nk, kNone);
  if (surfaces)
    for (uint32_t f = 0; f < nk; ++f) out.face_surface[f] = soup.facet_surface[fsource[f]];
  for (uint32_t h = 0; h < nh; ++h) org[invrot(q[h])] = hface[h];
  for (uint32_t f = 0; f < nk; ++f) fedge[f] = q[fstart[f]];
  rep.face_facet = fsource;
  std::vector<uint8_t> boundary_facet;
  for (uint32_t h = 0; h < nh; ++h) {
    if (twin[h] != kNone) continue;
    ++rep.boundary_edges;
    if (boundary_facet.empty()) boundary_facet.assign(nk, 0);
    boundary_facet[hface[h]] = 1;
    const QEdge s = sym(q[h]);
    if (org[invrot(s)] != kNone) continue;
    const Index hole = out.add_face(true);
    QEdge e = s;
    do {
      org[invrot(e)] = hole;
      e = out.lnext(e);
    } while (e != s);
    fedge[hole] = s;
    rep.face_facet.push_back(kNone);
    ++rep.holes;
  }
  for (uint32_t f = 0; f < boundary_facet.size(); ++f)
    if (boundary_facet[f]) rep.boundary_facets.push_back(fsource[f]);

  // ---- 8. edge tags: look the edge up among the half-edges of its lower vertex -----
  for (const EdgeTag& t : soup.edge_tags) {
    bool found = false;
    if (t.v0 < nv && t.v1 < nv && t.v0 != t.v1) {
      const uint32_t lo = std::min(t.v0, t.v1), hi = std::max(t.v0, t.v1);
      for (uint32_t i = bucket[lo]; i < bucket[lo + 1]; ++i) {
        const uint32_t h = order[i];
        if (std::max(hv[h], dest(h)) != hi) continue;
        out.edge_sharpness[edge_of(q[h])] = t.sharpness;  // every record of a split edge
        found = true;
      }
    }
    if (!found) rep.unknown_edge_tags.push_back(t);
  }

  rep.vertices = out.vertex_count();
  rep.edges = out.edge_count();
  rep.facets = nk;
  return rep;
}

PolygonSoup mesh_to_soup(const Mesh& mesh) {
  PolygonSoup s;
  s.positions = mesh.position;
  s.normals = mesh.normal;
  s.texcoords = mesh.texcoord;
  const bool corners = !mesh.corner_texcoord.empty() && mesh.texcoord.size() == mesh.vertex_count();
  s.vertex_corner = mesh.vertex_corner;
  s.vertex_sharpness = mesh.vertex_sharpness;
  s.facet_start.push_back(0);
  bool any_surface = false;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    if (mesh.is_hole(f) || mesh.face_edge(f) == kNone) continue;
    const QEdge start = mesh.face_edge(f);
    QEdge e = start;
    do {
      if (corners) {
        const glm::dvec3 t = mesh.texcoord_at(e);
        if (t != mesh.texcoord[mesh.org(e)]) s.corner_texcoords.emplace_back(uint32_t(s.facet_vertices.size()), t);
      }
      s.facet_vertices.push_back(mesh.org(e));
      e = mesh.lnext(e);
    } while (e != start);
    s.facet_start.push_back(static_cast<uint32_t>(s.facet_vertices.size()));
    const int32_t surf = f < mesh.face_surface.size() ? mesh.face_surface[f] : -1;
    s.facet_surface.push_back(surf);
    any_surface |= surf != -1;
  }
  if (!any_surface) s.facet_surface.clear();
  for (Index ed = 0; ed < mesh.edge_capacity(); ++ed)
    if (mesh.edge_alive(ed) && mesh.edge_sharpness[ed] != 0.0f)
      s.edge_tags.push_back({mesh.org(primal(ed)), mesh.dest(primal(ed)), mesh.edge_sharpness[ed]});
  return s;
}

void update_positions(const PolygonSoup& soup, const BuildReport& report, Mesh& mesh) {
  const size_t n = std::min(soup.positions.size(), mesh.position.size());
  std::copy(soup.positions.begin(), soup.positions.begin() + n, mesh.position.begin());
  for (size_t i = 0; i < report.vertex_source.size() && n + i < mesh.position.size(); ++i)
    if (report.vertex_source[i] < soup.positions.size())
      mesh.position[n + i] = soup.positions[report.vertex_source[i]];
}

}  // namespace slv::qe
