#include "slf/flags.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace slv::slf {

bool FlagFamily::implements(double v) const { return std::trunc(v) == v && v >= lo && v <= hi; }

std::string_view FlagFamily::name_of(double v) const {
  for (const Constant& c : names)
    if (c.value == v) return c.name;
  return {};
}

std::string FlagFamily::describe() const {
  std::string out;
  if (!values_text.empty()) {
    out = values_text;
  } else {
    std::set<double> seen;
    for (const Constant& c : names) {
      if (c.value < lo || c.value > hi || !seen.insert(c.value).second) continue;
      out += (out.empty() ? "" : ", ") + std::string(c.name);
    }
  }
  return out + " (" + std::to_string(lo) + "-" + std::to_string(hi) + ")";
}

std::optional<std::string> FlagFamily::problem(double v, std::string_view where, std::string_view field,
                                               std::string_view written) const {
  if (implements(v)) return std::nullopt;
  std::string head = std::string(where) + ": " + std::string(field) + " " + std::string(written);
  std::string_view known = std::trunc(v) == v ? name_of(v) : std::string_view{};
  if (!known.empty() && !unimplemented_fallback.empty()) {
    if (known != written) head += " (" + std::string(known) + ")";
    return head + " is not implemented by slideview; using " + std::string(unimplemented_fallback);
  }
  return head + " is not one of " + describe();
}

