// Reading the current framebuffer back to memory (screenshots, golden tests).
#pragma once

#include <cstdint>
#include <vector>

namespace slv::context {

// RGBA8 pixels of the current read framebuffer's lower-left w x h, rows top-down
// (GL's are bottom-up). Empty if w or h is not positive.
std::vector<uint8_t> read_rgba(int w, int h);

}  // namespace slv::context
