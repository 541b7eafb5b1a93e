#include "tcl/session.h"

#include "tcl/time_limit.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include <tk.h>

#include "slf/flags.h"
#include "slf/line_ends.h"
#include "tcl/block_progress.h"
#include "util/confine.h"
#include "tcl/slide_command.h"

#ifndef SLV_TCL_LIB_DIR
#define SLV_TCL_LIB_DIR "tcl/lib"
#endif

namespace slv::tcl {

namespace fs = std::filesystem;

namespace {

std::string list_of(Tcl_Interp* interp, const std::vector<std::string>& items) {
  Tcl_Obj* l = Tcl_NewListObj(0, nullptr);
  for (const std::string& s : items)
    Tcl_ListObjAppendElement(interp, l, Tcl_NewStringObj(s.c_str(), -1));
  Tcl_IncrRefCount(l);
  std::string out = Tcl_GetString(l);
  Tcl_DecrRefCount(l);
  return out;
}

// `exit ?code?` inside a scene: stop the viewer after this frame, cleanly. Returns an
// error with errorCode SLIDEVIEW EXIT so the script unwinds; it is never reported.
int ExitCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto* s = static_cast<Session*>(cd);
  int code = 0;
  if (objc > 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "?returnCode?");
    return TCL_ERROR;
  }
  if (objc == 2 && Tcl_GetIntFromObj(interp, objv[1], &code) != TCL_OK) return TCL_ERROR;
  if (s->options().safe) {
    // A safe scene cannot end the viewer (or choose its exit status): its scripts stop.
    s->stop_scene_scripts(code);
    Tcl_SetObjResult(interp, Tcl_NewStringObj("exit requested", -1));
    Tcl_SetErrorCode(interp, "SLIDEVIEW", "EXIT", nullptr);
    return TCL_ERROR;
  }
  s->request_exit(code);
  Tcl_SetObjResult(interp, Tcl_NewStringObj("exit requested", -1));
  Tcl_SetErrorCode(interp, "SLIDEVIEW", "EXIT", nullptr);
  return TCL_ERROR;
}

// Background errors (Tk callbacks, `after` scripts) go to the diagnostics, once each.
int BgErrorCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto* s = static_cast<Session*>(cd);
  if (objc < 2) return TCL_OK;
  std::string msg = Tcl_GetString(objv[1]);
  if (objc >= 3) {
    Tcl_Obj* code = nullptr;
    Tcl_Obj* key = Tcl_NewStringObj("-errorcode", -1);
    Tcl_IncrRefCount(key);
    if (Tcl_DictObjGet(interp, objv[2], key, &code) == TCL_OK && code &&
        std::string(Tcl_GetString(code)).rfind("SLIDEVIEW EXIT", 0) == 0) {
      Tcl_DecrRefCount(key);
      return TCL_OK;
    }
    Tcl_DecrRefCount(key);
  }
  if (s->diags().once("bgerror:" + msg))
    s->diags().error({}, "Tcl error in a callback: " + msg);
  return TCL_OK;
}

// Safe mode: `source NAME` of a legacy helper file not under the access path. The
// trusted parent reads our copy (or the one beside the scene) into the child.
int LegacySourceCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto* s = static_cast<Session*>(cd);
  if (objc != 2) {
    Tcl_WrongNumArgs(interp, 1, objv, "name");
    return TCL_ERROR;
  }
  std::string name = Tcl_GetString(objv[1]);
  fs::path p = fs::path(s->options().scene_dir) / name;
  std::error_code ec;
  if (!fs::exists(p, ec)) p = fs::path(s->lib_dir()) / "legacy" / name;
  Tcl_Obj* path = Tcl_NewStringObj(p.string().c_str(), -1);
  Tcl_IncrRefCount(path);
  int code = Tcl_FSEvalFileEx(s->interp(), path, "utf-8");
  Tcl_DecrRefCount(path);
  return code;
}

}  // namespace

void Session::init_process(const char* argv0) { Tcl_FindExecutable(argv0); }

