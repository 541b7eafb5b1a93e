// One Tcl interpreter per scene: the SLF_ constants as globals, our Tcl packages on
// auto_path, Tk (or inert stand-ins when there is no display), the `slide` command,
// tclinit/tclupdate blocks, and error reporting with .slf locations.
//
// With --safe the scene's Tcl runs in a safe child interpreter (no exec, open, socket,
// file writes, load); the trusted parent only provides `source`/`package require` of
// our own libraries and files under the scene's folder.
#pragma once

#include <map>
#include <set>
#include <memory>
#include <string>
#include <vector>

#include <tcl.h>

#include "scene/scene.h"
#include "slf/ast.h"
#include "tcl/host.h"
#include "tcl/tcl_engine.h"
#include "tcl/time_limit.h"
#include "util/diagnostics.h"

namespace slv::tcl {

struct SessionOptions {
  bool safe = false;
  bool want_tk = true;       // try to load Tk (needs a display); else the stand-ins
  std::string scene_dir;     // folder of the main .slf file (for `source`, imports)
  std::string lib_dir;       // our tcl/lib; empty = the built-in default
  bool verbose = false;
  TclLimits limits;          // how long scene scripts may run (no hang on `while 1 {}`)
};

// A scene's Tcl text with every line end (CR LF, CR, CR CR LF) made LF, as Tcl's
// `source` would (slf/line_ends.h).
std::string tcl_text(const std::string& script);

class Session {
 public:
  // Call once per process, before any Session (Tcl_FindExecutable).
  static void init_process(const char* argv0);

  Session(scene::Scene& scene, Diagnostics& diags, Host* host, SessionOptions options);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // The interpreter scene scripts run in.
  Tcl_Interp* interp() const { return scene_interp_; }
  scene::ScriptEngine& engine() { return *engine_; }
  scene::Scene& scene() { return scene_; }
  Diagnostics& diags() { return diags_; }
  Host* host() const { return host_; }
  bool tk_loaded() const { return tk_loaded_; }
  bool tk_standin() const { return !tk_loaded_; }
  const SessionOptions& options() const { return options_; }

  // Runs a tclinit/tclupdate block; errors are reported with the block's location.
  bool run_block(const slf::TclBlock& block);
  // Runs arbitrary Tcl (--eval, --script); errors reported under `what`.
  bool eval(const std::string& script, const std::string& what);
  bool eval_file(const std::string& path);
  // Sets a global (`name` or `arr(elem)`), for --set.
  bool set_var(const std::string& name, const std::string& value);
  // For --set after tclinit: what is wrong with setting `arr(elem)` in this scene, or
  // "" when nothing is: the scene made no array `arr`, or `arr` has no element `elem`
  // (a typo such as oSubdivision(tpye); the message lists the elements it has).
  std::string unknown_element(const std::string& name) const;
  void set_time(double seconds, long frame);
  // The global variables the scene made (not the SLF_ constants, Tcl's or Tk's own),
  // scalars by name and arrays by element, `arr(elem)`, with their values: what a
  // reload compares and carries over.
  std::map<std::string, std::string> scene_variables() const;
  // Sets `name` (scalar or arr(elem)) to `value` if this scene has it; false if not.
  bool restore_var(const std::string& name, const std::string& value);

  // The moment the panels are first displayed (after the tclinit blocks and --set,
  // before --eval, --script and the first frame): every classic scale made so far runs
  // its -command once with its value appended, as in SLIDE's Tk 8.2-8.4; scales made
  // later do at the next idle time (tcl/lib/tkcompat/scale_display.tcl). Call once.
  void display_scales();

  // Processes pending Tk/Tcl events, at most `max_events` (bounded: a
  // self-rescheduling `after idle` would otherwise never return). Returns how many ran.
  int process_events(int max_events = 1000);

  // While a long evaluation pumps events (util/progress.h: the panels stay live), the
  // nodes are half evaluated: `slide` commands that change or export the scene are
  // kept, in order, and run when the evaluation is over (run_deferred); those that only
  // read (get, list, stats, implemented) run at once.
  void set_scene_busy(bool busy) { scene_busy_ = busy; }
  bool scene_busy() const { return scene_busy_; }
  void defer(Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]);
  // Runs the kept commands (errors reported like a Tk callback's); returns how many ran.
  size_t run_deferred();

  bool exit_requested() const { return exit_requested_; }
  int exit_code() const { return exit_code_; }
  void request_exit(int code);
  // `exit` in a --safe scene: one warning, and its tclinit/tclupdate blocks run no more.
  void stop_scene_scripts(int code);

  std::string lib_dir() const { return lib_dir_; }
  // --safe: whether a `slide` command may read (write = false) or write `path`: only
  // in the scene's folder and below, and a write never replaces a file this run did not
  // write itself. `resolved` gets the absolute path (relative ones from the scene's
  // folder); `why` the refusal. Without --safe everything is allowed as given.
  bool allowed_file(const std::string& path, bool write, std::string* resolved, std::string* why);

  // Statements `slide create` made (a long tclinit reports how far it is).
  void count_created() { ++created_; }

  // Reports the interpreter's current error (result + -errorline mapped into `loc`).
  void report_error(SourceLoc loc, const std::string& what);

  // Where the Tcl command running now was written, for the statements `slide create`
  // makes: the line, in the scene file, of the top-level command of the tclinit or
  // tclupdate block being run (the `slide create` itself, or the loop or proc call it
  // runs in). Unknown ({}) outside blocks (Tk callbacks, --eval).
  SourceLoc command_location();

  // The script running now has passed its time limit (tcl/time_limit.h): C++ loops that
  // run on its behalf (`slide frames N`) stop too, since Tcl itself checks its limits
  // only between Tcl commands.
  bool limit_exceeded() const { return Tcl_LimitExceeded(scene_interp_) != 0; }

 private:
  void define_constants();
  void setup_paths();
  void setup_tk();
  void install_commands();
  // Sources tcl/lib/RELATIVE into the scene's interpreter (through the parent with
  // --safe); a failure is a warning naming `what`.
  bool source_lib(const std::string& relative, const std::string& what);

  scene::Scene& scene_;
  Diagnostics& diags_;
  Host* host_;
  SessionOptions options_;
  Tcl_Interp* master_ = nullptr;
  Tcl_Interp* scene_interp_ = nullptr;
  std::unique_ptr<TclEngine> engine_;
  std::string lib_dir_;
  bool tk_loaded_ = false;
  bool exit_requested_ = false;
  int exit_code_ = 0;
  const slf::TclBlock* running_block_ = nullptr;  // set while run_block runs it
  bool scene_busy_ = false;
  size_t created_ = 0;
  bool scripts_stopped_ = false;
  std::set<std::string> written_;  // --safe: files this run wrote (it may write them again)
  struct Deferred {
    Tcl_Interp* interp;
    Tcl_Obj* command;  // a list: slide SUB ARGS..., one reference held
  };
  std::vector<Deferred> deferred_;
};

}  // namespace slv::tcl
