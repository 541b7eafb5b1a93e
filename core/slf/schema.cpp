// The statement table. Sources: spec/slide-language.md sections 3 and 11, the seed
// "Mesh Nodes" chapter, and the fields that real corpus files use.
#include "slf/schema.h"

#include "algorithms/delaunay/delaunay.h"
#include "algorithms/generalface/generalface.h"
#include "algorithms/offset/offset.h"
#include "algorithms/subdivision/subdivision.h"
#include "algorithms/sweep/sweep.h"
#include "geom/predicates.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <set>

namespace slv::slf {

std::string ArgShape::describe() const {
  if (!hint.empty()) return std::string(hint);
  if (!list) {
    switch (type) {
      case ValueType::Number: return "a number";
      case ValueType::Flag: return "a flag";
      case ValueType::Id: return "an id";
      case ValueType::String: return "a string";
      case ValueType::Any: break;
    }
    return "a value";
  }
  if (max < 0) return "( value ... )";
  if (min == max) {
    std::string s = "(";
    for (int i = 0; i < min; ++i) s += " v";
    return s + " )";
  }
  return "( " + std::to_string(min) + " to " + std::to_string(max) + " values )";
}

const FieldSpec* StatementSpec::field(std::string_view name) const {
  for (const FieldSpec& f : fields)
    if (f.name == name) return &f;
  return nullptr;
}

const StatementSpec* StatementSpec::child(std::string_view kw) const {
  for (const StatementSpec* c : children)
    if (c->keyword == kw) return c;
  return nullptr;
}

bool StatementSpec::is_end(std::string_view word) const {
  return std::find(end_keywords.begin(), end_keywords.end(), word) != end_keywords.end();
}

namespace {

// ---- argument shapes -------------------------------------------------------------
ArgShape scalar(ValueType t = ValueType::Any) {
  ArgShape a;
  a.type = t;
  return a;
}
ArgShape list_range(int lo, int hi, std::string_view hint, ValueType t = ValueType::Number) {
  ArgShape a;
  a.list = true;
  a.min = lo;
  a.max = hi;
  a.type = t;
  a.hint = hint;
  return a;
}
ArgShape list(int n, std::string_view hint, ValueType t = ValueType::Number) { return list_range(n, n, hint, t); }
ArgShape id_list(std::string_view hint = "( id ... )") { return list_range(1, -1, hint, ValueType::Id); }
// A positional id, with the name the reference writes for it (docs/language.md).
ArgShape named_id(std::string_view name) {
  ArgShape a = scalar(ValueType::Id);
  a.doc_name = name;
  return a;
}
ArgShape keyword_ok(ArgShape a) {
  a.keyword_ok = true;
  return a;
}

// ---- fields ----------------------------------------------------------------------
// Each helper makes one field declaration; the arguments after the name are its
// default (where it has one) and its role.
using R = Role;

FieldSpec num(std::string_view n, double def, Role r = R::Frame) {
  FieldSpec f{n, {scalar(ValueType::Number)}, 1, 1};
  f.role = r;
  f.defaults = {def};
  return f;
}
// A flag read as a C++ enum (scene::FieldValues::flag<E>).
template <class E>
FieldSpec flag(std::string_view n, const FlagFamily& fam, E def, Role r) {
  FieldSpec f{n, {scalar(ValueType::Flag)}, 1, 1};
  f.role = r;
  f.defaults = {static_cast<double>(static_cast<int>(def))};
  f.family = &fam;
  f.enum_type = &typeid(E);
  return f;
}
// A flag read as a number: on/off switches, solidity.
FieldSpec flag(std::string_view n, const FlagFamily& fam, double def, Role r) {
  FieldSpec f{n, {scalar(ValueType::Flag)}, 1, 1};
  f.role = r;
  f.defaults = {def};
  f.family = &fam;
  return f;
}
FieldSpec on_off(std::string_view n, bool def, Role r) { return flag(n, flags::on_off, def ? 1.0 : 0.0, r); }
FieldSpec idf(std::string_view n, Role r = R::Frame) {
  FieldSpec f{n, {scalar(ValueType::Id)}, 1, 1};
  f.role = r;
  return f;
}
FieldSpec str(std::string_view n) { return {n, {scalar(ValueType::String)}, 1, 1}; }
FieldSpec any(std::string_view n, Role r) {
  FieldSpec f{n, {scalar(ValueType::Any)}, 1, 1};
  f.role = r;
  return f;
}
FieldSpec kept(FieldSpec f) {
  f.role = R::Kept;
  f.defaults.clear();
  return f;
}
FieldSpec triple(std::string_view n, std::string_view hint, std::vector<double> def, Role r = R::Frame) {
  FieldSpec f{n, {list(3, hint)}, 1, 1};
  f.role = r;
  f.defaults = std::move(def);
  return f;
}
FieldSpec pair(std::string_view n, std::string_view hint, std::vector<double> def) {
  FieldSpec f{n, {list(2, hint)}, 1, 1};
  f.defaults = std::move(def);
  return f;
}
FieldSpec ids(std::string_view n, std::string_view hint = "( id ... )", Role r = R::Frame) {
  FieldSpec f{n, {id_list(hint)}, 1, 1};
  f.role = r;
  return f;
}

FieldSpec rotate_axis_angle() {
  ArgShape angle = list(1, "( degrees )");
  angle.scalar_ok = true;
  return {"rotate", {list(3, "( ax ay az )"), angle}, 2, 2};
}

// `texture (u v [w]) ...`: 1 to 4 corner coordinates (spec 3.4); points and vertices
// take one. Texture coordinates are built with the topology (a change rebuilds).
FieldSpec texture(int max_lists) {
  FieldSpec f{"texture", {list_range(2, 3, "( u v [w] )")}, 1, max_lists};
  f.role = R::Topology;
  f.optional = true;
  return f;
}

using Fields = std::vector<FieldSpec>;

Fields operator+(Fields a, const Fields& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Fields rib() { return {str("ribbegin"), str("ribend")}; }
// Attributes that instances, groups and faces pass down (spec 3.4, 11.5): the
// innermost explicit value wins; SLF_INHERIT (0) defers upward.
FieldSpec surface_ref() { return idf("surface"); }
FieldSpec shading() { return flag("shading", flags::shading, Shading::Inherit, R::Frame); }
FieldSpec lod() { return flag("lod", flags::lod, Lod::Full, R::Frame); }
FieldSpec solid() { return flag("solid", flags::solid, 0.0, R::Frame); }  // SLF_SOLID
// The fields every geometry node takes (spec 3.4).
Fields common_geometry() { return Fields{texture(4), solid(), surface_ref(), shading(), lod()} + rib(); }
// group-like containers (spec 3.7; solid too, since slideui's group panel sets it).
Fields group_attrs() { return Fields{surface_ref(), shading(), lod(), solid()} + rib(); }
Fields transforms() {
  Fields f = {triple("translate", "( x y z )", {}), triple("scale", "( x y z )", {}), rotate_axis_angle()};
  for (FieldSpec& t : f) t.role = R::Transform, t.repeats = true;
  return f;
}
FieldSpec accuracy(Role r) { return flag("accuracy", flags::accuracy, geom::Accuracy::Float, r); }
FieldSpec drawcontrols() { return on_off("drawcontrols", false, R::View); }
// Vertices closer than this are welded when a container merges its instances
// (0: the merge's own default, algorithms/container/merge.h).
FieldSpec mergeepsilon() { return num("mergeepsilon", 0.0, R::Topology); }

// `bitmap "file" [SLF_TEXMAP | SLF_ENVMAP]`: the surface's image (scene/texture_images.h)
// and how it is applied; read when the surface is made.
FieldSpec bitmap() {
  FieldSpec f{"bitmap", {scalar(ValueType::String), scalar(ValueType::Flag)}, 1, 2};
  f.role = R::Frame;
  return f;
}

FieldSpec frustum() {
  FieldSpec f{"frustum", {list(3, "( xmin ymin zmin )"), list(3, "( xmax ymax zmax )")}, 2, 2};
  f.defaults = {-0.5, -0.5, -100.0, 0.5, 0.5, -0.01};
  return f;
}

// ---- the table -------------------------------------------------------------------
struct Table {
  std::deque<StatementSpec> storage;  // deque: stable addresses for child pointers
  std::vector<const StatementSpec*> top;
  std::set<std::string, std::less<>> resync;

  StatementSpec& add(StatementSpec s, bool listed = true) {
    if (s.end_keywords.empty()) s.end_keywords.push_back(intern("end" + std::string(s.keyword)));
    storage.push_back(std::move(s));
    if (listed) top.push_back(&storage.back());
    return storage.back();
  }
  // end keywords built at run time need storage that outlives the views
  std::deque<std::string> strings;
  std::string_view intern(std::string s) {
    strings.push_back(std::move(s));
    return strings.back();
  }

  Table();
};

StatementSpec make(std::string_view kw, Category cat, bool has_id, std::vector<ArgShape> pos,
                   Fields fields) {
  StatementSpec s;
  s.keyword = kw;
  s.category = cat;
  s.has_id = has_id;
  s.positional = std::move(pos);
  s.fields = std::move(fields);
  return s;
}

StatementSpec part(std::string_view kw, std::string_view parent, bool has_id,
                   std::vector<ArgShape> pos, Fields fields) {
  StatementSpec s = make(kw, Category::Part, has_id, std::move(pos), std::move(fields));
  s.top_level = false;
  s.parent = parent;
  return s;
}

Table::Table() {
  const ValueType Id = ValueType::Id;
  using namespace flags;

  // Children shared by several parents.
  StatementSpec& lookat =
      add(part("lookat", "instance", false, {},
               {triple("eye", "( x y z )", {0, 0, 0}), triple("target", "( x y z )", {0, 0, -1}),
                triple("up", "( x y z )", {0, 1, 0})}),
          false);
  StatementSpec inst = part("instance", "group", false, {named_id("TARGET")},
                            Fields{idf("id"), surface_ref(), shading(), lod(), solid()} + transforms());
  inst.children = {&lookat};
  const StatementSpec* instance = &add(std::move(inst));  // listed: `slide create instance`

  auto container = [&](std::string_view kw, Fields fields, Category cat = Category::Container) {
    StatementSpec s = make(kw, cat, true, {}, std::move(fields));
    s.children = {instance};
    return s;
  };

  // ---- attributes and basic geometry (spec 3.1-3.5, 3.7-3.16) ----
  // reflectivity defaults to (1 1 0): no highlight unless ks is written. The original
  // docs' tclinit column says {1.0 1.0 0.0}, and the old viewer's screenshots agree:
  // surfaces that write no reflectivity show ambient + diffuse only (lit lime
  // (115,154,0) = 0.75 x (0.6 0.8 0)), where ks = 1 would whiten them
  // (docs/compatibility.md, "Lighting").
  add(make("surface", Category::Attribute, true, {},
           Fields{triple("color", "( r g b )", {0.5, 0.5, 0.5}),
                  triple("reflectivity", "( ka kd ks )", {1.0, 1.0, 0.0}), num("exponent", 1.0),
                  num("metallic", 0.0),
                  bitmap()} +
               rib()));
  add(make("point", Category::Attribute, true, {list(3, "( x y z )")}, {texture(1)}));
  add(make("face", Category::Attribute, true, {id_list("( point ... )")}, {surface_ref(), shading(), lod()}));
  add(make("object", Category::Geometry, true, {id_list("( face ... )")}, common_geometry()));
  add(container("group", group_attrs()));
  add(make("camera", Category::Camera, true, {},
           {flag("projection", flags::projection, Projection::Perspective, R::Frame),
            frustum()}));
  add(make("light", Category::Light, true, {},
           {flag("type", flags::light_type, LightType::Ambient, R::Frame), triple("color", "( r g b )", {1, 1, 1}),
            num("deaddistance", 1.0), num("falloff", 0.0), num("angularfalloff", 1.0), num("angle", 30.0)}));
  add(make("window", Category::Display, true, {},
           {triple("background", "( r g b )", {0, 0, 0}), pair("origin", "( x y )", {0.25, 0.25}),
            pair("size", "( w h )", {0.5, 0.5}), on_off("resize", true, R::Frame), on_off("ratio", true, R::Frame)}));
  add(make("viewport", Category::Display, true, {named_id("WINDOW")},
           {pair("origin", "( x y )", {0, 0}), pair("size", "( w h )", {1, 1})}));
  {
    FieldSpec light = idf("light");
    light.repeats = true;
    add(make("render", Category::Display, false, {named_id("VIEWPORT"), named_id("CAMERA_PATH"), named_id("ROOT_PATH")}, {light, idf("tcltag")}));
  }
  add(container("arealight", Fields{triple("color", "( r g b )", {1, 1, 1}), num("samples", 1)} + group_attrs(),
                Category::Light));

  // ---- the mesh family (spec 3.17, 11.3; seed chapter) ----
  {
    StatementSpec& vprop = add(
        part("vertexproperty", "mesh", true, {}, {flag("type", vertex_type, VertexType::Smooth, R::Topology)}),
        false);
    FieldSpec normal = triple("normal", "( nx ny nz )", {}, R::Geometry);
    normal.optional = true;
    StatementSpec& vertex =
        add(part("vertex", "mesh", true, {list(3, "( x y z )")}, {normal, texture(1), idf("vertexproperty")}), false);
    StatementSpec& facet = add(part("facet", "mesh", true, {id_list("( vertex ... )")}, {}), false);
    StatementSpec& eprop =
        add(part("edgeproperty", "mesh", true, {}, {num("sharpness", 0.0, R::Topology)}), false);
    StatementSpec& edge =
        add(part("edge", "mesh", true, {list(2, "( vertex vertex )", Id)}, {idf("edgeproperty")}), false);
    StatementSpec m = make("mesh", Category::Geometry, true, {}, common_geometry());
    m.children = {&vprop, &vertex, &facet, &eprop, &edge};
    add(std::move(m));
  }
  // The 2015 viewer's extra terrain and generalface fields (spec 11.3).
  const Fields extras = {kept(on_off("cleanupcontour", false, R::Kept)),
                         kept(on_off("millingcontour", false, R::Kept)),
                         kept(num("individualvoronoimin", 0)),
                         kept(num("individualvoronoimax", 0)),
                         kept(on_off("drawindividualvoronoi", false, R::Kept)),
                         kept(on_off("drawvoronoi", false, R::Kept)),
                         kept(on_off("drawheight", false, R::Kept)),
                         kept(on_off("drawmillingcontour", false, R::Kept))};
  add(make("convexhull", Category::Geometry, true, {id_list("( point ... )")},
           Fields{accuracy(R::Topology)} + common_geometry()));
  add(make("terrain", Category::Geometry, true, {id_list("( point ... )")},
           Fields{flag("type", delaunay_type, algo::DelaunayType::DivideAndConquerAlternating, R::Topology),
                  flag("voronoi", voronoi_type, VoronoiType::Off, R::View), accuracy(R::Topology),
                  on_off("random", false, R::Topology), on_off("drawdelaunay", true, R::View),
                  on_off("drawvertices", false, R::View)} +
               extras + common_geometry()));
  {
    FieldSpec contour = ids("contour", "( point ... )", R::Topology);
    contour.repeats = true;
    // No default type: without one, the seed's y-monotone sweep; a given type picks a
    // terrain Delaunay algorithm as the starting triangulation.
    // -1 (the default): the seed's y-monotone sweep; a terrain Delaunay type starts
    // from that triangulation and inserts the contours.
    FieldSpec type = flag("type", generalface_type, static_cast<algo::DelaunayType>(algo::kGeneralFaceYMonotone),
                          R::Topology);
    add(make("generalface", Category::Geometry, true, {id_list("( point ... )")},
             Fields{contour, type, flag("voronoi", voronoi_type, VoronoiType::Off, R::View), accuracy(R::Topology),
                    on_off("random", false, R::Topology), num("offsets", 0, R::View), num("offsetmin", 0, R::View),
                    num("offsetmax", 0, R::View), on_off("drawcontours", false, R::View),
                    on_off("drawvertices", false, R::View), on_off("drawCDT", true, R::View),
                    on_off("drawoffset", false, R::View)} +
                 extras + common_geometry()));
  }
  add(container("subdivision",
                Fields{flag("type", subdivision_type, algo::Scheme::CatmullClark, R::Topology),
                       num("subdivisions", 0, R::Topology), drawcontrols(),
                       kept(on_off("drawvertices", false, R::Kept)), kept(on_off("drawcurrent", false, R::Kept)),
                       kept(flag("errormetric", error_metric, 0.0, R::Kept)), kept(num("tolerance", 0)),
                       kept(num("facetsmax", 0)), any("uknots", R::Kept), any("uorder", R::Kept),
                       any("vknots", R::Kept), any("vorder", R::Kept),
                       flag("interpolateboundary", boundary_interpolation, algo::BoundaryInterpolation::EdgeOnly,
                            R::Topology),
                       mergeepsilon()} +
                    common_geometry()));
  add(container("offset", Fields{flag("type", offset_type, algo::OffsetType::Angular, R::Topology),
                                 num("height", 0, R::Geometry), num("width", 0, R::Geometry), drawcontrols(),
                                 mergeepsilon()} +
                              common_geometry()));
  add(container("dual", Fields{drawcontrols(), mergeepsilon()} + common_geometry()));
  add(container("mirror", Fields{drawcontrols(), mergeepsilon()} + common_geometry()));

  // ---- the parametric primitives (spec 3.6; algorithms/primitives/primitives.h) ----
  // Surfaces of revolution about z; angles in degrees. Lengths and ranges move the
  // vertices only (unless a range becomes a full turn or reaches a pole: then the node
  // rebuilds); slice counts and caps are topology.
  {
    auto geo = [](std::string_view name, double def) { return num(name, def, R::Geometry); };
    auto slices = [](std::string_view name, double def) { return num(name, def, R::Topology); };
    const Fields theta = {geo("thetamin", 0), geo("thetamax", 360)};
    const Fields caps = {on_off("begincap", false, R::Topology), on_off("endcap", false, R::Topology)};
    add(make("sphere", Category::Geometry, true, {},
             Fields{geo("radius", 1)} + theta + Fields{geo("phimin", -90), geo("phimax", 90)} +
                 Fields{slices("thetaslices", 16), slices("phislices", 8)} + common_geometry()));
    add(make("cylinder", Category::Geometry, true, {},
             Fields{geo("radius", 1), geo("zmin", 0), geo("zmax", 1)} + theta +
                 Fields{slices("thetaslices", 16), slices("phislices", 1)} + caps + common_geometry()));
    // zmax SLF_INFINITY: up to the apex.
    add(make("cone", Category::Geometry, true, {},
             Fields{geo("radius", 1), geo("height", 1), geo("zmin", 0), geo("zmax", 1e30)} + theta +
                 Fields{slices("thetaslices", 16), slices("phislices", 1)} + caps + common_geometry()));
    add(make("disk", Category::Geometry, true, {},
             Fields{geo("radius", 1), geo("height", 0)} + theta +
                 Fields{slices("thetaslices", 16), slices("phislices", 1)} + common_geometry()));
    add(make("ring", Category::Geometry, true, {},
             Fields{geo("innerradius", 0.5), geo("outerradius", 1), geo("height", 0)} + theta +
                 Fields{slices("thetaslices", 16), slices("phislices", 1)} + common_geometry()));
    add(make("torus", Category::Geometry, true, {},
             Fields{geo("majorradius", 1), geo("minorradius", 0.25)} + theta +
                 Fields{geo("phimin", 0), geo("phimax", 360), slices("thetaslices", 16), slices("phislices", 8)} +
                 common_geometry()));
  }
  // ---- curves (spec 3.18; docs/nodes-curves.md) ----
  {
    // Data for the sweep: a point with the cross-section's scale, rotation and shape
    // there. Curves take its position.
    StatementSpec cp = make("controlpoint", Category::Attribute, true, {},
                            Fields{idf("point", R::Topology), triple("scale", "( sx sy sz )", {1, 1, 1}, R::Geometry),
                                   triple("rotate", "( rx ry rz )", {0, 0, 0}, R::Geometry),
                                   idf("crosssection", R::Topology)} +
                                rib());
    cp.end_keywords = {"endcontrolpoint", "endpoint"};  // the spec's table says endpoint
    add(std::move(cp));
  }
  // Point lists name points or controlpoints. Slices: segments over the whole curve
  // (<= 1000; docs/nodes-curves.md).
  add(make("bsplinecurve", Category::Geometry, true, {},
           Fields{num("order", 4, R::Topology),
                  [] {
                    FieldSpec k{"knotlist", {list_range(0, -1, "( k0 k1 ... )")}, 1, 1};
                    k.role = R::Topology;  // the knot count decides which knots are used
                    k.optional = true;     // absent: uniform knots (algorithms/curves)
                    return k;
                  }(),
                  kept(num("knots", 0)), ids("controlpointlist", "( point ... )", R::Topology),
                  on_off("closed", false, R::Topology), num("slices", 5, R::Topology), drawcontrols()} +
               common_geometry()));
  add(make("beziercurve", Category::Geometry, true, {},
           Fields{ids("controlpointlist", "( point ... )", R::Topology), num("slices", 5, R::Topology),
                  drawcontrols(), on_off("closed", false, R::Topology)} +
               common_geometry()));
  add(make("polyline", Category::Geometry, true, {},
           Fields{ids("pointlist", "( point ... )", R::Topology), on_off("drawpoints", false, R::View),
                  on_off("closed", false, R::Topology), kept(num("slices", 0)),
                  kept(on_off("drawcontrols", false, R::Kept))} +
               common_geometry()));

  // ---- parsed and kept; built by later issues (spec 3.6, 3.18, 3.19) ----
  // Their fields have no defaults or roles yet: no node reads them.
  auto later = [&](StatementSpec s) {
    s.implemented = false;
    return &add(std::move(s));
  };
  auto n = [](std::string_view name) { return FieldSpec{name, {scalar(ValueType::Number)}, 1, 1}; };
  auto f = [](std::string_view name) { return FieldSpec{name, {scalar(ValueType::Flag)}, 1, 1}; };
  // The cyclide's fields are not settled by the sources (spec 3.6, 9): it keeps the
  // primitives' old shared field set, parsed and kept.
  const Fields prim = {n("radius"),      n("height"),      n("zmin"),        n("zmax"),
                       n("thetamin"),    n("thetamax"),    n("phimin"),      n("phimax"),
                       n("thetaslices"), n("phislices"),   f("begincap"),    f("endcap"),
                       n("majorradius"), n("minorradius"), n("innerradius"), n("outerradius")};
  later(make("cyclide", Category::Geometry, true, {}, prim + common_geometry()));
  // The sweep and its cross-section (spec 3.18; docs/nodes-sweep.md). The type is a
  // bare word (circle, star, polyline ID), not an SLF_ flag; absent, a circle.
  {
    FieldSpec type{"type", {keyword_ok(scalar(ValueType::Flag)), scalar(Id)}, 1, 2};
    type.role = R::Topology;
    type.optional = true;  // absent: circle
    add(make("crosssection", Category::Attribute, true, {},
             Fields{type, idf("surface"), num("radius", 1, R::Geometry), num("slices", 8, R::Topology),
                    num("outerradius", 1, R::Geometry), num("innerradius", 0.5, R::Geometry)} +
                 rib()));
  }
  {
    // The transform shapes the cross-section in its own plane (z dropped): geometry.
    Fields shape = transforms();
    StatementSpec& transform = add(part("transform", "crosssection", false, {}, shape), false);
    StatementSpec& path =
        add(part("path", "sweep", false, {named_id("CURVE")},
                 {on_off("closed", false, R::Topology), on_off("minimizetorsion", true, R::Geometry),
                  num("symmetry", 1, R::Topology), num("azimuth", 0, R::Geometry), num("twist", 0, R::Geometry)}),
            false);
    StatementSpec cs = part("crosssection", "sweep", false, {named_id("CROSSSECTION_ID")},
                            {idf("surface", R::Topology), on_off("orientation", false, R::Topology),
                             on_off("begincap", false, R::Topology), on_off("endcap", false, R::Topology)});
    cs.children = {&transform};
    StatementSpec& sweep_cs = add(std::move(cs), false);
    StatementSpec sw = make("sweep", Category::Geometry, true, {},
                            Fields{on_off("drawpath", false, R::View), on_off("drawsweep", true, R::View),
                                   drawcontrols(),
                                   flag("meshtype", mesh_type, algo::SweepMeshType::Quadrilaterals, R::Topology),
                                   num("slices", 0, R::Topology)} +
                                common_geometry());
    sw.children = {&path, &sweep_cs};
    add(std::move(sw));
  }
  later(make("fog", Category::Display, true, {},
             {f("type"), triple("color", "( r g b )", {}), n("start"), n("end"), n("density")}));
  for (std::string_view kw : {"union", "difference", "intersection"}) later(container(kw, common_geometry()));

  // Resynchronization keywords: file-level keywords that are never a field or a
  // child name anywhere.
  std::set<std::string_view> inner;
  for (const StatementSpec& s : storage) {
    for (const FieldSpec& f : s.fields) inner.insert(f.name);
    for (const StatementSpec* c : s.children) inner.insert(c->keyword);
  }
  for (const StatementSpec* s : top)
    if (s->top_level && !inner.count(s->keyword)) resync.emplace(s->keyword);
  for (std::string_view d : {"include", "tclinit", "tclupdate"}) resync.emplace(d);
}

const Table& table() {
  static const Table t;
  return t;
}

}  // namespace

const StatementSpec* find_statement(std::string_view keyword) {
  for (const StatementSpec* s : table().top)
    if (s->keyword == keyword) return s;
  return nullptr;
}

const std::vector<const StatementSpec*>& all_statements() { return table().top; }

bool is_resync_keyword(std::string_view word) {
  return table().resync.find(word) != table().resync.end();
}

std::string_view closest_name(std::string_view word,
                              const std::vector<std::string_view>& candidates) {
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  if (word.size() > 64) return {};  // garbage, not a typo
  std::string_view best;
  size_t best_d = SIZE_MAX;
  const size_t limit = word.size() <= 4 ? 1 : 2;  // a plausible typo
  for (std::string_view c : candidates) {
    size_t gap = c.size() > word.size() ? c.size() - word.size() : word.size() - c.size();
    if (gap > limit) continue;  // cannot be within the limit
    // Levenshtein distance, case-insensitive, two rows.
    std::vector<size_t> prev(c.size() + 1), cur(c.size() + 1);
    for (size_t j = 0; j <= c.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= word.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= c.size(); ++j) {
        size_t sub = prev[j - 1] + (lower(word[i - 1]) == lower(c[j - 1]) ? 0 : 1);
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
      }
      std::swap(prev, cur);
    }
    size_t d = prev[c.size()];
    if (d < best_d) best_d = d, best = c;
  }
  return best_d <= limit ? best : std::string_view{};
}

}  // namespace slv::slf