// Where our tcl/lib is: SLV_TCL_LIB_DIR in the environment; the caller's; beside the
// executable as `cmake --install` lays it out (bin/slideview, share/slideview/tcl/lib),
// so an installed binary needs no source tree; else the source folder compiled in.
static std::string find_lib_dir(const std::string& given) {
  if (const char* env = std::getenv("SLV_TCL_LIB_DIR")) return env;
  if (!given.empty()) return given;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "slideview" / "tcl" / "lib";
    if (fs::is_directory(installed / "slideui", ec)) return installed.string();
  }
  return SLV_TCL_LIB_DIR;
}

Session::Session(scene::Scene& scene, Diagnostics& diags, Host* host, SessionOptions options)
    : scene_(scene), diags_(diags), host_(host), options_(std::move(options)) {
  lib_dir_ = find_lib_dir(options_.lib_dir);
  if (options_.verbose) std::fprintf(stderr, "slideview: Tcl library %s\n", lib_dir_.c_str());
  master_ = Tcl_CreateInterp();
  if (Tcl_Init(master_) != TCL_OK)
    diags_.warning({}, std::string("Tcl library not found: ") + Tcl_GetStringResult(master_));
  if (options_.safe) {
    std::vector<std::string> access = {Tcl_GetVar(master_, "tcl_library", TCL_GLOBAL_ONLY)
                                           ? Tcl_GetVar(master_, "tcl_library", TCL_GLOBAL_ONLY)
                                           : ""};
    access.push_back(lib_dir_);
    std::error_code ec;
    for (auto& e : fs::directory_iterator(lib_dir_, ec))
      if (e.is_directory()) access.push_back(e.path().string());
    if (!options_.scene_dir.empty()) access.push_back(options_.scene_dir);
    std::string cmd = list_of(master_, {"safe::interpCreate", "slvscene", "-accessPath", list_of(master_, access)});
    if (Tcl_EvalEx(master_, cmd.c_str(), -1, TCL_EVAL_GLOBAL) != TCL_OK) {
      diags_.error({}, std::string("cannot create the safe interpreter: ") +
                           Tcl_GetStringResult(master_));
      scene_interp_ = Tcl_CreateChild(master_, "slvscene", 1);
    } else {
      scene_interp_ = Tcl_GetChild(master_, "slvscene");
    }
  } else {
    scene_interp_ = master_;
  }
  engine_ = std::make_unique<TclEngine>(scene_interp_, options_.limits.dynamic_value);
  define_constants();
  setup_paths();
  install_commands();
  setup_tk();
}

Session::~Session() {
  for (Deferred& d : deferred_) Tcl_DecrRefCount(d.command);
  engine_.reset();
  if (master_) Tcl_DeleteInterp(master_);
}

void Session::define_constants() {
  for (const slf::Constant& c : slf::all_constants()) {
    std::string name(c.name);
    Tcl_Obj* v = (c.value == static_cast<double>(static_cast<long>(c.value)) && c.value < 1e15)
                     ? Tcl_NewLongObj(static_cast<long>(c.value))
                     : Tcl_NewDoubleObj(c.value);
    Tcl_SetVar2Ex(scene_interp_, name.c_str(), nullptr, v, TCL_GLOBAL_ONLY);
  }
  Tcl_SetVar2Ex(scene_interp_, "SLF_PI", nullptr, Tcl_NewDoubleObj(slf::kPi), TCL_GLOBAL_ONLY);
  Tcl_SetVar2Ex(scene_interp_, "SLF_NULL", nullptr, Tcl_NewStringObj("", 0), TCL_GLOBAL_ONLY);
  set_time(0.0, 0);
}

void Session::set_time(double seconds, long frame) {
  Tcl_SetVar2Ex(scene_interp_, "SLF_TIME", nullptr, Tcl_NewDoubleObj(seconds), TCL_GLOBAL_ONLY);
  Tcl_SetVar2Ex(scene_interp_, "SLF_FRAME", nullptr, Tcl_NewLongObj(frame), TCL_GLOBAL_ONLY);
}

