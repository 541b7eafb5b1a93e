// The face in its plane: contours mapped to 2D, cleaned, checked and oriented, ready for
// the triangulators and the Voronoi engine. Internal to slv_generalface.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "geom/predicates.h"
#include "algorithms/generalface/generalface.h"

namespace slv::algo::gf {

struct PlanarFace {
  std::vector<glm::dvec2> pts;        // all kept vertices, contour after contour
  std::vector<glm::dvec3> pts3;       // their input 3D positions
  std::vector<uint32_t> start;        // contour c owns [start[c], start[c + 1])
  std::vector<int> source_contour;    // input contour number (0 = outer, k = contours[k-1])
  std::vector<uint32_t> source_index; // per vertex: index in its input contour
  std::vector<int> depth;             // nesting depth per kept contour (0 = outer)
  glm::dvec3 origin{0}, u{1, 0, 0}, v{0, 1, 0}, n{0, 0, 1};
  bool shared_vertices = false;       // two contours touch at a common vertex
  size_t removed_points = 0, reversed = 0;
  geom::Accuracy acc = geom::Accuracy::Float;

  size_t contour_count() const { return start.size() - 1; }
  std::vector<uint32_t> nxt, prv;     // per vertex: next / previous in its contour
  uint32_t next(uint32_t i) const { return nxt[i]; }  // interior on the left of i -> next(i)
  uint32_t prev(uint32_t i) const { return prv[i]; }
  int contour_of(uint32_t i) const;
  size_t size() const { return pts.size(); }
};

struct PrepareOptions {
  bool allow_shared_vertices = false;  // contours may touch at a common vertex
};

// Maps, cleans (duplicate points, zero-area spikes), checks for crossings and touching,
// orients (interior on the left of every edge) and computes nesting. Returns false with
// a message in errors when the input cannot be triangulated.
bool prepare_face(const GeneralFaceInput& in, const PrepareOptions& opt, PlanarFace& face,
                  std::vector<std::string>& warnings, std::vector<std::string>& errors);

std::string fmt_point(glm::dvec2 p);

}  // namespace slv::algo::gf
