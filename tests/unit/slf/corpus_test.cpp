// Parses every .slf under ${SLV_SHARED_DIR}/slide_corpus: nothing may crash, and no
// statement or field in the parser's scope may be reported unknown. Prints the
// per-file error counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "slf/parser.h"

namespace fs = std::filesystem;
using namespace slv;

namespace {

std::vector<fs::path> corpus_files() {
  std::vector<fs::path> out;
  fs::path root = fs::path(SLV_SHARED_DIR) / "slide_corpus";
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return out;
  for (auto it = fs::recursive_directory_iterator(root, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (it->is_regular_file() && it->path().extension() == ".slf") out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(SlfCorpus, EveryFileParsesWithoutUnknownNames) {
  std::vector<fs::path> files = corpus_files();
  if (files.empty()) GTEST_SKIP() << "no corpus at " << SLV_SHARED_DIR << "/slide_corpus";
  size_t total_statements = 0;
  for (const fs::path& p : files) {
    SourceFiles sources;
    Diagnostics diags(&sources);
    slf::SceneFile scene = slf::parse_file(p.string(), sources, diags);
    total_statements += scene.statements.size();
    std::cout << diags.error_count() << " errors, " << scene.statements.size()
              << " statements, " << scene.tcl_blocks.size() << " tcl blocks: "
              << fs::relative(p, fs::path(SLV_SHARED_DIR)).string() << "\n";
    for (const Diagnostic& d : diags.all()) {
      std::cout << "    " << diags.format(d) << "\n";
      EXPECT_EQ(d.message.find("unknown statement"), std::string::npos) << diags.format(d);
      EXPECT_EQ(d.message.find("unknown field"), std::string::npos) << diags.format(d);
      EXPECT_EQ(d.message.find("not allowed inside"), std::string::npos) << diags.format(d);
    }
  }
  EXPECT_GT(total_statements, 1000u);  // the corpus really was read
}
