// The SLF_ constants (spec 4.1 and 11.1), declared once as flag families: the names a
// flag field accepts, their numbers, and the range slideview implements. The
// statement declarations (schema.h) give each flag field its family; from the
// families come the constants table that the Tcl embedding exports and the scene
// reads bare words with, and the one range check every flag field gets
// (FlagFamily::problem, used at the literal and again for each dynamic value).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slv::slf {

struct Constant {
  std::string_view name;
  double value;
};

// The values the language gives a name to, for the frame builder and the renderer
// (the values are those of the SLF_ constants).
enum class Shading : int { Inherit = 0, Wire = 1, Flat = 2, Gouraud = 3, Phong = 4 };
enum class Lod : int { Off = 0, Bound = 1, Edges = 2, Full = 3 };
enum class LightType : int { Ambient = 0, Directional = 1, Point = 2, Spot = 3 };
enum class Projection : int { Parallel = 0, Perspective = 1 };
enum class VertexType : int { Smooth = 0, Corner = 1 };
enum class VoronoiType : int {
  Off = 0, Delaunay = 1, DivideAndConquer = 2, DivideAndConquerAlternating = 3, Cones = 4, Planes = 5 };

struct FlagFamily {
  FlagFamily(std::string_view what_, std::vector<Constant> names_, int lo_, int hi_,
             std::string_view unimplemented_fallback_ = {}, std::string_view values_text_ = {})
      : what(what_), names(std::move(names_)), lo(lo_), hi(hi_), unimplemented_fallback(unimplemented_fallback_),
        values_text(values_text_) {}

  std::string_view what;         // "Delaunay type", for messages
  std::vector<Constant> names;   // every SLF_ name of the family, aliases included
  int lo = 0, hi = 1;            // the values slideview implements
  // Names outside lo..hi that the 2015 viewer knew (subdivision schemes from 100 up):
  // a node given one says it is not implemented and uses this instead.
  std::string_view unimplemented_fallback;
  // Written in messages instead of the names (interpolateboundary has none).
  std::string_view values_text;

  bool implements(double v) const;
  // The first name with this value, or "" (aliases come after the canonical name).
  std::string_view name_of(double v) const;
  // "SLF_INHERIT, SLF_WIRE, SLF_FLAT, SLF_GOURAUD, SLF_PHONG (0-4)"
  std::string describe() const;
  // What is wrong with `v` for a field `field` of `where` ("object o"), or nothing:
  //   "object o: shading 99 is not one of SLF_INHERIT, ... (0-4)"
  //   "subdivision S: type 117 (SLF_SUBDIVISION_...) is not implemented by slideview; using Catmull-Clark"
  // `written` is how the value was written (the word or the number's text).
  std::optional<std::string> problem(double v, std::string_view where, std::string_view field,
                                     std::string_view written) const;
};

namespace flags {
extern const FlagFamily on_off, solid, shading, lod, projection, light_type, texture_map, vertex_type,
    subdivision_type, error_metric, boundary_interpolation, offset_type, delaunay_type, voronoi_type,
    generalface_type, accuracy, mesh_type, fog_type;
}  // namespace flags

// Every family, in the order of spec 11.1.
std::span<const FlagFamily* const> all_families();

// Every SLF_ constant with a numeric value: the families' names and the plain numbers
// (SLF_INFINITY, SLF_PI). SLF_NULL, a string, is not in the table.
const std::vector<Constant>& all_constants();

// Looks up "SLF_NAME" (or "$SLF_NAME").
std::optional<double> constant_value(std::string_view name);

inline constexpr double kInfinity = 1e30;           // SLF_INFINITY
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace slv::slf
