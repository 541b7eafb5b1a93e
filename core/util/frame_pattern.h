// One file per frame: an output name with a printf-style integer conversion (%d,
// %4d, %04d) is a pattern, the frame's number put in its place ("shot-%04d.png" ->
// shot-0000.png, shot-0001.png, ...); in a pattern %% is a percent sign. A name
// without such a conversion is one file, taken as it is.
#pragma once

#include <string>

namespace slv {

struct FramePattern {
  bool is_pattern = false;
  std::string before, after;  // around the conversion, %% already made %
  int width = 0;              // the minimum number of digits
  bool zero_pad = false;
};

// false with *error for a name with two conversions or a % that is neither %% nor
// one of the forms above (in a name that has a conversion).
bool parse_frame_pattern(const std::string& name, FramePattern* out, std::string* error);
// The name of frame `n` (the pattern's text, or the name itself when it is none).
std::string frame_file_name(const FramePattern& p, const std::string& name, long n);

}  // namespace slv
