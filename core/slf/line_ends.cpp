#include "slf/line_ends.h"

namespace slv::slf {

std::size_t line_end_length(std::string_view text, std::size_t pos) {
  if (pos >= text.size()) return 0;
  if (text[pos] == '\n') return 1;
  if (text[pos] != '\r') return 0;
  if (pos + 1 < text.size() && text[pos + 1] == '\n') return 2;
  if (pos + 2 < text.size() && text[pos + 1] == '\r' && text[pos + 2] == '\n') return 3;
  return 1;
}

std::string normalize_line_ends(std::string_view text) {
  if (text.find('\r') == std::string_view::npos) return std::string(text);
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    std::size_t n = line_end_length(text, i);
    if (n == 0) {
      out += text[i++];
    } else {
      out += '\n';
      i += n;
    }
  }
  return out;
}

}  // namespace slv::slf
