// One run of slideview: load the scene (parse, tclinit, macros, --set/--eval/--script),
// then run frames headless or in windows. The frame step is shared:
//   SLF_TIME/SLF_FRAME -> tclupdate blocks -> dynamic values -> refresh dirty nodes
//   -> flatten to a draw list -> draw.
#pragma once

#include <memory>
#include <string>

#include "main/cli.h"
#include "scene/draw_list.h"
#include "scene/scene.h"
#include "slf/ast.h"
#include "tcl/host.h"
#include "tcl/session.h"
#include "tcl/set_watch.h"
#include "util/diagnostics.h"

namespace slv::app {

class Display;  // where frames are drawn: headless context or GLFW windows

class App : public tcl::Host {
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
  void request_exit(int code) override;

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
  int run_headless();
  int run_windowed();
  int finish(int status);
  bool write_outputs();

  Options options_;
  SourceFiles files_;
  Diagnostics diags_{&files_};
  slf::SceneFile file_;
  std::unique_ptr<scene::Scene> scene_;
  std::unique_ptr<tcl::Session> session_;
  std::unique_ptr<Display> display_;
  std::unique_ptr<tcl::SetWatch> set_watch_;  // until the first frame ran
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
};

}  // namespace slv::app
