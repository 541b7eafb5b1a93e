// Diagnostics shared by every layer: a source location (file, line, column), a
// severity and a message, collected in order and formatted the way compilers do:
//   scenes/a.slf:12:7: error: expected ')' but found 'endface'
//     included from scenes/main.slf:3:1
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace slv {

// file is an index into SourceFiles; -1 means "no file" (e.g. a Tcl command).
struct SourceLoc {
  int file = -1;
  int line = 0;  // 1-based; 0 = unknown
  int col = 0;   // 1-based; 0 = unknown
};

// The files a scene was read from, with the place each was included from.
class SourceFiles {
 public:
  int add(std::string path, SourceLoc included_from = {});
  const std::string& path(int file) const;
  SourceLoc included_from(int file) const;
  int count() const { return static_cast<int>(paths_.size()); }

 private:
  std::vector<std::string> paths_;
  std::vector<SourceLoc> from_;
};

enum class Severity { Note, Warning, Error };

// A message as diagnostics keep it: at most a few hundred bytes ("... (N more bytes)"),
// bytes that are not UTF-8 written as \xNN.
std::string sanitize_message(const std::string& m);

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;
};

class Diagnostics {
 public:
  explicit Diagnostics(const SourceFiles* files = nullptr) : files_(files) {}
  void set_files(const SourceFiles* files) { files_ = files; }
  const SourceFiles* files() const { return files_; }

  void error(SourceLoc loc, std::string message);
  void warning(SourceLoc loc, std::string message);
  void note(SourceLoc loc, std::string message);
  void add(Diagnostic d);

  // Reports only the first time `key` is seen (per-frame problems are reported once).
  bool once(std::string_view key);
  // error() the first time this message is given for this place: for problems found
  // when the scene is resolved again, which happens whenever its structure changes
  // (a tclupdate that re-creates a node does so every frame).
  void error_once(SourceLoc loc, const std::string& message);
  void warning_once(SourceLoc loc, const std::string& message);  // the same for warnings

  const std::vector<Diagnostic>& all() const { return list_; }
  size_t error_count() const { return errors_; }
  size_t warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }

  // "file:line:col: error: message" plus one "  included from ..." line per level.
  std::string format(const Diagnostic& d) const;
  std::string format_location(SourceLoc loc) const;  // "file:line:col" (or "<tcl>")
  std::string format_all() const;

  // Caps the list so garbage input cannot exhaust memory; counts are still exact.
  static constexpr size_t kMaxKept = 1000;

 private:
  const SourceFiles* files_;
  std::vector<Diagnostic> list_;
  std::unordered_set<std::string> seen_;
  size_t errors_ = 0, warnings_ = 0, dropped_ = 0;
};

}  // namespace slv
