// Internal helpers of the readers and writers: a line/token scanner over a buffer
// and shortest round-trip number formatting.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

namespace slv::io::detail {

inline void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
// Shortest form that reads back as the same float (sharpness values are floats).
inline void append_number(std::string& out, float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}
inline void append_number(std::string& out, int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

inline bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Splits a buffer into lines and a line into whitespace-separated tokens.
class Scanner {
 public:
  explicit Scanner(std::string_view data) : data_(data) {}
  // Next line (without the newline); false at the end. line() is its 1-based number.
  bool next_line(std::string_view& out) {
    if (pos_ >= data_.size()) return false;
    const size_t nl = data_.find('\n', pos_);
    const size_t end = nl == std::string_view::npos ? data_.size() : nl;
    out = data_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    return true;
  }
  int line() const { return line_; }
  size_t offset() const { return pos_; }

 private:
  std::string_view data_;
  size_t pos_ = 0;
  int line_ = 0;
};

// Pops the next token from `s` (empty when none).
inline std::string_view token(std::string_view& s) {
  size_t i = 0;
  while (i < s.size() && is_space(s[i])) ++i;
  size_t j = i;
  while (j < s.size() && !is_space(s[j])) ++j;
  const std::string_view t = s.substr(i, j - i);
  s.remove_prefix(j);
  return t;
}

inline bool parse_double(std::string_view t, double& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}
inline bool parse_int(std::string_view t, int64_t& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline std::string where(const std::string& name, int line) {
  return name + ":" + std::to_string(line) + ": ";
}

}  // namespace slv::io::detail
