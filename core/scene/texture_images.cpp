#include "scene/texture_images.h"

#include <filesystem>
#include <map>
#include <mutex>

namespace slv::scene {

namespace fs = std::filesystem;

namespace {
struct Cached {
  std::weak_ptr<const io::Image> image;
  uintmax_t size = 0;
  fs::file_time_type mtime{};
};
}  // namespace

std::shared_ptr<const io::Image> texture_image(const std::string& path, std::string* error) {
  static std::mutex mutex;
  static std::map<std::string, Cached> cache;
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  const fs::file_time_type mtime = ec ? fs::file_time_type{} : fs::last_write_time(path, ec);
  std::lock_guard lock(mutex);
  Cached& c = cache[path];
  if (!ec && c.size == size && c.mtime == mtime)
    if (std::shared_ptr<const io::Image> img = c.image.lock()) return img;
  auto img = std::make_shared<io::Image>();
  if (!io::read_image(path, img.get(), error)) {
    cache.erase(path);
    return nullptr;
  }
  c = {img, size, mtime};
  return img;
}

std::string resolve_beside(const std::string& name, const std::string& statement_file) {
  const fs::path p(name);
  if (p.is_absolute() || statement_file.empty()) return name;
  const fs::path beside = fs::path(statement_file).parent_path() / p;
  std::error_code ec;
  if (!beside.parent_path().empty() && fs::exists(beside, ec)) return beside.string();
  return name;
}

}  // namespace slv::scene
