// The Tcl embedding: constants, tclinit/macros/dynamic values, the slide command, safe
// mode, error reporting with .slf locations. Tk is not loaded (no DISPLAY needed): the
// stand-ins provide the widgets.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "scene/instances.h"
#include "scene/scene.h"
#include "slf/parser.h"
#include "tcl/session.h"
#include "tcl/set_watch.h"

using namespace slv;

namespace {

struct TclFixture : ::testing::Test {
  static void SetUpTestSuite() { tcl::Session::init_process("test_tcl"); }

  SourceFiles files;
  Diagnostics diags{&files};
  scene::Scene scene{diags};
  std::unique_ptr<tcl::Session> session;
  slf::SceneFile file;

  tcl::TclLimits limits;  // tests that need short ones set them before start()
  std::string scene_dir;  // the scene's folder (--safe confines files to it)

  void start(const std::string& text, bool safe = false) {
    begin(text, safe);
    run_init();
  }
  // start() in two steps, for tests that act between making the interpreter and tclinit.
  void begin(const std::string& text, bool safe = false) {
    file = slf::parse_string(text, "test.slf", files, diags);
    scene.add_file(file);
    tcl::SessionOptions o;
    o.limits = limits;
    o.safe = safe;
    o.scene_dir = scene_dir;
    o.want_tk = false;
    o.lib_dir = SLV_TCL_LIB_DIR;
    session = std::make_unique<tcl::Session>(scene, diags, nullptr, o);
  }
  void run_init() {
    for (const auto& b : file.tcl_blocks)
      if (b.kind == slf::TclBlock::Kind::Init) session->run_block(b);
    scene.compile_scripts(session->engine());
  }
  void frame() {
    for (const auto& b : file.tcl_blocks)
      if (b.kind == slf::TclBlock::Kind::Update) session->run_block(b);
    scene.evaluate(session->engine());
    scene.refresh();
  }
  std::string eval(const std::string& script) {
    if (Tcl_EvalEx(session->interp(), script.c_str(), -1, TCL_EVAL_GLOBAL) != TCL_OK)
      return "ERROR: " + std::string(Tcl_GetStringResult(session->interp()));
    return Tcl_GetStringResult(session->interp());
  }
  bool has_error(const std::string& s) const {
    for (const Diagnostic& d : diags.all())
      if (d.severity == Severity::Error && d.message.find(s) != std::string::npos) return true;
    return false;
  }
  const Diagnostic* find_diag(const std::string& s) const {
    for (const Diagnostic& d : diags.all())
      if (d.message.find(s) != std::string::npos) return &d;
    return nullptr;
  }
};

const char* kTri = "point a (0 0 0) endpoint point b (1 0 0) endpoint point c (0 1 0) endpoint\n"
                   "face f (a b c) endface\n";

}  // namespace

TEST_F(TclFixture, ConstantsAreGlobals) {
  start("");
  EXPECT_EQ(eval("set SLF_FULL"), "3");
  EXPECT_EQ(eval("set SLF_HOLLOW"), "1");
  EXPECT_EQ(eval("set SLF_SPOT"), "3");
  EXPECT_EQ(eval("set SLF_CATMULL_CLARK"), "5");
  EXPECT_EQ(eval("set SLF_SUBDIVISION_TRIANGLE_LOOP"), "3");
  EXPECT_EQ(eval("set SLF_OFFSET_PERFORATED"), "2");
  EXPECT_EQ(eval("set SLF_TERRAIN_DELAUNAY_DIVIDE_AND_CONQUER"), "3");
  EXPECT_EQ(eval("set SLF_VORONOI_CONES"), "4");
  EXPECT_EQ(eval("set SLF_EXACT"), "2");
  EXPECT_EQ(eval("set SLF_VERTEX_CORNER"), "1");
  EXPECT_EQ(eval("set SLF_NULL"), "");
  EXPECT_EQ(eval("expr {$SLF_INFINITY >= 1e30}"), "1");
  EXPECT_EQ(eval("expr {abs($SLF_PI - 3.14159265358979) < 1e-12}"), "1");
  EXPECT_EQ(eval("list $SLF_TIME $SLF_FRAME"), "0.0 0");
  session->set_time(1.5, 45);
  EXPECT_EQ(eval("list $SLF_TIME $SLF_FRAME"), "1.5 45");
}

