#include "util/frame_pattern.h"

#include <cctype>
#include <string>

namespace slv {

namespace {

// At name[i] == '%': the length of a %[0][width]d conversion there, 0 if it is none.
size_t conversion_at(const std::string& name, size_t i, int* width, bool* zero) {
  size_t j = i + 1;
  *zero = j < name.size() && name[j] == '0';
  if (*zero) ++j;
  size_t digits = j;
  while (j < name.size() && std::isdigit(static_cast<unsigned char>(name[j]))) ++j;
  if (j >= name.size() || name[j] != 'd' || j - digits > 2) return 0;
  *width = j > digits ? std::stoi(name.substr(digits, j - digits)) : 0;
  return j + 1 - i;
}

}  // namespace

bool parse_frame_pattern(const std::string& name, FramePattern* out, std::string* error) {
  FramePattern p;
  std::string text;
  bool any_other = false;
  for (size_t i = 0; i < name.size();) {
    if (name[i] != '%') {
      text += name[i++];
      continue;
    }
    if (i + 1 < name.size() && name[i + 1] == '%') {
      text += '%';
      i += 2;
      continue;
    }
    int width = 0;
    bool zero = false;
    const size_t len = conversion_at(name, i, &width, &zero);
    if (len == 0) {
      any_other = true;
      text += name[i++];
      continue;
    }
    if (p.is_pattern) {
      *error = "'" + name + "' has two frame-number conversions; one file per frame takes one (%d, %4d, %04d)";
      return false;
    }
    p.is_pattern = true;
    p.before = text;
    text.clear();
    p.width = width;
    p.zero_pad = zero;
    i += len;
  }
  if (!p.is_pattern) {
    *out = FramePattern{};
    return true;
  }
  if (any_other) {
    *error = "'" + name + "': a % that is not the frame number (%d, %4d, %04d) or %% in a frame pattern";
    return false;
  }
  p.after = text;
  *out = p;
  return true;
}

std::string frame_file_name(const FramePattern& p, const std::string& name, long n) {
  if (!p.is_pattern) return name;
  std::string digits = std::to_string(n);  // frames count from 0
  if (digits.size() < static_cast<size_t>(p.width))
    digits.insert(0, static_cast<size_t>(p.width) - digits.size(), p.zero_pad ? '0' : ' ');
  return p.before + digits + p.after;
}

}  // namespace slv
