// What the Tcl side asks of the program that hosts it (the slideview app): things
// that need a GL context or the main loop. tcl/ never includes app/ headers.
#pragma once

#include <string>

namespace slv::tcl {

class Host {
 public:
  virtual ~Host() = default;
  // `slide screenshot FILE`: writes the next drawn frame of the first window to PNG.
  // `path` is as the script wrote it; the host resolves a relative one (output_path).
  virtual bool screenshot(const std::string& path, std::string* error) = 0;
  // Where a relative output path of a script goes (slideview: the folder it was started
  // in, not the scene's folder it runs in), made absolute; the messages name this.
  virtual std::string output_path(const std::string& path) const { return path; }
  // `slide frames N`: runs N frames of the main loop, then returns to the script.
  virtual bool run_frames(int n, std::string* error) = 0;
  // `slfwin handleWriteRIB` (the movie panel's WriteRib): writes the current frame as
  // RenderMan RIB to a numbered file and says which.
  virtual bool write_frame_rib(std::string* written, std::string* error) = 0;
  // `slide export-scene FILE`: writes what the first window shows (.pov .glb .obj .stl).
  virtual bool export_scene(const std::string& path, std::string* error) {
    (void)path;
    *error = "this program cannot export scenes";
    return false;
  }
  // `exit` from Tcl: the viewer should stop after the current frame.
  virtual void request_exit(int code) = 0;
};

}  // namespace slv::tcl