TEST_F(TclFixture, TclinitBlocksRunInOrderAndMacrosAfterThem) {
  start(std::string(kTri) + R"(
tclinit { set order first }
object o (f) shading %{ expr $later + 0 }% endobject
tclinit { append order ,second; set later 4 }
)");
  EXPECT_EQ(eval("set order"), "first,second");
  EXPECT_FALSE(diags.has_errors()) << diags.format_all();
  frame();
  scene::Frame fr;
  scene.build_frame(fr);
  ASSERT_EQ(fr.windows[0].views[0].items.size(), 1u);
  EXPECT_EQ(fr.windows[0].views[0].items[0].shading, scene::Shading::Phong);
}

TEST_F(TclFixture, DynamicValuesFollowTclVariables) {
  start(R"(
tclinit { set x 1.0 }
point a (0 0 0) endpoint point b ({ expr $x * 2 } 0 0) endpoint point c (0 1 0) endpoint
face f (a b c) endface
object o (f) endobject
)");
  frame();
  auto* o = scene.find_geometry("o");
  EXPECT_FLOAT_EQ(o->output().buffers.bbox_max.x, 2.0f);
  eval("set x 5");
  frame();
  EXPECT_FLOAT_EQ(o->output().buffers.bbox_max.x, 10.0f);
  EXPECT_EQ(o->stats().topology_builds, 1u);
  EXPECT_EQ(o->stats().geometry_updates, 1u);
}

TEST_F(TclFixture, TclupdateRunsEveryFrameAndSeesTime) {
  start(R"(
tclinit { set n 0 }
tclupdate { incr n; set t $SLF_TIME }
)");
  session->set_time(0.25, 1);
  frame();
  session->set_time(0.5, 2);
  frame();
  EXPECT_EQ(eval("set n"), "2");
  EXPECT_EQ(eval("set t"), "0.5");
}

TEST_F(TclFixture, TclinitErrorIsReportedAtItsFileLine) {
  start("\n\ntclinit {\n  set ok 1\n  this_is_not_a_command\n}\n");
  const Diagnostic* d = find_diag("invalid command name \"this_is_not_a_command\"");
  ASSERT_NE(d, nullptr) << diags.format_all();
  EXPECT_EQ(d->loc.line, 5);
  EXPECT_EQ(eval("set ok"), "1");
}

// Statements made by `slide create` carry the line of the block's top-level command
// that made them, so what the scene later says about them points into the file: the
// command itself, or the loop / proc call it ran in. Outside blocks: no location.
TEST_F(TclFixture, SlideCreatedStatementsAreReportedAtTheirBlockLine) {
  start(std::string(kTri) +            // lines 1-2
        "\n"                            // 3
        "tclinit {\n"                   // 4
        "  proc mk {id} {\n"            // 5
        "    slide create face $id {a b nowhere}\n"
        "  }\n"
        "  slide create face f1 {a b gone}\n"  // 8
        "  foreach i {1 2} {\n"         // 9
        "    set x $i\n"
        "    slide create face g$i [list a b lost$i]\n"
        "  }\n"
        "  mk h\n"                      // 13
        "}\n"
        "tclupdate {\n"                 // 15
        "  slide create face u {a b late}\n"  // 16
        "}\n");
  frame();
  EXPECT_EQ(eval("slide create face w {a b never}"), "w");  // outside any block
  scene.resolve();
  scene.refresh();
  auto line_of = [&](const std::string& what) {
    const Diagnostic* d = find_diag(what);
    return d ? d->loc.line : -1;
  };
  EXPECT_EQ(line_of("face f1: unknown point 'gone'"), 8);
  EXPECT_EQ(line_of("face g1: unknown point 'lost1'"), 9);
  EXPECT_EQ(line_of("face g2: unknown point 'lost2'"), 9);
  EXPECT_EQ(line_of("face h: unknown point 'nowhere'"), 13);
  EXPECT_EQ(line_of("face u: unknown point 'late'"), 16);
  EXPECT_EQ(line_of("face w: unknown point 'never'"), 0);
  // The tclupdate re-creates face u every frame, so the scene is resolved again every
  // frame: each problem is still reported once, not once per frame.
  for (int i = 0; i < 3; ++i) frame();
  auto count = [&](const std::string& what) {
    int n = 0;
    for (const Diagnostic& d : diags.all()) n += d.message.find(what) != std::string::npos;
    return n;
  };
  EXPECT_EQ(count("face u: unknown point 'late'"), 1) << diags.format_all();
  EXPECT_EQ(count("face f1: unknown point 'gone'"), 1);
  // The command's result is its own (the location lookup leaves it alone).
  EXPECT_EQ(eval("set r [slide create point q {1 2 3}]; set r"), "q");
}

