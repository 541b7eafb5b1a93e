#include "util/diagnostics.h"

#include <algorithm>

namespace slv {

int SourceFiles::add(std::string path, SourceLoc included_from) {
  paths_.push_back(std::move(path));
  from_.push_back(included_from);
  return static_cast<int>(paths_.size()) - 1;
}

const std::string& SourceFiles::path(int file) const {
  static const std::string none = "<tcl>";
  if (file < 0 || file >= count()) return none;
  return paths_[static_cast<size_t>(file)];
}

SourceLoc SourceFiles::included_from(int file) const {
  if (file < 0 || file >= count()) return {};
  return from_[static_cast<size_t>(file)];
}

void Diagnostics::error(SourceLoc loc, std::string message) {
  add({Severity::Error, loc, std::move(message)});
}
void Diagnostics::warning(SourceLoc loc, std::string message) {
  add({Severity::Warning, loc, std::move(message)});
}
void Diagnostics::note(SourceLoc loc, std::string message) {
  add({Severity::Note, loc, std::move(message)});
}

namespace {
// A message quotes what it found, which may be anything: a 100 MB macro result, bytes
// that are not UTF-8. What is kept is at most kMaxMessageBytes, valid UTF-8 (other
// bytes as \xNN), so a log line stays a line and --stats stays valid JSON.
constexpr size_t kMaxMessageBytes = 600;

// Length of the valid UTF-8 sequence at s[i], or 0.
size_t utf8_length(const std::string& s, size_t i) {
  const auto c = static_cast<unsigned char>(s[i]);
  size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
  if (n == 2 && c < 0xC2) return 0;  // overlong
  return n;
}
}  // namespace

std::string sanitize_message(const std::string& m) {
  std::string out;
  out.reserve(std::min(m.size(), kMaxMessageBytes + 32));
  size_t i = 0;
  for (; i < m.size() && out.size() < kMaxMessageBytes;) {
    const size_t n = utf8_length(m, i);
    if (n == 0) {
      static const char* hex = "0123456789abcdef";
      const auto c = static_cast<unsigned char>(m[i]);
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      ++i;
    } else {
      out.append(m, i, n);
      i += n;
    }
  }
  if (i < m.size()) out += "... (" + std::to_string(m.size() - i) + " more bytes)";
  return out;
}

void Diagnostics::add(Diagnostic d) {
  d.message = sanitize_message(d.message);
  if (d.severity == Severity::Error) ++errors_;
  if (d.severity == Severity::Warning) ++warnings_;
  if (list_.size() >= kMaxKept) {
    ++dropped_;
    return;
  }
  list_.push_back(std::move(d));
}

bool Diagnostics::once(std::string_view key) { return seen_.emplace(key).second; }

namespace {
std::string place_key(const char* kind, SourceLoc loc, const std::string& message) {
  return std::string(kind) + "@" + std::to_string(loc.file) + ":" + std::to_string(loc.line) + ":" +
         std::to_string(loc.col) + ":" + message;
}
}  // namespace

void Diagnostics::error_once(SourceLoc loc, const std::string& message) {
  if (once(place_key("error", loc, message))) error(loc, message);
}

void Diagnostics::warning_once(SourceLoc loc, const std::string& message) {
  if (once(place_key("warning", loc, message))) warning(loc, message);
}

std::string Diagnostics::format_location(SourceLoc loc) const {
  std::string s = files_ ? files_->path(loc.file) : std::string("<input>");
  if (loc.line > 0) {
    s += ':' + std::to_string(loc.line);
    if (loc.col > 0) s += ':' + std::to_string(loc.col);
  }
  return s;
}

std::string Diagnostics::format(const Diagnostic& d) const {
  static const char* names[] = {"note", "warning", "error"};
  std::string s = format_location(d.loc) + ": " + names[static_cast<int>(d.severity)] +
                  ": " + d.message;
  if (files_) {
    // Walk the include chain; bounded, since include cycles are rejected earlier.
    SourceLoc from = files_->included_from(d.loc.file);
    for (int depth = 0; from.file >= 0 && depth < 64; ++depth) {
      s += "\n  included from " + format_location(from);
      from = files_->included_from(from.file);
    }
  }
  return s;
}

std::string Diagnostics::format_all() const {
  std::string out;
  for (const Diagnostic& d : list_) out += format(d) + '\n';
  if (dropped_ > 0)
    out += std::to_string(dropped_) + " more diagnostics not shown\n";
  return out;
}

}  // namespace slv
