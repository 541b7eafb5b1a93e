// The statement table. Sources: spec/slide-language.md sections 3 and 11, the seed
// "Mesh Nodes" chapter, and the fields that real corpus files use.
#include "slf/schema.h"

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
ArgShape scalar(ValueType t = ValueType::Any) { return {false, 1, 1, false, t, {}}; }
ArgShape list(int n, std::string_view hint, ValueType t = ValueType::Number) {
  return {true, n, n, false, t, hint};
}
ArgShape list_range(int lo, int hi, std::string_view hint, ValueType t = ValueType::Number) {
  return {true, lo, hi, false, t, hint};
}
ArgShape keyword_ok(ArgShape a) {
  a.keyword_ok = true;
  return a;
}
ArgShape id_list(std::string_view hint = "( id ... )") {
  return {true, 1, -1, false, ValueType::Id, hint};
}

// ---- fields ----------------------------------------------------------------------
FieldSpec num(std::string_view n) { return {n, {scalar(ValueType::Number)}, 1, 1}; }
FieldSpec flag(std::string_view n) { return {n, {scalar(ValueType::Flag)}, 1, 1}; }
FieldSpec idf(std::string_view n) { return {n, {scalar(ValueType::Id)}, 1, 1}; }
FieldSpec str(std::string_view n) { return {n, {scalar(ValueType::String)}, 1, 1}; }
FieldSpec any(std::string_view n) { return {n, {scalar(ValueType::Any)}, 1, 1}; }
FieldSpec triple(std::string_view n, std::string_view hint = "( x y z )") {
  return {n, {list(3, hint)}, 1, 1};
}
FieldSpec pair(std::string_view n, std::string_view hint = "( x y )") {
  return {n, {list(2, hint)}, 1, 1};
}
FieldSpec ids(std::string_view n, std::string_view hint = "( id ... )") {
  return {n, {id_list(hint)}, 1, 1};
}

FieldSpec rotate_axis_angle() {
  ArgShape angle = list(1, "( degrees )");
  angle.scalar_ok = true;
  return {"rotate", {list(3, "( ax ay az )"), angle}, 2, 2};
}

// `texture (u v [w]) ...`: 1 to 4 corner coordinates (spec 3.4); points and vertices
// take one.
FieldSpec texture(int max_lists) {
  return {"texture", {list_range(2, 3, "( u v [w] )")}, 1, max_lists};
}

using Fields = std::vector<FieldSpec>;