// No script hangs the viewer: an endless loop in a tclinit, a tclupdate or a dynamic
// value is stopped at its time limit (even inside `catch`), reported once at its place,
// and the rest of the scene runs (the frame's later dynamic values too, though the
// values share one deadline per pass); the interpreter works again afterwards.
TEST_F(TclFixture, EndlessScriptsAreStoppedAtTheirTimeLimit) {
  limits.tclinit = 0.2;
  limits.tclupdate = 0.2;
  limits.dynamic_value = 0.1;
  start(std::string(kTri) +                                     // 1-2
        "tclinit {\n  set before 1\n  catch { while 1 {} }\n  set after 1\n}\n"  // 3-7
        "tclinit { set second 1 }\n"                              // 8
        "tclupdate {\n  while 1 {}\n}\n"                         // 9-11
        "object o (f) lod { while 1 {} } endobject\n"             // 12
        // 13: after it, in the same pass; a loop, so that Tcl checks its limit
        "object o2 (f) solid { set k 0; foreach i {1 2 3 4 5 6 7 8 9 10 11 12} { incr k }; expr {$k > 99} }"
        " endobject\n");
  EXPECT_EQ(eval("set before"), "1");
  EXPECT_EQ(eval("info exists after"), "0");  // catch did not swallow the limit
  EXPECT_EQ(eval("set second"), "1");         // the next block ran
  for (int i = 0; i < 3; ++i) frame();
  auto lines_of = [&](const std::string& what) {
    std::vector<int> lines;
    for (const Diagnostic& d : diags.all())
      if (d.severity == Severity::Error && d.message.find(what) != std::string::npos &&
          d.message.find("time limit exceeded: it ran longer than") != std::string::npos)
        lines.push_back(d.loc.line);
    return lines;
  };
  EXPECT_EQ(lines_of("Tcl error in tclinit"), std::vector<int>{5}) << diags.format_all();
  EXPECT_EQ(lines_of("Tcl error in tclupdate"), std::vector<int>{10});
  EXPECT_EQ(lines_of("Tcl error in dynamic value { while 1 {} }"), std::vector<int>{12});
  // The values after the endless one in the same pass get a deadline of their own.
  EXPECT_EQ(find_diag("incr k"), nullptr) << diags.format_all();
  EXPECT_EQ(eval("expr {6 * 7}"), "42");
}

// A limit inside another (a tclinit's `slide frames` runs tclupdate blocks and dynamic
// values under their own limits) keeps the outer deadline, and leaves Tcl's "exceeded"
// state set when it ends, so the outer script's C++ loop sees it and stops.
TEST_F(TclFixture, NestedTimeLimitsKeepTheOuterDeadline) {
  start(kTri);
  Tcl_Interp* in = session->interp();
  {
    tcl::TimeLimit outer(in, 0.2);
    for (int i = 0; i < 3; ++i) {
      tcl::TimeLimit inner(in, 30.0);  // would allow 30 s on its own
      EXPECT_NE(Tcl_EvalEx(in, "while 1 {}", -1, TCL_EVAL_GLOBAL), TCL_OK);
    }
    EXPECT_TRUE(session->limit_exceeded());
  }
  EXPECT_FALSE(session->limit_exceeded());  // the outermost limit's end resets it
  EXPECT_EQ(eval("expr {6 * 7}"), "42");
}

TEST_F(TclFixture, FailingDynamicValueIsReportedOnceWithItsLocation) {
  start(std::string(kTri) + "object o (f) lod { expr $undefinedVar } endobject\n");
  for (int i = 0; i < 4; ++i) frame();
  int n = 0;
  for (const Diagnostic& d : diags.all())
    if (d.message.find("undefinedVar") != std::string::npos) {
      ++n;
      EXPECT_EQ(d.loc.line, 3);
    }
  EXPECT_EQ(n, 1);
}

