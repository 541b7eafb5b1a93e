// rib_check FILE...: the RIB checker of rib_check.h as a program, for the shell tests
// that export whole scenes (tests/unit/export/test_rib_scenes.sh). Prints each file's
// problems and request counts ("PointsPolygons 3", "tag:crease 4"); exit 1 on a problem.
#include <fstream>
#include <iostream>
#include <sstream>

#include "rib_check.h"

int main(int argc, char** argv) {
  int status = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::cerr << argv[i] << ": cannot read\n";
      status = 1;
      continue;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    slv::test::RibCheck c(ss.str());
    for (const std::string& p : c.problems) std::cout << argv[i] << ": " << p << "\n";
    for (const auto& [name, n] : c.counts) std::cout << argv[i] << ": " << name << " " << n << "\n";
    if (!c.ok()) status = 1;
  }
  return status;
}
