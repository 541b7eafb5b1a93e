// Parser: every statement kind, the seed's examples, includes, and the lexical
// corner cases real files use.
#include <gtest/gtest.h>

#include "slf/schema.h"
#include "test_util.h"

using namespace slv;
using namespace slv::slf;
using slftest::Parsed;

namespace {

const Statement* find(const SceneFile& s, std::string_view kw, std::string_view id) {
  for (const Statement& st : s.statements)
    if (st.keyword == kw && st.id == id) return &st;
  return nullptr;
}

std::vector<double> numbers(const Arg& a) {
  std::vector<double> v;
  for (const Scalar& s : a.elems) v.push_back(s.number);
  return v;
}

std::vector<std::string> words(const Arg& a) {
  std::vector<std::string> v;
  for (const Scalar& s : a.elems) v.push_back(s.text);
  return v;
}

}  // namespace

TEST(SlfParser, CoreStatements) {
  Parsed p;
  slftest::parse_text(p, R"(
surface Y  color ( 1 1 0 )endsurface
surface S
  color (0.5 0.5 0.5) reflectivity (1 1 1) exponent 5 metallic 0.2
  bitmap "wood.gif" SLF_TEXMAP ribbegin "Attribute" ribend "x"
endsurface
point Y ( 1 2 3 ) texture ( 0 1 ) endpoint
face F (X XY XYZ XZ )endface
face G (a b c) surface S endface
object cube (F G) solid SLF_HOLLOW shading SLF_WIRE lod SLF_FULL surface S
  texture (0 0) (1 0) (1 1) (0 1) ribbegin "a" ribend "b" endobject
group world
  surface S shading SLF_FLAT lod SLF_BOUND
  instance cube
    id c1
    translate (-1.1 0 0) scale(0.1 0.1 0.1)
    rotate(1 0 0)(90)
    lookat eye (0 0 0) target (-1 -1 -1) up (0 1 0) endlookat
    translate (1 1 1)
  endinstance
  instance sun surface Y endinstance
endgroup
camera cam projection SLF_PERSPECTIVE frustum ( -0.1 -0.1 -2.0 ) ( 0.1 0.1 -0.01) endcamera
light sun type SLF_SPOT color (1 1 1) deaddistance 1 falloff 2 angularfalloff 1 angle 30 endlight
window W background (0.3 0.6 0.3) origin (0.25 0.25) size (0.5 0.5) resize SLF_ON ratio SLF_OFF endwindow
viewport vp W origin ( 0.0 0.0 ) size ( 1.0 1.0 ) endviewport
render vp gCam.iCam.cam world light world.front_sun.sun light amb tcltag main endrender
arealight al color (1 1 1) samples 30 instance cube endinstance endarealight
)");
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  ASSERT_EQ(p.scene.statements.size(), 13u);

  const Statement* s = find(p.scene, "surface", "S");
  ASSERT_NE(s, nullptr);
  ASSERT_NE(s->field("bitmap"), nullptr);
  ASSERT_EQ(s->field("bitmap")->args.size(), 2u);
  EXPECT_EQ(s->field("bitmap")->args[0].elems[0].kind, Scalar::Kind::String);
  EXPECT_EQ(s->field("bitmap")->args[1].elems[0].text, "SLF_TEXMAP");
  EXPECT_EQ(numbers(s->field("exponent")->args[0]), std::vector<double>{5});

  const Statement* y = find(p.scene, "point", "Y");  // own name space from surface Y
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(numbers(y->positional[0]), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(y->field("texture")->args.size(), 1u);

  const Statement* f = find(p.scene, "face", "F");
  EXPECT_EQ(words(f->positional[0]), (std::vector<std::string>{"X", "XY", "XYZ", "XZ"}));

  const Statement* obj = find(p.scene, "object", "cube");
  EXPECT_EQ(obj->field("texture")->args.size(), 4u);
  EXPECT_EQ(obj->field("solid")->args[0].elems[0].text, "SLF_HOLLOW");

  const Statement* g = find(p.scene, "group", "world");
  ASSERT_EQ(g->children.size(), 2u);
  const Statement& inst = g->children[0];
  EXPECT_EQ(inst.keyword, "instance");
  EXPECT_EQ(words(inst.positional[0]), std::vector<std::string>{"cube"});
  // Transforms and lookat in written order, seq shared between fields and children.
  std::vector<std::pair<int, std::string>> order;
  for (const Field& fl : inst.fields) order.emplace_back(fl.seq, fl.name);
  for (const Statement& c : inst.children) order.emplace_back(c.seq, c.keyword);
  std::sort(order.begin(), order.end());
  std::vector<std::string> names;
  for (auto& o : order) names.push_back(o.second);
  EXPECT_EQ(names, (std::vector<std::string>{"id", "translate", "scale", "rotate", "lookat",
                                             "translate"}));
  EXPECT_EQ(inst.fields_named("translate").size(), 2u);
  const Field* rot = inst.field("rotate");
  ASSERT_EQ(rot->args.size(), 2u);
  EXPECT_EQ(numbers(rot->args[0]), (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(numbers(rot->args[1]), std::vector<double>{90});
  const Statement& look = inst.children[0];
  EXPECT_EQ(numbers(look.field("target")->args[0]), (std::vector<double>{-1, -1, -1}));
  // Groups' fields and children share seq too.
  EXPECT_LT(g->field("lod")->seq, g->children[0].seq);

  const Statement* cam = find(p.scene, "camera", "cam");
  ASSERT_EQ(cam->field("frustum")->args.size(), 2u);
  EXPECT_DOUBLE_EQ(cam->field("frustum")->args[1].elems[2].number, -0.01);

  const Statement* vp = find(p.scene, "viewport", "vp");
  EXPECT_EQ(words(vp->positional[0]), std::vector<std::string>{"W"});

  const Statement* r = find(p.scene, "render", "");
  ASSERT_NE(r, nullptr);
  ASSERT_EQ(r->positional.size(), 3u);
  EXPECT_EQ(r->positional[1].elems[0].text, "gCam.iCam.cam");
  auto lights = r->fields_named("light");
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[1]->args[0].elems[0].text, "amb");
  EXPECT_EQ(r->field("light"), lights[1]);  // the last one

  for (size_t i = 0; i < p.scene.statements.size(); ++i)
    EXPECT_EQ(p.scene.statements[i].seq, static_cast<int>(i));
}

TEST(SlfParser, SeedTetrahedronMesh) {
  Parsed p;
  p.scene = parse_file(slftest::data("tetrahedron.slf"), p.files, p.diags);
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  ASSERT_EQ(p.scene.statements.size(), 1u);
  const Statement& m = p.scene.statements[0];
  EXPECT_EQ(m.keyword, "mesh");
  EXPECT_EQ(m.id, "mTetra");
  int vertices = 0, facets = 0, edges = 0, vprops = 0, eprops = 0;
  for (const Statement& c : m.children) {
    vertices += c.keyword == "vertex";
    facets += c.keyword == "facet";
    edges += c.keyword == "edge";
    vprops += c.keyword == "vertexproperty";
    eprops += c.keyword == "edgeproperty";
  }
  EXPECT_EQ(vertices, 4);
  EXPECT_EQ(facets, 4);
  EXPECT_EQ(edges, 3);
  EXPECT_EQ(vprops, 1);
  EXPECT_EQ(eprops, 3);
  const Statement& v1 = m.children[1];
  EXPECT_EQ(v1.id, "v1");
  EXPECT_EQ(numbers(v1.positional[0]), (std::vector<double>{1, -1, 1}));
  EXPECT_EQ(v1.field("vertexproperty")->args[0].elems[0].text, "vpCorner");
  const Statement& f1 = m.children[5];
  EXPECT_EQ(words(f1.positional[0]), (std::vector<std::string>{"v2", "v1", "v3"}));
  const Statement& e3 = m.children.back();
  EXPECT_EQ(e3.keyword, "edge");
  EXPECT_EQ(words(e3.positional[0]), (std::vector<std::string>{"v1", "v4"}));
  EXPECT_EQ(e3.field("edgeproperty")->args[0].elems[0].text, "epSharp");
  EXPECT_EQ(e3.loc.line, 36);
  EXPECT_EQ(e3.loc.col, 3);
}

TEST(SlfParser, SeedAnnulusGeneralface) {
  Parsed p;
  p.scene = parse_file(slftest::data("annulus.slf"), p.files, p.diags);
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  ASSERT_EQ(p.scene.tcl_blocks.size(), 1u);
  EXPECT_EQ(p.scene.tcl_blocks[0].kind, TclBlock::Kind::Init);
  EXPECT_NE(p.scene.tcl_blocks[0].script.find("CreateSLIDEGeneralFaceUI"), std::string::npos);
  EXPECT_EQ(p.scene.tcl_blocks[0].script.front(), '\n');  // braces stripped, text kept
  ASSERT_EQ(p.scene.statements.size(), 10u);
  const Statement& gf = p.scene.statements.back();
  EXPECT_EQ(gf.keyword, "generalface");
  EXPECT_EQ(gf.positional[0].elems.size(), 5u);
  ASSERT_EQ(gf.fields_named("contour").size(), 1u);
  EXPECT_EQ(gf.field("contour")->args[0].elems.size(), 4u);
  const Scalar& type = gf.field("type")->args[0].elems[0];
  EXPECT_EQ(type.kind, Scalar::Kind::Dynamic);
  EXPECT_EQ(type.text, " expr $oGeneralFace(type) ");
  EXPECT_EQ(type.loc.line, 24);
  EXPECT_EQ(type.loc.col, 8);
}

TEST(SlfParser, SeedContainersWithInclude) {
  Parsed p;
  p.scene = parse_file(slftest::data("containers.slf"), p.files, p.diags);
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  // 6 points + 8 faces + 1 object from the include, then 4 containers.
  ASSERT_EQ(p.scene.statements.size(), 19u);
  EXPECT_EQ(p.scene.statements[14].id, "oOctahedron");
  EXPECT_EQ(p.scene.statements[14].loc.file, 1);
  EXPECT_EQ(p.files.included_from(1).line, 5);
  const char* kinds[] = {"subdivision", "offset", "dual", "mirror"};
  for (int i = 0; i < 4; ++i) {
    const Statement& c = p.scene.statements[15 + i];
    EXPECT_EQ(c.keyword, kinds[i]);
    ASSERT_EQ(c.children.size(), 1u);
    EXPECT_EQ(c.children[0].positional[0].elems[0].text, "oOctahedron");
    EXPECT_EQ(c.field("drawcontrols")->args[0].elems[0].kind, Scalar::Kind::Dynamic);
  }
}

TEST(SlfParser, MeshFamilyFieldsAndLaterStatements) {
  Parsed p;
  slftest::parse_text(p, R"(
convexhull H ( p1 p2 p3 p4 ) solid SLF_SOLID surface S endconvexhull
terrain T ( p1 p2 p3 ) type SLF_TERRAIN_DELAUNAY_INCREMENTAL voronoi SLF_VORONOI_DELAUNAY
  accuracy SLF_EXACT random SLF_ON drawdelaunay 1 drawvertices 0 drawvoronoi 1 drawheight 0
  cleanupcontour 1 millingcontour 0 individualvoronoimin 0 individualvoronoimax 3
  drawindividualvoronoi 0 drawmillingcontour 1 endterrain
generalface G ( a b c d ) contour ( e f g ) contour ( h i j ) offsets 3 offsetmin 0.1
  offsetmax 0.5 drawcontours 1 drawvertices 1 drawCDT 0 drawoffset 1 endgeneralface
subdivision sd type SLF_LOOP subdivisions 2 drawcontrols 1 drawvertices 0 drawcurrent 0
  errormetric SLF_ERROR_METRIC_LIMIT_DISTANCE tolerance 0.01 facetsmax 1000
  uknots {expr $o(weightededges)} uorder 1 vknots 0 vorder 0 interpolateboundary 1
  mergeepsilon 1e-6 instance H endinstance endsubdivision
offset of type SLF_OFFSET_PERFORATED height 0.1 width 0.05 mergeepsilon 0 instance sd endinstance endoffset
sphere sp radius 2 endsphere
cylinder cy radius 1 thetaslices 12 begincap 1 endcap 0 endcylinder
cone co radius 1 height 2 zmin 0 zmax 1 thetaslices 8 begincap 1 endcone
torus to majorradius 2 minorradius 0.5 thetamax 360 phislices 8 thetaslices 16 endtorus
disk di radius 1 enddisk
ring ri innerradius 1 outerradius 2 endring
cyclide cc endcyclide
controlpoint cp point p1 scale (1 1 1) rotate (0 0 0) crosssection cs endcontrolpoint
controlpoint cq point p2 endpoint
bsplinecurve b order 4 knotlist (0 1 2 3 4 5 6 7) controlpointlist (p1 p2 p3 p4) closed 0 slices 5 drawcontrols 0 endbsplinecurve
beziercurve bz controlpointlist (p1 cp p3) slices 10 drawcontrols {expr $v} endbeziercurve
polyline pl pointlist (p1 p2) drawpoints 1 endpolyline
crosssection cs type circle radius 0.1 slices 8 endcrosssection
crosssection cst type star outerradius 1 innerradius 0.5 slices 5 endcrosssection
crosssection csp   type polyline  pl   endcrosssection
sweep sw
  path b closed 1 minimizetorsion 1 symmetry 4 azimuth 0 twist 90 endpath
  crosssection cs surface S orientation 1 begincap 1 endcap 1
    transform scale (1 2 1) rotate (0 0 1) (45) translate (0 0 1) endtransform
  endcrosssection
  drawpath 1 drawsweep 1 meshtype SLF_QUADRILATERALS solid SLF_SOLID
endsweep
fog fg type SLF_LINEAR color (1 1 1) start 1 end 10 density 0.5 endfog
union u instance sp endinstance endunion
difference d instance sp endinstance enddifference
intersection i instance sp endinstance endintersection
)");
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  EXPECT_EQ(p.scene.statements.size(), 25u);
  const Statement* gf = find(p.scene, "generalface", "G");
  EXPECT_EQ(gf->fields_named("contour").size(), 2u);
  const Statement* csp = find(p.scene, "crosssection", "csp");
  ASSERT_EQ(csp->field("type")->args.size(), 2u);
  EXPECT_EQ(csp->field("type")->args[0].elems[0].text, "polyline");
  EXPECT_EQ(csp->field("type")->args[1].elems[0].text, "pl");
  const Statement* cs = find(p.scene, "crosssection", "cs");
  EXPECT_EQ(cs->field("type")->args.size(), 1u);
  const Statement* sw = find(p.scene, "sweep", "sw");
  ASSERT_EQ(sw->children.size(), 2u);
  EXPECT_EQ(sw->children[1].children.size(), 1u);
  EXPECT_EQ(sw->children[1].children[0].keyword, "transform");
  EXPECT_EQ(sw->children[1].field("endcap")->args[0].elems[0].number, 1.0);
  EXPECT_TRUE(find_statement("sweep")->implemented);
  EXPECT_FALSE(find_statement("fog")->implemented);  // still parsed and kept only
  EXPECT_TRUE(find_statement("subdivision")->implemented);
}

TEST(SlfParser, ScalarKindsAnywhere) {
  Parsed p;
  slftest::parse_text(p, "point p ( {expr $x} %{ expr 2 }% $SLF_PI ) endpoint\n"
                         "surface s color({expr 1}{expr 0}0)exponent %{expr 3}% endsurface\n");
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  const Arg& a = p.scene.statements[0].positional[0];
  ASSERT_EQ(a.elems.size(), 3u);
  EXPECT_EQ(a.elems[0].kind, Scalar::Kind::Dynamic);
  EXPECT_EQ(a.elems[1].kind, Scalar::Kind::Macro);
  EXPECT_EQ(a.elems[2].kind, Scalar::Kind::Word);
  EXPECT_EQ(a.elems[2].text, "$SLF_PI");
  EXPECT_EQ(p.scene.statements[1].field("color")->args[0].elems.size(), 3u);
  EXPECT_EQ(p.scene.statements[1].field("exponent")->args[0].elems[0].kind, Scalar::Kind::Macro);
}

TEST(SlfParser, TclBlocksGluedAndInOrder) {
  Parsed p;
  slftest::parse_text(p, "tclinit{set a 1}\ntclupdate {set b 2}\ntclinit {\n  # a Tcl comment (* \n}\n");
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  ASSERT_EQ(p.scene.tcl_blocks.size(), 3u);
  EXPECT_EQ(p.scene.tcl_blocks[0].script, "set a 1");
  EXPECT_EQ(p.scene.tcl_blocks[1].kind, TclBlock::Kind::Update);
  EXPECT_EQ(p.scene.tcl_blocks[2].script, "\n  # a Tcl comment (* \n");
  EXPECT_EQ(p.scene.tcl_blocks[2].loc.line, 3);
}

TEST(SlfParser, RegionCommentsSwitchOffBlocks) {
  Parsed p;
  slftest::parse_text(p, "(* tclinit { oops \n (* nested *) group g endgroup *)\nsurface s endsurface");
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  ASSERT_EQ(p.scene.statements.size(), 1u);
  EXPECT_EQ(p.scene.tcl_blocks.size(), 0u);
}

TEST(SlfParser, EndcapAndBegincapAreFields) {
  Parsed p;
  slftest::parse_text(p, "cylinder c endcap 1 begincap 0 endcylinder");
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  ASSERT_EQ(p.scene.statements.size(), 1u);
  EXPECT_EQ(p.scene.statements[0].fields.size(), 2u);
}

TEST(SlfParser, CrlfFileLocations) {
  Parsed p;
  p.scene = parse_file(slftest::data("crlf.slf"), p.files, p.diags);
  ASSERT_EQ(p.scene.statements.size(), 1u);
  EXPECT_EQ(p.scene.statements[0].field("frustum")->args.size(), 2u);
  ASSERT_EQ(p.diags.error_count(), 1u) << p.all();
  EXPECT_EQ(p.diags.all()[0].loc.line, 5);
  EXPECT_EQ(p.diags.all()[0].loc.col, 1);
  EXPECT_NE(p.diags.all()[0].message.find("unknown statement 'bogus'"), std::string::npos);
}

TEST(SlfParser, IncludesRelativeToTheIncludingFile) {
  Parsed p;
  p.scene = parse_file(slftest::data("inc/main.slf"), p.files, p.diags);
  EXPECT_EQ(p.diags.error_count(), 0u) << p.all();
  std::vector<std::string> ids;
  for (const Statement& s : p.scene.statements) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"sMain", "sLeaf", "sMiddle", "sLast"}));
  EXPECT_EQ(p.files.count(), 3);
}