TEST_F(TclFixture, SlideCreateListGetSetDelete) {
  start(R"(
tclinit {
  slide create point p0 {0 0 0}
  slide create point p1 {2 0 0}
  slide create point p2 {0 2 0}
  slide create face f1 {p0 p1 p2}
  slide create object o1 {f1} -shading $SLF_GOURAUD
  slide create group g
  slide create instance i1 g o1 -xforms {{rotate (0 0 1) 90} {translate (1 0 0)}}
}
)");
  EXPECT_FALSE(diags.has_errors()) << diags.format_all();
  EXPECT_EQ(eval("slide list object"), "o1");
  EXPECT_EQ(eval("slide list point"), "p0 p1 p2");
  EXPECT_EQ(eval("slide get object o1 -shading"), "3");
  frame();
  scene::Frame fr;
  scene.build_frame(fr);
  ASSERT_EQ(fr.windows[0].views[0].items.size(), 1u);
  const scene::DrawItem& it = fr.windows[0].views[0].items[0];
  // rotate first, then translate: (2,0,0) -> (0,2,0) -> (1,2,0).
  glm::vec4 p = it.model * glm::vec4(2, 0, 0, 1);
  EXPECT_NEAR(p.x, 1.0f, 1e-5);
  EXPECT_NEAR(p.y, 2.0f, 1e-5);
  EXPECT_EQ(it.shading, scene::Shading::Gouraud);
  EXPECT_EQ(eval("slide set object o1 -shading $SLF_WIRE"), "");
  EXPECT_EQ(eval("slide get object o1 -shading"), "1");
  std::string st = eval("slide stats o1");
  EXPECT_NE(st.find("vertices 3"), std::string::npos) << st;
  EXPECT_NE(st.find("facets 1"), std::string::npos) << st;
  // Deleting the object deletes its instances.
  EXPECT_EQ(eval("slide delete object o1"), "");
  frame();
  scene.build_frame(fr);
  EXPECT_TRUE(fr.windows[0].views[0].items.empty());
  auto* g = scene.find_geometry("g");
  EXPECT_TRUE(g->instance_list()->items.empty());
}

TEST_F(TclFixture, SlideCreateWithDynamicOptionValues) {
  start(R"(
tclinit {
  set r 1.0
  slide create point p0 {0 0 0}
  slide create point p1 [list [list expr {$r} * 3] 0 0]
  slide create point p2 {0 1 0}
  slide create face f1 {p0 p1 p2}
  slide create object o1 {f1} -lod { expr $lodv }
  set lodv $SLF_FULL
}
)");
  frame();
  EXPECT_FLOAT_EQ(scene.find_geometry("o1")->output().buffers.bbox_max.x, 3.0f);
  eval("set r 2");
  frame();
  EXPECT_FLOAT_EQ(scene.find_geometry("o1")->output().buffers.bbox_max.x, 6.0f);
}

TEST_F(TclFixture, SlideErrorsNameTheNodeAndField) {
  start("");
  std::string e = eval("slide delete object nothere");
  EXPECT_NE(e.find("no object named 'nothere'"), std::string::npos) << e;
  e = eval("slide create surface s -colour {1 0 0}");
  EXPECT_NE(e.find("ERROR"), std::string::npos) << e;
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
  e = eval("slide frobnicate");
  EXPECT_NE(e.find("bad option \"frobnicate\""), std::string::npos) << e;
  e = eval("slide stats nope");
  EXPECT_NE(e.find("no geometry node named 'nope'"), std::string::npos) << e;
  e = eval("slide create instance i1 noGroup o1");
  EXPECT_NE(e.find("no group-like node named 'noGroup'"), std::string::npos) << e;
}

TEST_F(TclFixture, ExitRequestsAStopInsteadOfKillingTheProcess) {
  start("tclinit { set before 1; exit 3; set after 1 }\n");
  EXPECT_TRUE(session->exit_requested());
  EXPECT_EQ(session->exit_code(), 3);
  EXPECT_EQ(eval("info exists after"), "0");
  EXPECT_EQ(find_diag("exit requested"), nullptr);  // not reported as an error
}

