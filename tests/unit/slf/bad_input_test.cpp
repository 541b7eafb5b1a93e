// A table of bad inputs and the diagnostic each must produce (exact line:col and a
// message substring), plus the robustness cases: deep nesting, huge numbers,
// garbage, binary, unterminated constructs. None may crash, hang or blow up.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>

#include "slf/lexer.h"
#include "test_util.h"

using namespace slv;
using namespace slv::slf;
using slftest::Parsed;

namespace {

struct BadCase {
  const char* text;
  int line, col;
  const char* message;  // substring of the first error
  int errors;           // exact number of errors expected
};

const BadCase kCases[] = {
    {"face f (a b c)\npoint p (1 2 3) endpoint", 2, 1,
     "expected 'endface' to close face 'f' (opened at test.slf:1:1) but found 'point'", 1},
    {"point p ( 1 2 )endpoint", 1, 9, "point 'p': expected ( x y z ) but found a list of 2", 1},
    {"point p endpoint", 1, 9, "point 'p': expected ( x y z ) but found 'endpoint'", 1},
    {"point p ( 1 2 3 endpoint", 1, 17,
     "expected ')' to close the '(' at test.slf:1:9 but found 'endpoint'", 1},
    {"surface s\n  colour (1 0 0)\nendsurface", 2, 3,
     "unknown field 'colour' in surface 's'; did you mean 'color'?", 1},
    {"surface s color 1 0 0 endsurface", 1, 17,
     "surface 's' field 'color': expected ( r g b ) but found '1'", 2},
    {"frobnicate x endfrobnicate\nsurface s endsurface", 1, 1, "unknown statement 'frobnicate'",
     1},
    {"gruop g endgruop", 1, 1, "unknown statement 'gruop'; did you mean 'group'?", 1},
    {"instance a endinstance", 1, 1, "'instance' is only allowed inside group", 1},
    {"endface", 1, 1, "unexpected 'endface': no 'face' statement is open", 1},
    {"group g\n instance a\nendgroup", 3, 1,
     "expected 'endinstance' to close instance (opened at test.slf:2:2) but found 'endgroup'", 1},
    {"group g instance a\n instance b endinstance endgroup", 2, 2,
     "expected 'endinstance' to close instance", 1},
    {"group g vertex v (1 2 3) endvertex endgroup", 1, 9,
     "'vertex' is not allowed inside group (only inside mesh)", 1},
    {"surface s", 1, 1, "surface 's' is not closed: expected 'endsurface' before end of file", 1},
    {"camera c frustum (0 0 0) endcamera", 1, 26,
     "camera 'c' field 'frustum': expected ( xmax ymax zmax ) but found 'endcamera'", 1},
    {"group g instance a rotate (0 0 1) endinstance endgroup", 1, 35,
     "instance field 'rotate': expected ( degrees ) but found 'endinstance'", 1},
    {"surface s exponent \"shiny\" endsurface", 1, 20,
     "surface 's' field 'exponent': expected a number but found string 'shiny'", 1},
    {"face f (a 3 c) endface", 1, 11, "face 'f': expected an id but found '3'", 1},
    {"point (1 2 3) endpoint", 1, 7, "point: expected an id but found '('", 1},
    {"render endrender", 1, 8, "render: expected an id but found 'endrender'", 3},
    {"tclinit set a 1", 1, 9, "tclinit: expected '{' but found 'set'", 2},
    {"include nofile.slf", 1, 1, "cannot open include file 'nofile.slf'", 1},
    {"include (x)", 1, 9, "include: expected a file name in quotes but found '('", 2},
    {"surface s color ((1 0 0)) endsurface", 1, 18, "nested '('", 2},
    {"point p (1 2 3) endpoint )", 1, 26, "expected a statement but found ')'", 1},
    {"point p (1 2 3) texture (1) endpoint", 1, 25,
     "point 'p' field 'texture': expected ( u v [w] ) but found a list of 1", 1},
    {"point p (1e999 0 0) endpoint", 1, 10, "number out of range: '1e999'", 1},
    {"surface s color (1 0 0) \"loose\" endsurface", 1, 25,
     "surface 's': expected a field name or 'endsurface' but found string 'loose'", 1},
    {"mesh m facet f (a b c) endmesh", 1, 24,
     "expected 'endfacet' to close facet 'f' (opened at test.slf:1:8) but found 'endmesh'", 1},
    {"(* never closed", 1, 1, "unterminated region comment '(*'", 1},
    {"surface s ribbegin \"abc endsurface", 1, 20, "unterminated string", 2},
    {"point p ({expr 1 2 3) endpoint", 1, 10, "unterminated '{'", 3},
    {"surface s endsurface\nsurface t colr (1 1 1) endsurface\nsurface u exponnt 2 endsurface",
     2, 11, "unknown field 'colr' in surface 't'; did you mean 'color'?", 2},
};

}  // namespace

