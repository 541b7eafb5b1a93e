#include "main/app.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "export/scene_export.h"
#include "main/display.h"
#include "main/mesh_scene.h"
#include "scene/print_check.h"
#include "scene/stats.h"
#include "slf/parser.h"
#include "util/frame_pattern.h"

namespace slv::app {

namespace fs = std::filesystem;

namespace {
std::string absolute(const std::string& p) {
  if (p.empty() || p == "-") return p;
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return ec ? p : a.lexically_normal().string();
}
}  // namespace

App::App(Options options) : options_(std::move(options)) {}

App::~App() {
  set_watch_.reset();  // its traces live in the session's interpreter
  display_.reset();
  session_.reset();
  scene_.reset();
}

void App::print_new_diagnostics() {
  // A broken file can produce hundreds of messages: the first kMaxPrinted are printed,
  // the rest counted once at the end (`--stats` and the overlay keep them all).
  constexpr size_t kMaxPrinted = 100;
  const auto& all = diags_.all();
  for (; printed_ < all.size(); ++printed_) {
    const Diagnostic& d = all[printed_];
    if (d.severity == Severity::Note && !options_.verbose) continue;
    if (shown_ < kMaxPrinted) std::fprintf(stderr, "%s\n", diags_.format(d).c_str());
    else ++held_back_;
    ++shown_;
  }
}

void App::print_held_back() {
  if (held_back_ == 0) return;
  std::fprintf(stderr, "slideview: ... and %zu more diagnostics (--stats FILE lists every one)\n", held_back_);
  held_back_ = 0;
}

bool App::load() {
  // Paths on the command line are relative to where slideview was started; the scene
  // then runs in its own folder, as SLIDE scenes expect (`source SLIDEUI.tcl`, STL files).
  if (options_.start_dir.empty()) {
    std::error_code cwd_ec;
    options_.start_dir = fs::current_path(cwd_ec).string();
  }
  options_.file = absolute(options_.file);
  options_.screenshot = absolute(options_.screenshot);
  if (options_.stats != "-") options_.stats = absolute(options_.stats);
  if (options_.stats == "-" && json_fd_ < 0) {
    std::fflush(stdout);
    json_fd_ = ::dup(STDOUT_FILENO);
    if (json_fd_ >= 0) ::dup2(STDERR_FILENO, STDOUT_FILENO);
  }
  for (auto& [node, file] : options_.exports) file = absolute(file);
  for (auto& s : options_.scripts) s = absolute(s);
  std::error_code ec;
  if (!fs::is_regular_file(options_.file, ec)) {
    std::fprintf(stderr, "slideview: cannot open '%s': %s\n", options_.file.c_str(),
                 fs::exists(options_.file, ec) ? "not a regular file" : "no such file");
    return false;
  }
  const std::string dir = fs::path(options_.file).parent_path().string();
  if (!dir.empty() && ::chdir(dir.c_str()) != 0)
    std::fprintf(stderr, "slideview: warning: cannot change to '%s'\n", dir.c_str());

  if (options_.width > 0 && options_.height > 0) {
    frame_options_.default_width = options_.width;
    frame_options_.default_height = options_.height;
  }
  const int first_file = files_.count();
  file_ = parse_scene(diags_);
  watch_sources(first_file);
  start_scene();
  return true;
}

slf::SceneFile App::parse_scene(Diagnostics& diags) {
  // A mesh file (slideview model.obj) is viewed as a generated scene (main/mesh_scene.h):
  // the mesh under a subdivision node and its slideui panel, not parsed as SLIDE text.
  // It is read here, so that a reload of a broken file keeps the last good scene; a
  // broken file leaves an empty scene and its located errors.
  mesh_.reset();
  if (is_mesh_file(options_.file)) {
    auto soup = std::make_unique<qe::PolygonSoup>();
    const bool read = read_mesh_file(options_.file, *soup, files_, diags);
    if (read) mesh_ = std::move(soup);
    return parse_mesh_scene(options_.file, read, files_, diags);
  }
  slf::ParseLimits limits;
  if (options_.safe) limits.confine_to = fs::path(options_.file).parent_path().string();
  return slf::parse_file(options_.file, files_, diags, limits);
}

void App::start_scene() {
  const std::string dir = fs::path(options_.file).parent_path().string();
  set_watch_.reset();  // its traces are in the session about to be replaced
  scene_ = std::make_unique<scene::Scene>(diags_);
  if (mesh_) import_mesh(*scene_, std::move(*mesh_));
  mesh_.reset();
  scene_->add_file(file_);

  tcl::SessionOptions so;
  so.safe = options_.safe;
  so.scene_dir = dir;
  so.verbose = options_.verbose;
  so.want_tk = true;
  session_ = std::make_unique<tcl::Session>(*scene_, diags_, this, so);
  if (options_.verbose && session_->tk_standin())
    std::fprintf(stderr, "slideview: no display for Tk: widgets are inert stand-ins\n");

  // Spec 5.1 / 11.5: every tclinit block once, in file order, after the whole file was
  // read; then the %{ }% macros; names resolve after that.
  // --set of a plain variable also goes in before tclinit, so a scene that reads it once
  // there (`if {![info exists iPoints]} {set iPoints 20}`) takes it; every --set goes in
  // again after tclinit, where the panels' arrays exist (and traces fire).
  for (const auto& [name, value] : options_.sets)
    if (name.find('(') == std::string::npos) session_->set_var(name, value);
  for (const auto& [name, value] : options_.defines) session_->set_var(name, value);
  // Who reads the --set variables, from tclinit on (tcl/set_watch.h); reported after
  // the first frame (of the first load: a reload does not say it again).
  if (frames_run_ == 0) {
    set_watch_ = std::make_unique<tcl::SetWatch>(session_->interp());
    for (const auto& [name, value] : options_.sets) set_watch_->watch(name, value);
  }
  for (const slf::TclBlock& b : file_.tcl_blocks)
    if (b.kind == slf::TclBlock::Kind::Init && !session_->exit_requested()) session_->run_block(b);
  if (set_watch_) set_watch_->applied();
  for (const auto& [name, value] : options_.sets) {
    const std::string problem = session_->unknown_element(name);
    if (!problem.empty()) {
      const std::string hint = set_watch_ && set_watch_->read_first_by_init(name)
                                   ? "; a tclinit read it before --set applies: use --define " + name + "=" + value
                                   : "";
      diags_.warning({}, "--set " + name + ": " + problem + hint + "; set anyway");
      if (set_watch_) set_watch_->forget(name);  // one warning for a typo is enough
    }
    session_->set_var(name, value);
  }
  // The scene's own values, before a reload puts back what the user had changed in the
  // panels of the scene before (where the variable still exists): the changes are
  // what differs from these at the next reload, so they keep being carried.
  if (set_watch_) set_watch_->pause(true);  // the viewer's copy is no read by the scene
  as_loaded_ = session_->scene_variables();
  if (set_watch_) set_watch_->pause(false);
  for (const auto& [name, value] : carried_over_) session_->restore_var(name, value);
  carried_over_.clear();
  // The panels come up now (SLIDE's Tk ran each scale's -command as it was first
  // displayed): after --set, so a scale set from the command line shows the same
  // state as its picture, and before --eval and the first frame.
  if (!session_->exit_requested()) session_->display_scales();
  for (const std::string& e : options_.evals) session_->eval(e, "--eval");
  scene_->compile_scripts(session_->engine());

  // Anything reading the clock needs frames even when nobody touches the scene.
  time_dependent_ = false;
  for (const slf::TclBlock& b : file_.tcl_blocks)
    if (b.kind == slf::TclBlock::Kind::Update) time_dependent_ = true;
  print_new_diagnostics();
}

void App::watch_sources(int first_file) {
  watched_.clear();
  for (int f = first_file; f < files_.count(); ++f) watched_.push_back({files_.path(f), stamp_of(files_.path(f))});
}

App::FileStamp App::stamp_of(const std::string& path) {
  std::error_code ec;
  FileStamp st;
  st.time = fs::last_write_time(path, ec);
  if (ec) return {};
  st.size = fs::file_size(path, ec);
  st.exists = !ec;
  return st;
}

bool App::sources_changed() const {
  for (const Watched& w : watched_)
    if (stamp_of(w.path) != w.stamp) return true;
  return false;
}

bool App::reload() {
  // Parse first, on the side: a file that does not parse (an editor's half-saved
  // state, a typo) leaves the scene on screen as it was, and says why.
  const int first_file = files_.count();
  Diagnostics trial(&files_);
  slf::SceneFile next = parse_scene(trial);
  watch_sources(first_file);
  if (trial.has_errors()) {
    SourceLoc file_loc;
    file_loc.file = first_file;
    diags_.error(file_loc, "reload: " + std::to_string(trial.error_count()) +
                               " error(s) in the edited file; the last good scene stays on screen");
    std::string first;
    for (const Diagnostic& d : trial.all())
      if (d.severity == Severity::Error) {
        if (first.empty()) {  // short: the file's name, not its path
          first = d.loc.file >= 0 ? fs::path(files_.path(d.loc.file)).filename().string() : std::string("?");
          if (d.loc.line > 0) first += ":" + std::to_string(d.loc.line) + ":" + std::to_string(d.loc.col);
          first += ": " + d.message;
        }
        diags_.add(d);
      }
    // Shown over the picture until a reload succeeds.
    reload_problem_ = fs::path(options_.file).filename().string() + " has " + std::to_string(trial.error_count()) +
                      " error(s); the last good scene stays (F1: diagnostics)\n" + first;
    print_new_diagnostics();
    return false;
  }
  // What the user changed since the scene was loaded (panel values, --eval'd state).
  const auto now = session_->scene_variables();
  carried_over_.clear();
  for (const auto& [name, value] : now) {
    auto it = as_loaded_.find(name);
    if (it != as_loaded_.end() && it->second != value) carried_over_.emplace_back(name, value);
  }
  // Frames point into the old scene's nodes: drop them before the nodes go. The old
  // interpreter takes its Tk panels with it.
  frame_ = scene::Frame{};
  set_watch_.reset();  // its traces are in the old interpreter
  session_.reset();
  scene_.reset();
  diags_ = Diagnostics(&files_);
  printed_ = shown_ = held_back_ = 0;
  for (const Diagnostic& d : trial.all()) diags_.add(d);
  file_ = std::move(next);
  reload_problem_.clear();
  std::fprintf(stderr, "slideview: reloaded %s (%zu panel value(s) kept)\n", options_.file.c_str(),
               carried_over_.size());
  start_scene();
  restart_time();
  return true;
}

size_t App::step() {
  auto t0 = std::chrono::steady_clock::now();
  session_->set_time(time_, frame_no_);
  for (const slf::TclBlock& b : file_.tcl_blocks)
    if (b.kind == slf::TclBlock::Kind::Update) session_->run_block(b);
  size_t changed = scene_->evaluate(session_->engine());
  refresh_watched();
  // `slide` commands a panel ran during a long evaluation waited for its end.
  if (session_->run_deferred() > 0) {
    changed += scene_->evaluate(session_->engine());
    refresh_watched();
  }
  scene_->build_frame(frame_, frame_options_);
  ++frame_no_;
  ++frames_run_;
  if (set_watch_) {  // the first frame has read what it reads
    for (const std::string& w : set_watch_->unread()) diags_.warning({}, w);
    set_watch_.reset();
  }
  total_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  print_new_diagnostics();
  return changed;
}

void App::refresh_watched() {
  {
    progress::Watch watch(this);
    scene_->refresh();
  }
  if (progress_line_) {
    if (isatty(2)) std::fprintf(stderr, scene_->refresh_cancelled() ? " cancelled\n" : " done\n");
    progress_line_ = false;
  }
  if (display_) display_->end_progress();
}

bool App::on_progress(const progress::Report& r) {
  print_new_diagnostics();  // a warning said before a slow stage began
  // On a terminal the line is redrawn in place; into a file or pipe, once a second.
  using Clock = std::chrono::steady_clock;
  const auto now = Clock::now();
  const bool print_now = now - last_progress_print_ >= (isatty(2) ? std::chrono::milliseconds(200)
                                                                   : std::chrono::milliseconds(1000));
  if (options_.verbose && print_now) {
    last_progress_print_ = now;
    std::string line = r.subject.empty() ? "evaluating" : r.subject;
    if (!r.stage.empty()) line += ": " + r.stage;
    char tail[64];
    if (r.fraction >= 0) std::snprintf(tail, sizeof tail, " %3.0f%% (%.1f s)", 100.0 * r.fraction, r.seconds);
    else std::snprintf(tail, sizeof tail, " (%.1f s)", r.seconds);
    std::fprintf(stderr, isatty(2) ? "\rslideview: %s%s" : "slideview: %s%s\n", line.c_str(), tail);
    progress_line_ = true;
  }
  if (!display_) return true;
  bool go = display_->show_progress(r);
  // The panels stay live: their clicks and drags register now, and what they ask of
  // the scene (a `slide` command) runs when this evaluation is over.
  session_->set_scene_busy(true);
  session_->process_events(200);
  session_->set_scene_busy(false);
  return go && !exit_requested_ && !session_->exit_requested();
}

bool App::screenshot(const std::string& path, std::string* error) {
  if (!display_) {
    *error = "no renderer (--check runs have none)";
    return false;
  }
  if (frames_run_ == 0) step();
  catch_up();
  return display_->screenshot(frame_, output_path(path), error);
}

void App::catch_up() {
  // Whatever a script changed since the last frame, evaluated and flattened (no
  // tclupdate, no frame counted): screenshots and exports of "now".
  scene_->evaluate(session_->engine());
  refresh_watched();
  scene_->build_frame(frame_, frame_options_);
}

std::string App::output_path(const std::string& path) const {
  // The process runs in the scene's folder; a relative name means the folder the user
  // started slideview in, as every other path on its command line does.
  fs::path p(path);
  if (p.is_relative() && !options_.start_dir.empty()) p = fs::path(options_.start_dir) / p;
  return p.lexically_normal().string();
}

bool App::write_frame_rib(std::string* written, std::string* error) {
  // The frame as last drawn, not re-evaluated: the movie helper calls this from a
  // tclupdate block, in the update after the one that set the state it records.
  if (frames_run_ == 0) catch_up();  // nothing drawn yet (a script before the first frame)
  // <scene>-NNNN.rib in the folder slideview was started from, NNNN counting the RIB
  // files of this run (the movie panel writes one per frame; a renderer then makes
  // <scene>-NNNN.tif).
  char num[32];
  std::snprintf(num, sizeof num, "-%04d", ++ribs_written_);
  const std::string name = fs::path(options_.file).stem().string() + num + ".rib";
  std::string path = output_path(name);
  // --safe: the scene's folder, never over a file this run did not write.
  if (options_.safe && !session_->allowed_file(name, true, &path, error)) return false;
  if (!write_scene_file(path, error)) return false;
  *written = path;
  return true;
}

bool App::export_scene(const std::string& path, std::string* error) {
  if (frames_run_ == 0) step();
  catch_up();  // as the screenshot
  return write_scene_file(absolute(path), error);
}

bool App::write_scene_file(const std::string& path, std::string* error) {
  exporter::SceneExportOptions o;
  o.width = options_.width;  // 0: the window statement's size, as the headless screenshot
  o.height = options_.height;
  o.title = fs::path(options_.file).filename().string();
  o.scene = scene_.get();
  std::string note;
  const scene::Frame seen = display_ ? display_->as_seen(frame_) : frame_;  // with the trackball
  if (!exporter::export_scene(seen, path, o, error, &note)) return false;
  if (!note.empty()) std::fprintf(stderr, "slideview: note: %s\n", note.c_str());
  if (options_.verbose) std::fprintf(stderr, "slideview: wrote %s\n", path.c_str());
  return true;
}

bool App::run_frames(int n, std::string* error) {
  if (nested_frames_ > 8) {
    *error = "slide frames called recursively too deeply";
    return false;
  }
  ++nested_frames_;
  for (int i = 0; i < n && !exit_requested_; ++i) {
    if (session_->limit_exceeded()) {
      *error = "stopped after " + std::to_string(i) + " of " + std::to_string(n) +
               " frames: the calling script ran past its time limit";
      --nested_frames_;
      return false;
    }
    step();
    time_ += options_.dt;
    if (display_) {
      std::string err;
      if (!display_->draw(frame_, &err)) {
        *error = err;
        --nested_frames_;
        return false;
      }
    }
    session_->process_events();
  }
  --nested_frames_;
  return true;
}

void App::request_exit(int code) {
  exit_requested_ = true;
  exit_code_ = code;
}

// The outputs named with a frame pattern (util/frame_pattern.h), for the frame just
// stepped: numbered by its SLF_FRAME.
bool App::write_frame_outputs() {
  bool ok = true;
  std::string error;
  FramePattern p;
  const long n = frame_no_ - 1;
  if (display_ && !options_.screenshot.empty() && parse_frame_pattern(options_.screenshot, &p, &error) &&
      p.is_pattern) {
    const std::string file = frame_file_name(p, options_.screenshot, n);
    if (!display_->screenshot(frame_, file, &error)) {
      std::fprintf(stderr, "slideview: screenshot: %s\n", error.c_str());
      ok = false;
    }
  }
  for (const std::string& name : options_.export_scenes)
    if (parse_frame_pattern(name, &p, &error) && p.is_pattern &&
        !write_scene_file(frame_file_name(p, name, n), &error)) {
      std::fprintf(stderr, "slideview: --export-scene: %s\n", error.c_str());
      ok = false;
    }
  return ok;
}

bool App::write_outputs() {
  bool ok = true;
  std::string error;
  FramePattern pattern;
  auto patterned = [&](const std::string& name) { return parse_frame_pattern(name, &pattern, &error) && pattern.is_pattern; };
  if (!options_.screenshot.empty() && !patterned(options_.screenshot)) {
    if (!display_->screenshot(frame_, options_.screenshot, &error)) {
      std::fprintf(stderr, "slideview: screenshot: %s\n", error.c_str());
      ok = false;
    } else if (options_.verbose) {
      std::fprintf(stderr, "slideview: wrote %s\n", options_.screenshot.c_str());
    }
  }
  for (const auto& [node, file] : options_.exports) {
    if (!scene::export_node(*scene_, node, file, &error)) {
      std::fprintf(stderr, "slideview: --export %s: %s\n", node.c_str(), error.c_str());
      ok = false;
    }
  }
  for (const std::string& file : options_.export_scenes)
    if (!patterned(file) && !write_scene_file(file, &error)) {
      std::fprintf(stderr, "slideview: --export-scene: %s\n", error.c_str());
      ok = false;
    }
  print_new_diagnostics();
  if (!options_.stats.empty()) {
    scene::RunInfo run;
    run.frames = frames_run_;
    run.frame_ms = mean_frame_ms();
    std::string json = scene::stats_json(*scene_, diags_, run);
    if (options_.stats == "-") {
      std::fflush(stdout);
      if (json_fd_ >= 0) {
        for (size_t at = 0; at < json.size();) {
          const ssize_t w = ::write(json_fd_, json.data() + at, json.size() - at);
          if (w <= 0) break;
          at += static_cast<size_t>(w);
        }
      } else {
        std::fwrite(json.data(), 1, json.size(), stdout);
      }
    } else {
      std::ofstream out(options_.stats, std::ios::binary);
      out << json;
      if (!out) {
        std::fprintf(stderr, "slideview: cannot write %s\n", options_.stats.c_str());
        ok = false;
      }
    }
  }
  return ok;
}

int App::finish(int status) {
  print_new_diagnostics();
  print_held_back();
  if (exit_requested_ && exit_code_ != 0) return exit_code_;
  if (status != 0) return status;
  return diags_.has_errors() ? 1 : 0;
}

int App::run_headless() {
  std::string error;
  if (!options_.check) {
    display_ = make_headless_display(options_.gl, options_.width, options_.height, options_.verbose, &error);
    if (!display_) {
      std::fprintf(stderr, "slideview: cannot create a headless %s context: %s\n", options_.gl.c_str(),
                   error.c_str());
      return finish(1);
    }
    display_->render_toggles().boundary = options_.boundary;
  }
  for (const std::string& s : options_.scripts) {
    if (exit_requested_) break;
    session_->eval_file(s);
    print_new_diagnostics();
  }
  if (options_.check) {
    step();
    options_.screenshot.clear();  // --check never renders
    bool printable = true;
    if (options_.print_check) {
      const std::vector<scene::PrintReport> reports = scene::print_check_frame(*scene_, frame_);
      for (const scene::PrintReport& r : reports) {
        std::printf("%s\n", r.line().c_str());
        printable = printable && r.printable;
      }
      if (reports.empty()) {
        std::printf("print check: the scene draws no mesh\n");
        printable = false;
      }
      std::fflush(stdout);
    }
    const bool frame_ok = write_frame_outputs();
    const int status = finish(write_outputs() && frame_ok ? 0 : 1);
    return status != 0 ? status : (printable ? 0 : 1);
  }
  long n = options_.frames;
  bool progress = n > 50 && isatty(2);
  bool ok = true;
  for (long i = 0; i < n && !exit_requested_; ++i) {
    step();
    session_->process_events();
    if (!write_frame_outputs()) {  // stop at the first frame that cannot be written
      ok = false;
      break;
    }
    time_ += options_.dt;
    if (progress && (i % 10 == 0 || i + 1 == n))
      std::fprintf(stderr, "\rslideview: frame %ld/%ld", i + 1, n);
  }
  if (progress) std::fprintf(stderr, "\n");
  if (frames_run_ == 0) {
    step();
    ok = write_frame_outputs() && ok;
  }
  ok = write_outputs() && ok;
  return finish(ok ? 0 : 1);
}

int App::run() {
  if (options_.headless || options_.check || !options_.stats.empty() || !options_.exports.empty() ||
      !options_.export_scenes.empty())
    return run_headless();
  return run_windowed();
}

}  // namespace slv::app