TEST_F(TclFixture, PackagesAndLegacyFilesAreFoundWithoutEnvironment) {
  start(R"(
tclinit {
  package require slideui
  CreateSLIDESubdivisionObject oSub
  source MATH.tcl
  set deg [RadToDeg $SLF_PI]
}
)");
  EXPECT_FALSE(diags.has_errors()) << diags.format_all();
  EXPECT_EQ(eval("set oSub(type)"), "5");
  EXPECT_EQ(eval("expr {round($deg)}"), "180");
}

TEST_F(TclFixture, TkStandInsKeepBoundVariables) {
  start(R"(
tclinit {
  toplevel .slfWindow.ui
  set v 2
  scale .slfWindow.ui.s -from 0 -to 10 -variable v -resolution 1
  .slfWindow.ui.s set 7
}
)");
  EXPECT_FALSE(diags.has_errors()) << diags.format_all();
  EXPECT_TRUE(session->tk_standin());
  EXPECT_EQ(eval("set v"), "7");
  EXPECT_EQ(eval("winfo exists .slfWINDOW"), "1");
}

// Each block has its own kind of line end (LF, CR LF, CR, CR CR LF), with a backslash
// continuation: Tcl sees proper newlines (the continued `expr` works), and an error's
// line in each block maps to the file line the lexer counts.
TEST_F(TclFixture, TclBlocksWithEveryKindOfLineEnd) {
  const char* eols[] = {"\n", "\r\n", "\r", "\r\r\n"};
  std::string text;
  for (int k = 0; k < 4; ++k) {
    const std::string e = eols[k];
    std::string K = std::to_string(k);
    // Five lines per block: block k starts at line 5k+1, its error is on line 5k+4.
    text += "tclinit {" + e + "  set v" + K + " [expr {1 \\" + e + "    + " + K + "}]" + e +
            "  error_in_" + K + e + "}" + e;
  }
  start(text);
  for (int k = 0; k < 4; ++k) {
    std::string K = std::to_string(k);
    SCOPED_TRACE("block " + K);
    EXPECT_EQ(eval("set v" + K), std::to_string(1 + k));
    const Diagnostic* d = find_diag("invalid command name \"error_in_" + K + "\"");
    ASSERT_NE(d, nullptr) << diags.format_all();
    EXPECT_EQ(d->loc.line, 5 * k + 4);
  }
}

// A classic scale's -command runs once when the panel is first displayed (SLIDE's Tk
// 8.2-8.4, tcl/lib/tkcompat/scale_display.tcl), not at creation, and after every
// tclinit block: here the command's proc is defined in the block after the scale's.
const char* kScalePanel = R"(
tclinit {
  toplevel .slfWindow.p
  set n 4
  scale .slfWindow.p.n -from 3 -to 20 -resolution 1 -variable n -command Build
  pack .slfWindow.p.n
}
tclinit {
  set calls {}
  proc Build {k} { lappend ::calls $k }
  Build 3
}
)";

TEST_F(TclFixture, ScaleCommandRunsOnceWhenThePanelIsDisplayed) {
  start(kScalePanel);
  EXPECT_EQ(eval("set calls"), "3");
  session->display_scales();
  EXPECT_EQ(eval("set calls"), "3 4");
  session->process_events();
  EXPECT_EQ(eval("set calls"), "3 4");  // once
  EXPECT_FALSE(diags.has_errors()) << diags.format_all();
}

TEST_F(TclFixture, ScaleCommandRunsAtStartupInSafeMode) {
  start(kScalePanel, true);
  session->display_scales();
  EXPECT_EQ(eval("set calls"), "3 4");
  EXPECT_FALSE(diags.has_errors()) << diags.format_all();
}

TEST_F(TclFixture, ScaleCommandErrorAtStartupIsReported) {
  start("tclinit {\n  scale .s -from 0 -to 5 -command NoSuchProc\n}\n");
  session->display_scales();
  EXPECT_TRUE(has_error("invalid command name \"NoSuchProc\"")) << diags.format_all();
}

