// `slide create` words -> Statement, with the same table as the parser.
#include <gtest/gtest.h>

#include "slf/command.h"
#include "test_util.h"

using namespace slv;
using namespace slv::slf;

namespace {

struct Made {
  Diagnostics diags;
  std::optional<Statement> st;
};

Made make(std::string_view kw, std::vector<std::string> words) {
  Made m;
  m.st = statement_from_command(kw, words, SourceLoc{-1, 3, 1}, m.diags);
  return m;
}

}  // namespace

TEST(SlfTclList, SplitsLikeTcl) {
  std::vector<std::string> out;
  std::string err;
  ASSERT_TRUE(split_tcl_list("  1 2 {expr $x} \"a b\" c\\ d {x {y z}} ", out, err));
  EXPECT_EQ(out, (std::vector<std::string>{"1", "2", "expr $x", "a b", "c d", "x {y z}"}));
  ASSERT_TRUE(split_tcl_list("", out, err));
  EXPECT_TRUE(out.empty());
  ASSERT_TRUE(split_tcl_list("{a \\} b}", out, err));  // escaped brace does not count
  EXPECT_EQ(out, std::vector<std::string>{"a \\} b"});
  EXPECT_FALSE(split_tcl_list("{a b", out, err));
  EXPECT_NE(err.find("unmatched open brace"), std::string::npos);
  EXPECT_FALSE(split_tcl_list("{a}b", out, err));
  EXPECT_FALSE(split_tcl_list("\"a", out, err));
}