TEST(SlfBadInput, TableOfDiagnostics) {
  for (const BadCase& c : kCases) {
    SCOPED_TRACE(c.text);
    Parsed p;
    slftest::parse_text(p, c.text);
    ASSERT_GE(p.diags.all().size(), 1u);
    const Diagnostic& d = p.diags.all()[0];
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.loc.line, c.line) << p.all();
    EXPECT_EQ(d.loc.col, c.col) << p.all();
    EXPECT_NE(d.message.find(c.message), std::string::npos) << p.all();
    EXPECT_EQ(p.diags.error_count(), static_cast<size_t>(c.errors)) << p.all();
    EXPECT_EQ(p.diags.format(d).rfind("test.slf:" + std::to_string(c.line) + ":" +
                                          std::to_string(c.col) + ": error: ",
                                      0),
              0u);
  }
}

TEST(SlfBadInput, EveryErrorInAFileIsReportedAndGoodStatementsSurvive) {
  Parsed p;
  slftest::parse_text(p, R"(
surface a colr (1 0 0) endsurface
point p1 (1 2) endpoint
point p2 (1 2 3) endpoint
face f (p1 p2 endface
object o (f) sold SLF_SOLID endobject
group g
  instance o
    translate (1 2 3)
    rotat (0 0 1) (30)
  endinstance
endgroup
camera c projection SLF_PERSPECTIVE endcamera
)");
  EXPECT_EQ(p.diags.error_count(), 5u) << p.all();
  std::vector<int> lines;
  for (const Diagnostic& d : p.diags.all()) lines.push_back(d.loc.line);
  EXPECT_EQ(lines, (std::vector<int>{2, 3, 5, 6, 10})) << p.all();
  // Every statement was still produced, with the fields that were fine.
  ASSERT_EQ(p.scene.statements.size(), 7u);
  const Statement& g = p.scene.statements[5];
  ASSERT_EQ(g.children.size(), 1u);
  EXPECT_NE(g.children[0].field("translate"), nullptr);
  EXPECT_EQ(p.scene.statements[6].keyword, "camera");
}

TEST(SlfBadInput, UnknownStatementWithoutEndResumesAtTheNextStatement) {
  Parsed p;
  slftest::parse_text(p, "bogus thing\n  surface S\n  color (1 0 0)\npoint p (1 2 3) endpoint\n"
                         "surface s endsurface\n");
  ASSERT_EQ(p.diags.error_count(), 1u) << p.all();
  ASSERT_EQ(p.scene.statements.size(), 2u);  // the indented `surface S` was skipped
  EXPECT_EQ(p.scene.statements[0].keyword, "point");
  EXPECT_EQ(p.scene.statements[1].keyword, "surface");
}

TEST(SlfBadInput, DeepNestingIsBounded) {
  // 100k opening parens, braces, comments and instances: each has to be bounded.
  std::string parens(100000, '(');
  std::string braces = "point p (" + std::string(100000, '{') + ") endpoint";
  std::string comments;
  for (int i = 0; i < 100000; ++i) comments += "(*";
  std::string instances = "group g\n";
  for (int i = 0; i < 20000; ++i) instances += "instance x ";
  for (const std::string* s : {&parens, &braces, &comments, &instances}) {
    Parsed p;
    slftest::parse_text(p, *s);
    EXPECT_GE(p.diags.error_count(), 1u);
    EXPECT_LE(p.diags.all().size(), Diagnostics::kMaxKept);
  }
}

TEST(SlfBadInput, DepthLimitOnStatements) {
  ParseLimits limits;
  limits.max_depth = 2;  // group > instance > lookat needs 3
  Parsed p;
  p.scene = parse_string("group g instance a lookat eye (0 0 0) endlookat endinstance endgroup",
                         "test.slf", p.files, p.diags, limits);
  ASSERT_GE(p.diags.error_count(), 1u);
  EXPECT_NE(p.diags.all()[0].message.find("nested more than 2 levels"), std::string::npos);
}

TEST(SlfBadInput, TenMegabytesOfGarbageInBoundedTimeAndMemory) {
  std::mt19937 rng(12345);
  std::string garbage(10u << 20, ' ');
  // Printable garbage with statement keywords sprinkled in, and no braces (which
  // would just swallow the rest as one dynamic value).
  const char alphabet[] = "abcdefgxyz0123456789.-+ ()\n\"#*$_";
  for (char& c : garbage) c = alphabet[rng() % (sizeof(alphabet) - 1)];
  for (size_t i = 0; i + 10 < garbage.size(); i += 997) garbage.replace(i, 6, " face ");
  auto t0 = std::chrono::steady_clock::now();
  Parsed p;
  slftest::parse_text(p, garbage);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(p.diags.error_count(), 1000u);
  EXPECT_EQ(p.diags.all().size(), Diagnostics::kMaxKept);
  EXPECT_LT(secs, 20.0);
}

TEST(SlfBadInput, BinaryInput) {
  std::mt19937 rng(7);
  std::string bin(1u << 20, '\0');
  for (char& c : bin) c = static_cast<char>(rng() & 0xff);
  Parsed p;
  slftest::parse_text(p, bin);
  EXPECT_GE(p.diags.error_count(), 1u);
  // Invalid bytes are reported a bounded number of times.
  size_t invalid = 0;
  for (const Diagnostic& d : p.diags.all())
    invalid += d.message.find("invalid byte") != std::string::npos;
  EXPECT_LE(invalid, static_cast<size_t>(Lexer::kMaxBinaryReports + 1));
}

TEST(SlfBadInput, MissingFile) {
  Parsed p;
  p.scene = parse_file("/nonexistent/dir/x.slf", p.files, p.diags);
  ASSERT_EQ(p.diags.error_count(), 1u);
  EXPECT_EQ(p.diags.format(p.diags.all()[0]), "/nonexistent/dir/x.slf: error: cannot open file");
  EXPECT_TRUE(p.scene.statements.empty());
}

TEST(SlfBadInput, DirectoryIsNotAFile) {
  Parsed p;
  p.scene = parse_file(SLF_TEST_DATA, p.files, p.diags);
  EXPECT_EQ(p.diags.error_count(), 1u);
}

TEST(SlfBadInput, IncludeDepthCap) {
  // A file that includes itself under another name each time is caught as a cycle;
  // the depth cap is for long legitimate-looking chains, tested with a tiny limit.
  ParseLimits limits;
  limits.max_include_depth = 1;
  Parsed p;
  p.scene = parse_file(slftest::data("inc/main.slf"), p.files, p.diags, limits);
  ASSERT_EQ(p.diags.error_count(), 1u) << p.all();
  EXPECT_NE(p.diags.all()[0].message.find("includes nested more than 1 levels deep"),
            std::string::npos);
}

// Only regular files are scenes or includes: a device would never end (/dev/zero), a
// FIFO would block, a directory is no text; each is one located error.
TEST(SlfBadInput, DevicesFifosAndDirectoriesAreRefused) {
  const std::string dir = testing::TempDir() + "slv_special";
  std::filesystem::create_directories(dir);
  const std::string fifo = dir + "/pipe";
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& target : {std::string("/dev/zero"), fifo, dir}) {
    SourceFiles files;
    Diagnostics diags(&files);
    const auto t0 = std::chrono::steady_clock::now();
    parse_string("include \"" + target + "\"\n", dir + "/main.slf", files, diags);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2)) << target;
    ASSERT_EQ(diags.error_count(), 1u) << target << ": " << diags.format_all();
    const std::string m = diags.all().front().message;
    EXPECT_TRUE(m.find("is not a regular file") != std::string::npos || m.find("is a directory") != std::string::npos)
        << m;
    SourceFiles f2;
    Diagnostics d2(&f2);
    parse_file(target, f2, d2);
    EXPECT_EQ(d2.error_count(), 1u) << target;
  }
  ::unlink(fifo.c_str());
}