TEST_F(TclFixture, SafeModeRefusesExecOpenSocketLoadButKeepsSlide) {
  start(R"(
tclinit { slide create point p0 {0 0 0} }
tclinit { exec ls }
tclinit { open /etc/passwd }
tclinit { socket localhost 80 }
tclinit { load libfoo.so }
tclinit { package require slideui; CreateSLIDEOffsetObject oOff }
tclinit { source SLIDEUI.tcl }
)",
        /*safe=*/true);
  EXPECT_EQ(eval("slide list point"), "p0");
  EXPECT_TRUE(has_error("invalid command name \"exec\"")) << diags.format_all();
  EXPECT_TRUE(has_error("invalid command name \"open\"")) << diags.format_all();
  EXPECT_TRUE(has_error("invalid command name \"socket\"")) << diags.format_all();
  EXPECT_TRUE(has_error("permission denied")) << diags.format_all();
  EXPECT_TRUE(has_error("refused: --safe")) << diags.format_all();
  EXPECT_FALSE(has_error("slideui")) << diags.format_all();
  EXPECT_EQ(eval("set oOff(type)"), "0");
  EXPECT_FALSE(has_error("SLIDEUI")) << diags.format_all();
  EXPECT_EQ(eval("info commands CreateRadioButtonFrame"), "CreateRadioButtonFrame");
}

// `slide set` takes an option's values as `slide create` does: every word up to the next
// option (a frustum's two lists); a bad value names `slide set`, once.
TEST_F(TclFixture, SlideSetTakesMultiValueOptions) {
  start("camera cam projection SLF_PARALLEL endcamera\n");
  EXPECT_EQ(eval("slide set camera cam -frustum {-2 -1 -10} {2 1 -0.5} -projection $SLF_PERSPECTIVE"), "");
  EXPECT_EQ(eval("slide get camera cam -frustum"), "{-2 -1 -10} {2 1 -0.5}");
  EXPECT_EQ(eval("slide get camera cam -projection"), eval("set SLF_PERSPECTIVE"));
  const std::string bad = eval("slide set camera cam -frustum {1 2} {3 4 5}");
  EXPECT_EQ(bad.rfind("ERROR: slide set camera cam: ", 0), 0u) << bad;
  EXPECT_EQ(bad.find("slide create"), std::string::npos) << bad;
  EXPECT_EQ(eval("slide set camera cam -frustum").rfind("ERROR: ", 0), 0u);
  EXPECT_EQ(eval("slide set camera cam frustum {1 1 1}").rfind("ERROR: wrong # args", 0), 0u);
}

// A panel shows a control only for a field the viewer acts on: `slide implemented`
// reads the declarations, and slideui leaves out what is only parsed and kept (the
// subdivision's facetsmax, tolerance, ...), keeping the array element for the scene.
TEST_F(TclFixture, PanelsShowOnlyControlsThatAct) {
  start("tclinit { package require slideui }\n");
  EXPECT_EQ(eval("slide implemented subdivision type"), "1");
  EXPECT_EQ(eval("slide implemented subdivision facetsmax"), "0");  // kept, no effect
  EXPECT_EQ(eval("slide implemented subdivision nosuchfield"), "0");
  EXPECT_EQ(eval("slide implemented nosuchkind type"), "0");
  EXPECT_EQ(eval("slide implemented subdivision").rfind("ERROR: wrong # args", 0), 0u);
  EXPECT_EQ(eval("CreateSLIDESubdivisionObject oS; toplevel .p; set w [CreateSLIDESubdivisionUI .p oS]; "
                 "list [winfo exists $w.scales.subdivisions] [winfo exists $w.scales.facetsmax] "
                 "[winfo exists $w.scales.tolerance] [info exists oS(facetsmax)]"),
            "1 0 0 1");
}

// --set's check after tclinit: an element the scene's array lacks (a typo) or an array
// it never made is named, with the elements the array has; a real element is fine.
TEST_F(TclFixture, UnknownArrayElementsAreNamed) {
  start("tclinit { array set oS {type 5 subdivisions 0} ; set plain 1 }\n");
  EXPECT_EQ(session->unknown_element("oS(type)"), "");
  EXPECT_EQ(session->unknown_element("oS(tpye)"), "'oS' has no element 'tpye' (it has subdivisions, type)");
  EXPECT_EQ(session->unknown_element("nope(x)"), "the scene has no array 'nope'");
  EXPECT_EQ(session->unknown_element("plain"), "");  // plain variables are not checked
  EXPECT_EQ(eval("set oS(type)"), "5");                // the check leaves the interpreter as it was
}