void Session::setup_paths() {
  std::vector<std::string> dirs = {lib_dir_};
  // SLIDE_LIBRARY lists further package folders (':'-separated, or a Tcl list).
  if (const char* env = std::getenv("SLIDE_LIBRARY")) {
    std::string s = env;
    size_t start = 0;
    while (start <= s.size()) {
      size_t sep = s.find_first_of(": ", start);
      if (sep == std::string::npos) sep = s.size();
      if (sep > start) dirs.push_back(s.substr(start, sep - start));
      start = sep + 1;
    }
  }
  Tcl_SetVar2(scene_interp_, "slv_scene_dir", nullptr, options_.scene_dir.c_str(), TCL_GLOBAL_ONLY);
  Tcl_SetVar2(scene_interp_, "slv_lib_dir", nullptr, lib_dir_.c_str(), TCL_GLOBAL_ONLY);
  if (options_.safe) {
    // The safe base maps auto_path to access-path tokens; legacy files come through
    // the parent.
    Tcl_CreateObjCommand(master_, "::slv::legacy_source", LegacySourceCmd, this, nullptr);
    Tcl_CreateAlias(scene_interp_, "::slv::legacy_source", master_, "::slv::legacy_source", 0, nullptr);
    std::string wrap =
        "rename ::source ::slv::safe_source\n"
        "proc ::source {args} {\n"
        "  set f [lindex $args end]\n"
        "  if {[llength $args] == 1 && [file tail $f] eq $f && $f in {" +
        std::string("SLIDEUI.tcl MATH.tcl MOVIE.tcl SLFCONSTS.tcl") +
        "}} { return [uplevel 1 [list ::slv::legacy_source $f]] }\n"
        "  uplevel 1 [list ::slv::safe_source {*}$args]\n"
        "}\n";
    if (Tcl_EvalEx(scene_interp_, wrap.c_str(), -1, TCL_EVAL_GLOBAL) != TCL_OK)
      diags_.warning({}, std::string("safe source wrapper: ") + Tcl_GetStringResult(scene_interp_));
    // Only slideview's own packages load in a safe scene: the safe base would also
    // find Tcl's (http, for one) on the access path it needs for itself.
    static const char* kPackages = R"TCL(
      rename ::package ::slv::safe_package
      proc ::package {sub args} {
        if {$sub eq "require"} {
          set a $args
          if {[lindex $a 0] eq "-exact"} { set a [lrange $a 1 end] }
          set name [lindex $a 0]
          if {$name ni {slideui parselib tkstandin Tcl Tk}} {
            return -code error "package require $name: a --safe scene loads only slideview's own packages (slideui, parselib)"
          }
        }
        uplevel 1 [list ::slv::safe_package $sub {*}$args]
      }
    )TCL";
    if (Tcl_EvalEx(scene_interp_, kPackages, -1, TCL_EVAL_GLOBAL) != TCL_OK)
      diags_.warning({}, std::string("safe package wrapper: ") + Tcl_GetStringResult(scene_interp_));
    return;
  }
  for (const std::string& d : dirs)
    Tcl_EvalObjv(scene_interp_, 3,
                 std::array<Tcl_Obj*, 3>{Tcl_NewStringObj("lappend", -1),
                                         Tcl_NewStringObj("auto_path", -1),
                                         Tcl_NewStringObj(d.c_str(), -1)}.data(),
                 TCL_EVAL_GLOBAL);
  // `source X`: relative names are looked up beside the scene first; the legacy helper
  // files (SLIDEUI.tcl, ...) fall back to our own compatible versions.
  const char* script = R"TCL(
namespace eval ::slv {}
rename ::source ::slv::builtin_source
proc ::source {args} {
  set f [lindex $args end]
  if {[file pathtype $f] eq "relative" && ![file exists $f]} {
    set beside [file join $::slv_scene_dir $f]
    set ours [file join $::slv_lib_dir legacy [file tail $f]]
    if {$::slv_scene_dir ne "" && [file exists $beside]} {
      set f $beside
    } elseif {[file tail $f] in {SLIDEUI.tcl MATH.tcl MOVIE.tcl SLFCONSTS.tcl} && [file exists $ours]} {
      set f $ours
    }
  }
  uplevel 1 [list ::slv::builtin_source {*}[lrange $args 0 end-1] $f]
}
)TCL";
  if (Tcl_EvalEx(scene_interp_, script, -1, TCL_EVAL_GLOBAL) != TCL_OK)
    diags_.warning({}, std::string("source wrapper: ") + Tcl_GetStringResult(scene_interp_));
}

