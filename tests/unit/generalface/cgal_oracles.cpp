// The only CGAL translation unit of the generalface tests.
#include "cgal_oracles.h"

#include <algorithm>
#include <list>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Segment_Delaunay_graph_2.h>
#include <CGAL/Segment_Delaunay_graph_filtered_traits_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

namespace gft {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int level = -1;
};
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// CGAL 5.5 has no mark_domain_in_triangulation: BFS by nesting level, the level rising
// by one across each constrained edge; odd levels are inside.
void mark_domains(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().level = -1;
  std::list<Cdt::Face_handle> border{cdt.infinite_face()};
  int level = 0;
  while (!border.empty()) {
    std::list<Cdt::Face_handle> next;
    std::list<Cdt::Face_handle> queue;
    for (auto f : border) if (f->info().level == -1) { f->info().level = level; queue.push_back(f); }
    while (!queue.empty()) {
      auto f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        auto n = f->neighbor(i);
        if (n->info().level != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) next.push_back(n);
        else { n->info().level = level; queue.push_back(n); }
      }
    }
    border.swap(next);
    ++level;
  }
}
}  // namespace

CgalCdtResult cgal_cdt(const std::vector<glm::dvec2>& points,
                       const std::vector<std::pair<size_t, size_t>>& edges, bool keep) {
  std::vector<K::Point_2> pts;
  pts.reserve(points.size());
  for (auto& p : points) pts.emplace_back(p.x, p.y);
  Cdt cdt;
  cdt.insert_constraints(pts.begin(), pts.end(), edges.begin(), edges.end());
  mark_domains(cdt);
  CgalCdtResult r;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().level % 2 != 1) continue;
    ++r.inside;
    if (!keep) continue;
    std::array<std::pair<double, double>, 3> k;
    for (int i = 0; i < 3; ++i) k[i] = {f->vertex(i)->point().x(), f->vertex(i)->point().y()};
    std::sort(k.begin(), k.end());
    r.triangles.insert(k);
  }
  return r;
}

std::vector<glm::dvec2> cgal_sdg_voronoi_vertices(const std::vector<glm::dvec2>& points,
                                                  const std::vector<std::pair<size_t, size_t>>& edges) {
  using Gt = CGAL::Segment_Delaunay_graph_filtered_traits_without_intersections_2<K, CGAL::Field_with_sqrt_tag>;
  using Sdg = CGAL::Segment_Delaunay_graph_2<Gt>;
  std::vector<Gt::Point_2> pts;
  for (auto& p : points) pts.emplace_back(p.x, p.y);
  Sdg sdg;
  sdg.insert_segments(pts.begin(), pts.end(), edges.begin(), edges.end());
  std::vector<glm::dvec2> out;
  for (auto f = sdg.finite_faces_begin(); f != sdg.finite_faces_end(); ++f) {
    const auto p = sdg.primal(f);
    out.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }
  return out;
}

}  // namespace gft