TEST(SlfParser, IncludeCycleIsAnErrorNamingTheChain) {
  Parsed p;
  p.scene = parse_file(slftest::data("inc/cycle_a.slf"), p.files, p.diags);
  ASSERT_EQ(p.diags.error_count(), 1u) << p.all();
  const Diagnostic& d = p.diags.all()[0];
  EXPECT_NE(d.message.find("include cycle"), std::string::npos);
  EXPECT_NE(d.message.find("cycle_a.slf -> "), std::string::npos);
  EXPECT_NE(d.message.find("cycle_b.slf -> "), std::string::npos);
  EXPECT_EQ(d.loc.line, 2);  // the include in cycle_b.slf
  EXPECT_NE(p.diags.format(d).find("included from"), std::string::npos);
  EXPECT_EQ(p.scene.statements.size(), 2u);  // sA, sB
}

TEST(SlfParser, MissingIncludeIsAnErrorAtTheInclude) {
  Parsed p;
  p.scene = parse_file(slftest::data("inc/missing.slf"), p.files, p.diags);
  ASSERT_EQ(p.diags.error_count(), 1u) << p.all();
  EXPECT_EQ(p.diags.all()[0].loc.line, 2);
  EXPECT_EQ(p.diags.all()[0].loc.col, 3);
  EXPECT_NE(p.diags.all()[0].message.find("cannot open include file 'no_such_file.slf'"),
            std::string::npos);
  EXPECT_EQ(p.scene.statements.size(), 2u);  // parsing went on
}