void Session::install_commands() {
  install_slide_command(*this);
  Tcl_Interp* target = scene_interp_;
  if (!options_.safe) Tcl_EvalEx(target, "rename ::exit ::slv::builtin_exit", -1, TCL_EVAL_GLOBAL);
  Tcl_CreateObjCommand(target, "::exit", ExitCmd, this, nullptr);
  Tcl_CreateObjCommand(target, "::slv::bgerror", BgErrorCmd, this, nullptr);
  Tcl_EvalEx(target, "interp bgerror {} ::slv::bgerror", -1, TCL_EVAL_GLOBAL);
}

void Session::setup_tk() {
  tk_loaded_ = false;
  const char* display = std::getenv("DISPLAY");
  if (options_.want_tk && !options_.safe && display && *display) {
    if (Tk_Init(scene_interp_) == TCL_OK) {
      tk_loaded_ = true;
    } else {
      diags_.warning({}, std::string("Tk could not start (") + Tcl_GetStringResult(scene_interp_) +
                             "); using inert stand-ins for Tk widgets");
    }
  }
  if (!tk_loaded_) source_lib("tkstandin/tkstandin.tcl", "Tk stand-ins");
  // Scales run their -command once when first displayed, as SLIDE's Tk did, with real
  // Tk and the stand-ins alike (display_scales below).
  source_lib("tkcompat/scale_display.tcl", "scale start-up rule");
  // Sizes and moves of the panel toplevels, for the viewer's window placement.
  if (tk_loaded_) source_lib("tkcompat/panel_layout.tcl", "panel placement");
  // The viewer's own Tk windows, never required to be shown (spec 11.5).
  const char* script =
      "foreach w {.slfWindow .slfWINDOW} {\n"
      "  if {[info commands toplevel] ne \"\" && ![winfo exists $w]} { toplevel $w; wm withdraw $w }\n"
      "}\n"
      "if {[info commands wm] ne \"\"} { catch {wm withdraw .} }\n";
  if (Tcl_EvalEx(scene_interp_, script, -1, TCL_EVAL_GLOBAL) != TCL_OK)
    diags_.warning({}, std::string("creating .slfWindow: ") + Tcl_GetStringResult(scene_interp_));
}

bool Session::source_lib(const std::string& relative, const std::string& what) {
  std::string path = (fs::path(lib_dir_) / relative).string();
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    diags_.warning({}, what + " not found at " + path);
    return false;
  }
  int code;
  if (options_.safe) {
    code = Tcl_EvalEx(master_, ("slvscene eval [list source " + list_of(master_, {path}) + "]").c_str(),
                      -1, TCL_EVAL_GLOBAL);
    // The child cannot read files: the parent feeds it the file's text.
    if (code != TCL_OK) {
      std::string feed = "set f [open " + list_of(master_, {path}) +
                         "]; set t [read $f]; close $f; slvscene eval $t";
      code = Tcl_EvalEx(master_, feed.c_str(), -1, TCL_EVAL_GLOBAL);
    }
  } else {
    Tcl_Obj* p = Tcl_NewStringObj(path.c_str(), -1);
    Tcl_IncrRefCount(p);
    code = Tcl_FSEvalFileEx(scene_interp_, p, "utf-8");
    Tcl_DecrRefCount(p);
  }
  if (code != TCL_OK)
    diags_.warning({}, what + " failed to load: " +
                           std::string(Tcl_GetStringResult(options_.safe ? master_ : scene_interp_)));
  return code == TCL_OK;
}

void Session::display_scales() {
  if (limit_exceeded()) return;
  TimeLimit limit(scene_interp_, options_.limits.events);
  const char* script =
      "if {[info commands ::slv::scales::startup] ne {}} { ::slv::scales::startup }";
  if (Tcl_EvalEx(scene_interp_, script, -1, TCL_EVAL_GLOBAL) != TCL_OK)
    report_error({}, "the scales' start-up commands");
}

void Session::request_exit(int code) {
  exit_requested_ = true;
  exit_code_ = code;
  if (host_) host_->request_exit(code);
}

