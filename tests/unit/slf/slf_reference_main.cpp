// slf_reference: prints the statement reference written from the declarations;
//   --check FILE   exits 1 (with the first difference) unless FILE's section 6 is it
//   --write FILE   replaces FILE's section 6 with it
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "slf/reference.h"

int main(int argc, char** argv) {
  const std::string ref = slv::slf::statement_reference();
  if (argc < 3) {
    std::fputs(ref.c_str(), stdout);
    return 0;
  }
  const std::string mode = argv[1], path = argv[2];
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string page = ss.str();
  const size_t at = page.find("## 6. Statement reference");
  if (!in || at == std::string::npos) {
    std::fprintf(stderr, "%s: no '## 6. Statement reference' section\n", path.c_str());
    return 2;
  }
  const std::string current = page.substr(at);
  if (mode == "--write") {
    std::ofstream(path) << page.substr(0, at) << ref;
    return 0;
  }
  if (current == ref) return 0;
  size_t i = 0;
  while (i < current.size() && i < ref.size() && current[i] == ref[i]) ++i;
  size_t line = 1;
  for (size_t k = 0; k < i; ++k) line += ref[k] == '\n';
  std::fprintf(stderr,
               "%s: section 6 differs from the declarations at its line %zu; run\n"
               "  build/tests/unit/slf/slf_reference --write %s\n",
               path.c_str(), line, path.c_str());
  return 1;
}
