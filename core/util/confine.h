// --safe: a path is allowed only inside a folder (the scene's) and below. The test is
// on the canonical path (symbolic links and ".." resolved as far as the path exists),
// so "../x", "/etc/passwd" and a link out of the folder are all outside.
#pragma once

#include <filesystem>
#include <string>

namespace slv::util {

// True if `path` (relative ones taken from `folder`) lies in `folder` or below;
// `resolved` gets the absolute path either way.
inline bool inside_folder(const std::string& path, const std::string& folder, std::string* resolved) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p(path);
  if (p.is_relative()) p = fs::path(folder) / p;
  fs::path canon = fs::weakly_canonical(p, ec);
  if (ec) canon = p.lexically_normal();
  if (resolved) *resolved = canon.string();
  fs::path root = fs::weakly_canonical(folder, ec);
  if (ec) root = fs::path(folder).lexically_normal();
  const std::string r = root.string(), c = canon.string();
  return !r.empty() && c.size() > r.size() && c.compare(0, r.size(), r) == 0 && (r.back() == '/' || c[r.size()] == '/');
}

}  // namespace slv::util