void Session::report_error(SourceLoc loc, const std::string& what) {
  Tcl_Obj* opts = Tcl_GetReturnOptions(scene_interp_, TCL_ERROR);
  Tcl_IncrRefCount(opts);
  auto get = [&](const char* k) -> std::string {
    Tcl_Obj* key = Tcl_NewStringObj(k, -1);
    Tcl_IncrRefCount(key);
    Tcl_Obj* v = nullptr;
    Tcl_DictObjGet(scene_interp_, opts, key, &v);
    Tcl_DecrRefCount(key);
    return v ? Tcl_GetString(v) : "";
  };
  std::string code = get("-errorcode");
  std::string line = get("-errorline");
  std::string msg = Tcl_GetStringResult(scene_interp_);
  Tcl_DecrRefCount(opts);
  if (code.rfind("SLIDEVIEW EXIT", 0) == 0) return;  // `exit` unwinding, not an error
  if (loc.line > 0 && !line.empty()) {
    loc.line += std::atoi(line.c_str()) - 1;
    loc.col = 0;
  }
  if (options_.safe) {
    static const char* refused[] = {"\"exec\"", "\"open\"", "\"socket\"", "\"load\"", "\"cd\"",
                                    "\"exit\"", "permission denied"};
    for (const char* r : refused)
      if (msg.find(r) != std::string::npos) {
        msg += " (refused: --safe runs the scene's Tcl in a safe interpreter)";
        break;
      }
  }
  if (msg == "time limit exceeded")
    msg += limit_note(what == "tclinit" ? options_.limits.tclinit
                      : what == "tclupdate" ? options_.limits.tclupdate : options_.limits.events);
  if (!diags_.once(std::to_string(loc.file) + ":" + std::to_string(loc.line) + ":" + what + ":" + msg)) return;
  diags_.error(loc, "Tcl error in " + what + ": " + msg);
}

std::string tcl_text(const std::string& script) {
  // Scenes written on Windows or classic Mac OS end their lines with CR LF, CR or
  // (converted twice) CR CR LF. Tcl's `source` would translate them; Tcl_EvalEx does
  // not, and a backslash-CR would not continue a line. Every kind becomes one LF, as
  // the lexer counts it one line, so -errorline maps to the file line.
  return slf::normalize_line_ends(script);
}

void Session::stop_scene_scripts(int code) {
  if (!scripts_stopped_)
    diags_.warning({}, "the scene called exit " + std::to_string(code) +
                           ": with --safe its tclinit and tclupdate blocks stop, the viewer stays");
  scripts_stopped_ = true;
}

bool Session::run_block(const slf::TclBlock& block) {
  if (scripts_stopped_) return false;
  const char* kind = block.kind == slf::TclBlock::Kind::Init ? "tclinit" : "tclupdate";
  std::string text = tcl_text(block.script);
  const slf::TclBlock* outer = running_block_;
  running_block_ = &block;
  int code;
  {
    TimeLimit limit(scene_interp_, block.kind == slf::TclBlock::Kind::Init ? options_.limits.tclinit
                                                                             : options_.limits.tclupdate);
    // tclupdate blocks run every frame: only tclinit ones are watched.
    std::optional<BlockProgress> progress;
    if (block.kind == slf::TclBlock::Kind::Init)
      progress.emplace(std::string(kind) + " at " + diags_.format_location(block.loc), [this] { return created_; });
    code = Tcl_EvalEx(scene_interp_, text.c_str(), static_cast<int>(text.size()), TCL_EVAL_GLOBAL);
  }
  running_block_ = outer;
  if (code != TCL_OK) {
    report_error(block.loc, kind);
    return false;
  }
  return true;
}

SourceLoc Session::command_location() {
  if (!running_block_) return {};
  // `info frame 1` is the outermost frame: the block's top-level command, whose "line"
  // counts from the block's first line (as -errorline does, see report_error). The
  // interpreter's result is the caller's (a `slide` command's arguments are already
  // read), but it is saved and restored all the same.
  Tcl_Obj* saved = Tcl_GetObjResult(scene_interp_);
  Tcl_IncrRefCount(saved);
  SourceLoc loc{};
  if (Tcl_EvalEx(scene_interp_, "info frame 1", -1, 0) == TCL_OK) {
    Tcl_Obj* key = Tcl_NewStringObj("line", -1);
    Tcl_IncrRefCount(key);
    Tcl_Obj* v = nullptr;
    int line = 0;
    if (Tcl_DictObjGet(nullptr, Tcl_GetObjResult(scene_interp_), key, &v) == TCL_OK && v &&
        Tcl_GetIntFromObj(nullptr, v, &line) == TCL_OK && line > 0) {
      loc = running_block_->loc;
      loc.line += line - 1;
      loc.col = 0;
    }
    Tcl_DecrRefCount(key);
  }
  Tcl_SetObjResult(scene_interp_, saved);
  Tcl_DecrRefCount(saved);
  return loc;
}

