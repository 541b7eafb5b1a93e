#include "main/cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "export/scene_export.h"
#include "util/frame_pattern.h"

namespace slv::app {

std::string usage_text() {
  return R"(usage: slideview [options] FILE.slf

Opens a SLIDE scene. With a display, every window statement becomes a window and the
scene's Tk panels drive it live; --headless renders offscreen (no X server needed).

options:
  --headless              no window; render offscreen
  -o, --screenshot PNG    write the last frame (of the first window) to PNG; implies --headless;
                          a name with %d (shot-%04d.png) writes every frame, numbered from 0
  --size WxH              framebuffer size (default: the window statement's, else 800x600)
  --frames N              frames to run before screenshot/stats/export (default 1)
  --dt SECONDS            SLF_TIME step per frame when headless (default 1/30)
  --set NAME=VALUE        set a Tcl variable after tclinit (array elements: 'oSub(type)=3');
                          repeatable
  --define NAME=VALUE     set a Tcl variable before tclinit (for one the scene reads there
                          once); repeatable
  --eval SCRIPT           run Tcl after tclinit; repeatable
  --script FILE           run a Tcl file after tclinit in the scene's interpreter (it may
                          use 'slide frames N', 'slide screenshot F', 'exit'); repeatable
  --stats FILE|-          after the last frame, write JSON statistics (per node: type,
                          vertices, edges, facets, boundary_edges, bbox, topology_builds,
                          geometry_updates, eval_ms; frames, frame_ms, diagnostics)
  --export NODE=FILE      after the last frame, write NODE's evaluated mesh (.obj .ply .off
                          .stl); repeatable
  --export-scene FILE     after the last frame, write what the first window shows (camera,
                          lights, surfaces, world transforms): .pov (POV-Ray), .glb (glTF),
                          .obj (+ .mtl), .stl; a %d pattern writes every frame; repeatable
  --check                 parse, run tclinit, build the scene, print diagnostics; no rendering
  --print-check           can the drawn meshes be 3D-printed? one line per node (closed,
                          manifold, outward, self-intersections, thinnest wall); exit 1 if not
  --safe                  run the scene's Tcl in a safe interpreter (no exec/open/socket/load)
  --gl osmesa|egl         headless GL backend (default osmesa)
  --boundary on|off       the red highlight of boundary edges (default on; key b toggles)
  -v, --verbose           say what happens
  --version, --help

viewer keys: w wireframe overlay, c control meshes, b boundary highlight, n normals,
space pause/resume time, r restart time (SLF_TIME, SLF_FRAME to 0), s screenshot,
F1 overlay (scene tree, inspector, statistics, diagnostics), f fit the scene, Home reset view,
1/2/3 camera mode CAD/EXPLORE/FLY, q/Esc quit.
mouse: left drag rotates (trackball), right drag or shift+left pans, wheel zooms.

exit status: 0 fine, 1 the scene has errors, 2 bad usage
)";
}

namespace {
bool parse_long(std::string_view s, long* out) {
  std::string t(s);
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || *end || errno) return false;
  *out = v;
  return true;
}
bool parse_double(std::string_view s, double* out) {
  std::string t(s);
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(t.c_str(), &end);
  if (t.empty() || *end || errno) return false;
  *out = v;
  return true;
}
}  // namespace

