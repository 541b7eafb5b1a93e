// The parametric primitives (spec 3.6): sphere, cylinder, cone, disk, ring, torus as
// quad-edge meshes. No scene includes: a node reads its fields into one of the *Spec
// structs below and calls the shape's function.
//
// Every primitive is a surface of revolution about the z axis: a profile of (r, z)
// points swept over the angle theta (degrees, counter-clockwise seen from +z, 0 on
// +x). So one algorithm (Revolution, below) makes them all, and the shapes differ
// only in their profile:
//
//   sphere    centred at the origin; latitude phi from phimin to phimax (degrees,
//             -90 = the south pole, 90 = the north pole), phislices bands
//   cylinder  radius `radius` from z = zmin to z = zmax (0 and 1), phislices bands
//   cone      base circle of `radius` at z = 0, apex at z = height, cut to
//             zmin <= z <= zmax (0 and SLF_INFINITY: the whole cone), phislices bands
//   disk      radius `radius` in the plane z = height (0), facing +z, phislices rings
//   ring      the annulus innerradius..outerradius in the plane z = height, facing
//             +z, phislices rings
//   torus     the circle of minorradius about the circle of majorradius in the xy
//             plane; phi goes round the tube (degrees, 0 = the outer equator, 90 = the
//             top), phislices bands
//
// Slices: thetaslices around the axis (default 16 for every shape) and phislices
// along the profile (default 8 for sphere and torus, 1 for the others). Counts are clamped,
// with one warning naming the field: thetaslices to [3, 1024]; phislices to [2, 1024]
// for the sphere, [3, 1024] for the torus, [1, 1024] for the others.
//
// Topology:
//  - A theta range of 360 degrees or more is a full turn: the last column of vertices
//    is the first (no seam). Less is a partial sweep: thetaslices + 1 columns, open at
//    the two meridians. A range given backwards (thetamax < thetamin) is swept from
//    the smaller to the larger angle, so the surface keeps its orientation.
//  - Poles: where the profile meets the axis (the sphere's poles when phi reaches
//    +-90, the cone's apex when zmax >= height, the disk's centre, the centre of a
//    cap) there is one vertex and a fan of triangles, never degenerate quads.
//  - Caps (cylinder, cone: begincap at the smaller z, endcap at the larger) are
//    disks: a centre vertex and a fan of triangles. Their rim edges are tagged
//    infinitely sharp (edge sharpness 10, as a mesh's `edgeproperty`), so the rim
//    shades as a crease and subdivision keeps the can a can. A cone that reaches its
//    apex has no end to cap (endcap is ignored there).
//  - Orientation: facets are counter-clockwise seen from outside (disk and ring: from
//    +z). Full sphere, full torus and capped full cylinder/cone are closed: no
//    boundary edges, V - E + F = 2 (0 for the torus).
//
// Which of these cases applies is the shape's topology (RevolutionTopology): it
// depends on the slice counts and caps, and also on whether a range is a full turn or
// reaches a pole. A geometry change (a radius, a range) that keeps it only moves the
// vertices (revolution_positions); one that changes it (thetamax slid to 360) needs a
// new mesh.
//
// Degenerate values are not errors: a negative radius or height reads as 0 (warned
// about once), equal limits give zero-width bands, an inner ring radius above the
// outer one turns the ring over. The mesh's topology never depends on them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "geom/texture_domain.h"
#include "quadedge/builder.h"
#include "quadedge/mesh.h"