TEST(SlfCommand, PointWithDynamicCoordinate) {
  Made m = make("point", {"p1", "1 2 {expr $x}"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  EXPECT_EQ(m.st->id, "p1");
  ASSERT_EQ(m.st->positional.size(), 1u);
  const Arg& a = m.st->positional[0];
  ASSERT_TRUE(a.is_list);
  ASSERT_EQ(a.elems.size(), 3u);
  EXPECT_EQ(a.elems[0].kind, Scalar::Kind::Number);
  EXPECT_EQ(a.elems[1].number, 2.0);
  EXPECT_EQ(a.elems[2].kind, Scalar::Kind::Dynamic);
  EXPECT_EQ(a.elems[2].text, "expr $x");
  EXPECT_EQ(a.elems[2].loc.line, 3);
}

TEST(SlfCommand, ListBuiltElementIsDynamic) {
  // [list expr {$r} * cos($t)] as a coordinate: an element with spaces.
  Made m = make("point", {"p", "{expr $r*cos(0.3)} 0 -1.5"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  EXPECT_EQ(m.st->positional[0].elems[0].kind, Scalar::Kind::Dynamic);
  EXPECT_EQ(m.st->positional[0].elems[0].text, "expr $r*cos(0.3)");
  EXPECT_EQ(m.st->positional[0].elems[2].number, -1.5);
}

TEST(SlfCommand, SurfaceColorOption) {
  Made m = make("surface", {"S", "-color", "1 0 0", "-exponent", "5", "-ribbegin", "Attr x"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  const Field* c = m.st->field("color");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->args[0].elems.size(), 3u);
  EXPECT_EQ(c->args[0].elems[0].number, 1.0);
  EXPECT_EQ(m.st->field("ribbegin")->args[0].elems[0].kind, Scalar::Kind::String);
  EXPECT_EQ(m.st->field("ribbegin")->args[0].elems[0].text, "Attr x");
  EXPECT_LT(c->seq, m.st->field("exponent")->seq);
}

TEST(SlfCommand, TerrainWithDynamicOptions) {
  Made m = make("terrain", {"T", "p1 p2 p3", "-type", "expr $o(type)", "-solid", "1",
                            "-voronoi", "{expr $oTerrain(type)}", "-shading",
                            "{ expr $oTerrain(solid) }", "-accuracy", "SLF_EXACT"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  EXPECT_EQ(m.st->positional[0].elems.size(), 3u);
  EXPECT_EQ(m.st->positional[0].elems[1].kind, Scalar::Kind::Word);
  EXPECT_EQ(m.st->field("type")->args[0].elems[0].kind, Scalar::Kind::Dynamic);
  EXPECT_EQ(m.st->field("type")->args[0].elems[0].text, "expr $o(type)");
  EXPECT_EQ(m.st->field("solid")->args[0].elems[0].kind, Scalar::Kind::Number);
  EXPECT_EQ(m.st->field("voronoi")->args[0].elems[0].text, "expr $oTerrain(type)");
  EXPECT_EQ(m.st->field("shading")->args[0].elems[0].kind, Scalar::Kind::Dynamic);
  EXPECT_EQ(m.st->field("shading")->args[0].elems[0].text, " expr $oTerrain(solid) ");
  EXPECT_EQ(m.st->field("accuracy")->args[0].elems[0].kind, Scalar::Kind::Word);
}

TEST(SlfCommand, GeneralfaceContours) {
  Made m = make("generalface", {"G", "a b c d", "-contours", "{e f g} {h i j k}"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  auto contours = m.st->fields_named("contour");
  ASSERT_EQ(contours.size(), 2u);
  EXPECT_EQ(contours[1]->args[0].elems.size(), 4u);
  EXPECT_EQ(contours[1]->args[0].elems[3].text, "k");
}

TEST(SlfCommand, PositionalsMayBeLeftOut) {
  // `slide set viewport vp -origin {..}` rebuilds from options only.
  Made m = make("viewport", {"vp", "-origin", "0.5 0.5"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  EXPECT_TRUE(m.st->positional.empty());
  EXPECT_NE(m.st->field("origin"), nullptr);
  // but what is given is still checked
  Made bad = make("viewport", {"vp", "3", "-origin", "0.5 0.5"});
  EXPECT_FALSE(bad.st);
}

TEST(SlfCommand, GeneralfaceWithoutPointsIsAllowed) {
  Made m = make("generalface", {"G", "-type", "SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  EXPECT_TRUE(m.st->positional.empty());
}

TEST(SlfCommand, InstanceWithXforms) {
  Made m = make("instance", {"I", "G", "T", "-xforms",
                             "{rotate (0 0 1) 30} {translate (1 0 0)} {scale (2 2 2)} "
                             "{rotate (1 0 0)({expr $a})} {lookat eye (0 0 1) target (0 0 0) up (0 1 0)}",
                             "-surface", "S"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  EXPECT_EQ(m.st->keyword, "instance");
  EXPECT_EQ(m.st->id, "I");
  EXPECT_EQ(m.st->field("id")->args[0].elems[0].text, "I");
  EXPECT_EQ(m.st->field("parent")->args[0].elems[0].text, "G");
  EXPECT_EQ(m.st->positional[0].elems[0].text, "T");
  auto rot = m.st->fields_named("rotate");
  ASSERT_EQ(rot.size(), 2u);
  ASSERT_EQ(rot[0]->args.size(), 2u);
  EXPECT_EQ(rot[0]->args[0].elems.size(), 3u);
  EXPECT_FALSE(rot[0]->args[1].is_list);  // bare 30
  EXPECT_EQ(rot[0]->args[1].elems[0].number, 30.0);
  EXPECT_TRUE(rot[1]->args[1].is_list);
  EXPECT_EQ(rot[1]->args[1].elems[0].kind, Scalar::Kind::Dynamic);
  ASSERT_EQ(m.st->children.size(), 1u);
  EXPECT_EQ(m.st->children[0].keyword, "lookat");
  EXPECT_EQ(m.st->children[0].fields.size(), 3u);
  // Written order: id, parent, rotate, translate, scale, rotate, lookat, surface.
  EXPECT_LT(rot[0]->seq, m.st->field("translate")->seq);
  EXPECT_LT(m.st->field("scale")->seq, rot[1]->seq);
  EXPECT_LT(rot[1]->seq, m.st->children[0].seq);
  EXPECT_LT(m.st->children[0].seq, m.st->field("surface")->seq);
}

TEST(SlfCommand, CameraFrustumTakesTwoWords) {
  Made m = make("camera", {"c", "-frustum", "-0.5 -0.5 -2", "0.5 0.5 -0.01", "-projection",
                           "SLF_PARALLEL"});
  ASSERT_TRUE(m.st) << m.diags.format_all();
  ASSERT_EQ(m.st->field("frustum")->args.size(), 2u);
  EXPECT_EQ(m.st->field("frustum")->args[0].elems[2].number, -2.0);
}

TEST(SlfCommand, ViewportAndRenderPositionals) {
  Made v = make("viewport", {"vp", "Window", "-size", "1 1"});
  ASSERT_TRUE(v.st) << v.diags.format_all();
  EXPECT_EQ(v.st->positional[0].elems[0].text, "Window");
  Made r = make("render", {"vp", "gCam.iCam.cam", "world", "-light", "amb"});
  ASSERT_TRUE(r.st) << r.diags.format_all();
  EXPECT_EQ(r.st->positional.size(), 3u);
  EXPECT_EQ(r.st->positional[1].elems[0].text, "gCam.iCam.cam");
}

TEST(SlfCommand, Errors) {
  struct Case {
    std::string kw;
    std::vector<std::string> words;
    const char* message;
  };
  const Case cases[] = {
      {"sufrace", {"S"}, "slide create sufrace: unknown type 'sufrace'; did you mean 'surface'?"},
      {"surface", {"S", "-colr", "1 0 0"},
       "slide create surface S: unknown option '-colr'; did you mean '-color'?"},
      {"surface", {"S", "-color", "1 0"},
       "slide create surface S: option '-color': expected ( r g b ) but found a list of 2"},
      {"surface", {"S", "-color"}, "slide create surface S: option '-color' needs a value"},
      {"surface", {"S", "-color", "{1 0 0"},
       "slide create surface S: option '-color': unmatched open brace in list"},
      {"point", {}, "slide create point: missing the id"},
      {"point", {"p", "1 2"}, "slide create point p: positional argument: expected ( x y z ) but found a list of 2"},
      {"face", {"f", "a 3 b"}, "slide create face f: positional argument: expected an id but found '3'"},
      {"instance", {"I", "G"}, "slide create instance I: missing the target"},
      {"instance", {"I", "G", "T", "-xforms", "{spin (0 0 1) 30}"},
       "slide create instance I: option '-xforms': unknown transform 'spin'"},
      {"instance", {"I", "G", "T", "-xforms", "{rotate (0 0 1)}"},
       "'rotate' expects ( degrees ) but the transform ends"},
      {"instance", {"I", "G", "T", "-xforms", "{translate (1 0)}"},
       "'translate' expects ( x y z ) but found a list of 2"},
      {"surface", {"S", "stray"}, "expected an option (-name value) but found 'stray'"},
      {"point", {"p", "1e999 0 0"}, "number out of range"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.kw);
    Made m = make(c.kw, c.words);
    EXPECT_FALSE(m.st.has_value());
    ASSERT_GE(m.diags.error_count(), 1u);
    EXPECT_NE(m.diags.all()[0].message.find(c.message), std::string::npos)
        << m.diags.all()[0].message;
    EXPECT_EQ(m.diags.all()[0].loc.line, 3);
  }
}

TEST(SlfCommand, AgreesWithTheFileForm) {
  // The same point written both ways gives the same statement shape.
  slftest::Parsed p;
  slftest::parse_text(p, "surface S color (1 0 0) exponent 5 endsurface");
  Made m = make("surface", {"S", "-color", "1 0 0", "-exponent", "5"});
  ASSERT_TRUE(m.st);
  const Statement& f = p.scene.statements.at(0);
  ASSERT_EQ(f.fields.size(), m.st->fields.size());
  for (size_t i = 0; i < f.fields.size(); ++i) {
    EXPECT_EQ(f.fields[i].name, m.st->fields[i].name);
    ASSERT_EQ(f.fields[i].args.size(), m.st->fields[i].args.size());
    for (size_t a = 0; a < f.fields[i].args.size(); ++a) {
      EXPECT_EQ(f.fields[i].args[a].is_list, m.st->fields[i].args[a].is_list);
      ASSERT_EQ(f.fields[i].args[a].elems.size(), m.st->fields[i].args[a].elems.size());
      for (size_t e = 0; e < f.fields[i].args[a].elems.size(); ++e)
        EXPECT_EQ(f.fields[i].args[a].elems[e].number, m.st->fields[i].args[a].elems[e].number);
    }
  }
}
