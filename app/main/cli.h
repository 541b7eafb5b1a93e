// The slideview command line (issue 2's contract; tests and tools depend on the names).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace slv::app {

struct Options {
  std::string file;
  // The working directory slideview was started in (App::load fills it before it
  // changes into the scene's folder): relative screenshot paths go here.
  std::string start_dir;
  bool headless = false;
  std::string screenshot;          // -o PNG
  int width = 0, height = 0;       // --size; 0 = the window statement's, else 800x600
  long frames = 1;
  double dt = 1.0 / 30.0;
  std::vector<std::pair<std::string, std::string>> sets;  // --set NAME=VALUE
  std::vector<std::pair<std::string, std::string>> defines;  // --define NAME=VALUE (before tclinit)
  std::vector<std::string> evals;  // --eval SCRIPT
  std::vector<std::string> scripts;  // --script FILE
  std::string stats;               // --stats FILE|-
  std::vector<std::pair<std::string, std::string>> exports;  // --export NODE=FILE
  // --export-scene FILE (.pov .glb .obj .stl), absolute; a %d pattern: one per frame
  std::vector<std::string> export_scenes;
  bool check = false;
  bool print_check = false;  // --print-check (implies --check)
  bool safe = false;
  std::string gl = "osmesa";
  bool verbose = false;
  bool boundary = true;            // --boundary on|off: the red boundary highlight at start
  bool version = false, help = false;
  bool frames_given = false;
};

// Parses argv; on a usage error returns false with the message in *error.
bool parse_command_line(int argc, char** argv, Options* out, std::string* error);
std::string usage_text();

}  // namespace slv::app