Fields operator+(Fields a, const Fields& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Fields rib() { return {str("ribbegin"), str("ribend")}; }
// The fields every geometry node takes (spec 3.4).
Fields common_geometry() {
  return Fields{texture(4), flag("solid"), idf("surface"), flag("shading"), flag("lod")} +
         rib();
}
// group-like containers (spec 3.7; solid too, since slideui's group panel sets it).
Fields group_attrs() {
  return Fields{idf("surface"), flag("shading"), flag("lod"), flag("solid")} + rib();
}
Fields transforms() { return {triple("translate"), triple("scale"), rotate_axis_angle()}; }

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

  // Children shared by several parents.
  StatementSpec& lookat =
      add(part("lookat", "instance", false, {},
               {triple("eye"), triple("target"), triple("up")}),
          false);
  StatementSpec inst = part("instance", "group", false, {scalar(Id)},
                            Fields{idf("id"), idf("surface"), flag("shading"), flag("lod"),
                                   flag("solid")} +
                                transforms());
  inst.children = {&lookat};
  const StatementSpec* instance = &add(std::move(inst));  // listed: `slide create instance`

  auto container = [&](std::string_view kw, Fields fields, Category cat = Category::Container) {
    StatementSpec s = make(kw, cat, true, {}, std::move(fields));
    s.children = {instance};
    return s;
  };

  // ---- attributes and basic geometry (issue 2) ----
  add(make("surface", Category::Attribute, true, {},
           Fields{triple("color", "( r g b )"), triple("reflectivity", "( ka kd ks )"),
                  num("exponent"), num("metallic"),
                  FieldSpec{"bitmap", {scalar(ValueType::String), scalar(ValueType::Flag)}, 1, 2}} +
               rib()));
  add(make("point", Category::Attribute, true, {list(3, "( x y z )")}, {texture(1)}));
  add(make("face", Category::Attribute, true, {id_list("( point ... )")},
           {idf("surface"), flag("shading"), flag("lod")}));
  add(make("object", Category::Geometry, true, {id_list("( face ... )")}, common_geometry()));
  add(container("group", group_attrs()));
  add(make("camera", Category::Camera, true, {},
           {flag("projection"),
            FieldSpec{"frustum", {list(3, "( xmin ymin zmin )"), list(3, "( xmax ymax zmax )")},
                      2, 2}}));
  add(make("light", Category::Light, true, {},
           {flag("type"), triple("color", "( r g b )"), num("deaddistance"), num("falloff"),
            num("angularfalloff"), num("angle")}));
  add(make("window", Category::Display, true, {},
           {triple("background", "( r g b )"), pair("origin"), pair("size", "( w h )"),
            flag("resize"), flag("ratio")}));
  add(make("viewport", Category::Display, true, {scalar(Id)},
           {pair("origin"), pair("size", "( w h )")}));
  add(make("render", Category::Display, false, {scalar(Id), scalar(Id), scalar(Id)},
           {idf("light"), idf("tcltag")}));
  {
    StatementSpec s = container("arealight", Fields{triple("color", "( r g b )"),
                                                    num("samples")} + group_attrs(),
                                Category::Light);
    add(std::move(s));
  }

  // ---- the mesh family (spec 3.17, 11.3; seed chapter) ----
  {
    StatementSpec& vprop = add(part("vertexproperty", "mesh", true, {}, {flag("type")}), false);
    StatementSpec& vertex = add(part("vertex", "mesh", true, {list(3, "( x y z )")},
                                     {triple("normal", "( nx ny nz )"), texture(1),
                                      idf("vertexproperty")}),
                                false);
    StatementSpec& facet = add(part("facet", "mesh", true, {id_list("( vertex ... )")}, {}), false);
    StatementSpec& eprop = add(part("edgeproperty", "mesh", true, {}, {num("sharpness")}), false);
    StatementSpec& edge = add(part("edge", "mesh", true, {list(2, "( vertex vertex )", Id)},
                                   {idf("edgeproperty")}),
                              false);
    StatementSpec m = make("mesh", Category::Geometry, true, {}, common_geometry());
    m.children = {&vprop, &vertex, &facet, &eprop, &edge};
    add(std::move(m));
  }
  const Fields delaunay = {flag("type"), flag("voronoi"), flag("accuracy"), flag("random")};
  const Fields extras = {flag("cleanupcontour"), flag("millingcontour"),
                         num("individualvoronoimin"), num("individualvoronoimax"),
                         flag("drawindividualvoronoi"), flag("drawvoronoi"), flag("drawheight"),
                         flag("drawmillingcontour")};
  add(make("convexhull", Category::Geometry, true, {id_list("( point ... )")},
           common_geometry()));
  add(make("terrain", Category::Geometry, true, {id_list("( point ... )")},
           delaunay + Fields{flag("drawdelaunay"), flag("drawvertices")} + extras +
               common_geometry()));
  {
    FieldSpec contour = ids("contour", "( point ... )");
    add(make("generalface", Category::Geometry, true, {id_list("( point ... )")},
             Fields{contour} + delaunay +
                 Fields{num("offsets"), num("offsetmin"), num("offsetmax"), flag("drawcontours"),
                        flag("drawvertices"), flag("drawCDT"), flag("drawoffset")} +
                 extras + common_geometry()));
  }
  add(container("subdivision",
                Fields{flag("type"), num("subdivisions"), flag("drawcontrols"),
                       flag("drawvertices"), flag("drawcurrent"), flag("errormetric"),
                       num("tolerance"), num("facetsmax"), any("uknots"), any("uorder"),
                       any("vknots"), any("vorder"), flag("interpolateboundary"),
                       num("mergeepsilon")} +
                    common_geometry()));
  add(container("offset", Fields{flag("type"), num("height"), num("width"), flag("drawcontrols"),
                                 num("mergeepsilon")} +
                              common_geometry()));
  add(container("dual", Fields{flag("drawcontrols"), num("mergeepsilon")} + common_geometry()));
  add(container("mirror", Fields{flag("drawcontrols"), num("mergeepsilon")} + common_geometry()));

  // ---- parsed and kept; built by later issues (spec 3.6, 3.18, 3.19) ----
  auto later = [&](StatementSpec s) {
    s.implemented = false;
    return &add(std::move(s));
  };
  // Primitives share one field set: the ones seen in real files (3.6) plus the
  // obvious counterparts (a ring's radii, theta/phi ranges).
  const Fields prim = {num("radius"), num("height"), num("zmin"), num("zmax"),
                       num("thetamin"), num("thetamax"), num("phimin"), num("phimax"),
                       num("thetaslices"), num("phislices"), flag("begincap"),
                       flag("endcap"), num("majorradius"), num("minorradius"),
                       num("innerradius"), num("outerradius")};
  for (std::string_view kw : {"sphere", "cylinder", "cone", "disk", "ring", "torus", "cyclide"})
    later(make(kw, Category::Geometry, true, {}, prim + common_geometry()));
  {
    StatementSpec cp = make("controlpoint", Category::Attribute, true, {},
                            Fields{idf("point"), triple("scale", "( sx sy sz )"),
                                   triple("rotate", "( rx ry rz )"), idf("crosssection")} +
                                rib());
    cp.end_keywords = {"endcontrolpoint", "endpoint"};  // the spec's table says endpoint
    later(std::move(cp));
  }
  const Fields curve = {flag("drawcontrols"), num("slices"), flag("closed")};
  later(make("bsplinecurve", Category::Geometry, true, {},
             Fields{num("order"), FieldSpec{"knotlist", {list_range(0, -1, "( k0 k1 ... )")}, 1, 1},
                    num("knots"), ids("controlpointlist")} +
                 curve + common_geometry()));
  later(make("beziercurve", Category::Geometry, true, {},
             Fields{ids("controlpointlist")} + curve + common_geometry()));
  later(make("polyline", Category::Geometry, true, {},
             Fields{ids("pointlist"), flag("drawpoints")} + curve + common_geometry()));
  later(make("crosssection", Category::Attribute, true, {},
             Fields{FieldSpec{"type", {keyword_ok(scalar(ValueType::Flag)), scalar(Id)},
                              1, 2},
                    idf("surface"), num("radius"), num("slices"), num("outerradius"),
                    num("innerradius")} +
                 rib()));
  {
    StatementSpec& transform =
        add(part("transform", "crosssection", false, {}, transforms()), false);
    StatementSpec& path = add(part("path", "sweep", false, {scalar(Id)},
                                   {flag("closed"), flag("minimizetorsion"), num("symmetry"),
                                    num("azimuth"), num("twist")}),
                              false);
    StatementSpec cs = part("crosssection", "sweep", false, {scalar(Id)},
                            {idf("surface"), flag("orientation"), flag("begincap"),
                             flag("endcap")});
    cs.children = {&transform};
    StatementSpec& sweep_cs = add(std::move(cs), false);
    StatementSpec sw = make("sweep", Category::Geometry, true, {},
                            Fields{flag("drawpath"), flag("drawsweep"), flag("drawcontrols"),
                                   flag("meshtype"), num("slices")} +
                                common_geometry());
    sw.children = {&path, &sweep_cs};
    later(std::move(sw));
  }
  later(make("fog", Category::Display, true, {},
             {flag("type"), triple("color", "( r g b )"), num("start"), num("end"),
              num("density")}));
  for (std::string_view kw : {"union", "difference", "intersection"}) {
    StatementSpec s = container(kw, common_geometry());
    later(std::move(s));
  }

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