bool Session::eval(const std::string& script, const std::string& what) {
  if (Tcl_EvalEx(scene_interp_, script.c_str(), static_cast<int>(script.size()), TCL_EVAL_GLOBAL) !=
      TCL_OK) {
    report_error({}, what);
    return false;
  }
  return true;
}

bool Session::eval_file(const std::string& path) {
  int code;
  if (options_.safe) {
    // The safe child cannot open files: read it here, run it there.
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      diags_.error({}, "cannot read script " + path);
      return false;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    code = Tcl_EvalEx(scene_interp_, text.c_str(), static_cast<int>(text.size()), TCL_EVAL_GLOBAL);
  } else {
    Tcl_Obj* p = Tcl_NewStringObj(path.c_str(), -1);
    Tcl_IncrRefCount(p);
    code = Tcl_FSEvalFileEx(scene_interp_, p, "utf-8");
    Tcl_DecrRefCount(p);
  }
  if (code != TCL_OK) {
    report_error({}, "script " + path);
    return false;
  }
  return true;
}

bool Session::set_var(const std::string& name, const std::string& value) {
  if (!Tcl_SetVar(scene_interp_, name.c_str(), value.c_str(), TCL_GLOBAL_ONLY | TCL_LEAVE_ERR_MSG)) {
    diags_.error({}, "--set " + name + ": " + Tcl_GetStringResult(scene_interp_));
    return false;
  }
  return true;
}

std::string Session::unknown_element(const std::string& name) const {
  const size_t open = name.find('(');
  if (open == std::string::npos || open == 0 || name.back() != ')') return "";
  const std::string arr = name.substr(0, open), elem = name.substr(open + 1, name.size() - open - 2);
  // `array names ARR`, as the words of one command (no quoting of the name needed).
  Tcl_Obj* words[] = {Tcl_NewStringObj("array", -1), Tcl_NewStringObj("names", -1), Tcl_NewStringObj(arr.c_str(), -1)};
  for (Tcl_Obj* w : words) Tcl_IncrRefCount(w);
  std::vector<std::string> have;
  if (Tcl_EvalObjv(scene_interp_, 3, words, TCL_EVAL_GLOBAL) == TCL_OK) {
    int n = 0;
    Tcl_Obj** items = nullptr;
    if (Tcl_ListObjGetElements(nullptr, Tcl_GetObjResult(scene_interp_), &n, &items) == TCL_OK)
      for (int i = 0; i < n; ++i) have.emplace_back(Tcl_GetString(items[i]));
  }
  for (Tcl_Obj* w : words) Tcl_DecrRefCount(w);
  Tcl_ResetResult(scene_interp_);
  if (have.empty()) return "the scene has no array '" + arr + "'";
  if (std::find(have.begin(), have.end(), elem) != have.end()) return "";
  std::sort(have.begin(), have.end());
  std::string list;
  for (size_t i = 0; i < have.size() && i < 16; ++i) list += (i ? ", " : "") + have[i];
  if (have.size() > 16) list += ", ...";
  return "'" + arr + "' has no element '" + elem + "' (it has " + list + ")";
}