namespace flags {
// Values: spec 4.1 (confirmed by SLFCONSTS.tcl) and 11.1 (slideview's decisions).
const FlagFamily on_off{"switch", {{"SLF_OFF", 0}, {"SLF_ON", 1}}, 0, 1};
const FlagFamily solid{"solidity", {{"SLF_SOLID", 0}, {"SLF_HOLLOW", 1}}, 0, 1};
const FlagFamily shading{"shading",
                         {{"SLF_INHERIT", 0}, {"SLF_WIRE", 1}, {"SLF_FLAT", 2}, {"SLF_GOURAUD", 3}, {"SLF_PHONG", 4}},
                         0, 4};
const FlagFamily lod{"level of detail", {{"SLF_OFF", 0}, {"SLF_BOUND", 1}, {"SLF_EDGES", 2}, {"SLF_FULL", 3}}, 0, 3};
const FlagFamily projection{"projection", {{"SLF_PARALLEL", 0}, {"SLF_PERSPECTIVE", 1}}, 0, 1};
const FlagFamily light_type{
    "light type", {{"SLF_AMBIENT", 0}, {"SLF_DIRECTIONAL", 1}, {"SLF_POINT", 2}, {"SLF_SPOT", 3}}, 0, 3};
const FlagFamily texture_map{"texture mapping", {{"SLF_TEXMAP", 1}, {"SLF_ENVMAP", 2}}, 1, 2};
const FlagFamily vertex_type{"vertex type", {{"SLF_VERTEX_SMOOTH", 0}, {"SLF_VERTEX_CORNER", 1}}, 0, 1};
const FlagFamily subdivision_type{
    "subdivision scheme",
    {{"SLF_SUBDIVISION_TRIANGLE_TESSELATE", 0},
     {"SLF_TRIANGLE", 0},
     {"SLF_SUBDIVISION_TRIANGLE_BUTTERFLY", 1},
     {"SLF_BUTTERFLY", 1},
     {"SLF_SUBDIVISION_TRIANGLE_ZORIN", 2},
     {"SLF_ZORIN", 2},
     {"SLF_SUBDIVISION_TRIANGLE_LOOP", 3},
     {"SLF_LOOP", 3},
     {"SLF_SUBDIVISION_DOO_SABIN", 4},
     {"SLF_DOO_SABIN", 4},
     {"SLF_SUBDIVISION_CATMULL_CLARK", 5},
     {"SLF_CATMULL_CLARK", 5},
     {"SLF_SUBDIVISION_SHARP_CATMULL_CLARK", 5},
     {"SLF_SUBDIVISION_SQRT_3", 6},
     {"SLF_SQRT_3", 6},
     // The 2015 viewer's other schemes: named, not implemented (spec 11.1).
     {"SLF_SUBDIVISION_DOO_SABIN_SELECTIVE", 100},
     {"SLF_SUBDIVISION_DOO_SABIN_SELECTIVE_LIMIT", 101},
     {"SLF_SUBDIVISION_CATMULL_CLARK_TESSELATE", 102},
     {"SLF_SUBDIVISION_CATMULL_CLARK_INTERPOLATE", 103},
     {"SLF_SUBDIVISION_CATMULL_CLARK_C2", 104},
     {"SLF_SUBDIVISION_CATMULL_CLARK_SELECTIVE", 105},
     {"SLF_SUBDIVISION_CATMULL_CLARK_OLD", 106},
     {"SLF_SUBDIVISION_CORNER_CUTTING", 107},
     {"SLF_SUBDIVISION_CORNER_ROUNDING", 108},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_TESSELATE", 109},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_LOOP", 110},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_SHARP_LOOP", 111},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_BUTTERFLY", 112},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_ZORIN", 113},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_SELECTIVE", 114},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_SELECTIVE_LIMIT", 115},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_SHARP_SELECTIVE_LIMIT", 116},
     {"SLF_SUBDIVISION_CORNER_ROUNDING_FACET_SHARP_SELECTIVE_LIMIT", 117},
     {"SLF_SUBDIVISION_TRIANGLE_LOOP_EDGE_RULE", 118},
     {"SLF_SUBDIVISION_TRIANGLE_SPHERE", 119},
     {"SLF_SUBDIVISION_SQRT_3_SPHERE_BARYCENTER", 120},
     {"SLF_SUBDIVISION_SQRT_3_SPHERE_CENTER", 121},
     {"SLF_SUBDIVISION_SQRT_3_SPHERE_RADIUS", 122},
     {"SLF_SUBDIVISION_SQRT_3_SPHERE_CAP_AREA", 123},
     {"SLF_SUBDIVISION_SQRT_3_SPHERE_TRIANGLE_AREA", 124},
     {"SLF_SUBDIVISION_SQRT_3_SPHERE_TANGENT", 125},
     {"SLF_SUBDIVISION_SQRT_3_SELECTIVE", 126},
     {"SLF_SUBDIVISION_SQRT_3_SELECTIVE_FACET", 127},
     {"SLF_SUBDIVISION_SQRT_4", 128},
     {"SLF_SUBDIVISION_SQRT_4_SELECTIVE", 129},
     {"SLF_SUBDIVISION_PROGRESSIVE", 130},
     {"SLF_SUBDIVISION_HETEROGENEOUS", 131},
     {"SLF_SUBDIVISION_HETEROGENEOUS_STAM_LOOP", 132},
     {"SLF_SUBDIVISION_HETEROGENEOUS_OLD", 133},
     {"SLF_SUBDIVISION_HETEROGENEOUS_TESSELATE", 134},
     {"SLF_SUBDIVISION_PENTAGON", 135},
     {"SLF_SUBDIVISION_PENTAGON_TESSELATE", 136},
     {"SLF_SUBDIVISION_GEOMETRIC", 137},
     {"SLF_SUBDIVISION_GEOMETRIC_TESSELATE", 138}},
    0,
    6,
    "Catmull-Clark"};
const FlagFamily error_metric{
    "error metric", {{"SLF_ERROR_METRIC_BEST_FIT_PLANE", 0}, {"SLF_ERROR_METRIC_LIMIT_DISTANCE", 1}}, 0, 1};
// OpenSubdiv's VtxBoundaryInterpolation; SLIDE has no names for it.
const FlagFamily boundary_interpolation{
    "boundary interpolation", {}, 0, 2, {}, "0 (none), 1 (edges), 2 (edges and corners)"};
