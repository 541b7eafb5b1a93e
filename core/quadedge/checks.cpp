#include "quadedge/checks.h"

#include <sstream>

#include "quadedge/traverse.h"

namespace slv::qe {

std::vector<std::string> check_mesh(const Mesh& m, size_t max_messages) {
  std::vector<std::string> errs;
  auto fail = [&](const std::string& s) {
    if (errs.size() < max_messages) errs.push_back(s);
  };
  auto qs = [](QEdge e) {
    std::ostringstream os;
    os << "quarter-edge " << e << " (edge " << edge_of(e) << "." << (e & 3u) << ")";
    return os.str();
  };
  const size_t nq = 4 * m.edge_capacity();
  const size_t nv = m.vertex_count(), nf = m.face_count();
  if (m.vertex_corner.size() != nv || m.vertex_sharpness.size() != nv)
    fail("vertex attribute arrays do not have one entry per vertex");
  if ((!m.normal.empty() && m.normal.size() != nv) || (!m.texcoord.empty() && m.texcoord.size() != nv))
    fail("normal/texcoord arrays are neither empty nor one per vertex");
  if (m.edge_sharpness.size() != m.edge_capacity()) fail("edge_sharpness is not one per edge record");
  if (!m.sector_normal.empty() && m.normal.empty()) fail("sector_normal given without normal");
  for (size_t i = 0; i < m.sector_normal.size(); ++i) {
    const QEdge e = m.sector_normal[i].first;
    if (i > 0 && !(m.sector_normal[i - 1].first < e)) fail("sector_normal is not sorted by quarter-edge");
    if (!is_primal(e) || edge_of(e) >= m.edge_capacity() || !m.edge_alive(edge_of(e)))
      fail("sector_normal names " + qs(e) + ", not a live primal quarter-edge");
  }
  if (!m.corner_texcoord.empty() && m.texcoord.empty()) fail("corner_texcoord given without texcoord");
  for (size_t i = 0; i < m.corner_texcoord.size(); ++i) {
    const QEdge e = m.corner_texcoord[i].first;
    if (i > 0 && !(m.corner_texcoord[i - 1].first < e)) fail("corner_texcoord is not sorted by quarter-edge");
    if (!is_primal(e) || edge_of(e) >= m.edge_capacity() || !m.edge_alive(edge_of(e)))
      fail("corner_texcoord names " + qs(e) + ", not a live primal quarter-edge");
  }
  if (m.face_surface.size() != nf) fail("face_surface is not one per face");
  if (!errs.empty()) return errs;

  size_t live = 0;
  // Per-element: how many orbits name it (must be exactly one for used elements).
  std::vector<uint32_t> vertex_orbits(nv, 0), face_orbits(nf, 0);
  std::vector<uint8_t> seen_onext(nq, 0), seen_lnext(nq, 0);
  for (QEdge e = 0; e < nq; ++e) {
    if (!m.edge_alive(edge_of(e))) continue;
    if ((e & 3u) == 0) ++live;
    if (rot(rot(rot(rot(e)))) != e || sym(e) != rot(rot(e)) || invrot(rot(e)) != e) {
      fail(qs(e) + ": Rot/Sym algebra broken");
      continue;
    }
    const QEdge n = m.onext(e);
    if (n >= nq || !m.edge_alive(edge_of(n)) || is_primal(n) != is_primal(e)) {
      fail(qs(e) + ": Onext leaves the live edges or changes kind");
      continue;
    }
    if (m.oprev(n) != e) fail(qs(e) + ": Oprev(Onext(e)) != e");
    const Index o = m.org(e);
    if (is_primal(e) ? o >= nv : o >= nf) {
      fail(qs(e) + (is_primal(e) ? ": origin vertex missing" : ": origin face missing"));
      continue;
    }
    if (!seen_onext[e]) {  // walk the Onext orbit once
      size_t guard = 0;
      QEdge q = e;
      do {
        seen_onext[q] = 1;
        if (m.org(q) != o) fail(qs(q) + ": origin differs around its Onext orbit");
        q = m.onext(q);
        // (A walk into a freed record stops: the main loop reports the edge that leads
        // there, and the accessors' debug assertions would stop at it.)
      } while (q != e && ++guard <= nq && q < nq && m.edge_alive(edge_of(q)));
      ++(is_primal(e) ? vertex_orbits[o] : face_orbits[o]);
    }
    if (is_primal(e) && !seen_lnext[e]) {
      const Index f = m.left(e);
      size_t guard = 0;
      QEdge q = e;
      do {
        seen_lnext[q] = 1;
        if (m.left(q) != f) fail(qs(q) + ": left face differs around its Lnext orbit");
        q = m.lnext(q);
      } while (q != e && ++guard <= nq && q < nq && m.edge_alive(edge_of(q)));
    }
  }
  if (live != m.edge_count()) fail("edge_count() disagrees with the live records");
  for (Index v = 0; v < nv; ++v) {
    const QEdge e = m.vertex_edge(v);
    if (e == kNone) {
      if (vertex_orbits[v]) fail("vertex " + std::to_string(v) + " has edges but no vertex_edge");
      continue;
    }
    if (e >= nq || !m.edge_alive(edge_of(e)) || !is_primal(e) || m.org(e) != v)
      fail("vertex_edge of vertex " + std::to_string(v) + " does not leave it");
    if (vertex_orbits[v] != 1)
      fail("vertex " + std::to_string(v) + " has " + std::to_string(vertex_orbits[v]) +
           " edge rings (a bow-tie)");
  }
  for (Index f = 0; f < nf; ++f) {
    const QEdge e = m.face_edge(f);
    if (e == kNone) {
      if (face_orbits[f]) fail("face " + std::to_string(f) + " has edges but no face_edge");
      continue;
    }
    if (e >= nq || !m.edge_alive(edge_of(e)) || !is_primal(e) || m.left(e) != f)
      fail("face_edge of face " + std::to_string(f) + " does not bound it");
    if (face_orbits[f] != 1)
      fail("face " + std::to_string(f) + " has " + std::to_string(face_orbits[f]) + " edge loops");
  }
  return errs;
}

long euler_characteristic(const Mesh& m, bool count_holes) {
  long v = 0, f = 0;
  for (Index i = 0; i < m.vertex_count(); ++i) v += m.vertex_edge(i) != kNone;
  for (Index i = 0; i < m.face_count(); ++i)
    if (m.face_edge(i) != kNone && (count_holes || !m.is_hole(i))) ++f;
  return v - long(m.edge_count()) + f;
}

Topology topology(const Mesh& m) {
  Topology t;
  t.vertices = m.vertex_count();
  t.edges = m.edge_count();
  for (Index f = 0; f < m.face_count(); ++f) {
    if (m.face_edge(f) == kNone) continue;
    (m.is_hole(f) ? t.holes : t.facets) += 1;
  }
  for_each_live_edge(m, [&](Index ed) { t.boundary_edges += m.is_boundary_edge(ed); });
  t.orientable = check_mesh(m, 1).empty();

  // Components: flood fill over vertices through edges; faces are counted once, at
  // the component of their face_edge's origin.
  std::vector<uint32_t> comp(m.vertex_count(), kNone);
  std::vector<Index> stack;
  for (Index s = 0; s < m.vertex_count(); ++s) {
    if (m.vertex_edge(s) == kNone) { ++t.isolated_vertices; continue; }
    if (comp[s] != kNone) continue;
    const uint32_t c = static_cast<uint32_t>(t.components.size());
    t.components.emplace_back();
    comp[s] = c;
    stack.push_back(s);
    while (!stack.empty()) {
      const Index v = stack.back();
      stack.pop_back();
      ++t.components[c].vertices;
      for (QEdge e : onext_orbit(m, m.vertex_edge(v))) {
        const Index w = m.dest(e);
        if (w < comp.size() && comp[w] == kNone) {
          comp[w] = c;
          stack.push_back(w);
        }
      }
    }
  }
  for_each_live_edge(m, [&](Index ed) {
    const Index v = m.org(primal(ed));
    if (v < comp.size() && comp[v] != kNone) ++t.components[comp[v]].edges;
  });
  for (Index f = 0; f < m.face_count(); ++f) {
    const QEdge e = m.face_edge(f);
    if (e == kNone) continue;
    const Index v = m.org(e);
    if (v >= comp.size() || comp[v] == kNone) continue;
    (m.is_hole(f) ? t.components[comp[v]].holes : t.components[comp[v]].facets) += 1;
  }
  for (const ComponentInfo& c : t.components) t.genus += c.genus();
  return t;
}

}  // namespace slv::qe
