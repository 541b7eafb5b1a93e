#include "export/scene_export.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "export/export_view.h"
#include "export/gltf.h"
#include "export/rib.h"
#include "export/obj_scene.h"
#include "export/pov.h"
#include "export/stl_scene.h"

namespace slv::exporter {

namespace fs = std::filesystem;

SceneFormat scene_format_from_path(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".pov") return SceneFormat::Pov;
  if (ext == ".glb") return SceneFormat::Glb;
  if (ext == ".obj") return SceneFormat::Obj;
  if (ext == ".stl") return SceneFormat::Stl;
  if (ext == ".rib") return SceneFormat::Rib;
  return SceneFormat::Unknown;
}

const char* scene_formats_expected() { return "expected .pov, .glb, .obj, .stl or .rib"; }

namespace {

bool write_file(const std::string& path, const std::string& data, std::string* error) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out.write(data.data(), static_cast<std::streamsize>(data.size()));
  if (out) out.close();
  if (!out) {
    *error = "cannot write '" + path + "'" + (errno ? std::string(": ") + std::strerror(errno) : std::string());
    return false;
  }
  return true;
}

}  // namespace

bool export_scene(const scene::Frame& frame, const std::string& path, const SceneExportOptions& options,
                  std::string* error, std::string* note) {
  const SceneFormat format = scene_format_from_path(path);
  if (format == SceneFormat::Unknown) {
    *error = "'" + path + "': unknown scene format (" + scene_formats_expected() + ")";
    return false;
  }
  if (format == SceneFormat::Rib) {
    if (!options.scene) {
      *error = "'" + path + "': RIB needs the scene graph";
      return false;
    }
    RibOptions ro;
    ro.width = options.width;
    ro.height = options.height;
    ro.display = fs::path(path).stem().string() + ".tif";
    std::ostringstream out;
    if (!write_rib(*options.scene, frame, ro, out, error)) {
      *error = "'" + path + "': " + *error;
      return false;
    }
    return write_file(path, out.str(), error);
  }
  ExportView view;
  std::string why;
  if (!pick_view(frame, options.width, options.height, &view, &why)) {
    *error = "'" + path + "': " + why;
    return false;
  }
  if (note) {
    note->clear();
    if (view.views_in_window > 1)
      *note = "'" + path + "': the first window has " + std::to_string(view.views_in_window) +
              " views; only the first was exported";
  }
  const std::string title = options.title.empty() ? "slideview scene" : options.title;
  switch (format) {
    case SceneFormat::Pov: return write_file(path, write_pov(view, title), error);
    case SceneFormat::Glb: return write_file(path, write_glb(view), error);
    case SceneFormat::Stl: return write_file(path, write_stl_scene(view), error);
    case SceneFormat::Obj: {
      const fs::path mtl = fs::path(path).replace_extension(".mtl");
      const ObjText t = write_obj_scene(view, mtl.filename().string());
      return write_file(path, t.obj, error) && write_file(mtl.string(), t.mtl, error);
    }
    case SceneFormat::Rib:
    case SceneFormat::Unknown: break;
  }
  return false;
}

}  // namespace slv::exporter
