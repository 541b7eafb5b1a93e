// Texture bitmaps by file. Each file is read once per process: several surfaces on one
// file, or a surface that a tclupdate re-makes every frame, share the pixels. A file
// that changed on disk since (size or modification time) is read again.
#pragma once

#include <memory>
#include <string>

#include "io/image.h"

namespace slv::scene {

// The pixels of `path`, or null with the reason in *error.
std::shared_ptr<const io::Image> texture_image(const std::string& path, std::string* error);

// Where a file named in a statement is: an absolute path as it is; a relative one
// beside the file the statement was read from when it exists there, else relative to
// the working directory (the scene's folder: the viewer runs there).
std::string resolve_beside(const std::string& name, const std::string& statement_file);

}  // namespace slv::scene