// A diagnostic quoting a huge or non-UTF-8 value keeps a few hundred bytes of valid
// UTF-8 and says how much it left out.
TEST(SlfBadInput, DiagnosticsQuoteBoundedValidUtf8) {
  Diagnostics d;
  d.error({}, "value '" + std::string(100000, 'x') + "'");
  d.error({}, std::string("bad \xff\xfe bytes, and \xc3\xa9 stays"));
  const std::string& big = d.all()[0].message;
  EXPECT_LT(big.size(), 700u);
  EXPECT_NE(big.find("more bytes)"), std::string::npos);
  EXPECT_EQ(d.all()[1].message, "bad \\xff\\xfe bytes, and \xc3\xa9 stays");
}

// --safe (ParseLimits::confine_to): an include outside the scene's folder is refused
// without being opened, so the error cannot quote it; one inside is read.
TEST(SlfBadInput, SafeIncludesStayInTheScenesFolder) {
  const std::string dir = testing::TempDir() + "slv_confined";
  std::filesystem::create_directories(dir + "/parts");
  { std::ofstream(dir + "/parts/p.slf") << "point p (0 0 0) endpoint\n"; }
  ParseLimits limits;
  limits.confine_to = dir;
  SourceFiles files;
  Diagnostics diags(&files);
  SceneFile f = parse_string("include \"/etc/passwd\"\ninclude \"../x.slf\"\ninclude \"parts/p.slf\"\n",
                             dir + "/main.slf", files, diags, limits);
  ASSERT_EQ(diags.error_count(), 2u) << diags.format_all();
  for (const Diagnostic& d : diags.all()) {
    EXPECT_NE(d.message.find("outside the scene's folder"), std::string::npos) << d.message;
    EXPECT_EQ(d.message.find("root"), std::string::npos) << d.message;
  }
  EXPECT_EQ(f.statements.size(), 1u);
}
