// One run of slideview: load the scene (parse, tclinit, macros, --set/--eval/--script),
// then run frames headless or in windows. The frame step is shared:
//   SLF_TIME/SLF_FRAME -> tclupdate blocks -> dynamic values -> refresh dirty nodes
//   -> flatten to a draw list -> draw.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>
#include <vector>
#include <string>

#include "main/cli.h"
#include "scene/draw_list.h"
#include "scene/scene.h"
#include "slf/ast.h"
#include "tcl/host.h"
#include "tcl/session.h"
#include "tcl/set_watch.h"
#include "util/diagnostics.h"
#include "util/progress.h"

namespace slv::app {

class Display;  // where frames are drawn: headless context or GLFW windows

class App : public tcl::Host, public progress::Listener {
 public:
  explicit App(Options options);
  ~App() override;

  // Parses and initialises; false if the scene could not be read at all.
  bool load();
  int run();  // returns the exit status

  // tcl::Host
  bool screenshot(const std::string& path, std::string* error) override;
  std::string output_path(const std::string& path) const override;
  bool run_frames(int n, std::string* error) override;
  bool write_frame_rib(std::string* written, std::string* error) override;
  bool export_scene(const std::string& path, std::string* error) override;
  void request_exit(int code) override;

  // progress::Listener: a long evaluation is running (shown after a quarter second):
  // the windows show it and stay live, the panels too, and Esc cancels it.
  bool on_progress(const progress::Report& r) override;

  // Reads the scene file again (Ctrl+R, or a change on disk): the camera stays, and
  // so do the panel values the user changed that exist in the new scene; a file that
  // no longer parses keeps the last good scene (its errors reported). false then.
  bool reload();
  // The .slf file, or one it includes, changed on disk since it was last read.
  bool sources_changed() const;
  // Why the last reload kept the old scene (its first error), "" after a good one.
  const std::string& reload_problem() const { return reload_problem_; }

  // The frame step (no drawing). Returns how many dynamic values changed.
  size_t step();
  const scene::Frame& frame() const { return frame_; }
  scene::Scene& scene() { return *scene_; }
  tcl::Session& session() { return *session_; }
  Diagnostics& diags() { return diags_; }
  const Options& options() const { return options_; }
  bool exit_requested() const { return exit_requested_; }
  double time() const { return time_; }
  long frame_number() const { return frame_no_; }
  void restart_time() { time_ = 0.0; frame_no_ = 0; }
  void set_time(double t) { time_ = t; }
  bool time_dependent() const { return time_dependent_; }
  void print_new_diagnostics();
  void print_held_back();  // "... and N more", once, at the end
  double mean_frame_ms() const { return frames_run_ ? total_ms_ / double(frames_run_) : 0.0; }

 private:
  // With --stats -: the real standard output, kept for the JSON; fd 1 then goes to
  // stderr, so whatever the scene prints (Tcl `puts`, "reading stl file") cannot break it.
  int json_fd_ = -1;
  std::string launch_dir_;
  int ribs_written_ = 0;  // slfwin handleWriteRIB's file counter  // where slideview was started (before it moved to the scene's folder)
  slf::SceneFile parse_scene(Diagnostics& diags);
  // Makes the scene and its Tcl session from file_: tclinit, --set, panels, --eval.
  void start_scene();
  struct FileStamp {
    std::filesystem::file_time_type time{};
    uintmax_t size = 0;
    bool exists = false;
    bool operator!=(const FileStamp& o) const { return time != o.time || size != o.size || exists != o.exists; }
  };
  struct Watched {
    std::string path;
    FileStamp stamp;
  };
  static FileStamp stamp_of(const std::string& path);
  void watch_sources(int first_file);  // the files read since files_ index first_file
  std::vector<Watched> watched_;
  std::string reload_problem_;
  std::map<std::string, std::string> as_loaded_;  // scene variables after the last (re)load
  std::vector<std::pair<std::string, std::string>> carried_over_;  // for the next start_scene
  // Scene::refresh with this App watching its progress.
  void refresh_watched();
  // Evaluates and flattens what scripts changed since the last frame.
  void catch_up();
  int run_headless();
  int run_windowed();
  int finish(int status);
  bool write_outputs();        // after the last frame (names without a frame pattern)
  bool write_frame_outputs();  // after each frame: the names with one (-o, --export-scene)
  bool write_scene_file(const std::string& path, std::string* error);  // frame_ -> path

  Options options_;
  SourceFiles files_;
  Diagnostics diags_{&files_};
  slf::SceneFile file_;
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<tcl::Session> session_;
  std::unique_ptr<Display> display_;
  std::unique_ptr<tcl::SetWatch> set_watch_;  // until the first frame ran
  std::unique_ptr<qe::PolygonSoup> mesh_;      // a mesh file read by parse_scene, for start_scene
  scene::Frame frame_;
  scene::FrameOptions frame_options_;
  double time_ = 0.0;
  long frame_no_ = 0;
  long frames_run_ = 0;
  double total_ms_ = 0.0;
  size_t printed_ = 0;
  size_t shown_ = 0, held_back_ = 0;  // diagnostics printed, and those past the cap
  bool exit_requested_ = false;
  int exit_code_ = 0;
  bool time_dependent_ = false;
  int nested_frames_ = 0;
  bool progress_line_ = false;
  std::chrono::steady_clock::time_point last_progress_print_{};  // -v: a "\r..." progress line is on stderr
};

}  // namespace slv::app