const FlagFamily offset_type{
    "offset type", {{"SLF_OFFSET_ANGULAR", 0}, {"SLF_OFFSET_ROUNDED", 1}, {"SLF_OFFSET_PERFORATED", 2}}, 0, 2};
const FlagFamily delaunay_type{"Delaunay type",
                               {{"SLF_TERRAIN_DELAUNAY_INCREMENTAL", 0},
                                {"SLF_TERRAIN_DELAUNAY_INCREMENTAL_SLOW", 1},
                                {"SLF_TERRAIN_DELAUNAY_INCREMENTAL_NO_BOUND", 2},
                                {"SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER", 3},
                                {"SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER_ALTERNATING", 4},
                                {"SLF_TERRAIN_DELAUNAY_CONVEX_HULL", 5},
                                // The seed's cut-off spelling of the default (spec 11.1).
                                {"SLF_TERRAIN_DELAUNAY_", 4}},
                               0,
                               5};
// A generalface's type: a terrain Delaunay type to start from, or -1 (no SLF name),
// the seed's y-monotone sweep, its default.
const FlagFamily generalface_type{"generalface type", delaunay_type.names, -1, 5, {},
                                  "-1 (the seed's y-monotone sweep) or an SLF_TERRAIN_DELAUNAY_* type"};
const FlagFamily voronoi_type{"Voronoi type",
                              {{"SLF_VORONOI_OFF", 0},
                               {"SLF_VORONOI_DELAUNAY", 1},
                               {"SLF_VORONOI_DIVIDE_AND_CONQUER", 2},
                               {"SLF_VORONOI_DIVIDE_AND_CONQUER_ALTERNATING", 3},
                               {"SLF_VORONOI_CONES", 4},
                               {"SLF_VORONOI_PLANES", 5}},
                              0,
                              5};
const FlagFamily accuracy{"accuracy", {{"SLF_FLOAT_NAIVE", 0}, {"SLF_FLOAT", 1}, {"SLF_EXACT", 2}}, 0, 2};
const FlagFamily mesh_type{"sweep mesh type", {{"SLF_TRIANGLES", 0}, {"SLF_QUADRILATERALS", 1}}, 0, 1};
const FlagFamily fog_type{"fog type", {{"SLF_LINEAR", 0}, {"SLF_EXP", 1}, {"SLF_EXP2", 2}}, 0, 2};
}  // namespace flags

std::span<const FlagFamily* const> all_families() {
  using namespace flags;
  static const FlagFamily* const kAll[] = {
      &on_off,           &solid,        &shading,   &lod,         &projection,   &light_type,
      &texture_map,      &vertex_type,  &subdivision_type,        &error_metric, &boundary_interpolation,
      &offset_type,      &delaunay_type, &generalface_type,      &voronoi_type, &accuracy,     &mesh_type,
      &fog_type};
  return kAll;
}

const std::vector<Constant>& all_constants() {
  static const std::vector<Constant> table = [] {
    std::vector<Constant> out;
    auto add = [&](const Constant& c) {
      for (const Constant& o : out) {
        if (o.name != c.name) continue;
        // A name in two families (SLF_OFF, SLF_INHERIT) must mean one number.
        if (o.value != c.value) throw std::logic_error("SLF constant " + std::string(c.name) + " has two values");
        return;
      }
      out.push_back(c);
    };
    for (const FlagFamily* f : all_families())
      for (const Constant& c : f->names) add(c);
    add({"SLF_INFINITY", kInfinity});
    add({"SLF_PI", kPi});
    add({"SLF_INHERIT", 0});  // also the id word "inherit the surface"
    return out;
  }();
  return table;
}

std::optional<double> constant_value(std::string_view name) {
  if (!name.empty() && name.front() == '$') name.remove_prefix(1);
  for (const Constant& c : all_constants())
    if (c.name == name) return c.value;
  return std::nullopt;
}

}  // namespace slv::slf