std::map<std::string, std::string> Session::scene_variables() const {
  // One Tcl pass: the list {name value name value ...}; arrays by element.
  static const char* kScript = R"TCL(
    set ::slv__out {}
    foreach ::slv__v [info globals] {
      if {[string match SLF_* $::slv__v] || [string match tcl_* $::slv__v] || [string match tk_* $::slv__v] ||
          [string match auto_* $::slv__v] || [string match slv__* $::slv__v] ||
          $::slv__v in {env errorInfo errorCode argv argv0 argc}} continue
      if {[array exists ::$::slv__v]} {
        foreach ::slv__e [array names ::$::slv__v] {
          lappend ::slv__out "${::slv__v}($::slv__e)" [set ::${::slv__v}($::slv__e)]
        }
      } elseif {[info exists ::$::slv__v]} {
        lappend ::slv__out $::slv__v [set ::$::slv__v]
      }
    }
    set ::slv__r $::slv__out
    unset ::slv__out ::slv__v
    catch {unset ::slv__e}
    set ::slv__r
  )TCL";
  std::map<std::string, std::string> out;
  Tcl_Obj* saved = Tcl_GetObjResult(scene_interp_);
  Tcl_IncrRefCount(saved);
  if (Tcl_EvalEx(scene_interp_, kScript, -1, TCL_EVAL_GLOBAL) == TCL_OK) {
    Tcl_Obj* list = Tcl_GetObjResult(scene_interp_);
    int n = 0;
    Tcl_Obj** items = nullptr;
    if (Tcl_ListObjGetElements(nullptr, list, &n, &items) == TCL_OK)
      for (int i = 0; i + 1 < n; i += 2) out[Tcl_GetString(items[i])] = Tcl_GetString(items[i + 1]);
  }
  Tcl_UnsetVar(scene_interp_, "slv__r", TCL_GLOBAL_ONLY);
  Tcl_SetObjResult(scene_interp_, saved);
  Tcl_DecrRefCount(saved);
  return out;
}

bool Session::restore_var(const std::string& name, const std::string& value) {
  // Only where the new scene made the variable: a panel value of a control that is
  // gone is left out, and so is an array element the new panel does not have.
  const char* now = Tcl_GetVar(scene_interp_, name.c_str(), TCL_GLOBAL_ONLY);
  if (!now) return false;
  if (value == now) return true;
  return set_var(name, value);
}

bool Session::allowed_file(const std::string& path, bool write, std::string* resolved, std::string* why) {
  if (!options_.safe) {
    *resolved = path;
    return true;
  }
  if (!util::inside_folder(path, options_.scene_dir, resolved)) {
    *why = "'" + path + "' is outside the scene's folder (--safe " + (write ? "writes" : "reads") +
           " only there and below)";
    return false;
  }
  std::error_code ec;
  if (write && fs::exists(*resolved, ec) && !written_.count(*resolved)) {
    *why = "'" + path + "' exists and this run did not write it (--safe never replaces a file it did not make)";
    return false;
  }
  if (write) written_.insert(*resolved);
  return true;
}

void Session::defer(Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Tcl_Obj* cmd = Tcl_NewListObj(objc, objv);
  Tcl_IncrRefCount(cmd);
  deferred_.push_back({interp, cmd});
}

size_t Session::run_deferred() {
  size_t n = 0;
  // A kept command may keep more (it cannot: the scene is not busy now), or run a
  // script that defers nothing; take the list first so the loop ends either way.
  std::vector<Deferred> todo;
  todo.swap(deferred_);
  for (Deferred& d : todo) {
    if (!exit_requested_ && !limit_exceeded()) {
      TimeLimit limit(scene_interp_, options_.limits.events);
      if (Tcl_EvalObjEx(d.interp, d.command, TCL_EVAL_GLOBAL) != TCL_OK) {
        if (d.interp != scene_interp_) Tcl_TransferResult(d.interp, TCL_ERROR, scene_interp_);
        report_error({}, std::string("'") + Tcl_GetString(d.command) + "' (run after the evaluation it arrived during)");
      }
      ++n;
    }
    Tcl_DecrRefCount(d.command);
  }
  return n;
}

int Session::process_events(int max_events) {
  // Past a script's deadline every Tcl command fails at once, and each event's
  // callback would fail into the background-error handler, which fails too: no events
  // until the script has returned.
  if (limit_exceeded()) return 0;
  int n = 0;
  TimeLimit limit(scene_interp_, options_.limits.events);
  while (n < max_events && Tcl_DoOneEvent(TCL_DONT_WAIT | TCL_ALL_EVENTS)) ++n;
  return n;
}

}  // namespace slv::tcl