// --set's read watch (tcl/set_watch.h), in App::load's order: plain variables set before
// tclinit, watch, tclinit, applied, the --set values written, one frame, unread. Each
// --set nothing read after it was set is named, with why.
TEST_F(TclFixture, SetValuesNothingReadAreNamed) {
  begin(std::string("tclinit {\n"
                    "  if {![info exists iPoints]} { set iPoints 20 }\n"  // reads the value --set gave
                    "  set n $iPoints\n"
                    "  array set cfg {z 0}\n"
                    "  catch { set early $cfg(a) }\n"                       // reads cfg(a) before it is set
                    "  array set cfg {a 1 b 2 c 3}\n"
                    "  set got $cfg(b)\n"                                   // written, then read, here only
                    "  set level 1\n"                                       // overwrites --set level
                    "  set l $level\n"
                    "}\n") +
        kTri + "point q ({expr $cfg(c)} 0 0) endpoint\n");
  const std::vector<std::pair<std::string, std::string>> sets = {
      {"iPoints", "100"}, {"unused", "1"}, {"level", "3"}, {"cfg(a)", "7"}, {"cfg(b)", "8"}, {"cfg(c)", "9"}};
  for (const auto& [name, value] : sets)
    if (name.find('(') == std::string::npos) session->set_var(name, value);
  tcl::SetWatch watch(session->interp());
  for (const auto& [name, value] : sets) watch.watch(name, value);
  run_init();
  watch.applied();
  for (const auto& [name, value] : sets) session->set_var(name, value);
  frame();  // the point's dynamic value reads cfg(c)
  const std::vector<std::string> unread = watch.unread();
  EXPECT_EQ(unread, (std::vector<std::string>{
                        "--set unused=1: nothing read unused after it was set (no dynamic value, tclupdate block, "
                        "panel or trace read it in the first frame)",
                        "--set level=3: nothing read level after it was set (the scene's tclinit sets it and "
                        "reads it there, before --set applies)",
                        "--set cfg(a)=7: nothing read cfg(a) after it was set (a tclinit reads it before --set "
                        "applies: use --define cfg(a)=7)",
                        "--set cfg(b)=8: nothing read cfg(b) after it was set (the scene's tclinit sets it and "
                        "reads it there, before --set applies)"}));
  EXPECT_EQ(eval("set n"), "100");     // iPoints took effect in tclinit: not reported
  EXPECT_EQ(eval("set cfg(c)"), "9");  // the traces left the values alone
  // The traces are gone: reading and writing after unread() records nothing more.
  EXPECT_EQ(eval("set unused"), "1");
  EXPECT_TRUE(watch.unread().empty());
}

// The array traced before tclinit made it does not disturb slideui: CreateSLIDE*Object
// still sees no variable of that name and makes the array.
TEST_F(TclFixture, SetWatchBeforeThePanelArrayExists) {
  begin("tclinit { package require slideui; CreateSLIDESubdivisionObject oS; set seen $oS(type) }\n");
  tcl::SetWatch watch(session->interp());
  watch.watch("oS(subdivisions)", "2");
  run_init();
  EXPECT_FALSE(has_error("scalar")) << diags.format_all();
  EXPECT_EQ(eval("array exists oS"), "1");
  watch.applied();
  session->set_var("oS(subdivisions)", "2");
  EXPECT_EQ(eval("set x $oS(subdivisions)"), "2");  // a read after --set: not reported
  EXPECT_TRUE(watch.unread().empty());
}