bool parse_command_line(int argc, char** argv, Options* o, std::string* error) {
  auto need = [&](int& i, std::string_view opt, std::string* val) {
    if (i + 1 >= argc) {
      *error = std::string(opt) + " needs a value";
      return false;
    }
    *val = argv[++i];
    return true;
  };
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i], v;
    // --opt=value
    if (a.rfind("--", 0) == 0 && a.find('=') != std::string::npos && a != "--set" &&
        a.rfind("--set=", 0) != 0 && a.rfind("--define=", 0) != 0 && a.rfind("--export=", 0) != 0 &&
        a.rfind("--eval=", 0) != 0) {
      size_t eq = a.find('=');
      std::string name = a.substr(0, eq), val = a.substr(eq + 1);
      if (name == "--size" || name == "--frames" || name == "--dt" || name == "--gl" || name == "--boundary" ||
          name == "--stats" || name == "--screenshot" || name == "--script" || name == "--export-scene") {
        a = name;
        v = val;
      }
    }
    auto value = [&](std::string* out) {
      if (!v.empty()) {
        *out = v;
        return true;
      }
      return need(i, a, out);
    };
    if (a == "-h" || a == "--help") o->help = true;
    else if (a == "--version") o->version = true;
    else if (a == "-v" || a == "--verbose") o->verbose = true;
    else if (a == "--headless") o->headless = true;
    else if (a == "--check") o->check = true;
    else if (a == "--print-check") o->print_check = o->check = true;
    else if (a == "--safe") o->safe = true;
    else if (a == "-o" || a == "--screenshot") {
      if (!value(&o->screenshot)) return false;
      FramePattern p;
      if (!parse_frame_pattern(o->screenshot, &p, error)) {
        *error = std::string(a) + ": " + *error;
        return false;
      }
      o->headless = true;
    } else if (a == "--export-scene") {
      std::string s;
      if (!value(&s)) return false;
      FramePattern p;
      if (!parse_frame_pattern(s, &p, error)) {
        *error = "--export-scene: " + *error;
        return false;
      }
      if (exporter::scene_format_from_path(s) == exporter::SceneFormat::Unknown) {
        *error = "--export-scene: '" + s + "': unknown scene format (" + exporter::scene_formats_expected() + ")";
        return false;
      }
      // Relative to where slideview started: the scene then runs in its own folder.
      std::error_code ec;
      const std::filesystem::path abs = std::filesystem::absolute(s, ec);
      o->export_scenes.push_back(ec ? s : abs.lexically_normal().string());
    } else if (a == "--size") {
      std::string s;
      if (!value(&s)) return false;
      size_t x = s.find_first_of("xX");
      long w = 0, h = 0;
      if (x == std::string::npos || !parse_long(s.substr(0, x), &w) || !parse_long(s.substr(x + 1), &h) ||
          w <= 0 || h <= 0 || w > 16384 || h > 16384) {
        *error = "--size: expected WxH with 1..16384, e.g. 800x600; got '" + s + "'";
        return false;
      }
      o->width = static_cast<int>(w);
      o->height = static_cast<int>(h);
    } else if (a == "--frames") {
      std::string s;
      if (!value(&s)) return false;
      if (!parse_long(s, &o->frames) || o->frames < 0) {
        *error = "--frames: expected a non-negative integer; got '" + s + "'";
        return false;
      }
      o->frames_given = true;
    } else if (a == "--dt") {
      std::string s;
      if (!value(&s)) return false;
      if (!parse_double(s, &o->dt) || !std::isfinite(o->dt) || o->dt < 0) {
        *error = "--dt: expected a non-negative number of seconds; got '" + s + "'";
        return false;
      }
    } else if (a == "--set" || a.rfind("--set=", 0) == 0 || a == "--define" || a.rfind("--define=", 0) == 0) {
      const bool define = a.rfind("--define", 0) == 0;
      const std::string opt = define ? "--define" : "--set";
      std::string s = a == opt ? "" : a.substr(opt.size() + 1);
      if (s.empty() && !need(i, a, &s)) return false;
      size_t eq = s.find('=');
      if (eq == std::string::npos || eq == 0) {
        *error = opt + ": expected NAME=VALUE; got '" + s + "'";
        return false;
      }
      (define ? o->defines : o->sets).emplace_back(s.substr(0, eq), s.substr(eq + 1));
    } else if (a == "--eval" || a.rfind("--eval=", 0) == 0) {
      std::string s = a == "--eval" ? "" : a.substr(7);
      if (s.empty() && !need(i, a, &s)) return false;
      o->evals.push_back(s);
    } else if (a == "--script") {
      std::string s;
      if (!value(&s)) return false;
      o->scripts.push_back(s);
    } else if (a == "--stats") {
      if (!value(&o->stats)) return false;
    } else if (a == "--export" || a.rfind("--export=", 0) == 0) {
      std::string s = a == "--export" ? "" : a.substr(9);
      if (s.empty() && !need(i, a, &s)) return false;
      size_t eq = s.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) {
        *error = "--export: expected NODE=FILE; got '" + s + "'";
        return false;
      }
      o->exports.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    } else if (a == "--boundary") {
      std::string s;
      if (!value(&s)) return false;
      if (s != "on" && s != "off") {
        *error = "--boundary: expected on or off; got '" + s + "'";
        return false;
      }
      o->boundary = s == "on";
    } else if (a == "--gl") {
      if (!value(&o->gl)) return false;
      if (o->gl != "osmesa" && o->gl != "egl") {
        *error = "--gl: expected osmesa or egl; got '" + o->gl + "'";
        return false;
      }
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      *error = "unknown option '" + a + "' (see --help)";
      return false;
    } else {
      if (!o->file.empty()) {
        *error = "only one scene file may be given ('" + o->file + "' and '" + a + "')";
        return false;
      }
      o->file = a;
    }
  }
  if (o->help || o->version) return true;
  if (o->file.empty()) {
    *error = "no scene file given";
    return false;
  }
  return true;
}

}  // namespace slv::app
