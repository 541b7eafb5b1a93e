// libFuzzer entry point for the SLIDE front end: the input is parsed as a .slf file,
// and also split as a Tcl list whose words are fed to `slide create`. Any crash,
// sanitizer report, hang or runaway allocation is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "slf/command.h"
#include "slf/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  {
    slv::SourceFiles files;
    slv::Diagnostics diags(&files);
    // A name with no directory: includes resolve against the working directory,
    // where the fuzzer is run from the build tree (no .slf files there to matter).
    slv::slf::SceneFile scene = slv::slf::parse_string(text, "fuzz.slf", files, diags);
    (void)diags.format_all();
  }
  {
    std::vector<std::string> words;
    std::string err;
    if (slv::slf::split_tcl_list(text, words, err) && !words.empty()) {
      slv::Diagnostics diags;
      std::string kw = words.front();
      words.erase(words.begin());
      (void)slv::slf::statement_from_command(kw, words, {}, diags);
    }
  }
  return 0;
}