// A panel clicked during a long evaluation (the viewer pumps events from inside it):
// commands that change the scene wait for its end, in order; reading ones answer now.
TEST_F(TclFixture, SlideCommandsDuringABusySceneRunAfterIt) {
  start(R"(
tclinit {
  slide create point p0 {0 0 0}
  slide create point p1 {2 0 0}
  slide create point p2 {0 2 0}
  slide create face f1 {p0 p1 p2}
  slide create object o1 {f1} -shading $SLF_GOURAUD
}
)");
  frame();
  session->set_scene_busy(true);
  EXPECT_EQ(eval("slide set object o1 -shading $SLF_WIRE"), "");
  EXPECT_EQ(eval("slide create point p3 {5 5 5}"), "");
  EXPECT_EQ(eval("slide set point p3 {6 6 6}; slide bogus"), "");  // kept as written
  EXPECT_EQ(eval("slide get object o1 -shading"), "3");  // not yet
  EXPECT_EQ(eval("slide list point"), "p0 p1 p2");
  EXPECT_NE(eval("slide stats o1").find("facets 1"), std::string::npos);
  session->set_scene_busy(false);
  EXPECT_EQ(session->run_deferred(), 4u);
  EXPECT_EQ(eval("slide get object o1 -shading"), "1");
  EXPECT_EQ(eval("slide list point"), "p0 p1 p2 p3");
  // The bad one is reported like a callback's error, naming the command.
  const Diagnostic* d = find_diag("slide bogus");
  ASSERT_NE(d, nullptr) << diags.format_all();
  EXPECT_NE(d->message.find("run after the evaluation"), std::string::npos) << d->message;
  EXPECT_EQ(session->run_deferred(), 0u);
}

// A tclinit that runs long says so on stderr (before any window exists), with how many
// statements it made; a quick one says nothing.
TEST_F(TclFixture, LongTclinitReportsOnStderr) {
  testing::internal::CaptureStderr();
  start("tclinit { slide create point p0 {0 0 0} }\ntclinit {\n  slide create point p1 {1 0 0}\n  after 2300\n}\n");
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("test.slf:1"), std::string::npos) << err;
  EXPECT_NE(err.find("tclinit at test.slf:2:1 still running (2 s, 2 statements created)"), std::string::npos) << err;
  EXPECT_NE(err.find("tclinit at test.slf:2:1 finished after 2 s"), std::string::npos) << err;
}

// --safe confines the files a scene's Tcl touches to its folder, never replaces a file
// the run did not write, and `exit` stops the scene's scripts instead of the viewer.
TEST_F(TclFixture, SafeSceneFilesStayInItsFolder) {
  scene_dir = testing::TempDir() + "slv_safe_scene";
  std::filesystem::remove_all(scene_dir);
  std::filesystem::create_directories(scene_dir + "/sub");
  { std::ofstream(scene_dir + "/mine.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; }
  start(R"(
tclinit {
  slide create point p0 {0 0 0}
  slide create point p1 {2 0 0}
  slide create point p2 {0 2 0}
  slide create face f1 {p0 p1 p2}
  slide create object o1 {f1}
}
tclupdate { set ::updates [expr {[info exists ::updates] ? $::updates + 1 : 1}] }
)", true);
  frame();
  EXPECT_NE(eval("slide export o1 /tmp/slv_safe_escape.obj").find("outside the scene's folder (--safe writes only"),
            std::string::npos);
  EXPECT_NE(eval("slide export o1 ../escape.obj").find("outside the scene's folder"), std::string::npos);
  EXPECT_NE(eval("slide export o1 mine.obj").find("exists and this run did not write it"), std::string::npos);
  EXPECT_EQ(eval("slide export o1 sub/new.obj"), "");
  EXPECT_EQ(eval("slide export o1 sub/new.obj"), "");  // its own file: again is fine
  EXPECT_TRUE(std::filesystem::exists(scene_dir + "/sub/new.obj"));
  EXPECT_NE(eval("slide import object m /etc/hostname").find("outside the scene's folder (--safe reads only"),
            std::string::npos);
  EXPECT_EQ(eval("slide import object m mine.obj"), "m");
  // Nothing of a refused file is read, so nothing of it is quoted.
  for (const Diagnostic& d : diags.all()) EXPECT_EQ(d.message.find("root:"), std::string::npos) << d.message;
  // Only slideview's own packages.
  EXPECT_NE(eval("package require http").find("a --safe scene loads only slideview's own packages"), std::string::npos);
  EXPECT_EQ(eval("package require slideui").rfind("ERROR", 0), std::string::npos);
  // exit: the scripts stop, the viewer does not.
  eval("exit 7");
  EXPECT_FALSE(session->exit_requested());
  const std::string before = eval("set ::updates");
  frame();
  frame();
  EXPECT_EQ(eval("set ::updates"), before);
  EXPECT_NE(find_diag("with --safe its tclinit and tclupdate blocks stop, the viewer stays"), nullptr);
}