TEST(SlfParser, ErrorsInIncludedFilesCarryTheChain) {
  Parsed p;
  p.scene = parse_file(slftest::data("inc/includes_bad.slf"), p.files, p.diags);
  ASSERT_EQ(p.diags.error_count(), 1u) << p.all();
  std::string text = p.diags.format(p.diags.all()[0]);
  EXPECT_NE(text.find("bad_leaf.slf:2:3: error: unknown field 'colour' in surface 's'; did you "
                      "mean 'color'?"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\n  included from "), std::string::npos);
  EXPECT_NE(text.find("includes_bad.slf:1:1"), std::string::npos);
}

TEST(SlfParser, SchemaLookups) {
  const StatementSpec* s = find_statement("rotate");
  EXPECT_EQ(s, nullptr);
  const StatementSpec* inst = find_statement("instance");
  ASSERT_NE(inst, nullptr);
  EXPECT_FALSE(inst->top_level);
  const FieldSpec* rot = inst->field("rotate");
  ASSERT_NE(rot, nullptr);
  EXPECT_EQ(rot->min_args, 2);
  EXPECT_TRUE(rot->shape(1).scalar_ok);
  EXPECT_NE(inst->child("lookat"), nullptr);
  const StatementSpec* render = find_statement("render");
  EXPECT_FALSE(render->has_id);
  EXPECT_EQ(render->positional.size(), 3u);
  const FieldSpec* tex = find_statement("object")->field("texture");
  EXPECT_EQ(tex->max_args, 4);
  EXPECT_TRUE(is_resync_keyword("group"));
  EXPECT_FALSE(is_resync_keyword("surface"));  // also a field
  EXPECT_EQ(closest_name("colr", {"color", "exponent"}), "color");
  EXPECT_EQ(closest_name("xyzzy", {"color", "exponent"}), "");
  EXPECT_EQ(closest_name("drawcdt", {"drawCDT"}), "drawCDT");
}
