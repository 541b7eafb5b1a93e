// build_mesh: polygon soup -> quad-edge mesh, with the repairs described in builder.h.
#include "quadedge/builder.h"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "quadedge/mesh_access.h"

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

// Union-find over half-edges (corners), path halving.
struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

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

  // ---- 1. keep the valid facets; half-edge h runs from hv[h] to hv[hnext[h]] -------
  std::vector<uint32_t> fstart;      // per kept facet, into the half-edge arrays
  std::vector<uint32_t> fsource;     // kept facet -> soup facet
  std::vector<uint32_t> hv;          // origin vertex (soup index)
  std::vector<uint32_t> hface;       // kept facet
  fstart.reserve(nf + 1);
  fsource.reserve(nf);
  hv.reserve(soup.facet_vertices.size());
  hface.reserve(soup.facet_vertices.size());
  std::vector<uint32_t> stamp(nv, kNone);  // last facet that used each vertex
  const size_t fv_size = soup.facet_vertices.size();
  for (uint32_t f = 0; f < nf; ++f) {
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
    for (uint32_t i = b; i < e; ++i) {
      hv.push_back(soup.facet_vertices[i]);
      hface.push_back(kf);
    }
  }
  const uint32_t nk = static_cast<uint32_t>(fsource.size());
  fstart.push_back(static_cast<uint32_t>(hv.size()));
  const uint32_t nh = static_cast<uint32_t>(hv.size());
  std::vector<uint32_t> hnext(nh), hprev(nh);
  for (uint32_t f = 0; f < nk; ++f) {
    const uint32_t b = fstart[f], e = fstart[f + 1];
    for (uint32_t h = b; h < e; ++h) {
      hnext[h] = h + 1 < e ? h + 1 : b;
      hprev[h] = h > b ? h - 1 : e - 1;
    }
  }

  // ---- 2. group half-edges by undirected edge (counting sort on the lower vertex) ---
  std::vector<uint32_t> bucket(nv + 1, 0);
  for (uint32_t h = 0; h < nh; ++h) ++bucket[std::min(hv[h], hv[hnext[h]]) + 1];
  for (size_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  std::vector<uint32_t> order(nh);
  {
    std::vector<uint32_t> fill(bucket.begin(), bucket.end() - 1);
    for (uint32_t h = 0; h < nh; ++h) order[fill[std::min(hv[h], hv[hnext[h]])]++] = h;
  }
  auto hi_of = [&](uint32_t h) { return std::max(hv[h], hv[hnext[h]]); };
  std::vector<uint32_t> group_begin;  // groups are ranges of `order`
  std::vector<uint32_t> hgroup(nh);
  group_begin.reserve(nh / 2 + 1);
  for (size_t v = 0; v < nv; ++v) {
    const uint32_t b = bucket[v], e = bucket[v + 1];
    if (e - b > 1) {
      auto less = [&](uint32_t x, uint32_t y) {
        const uint32_t hx = hi_of(x), hy = hi_of(y);
        return hx != hy ? hx < hy : x < y;
      };
      if (e - b <= 16) {  // insertion sort: buckets are about a vertex's valence
        for (uint32_t i = b + 1; i < e; ++i)
          for (uint32_t j = i; j > b && less(order[j], order[j - 1]); --j) std::swap(order[j], order[j - 1]);
      } else {
        std::sort(order.begin() + b, order.begin() + e, less);
      }
    }
    for (uint32_t i = b; i < e; ++i) {
      if (i == b || hi_of(order[i]) != hi_of(order[i - 1]))
        group_begin.push_back(i);
      hgroup[order[i]] = static_cast<uint32_t>(group_begin.size() - 1);
    }
  }
  const uint32_t ng = static_cast<uint32_t>(group_begin.size());
  group_begin.push_back(nh);
  auto group_size = [&](uint32_t g) { return group_begin[g + 1] - group_begin[g]; };

  // ---- 3. orientation: BFS across two-facet edges ---------------------------------
  std::vector<uint8_t> flip(nk, 0);
  if (options.repair_orientation) {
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
          const uint32_t g = hgroup[h];
          if (group_size(g) != 2) continue;
          const uint32_t a = order[group_begin[g]], b = order[group_begin[g] + 1];
          const uint32_t o = a == h ? b : a;
          const uint32_t f2 = hface[o];
          if (f2 == f || seen[f2]) continue;  // conflicts are found when pairing
          flip[f2] = flip[f] ^ (hv[h] == hv[o] ? 1 : 0);
          flips += flip[f2];
          seen[f2] = 1;
          component.push_back(f2);
        }
      }
      if (2 * flips > component.size())
        for (uint32_t f : component) flip[f] ^= 1;
    }
    for (uint32_t f = 0; f < nk; ++f)
      if (flip[f]) {
        rep.flipped_facets.push_back(fsource[f]);
        // Reverse the loop in place: each half-edge keeps its undirected edge, starts
        // at its old destination, and next/prev trade places.
        const uint32_t b = fstart[f], e = fstart[f + 1];
        const uint32_t first = hv[b];
        for (uint32_t h = b; h + 1 < e; ++h) hv[h] = hv[h + 1];
        hv[e - 1] = first;
        for (uint32_t h = b; h < e; ++h) std::swap(hnext[h], hprev[h]);
      }
  }

  // ---- 4. pairing: each half-edge gets at most one opposite twin --------------------
  std::vector<uint32_t> twin(nh, kNone);
  std::vector<uint8_t> conflict_facet(nk, 0);
  for (uint32_t g = 0; g < ng; ++g) {
    const uint32_t b = group_begin[g], n = group_size(g);
    if (n == 1) continue;
    if (n == 2) {
      const uint32_t x = order[b], y = order[b + 1];
      if (hv[x] != hv[y] && hface[x] != hface[y]) {
        twin[x] = y;
        twin[y] = x;
      } else {
        conflict_facet[hface[x]] = conflict_facet[hface[y]] = 1;
      }
      continue;
    }
    NonManifoldEdge nm;
    nm.v0 = std::min(hv[order[b]], hv[hnext[order[b]]]);
    nm.v1 = std::max(hv[order[b]], hv[hnext[order[b]]]);
    const uint32_t x = order[b];
    for (uint32_t i = b + 1; i < b + n && twin[x] == kNone; ++i) {
      const uint32_t y = order[i];
      if (hv[y] != hv[x] && hface[y] != hface[x]) {
        twin[x] = y;
        twin[y] = x;
      }
    }
    for (uint32_t i = b; i < b + n; ++i) {
      const uint32_t h = order[i];
      nm.facets.push_back(fsource[hface[h]]);
      if (twin[h] == kNone) nm.detached.push_back(fsource[hface[h]]);
    }
    rep.nonmanifold_edges.push_back(std::move(nm));
  }
  for (uint32_t f = 0; f < nk; ++f)
    if (conflict_facet[f]) rep.orientation_conflicts.push_back(fsource[f]);

  // ---- 5. one vertex per fan: corners joined across paired edges ---------------------
  std::vector<uint32_t> vid(nh);
  uint32_t vertex_total = static_cast<uint32_t>(nv);
  {
    UnionFind uf(nh);
    for (uint32_t h = 0; h < nh; ++h)
      if (twin[h] != kNone) uf.unite(h, hnext[twin[h]]);
    std::vector<uint32_t> root_vertex(nh, kNone);
    std::vector<uint8_t> used(nv, 0);
    for (uint32_t h = 0; h < nh; ++h) {
      const uint32_t r = uf.find(h);
      if (root_vertex[r] == kNone) {
        const uint32_t v = hv[h];
        if (!used[v]) {
          used[v] = 1;
          root_vertex[r] = v;
        } else {
          root_vertex[r] = vertex_total++;
          rep.vertex_source.push_back(v);
        }
      }
      vid[h] = root_vertex[r];
    }
  }

  // ---- 6. quad-edge records -------------------------------------------------------
  std::vector<QEdge> q(nh);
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
  out.position.reserve(vertex_total);
  out.position.assign(soup.positions.begin(), soup.positions.end());
  for (uint32_t v : rep.vertex_source) out.position.push_back(soup.positions[v]);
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

  MeshAccess::allocate_edges(out, ne);
  auto& onext = MeshAccess::onext(out);
  auto& org = MeshAccess::org(out);
  auto& vedge = MeshAccess::vertex_edge(out);
  std::vector<QEdge> boundary_out(vertex_total, kNone);  // the unpaired half-edge leaving v
  for (uint32_t h = 0; h < nh; ++h) {
    const QEdge e = q[h];
    org[e] = vid[h];
    onext[e] = sym(q[hprev[h]]);  // Lprev(e) = Sym(Onext(e))
    vedge[vid[h]] = e;
    if (twin[h] == kNone) {
      org[sym(e)] = vid[hnext[h]];
      boundary_out[vid[h]] = e;
    }
  }
  // Around a boundary vertex the ring closes across the hole: the edge whose left is
  // the hole is followed by the one whose right is the hole.
  for (uint32_t h = 0; h < nh; ++h)
    if (twin[h] == kNone) onext[sym(q[h])] = boundary_out[vid[hnext[h]]];
  MeshAccess::derive_dual_onext(out);

  // ---- 7. faces: facets first (face index = kept facet index), then holes ----------
  auto& fedge = MeshAccess::face_edge(out);
  out.face_hole.reserve(nk + 16);
  const bool surfaces = soup.facet_surface.size() == nf;
  for (uint32_t f = 0; f < nk; ++f) {
    const Index face = out.add_face(false);
    if (surfaces) out.face_surface[face] = soup.facet_surface[fsource[f]];
    for (uint32_t h = fstart[f]; h < fstart[f + 1]; ++h) org[invrot(q[h])] = face;
    fedge[face] = q[fstart[f]];
    rep.face_facet.push_back(fsource[f]);
  }
  std::vector<uint8_t> boundary_facet(nk, 0);
  for (uint32_t h = 0; h < nh; ++h) {
    if (twin[h] != kNone) continue;
    ++rep.boundary_edges;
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
  for (uint32_t f = 0; f < nk; ++f)
    if (boundary_facet[f]) rep.boundary_facets.push_back(fsource[f]);

  // ---- 8. edge tags: look the edge up among the groups of its lower vertex ---------
  for (const EdgeTag& t : soup.edge_tags) {
    bool found = false;
    if (t.v0 < nv && t.v1 < nv && t.v0 != t.v1) {
      const uint32_t lo = std::min(t.v0, t.v1), hi = std::max(t.v0, t.v1);
      for (uint32_t i = bucket[lo]; i < bucket[lo + 1]; ++i) {
        const uint32_t h = order[i];
        if (hi_of(h) != hi) continue;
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
  s.vertex_corner = mesh.vertex_corner;
  s.vertex_sharpness = mesh.vertex_sharpness;
  s.facet_start.push_back(0);
  bool any_surface = false;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    if (mesh.is_hole(f) || mesh.face_edge(f) == kNone) continue;
    const QEdge start = mesh.face_edge(f);
    QEdge e = start;
    do {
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