namespace slv::algo {

// The largest slice count along either direction.
inline constexpr int kMaxPrimitiveSlices = 1024;
// The sharpness of a cap's rim (>= 10: infinitely sharp).
inline constexpr float kCapRimSharpness = 10.0f;

struct SphereSpec {
  double radius = 1.0;
  double thetamin = 0.0, thetamax = 360.0;
  double phimin = -90.0, phimax = 90.0;
  int thetaslices = 16, phislices = 8;
};

struct CylinderSpec {
  double radius = 1.0;
  double zmin = 0.0, zmax = 1.0;
  double thetamin = 0.0, thetamax = 360.0;
  int thetaslices = 16, phislices = 1;
  bool begincap = false, endcap = false;
};

struct ConeSpec {
  double radius = 1.0, height = 1.0;
  double zmin = 0.0, zmax = 1e30;  // SLF_INFINITY: up to the apex
  double thetamin = 0.0, thetamax = 360.0;
  int thetaslices = 16, phislices = 1;
  bool begincap = false, endcap = false;
};

struct DiskSpec {
  double radius = 1.0, height = 0.0;
  double thetamin = 0.0, thetamax = 360.0;
  int thetaslices = 16, phislices = 1;
};

struct RingSpec {
  double innerradius = 0.5, outerradius = 1.0, height = 0.0;
  double thetamin = 0.0, thetamax = 360.0;
  int thetaslices = 16, phislices = 1;
};

struct TorusSpec {
  double majorradius = 1.0, minorradius = 0.25;
  double thetamin = 0.0, thetamax = 360.0;
  double phimin = 0.0, phimax = 360.0;
  int thetaslices = 16, phislices = 8;
};

// What decides a revolution's mesh connectivity. Two revolutions with the same
// topology have the same vertex and facet numbering.
struct RevolutionTopology {
  int slices = 0;            // around the axis
  bool full_turn = false;    // no seam
  size_t profile_points = 0;
  bool closed = false;       // the profile wraps (a full torus tube)
  bool pole_begin = false, pole_end = false;  // first/last profile point on the axis
  // The first/last profile point is a cap's centre: the ring next to it (the cap's
  // rim) is tagged sharp. Implies the pole.
  bool cap_begin = false, cap_end = false;
  bool operator==(const RevolutionTopology&) const = default;
};

// A profile swept about the z axis.
struct Revolution {
  std::vector<glm::dvec2> profile;  // (r, z), in the order that makes the outside the left
  RevolutionTopology topology;      // profile_points == profile.size()
  double theta0 = 0.0, theta1 = 0.0;  // radians, theta0 <= theta1
  geom::TextureDomain texture;        // where the (u, v) domain goes (revolution_soup)
  std::vector<std::string> warnings;  // clamps, negative radii
};

// The profile and topology of each shape (the values clamped as documented above).
Revolution sphere_revolution(const SphereSpec& s);
Revolution cylinder_revolution(const CylinderSpec& s);
Revolution cone_revolution(const ConeSpec& s);
Revolution disk_revolution(const DiskSpec& s);
Revolution ring_revolution(const RingSpec& s);
Revolution torus_revolution(const TorusSpec& s);

// The polygon soup of a revolution: vertices ring by ring along the profile (a pole
// is one vertex, any other point one per column), facets band by band, each band
// slice by slice; the cap rims as sharp edge tags. Texture coordinates: u runs round
// the axis (0 at thetamin, 1 at thetamax), v along the profile (0 at its first point:
// the sphere's south pole, a cylinder's or cone's zmin, a disk's or ring's rim, the
// torus's outer equator going up), through r.texture.
qe::PolygonSoup revolution_soup(const Revolution& r);

// The vertex positions of revolution_soup(r), in its order.
std::vector<glm::dvec3> revolution_positions(const Revolution& r);

struct PrimitiveResult {
  std::vector<std::string> warnings;
  RevolutionTopology topology;
  qe::BuildReport report;
};

// Replaces `out` with the mesh of `r` (through qe::build_mesh).
PrimitiveResult build_revolution(const Revolution& r, qe::Mesh& out);

// Moves the vertices of a mesh that build_revolution made with the same topology to
// the positions of `r`. Returns false (and changes nothing) when `r`'s topology is
// not `built`: the caller rebuilds.
bool update_revolution(const Revolution& r, const RevolutionTopology& built, qe::Mesh& mesh);

// One function per shape: replaces `out` with the shape's mesh.
PrimitiveResult sphere(const SphereSpec& s, qe::Mesh& out);
PrimitiveResult cylinder(const CylinderSpec& s, qe::Mesh& out);
PrimitiveResult cone(const ConeSpec& s, qe::Mesh& out);
PrimitiveResult disk(const DiskSpec& s, qe::Mesh& out);
PrimitiveResult ring(const RingSpec& s, qe::Mesh& out);
PrimitiveResult torus(const TorusSpec& s, qe::Mesh& out);

}  // namespace slv::algo
