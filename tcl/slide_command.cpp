#include "tcl/slide_command.h"

#include <cstdio>
#include <sstream>

#include "scene/instances.h"
#include "scene/stats.h"
#include "slf/command.h"
#include "slf/schema.h"
#include "tcl/session.h"

namespace slv::tcl {

namespace {

using Words = std::vector<std::string>;

int fail(Tcl_Interp* interp, const std::string& msg) {
  Tcl_SetObjResult(interp, Tcl_NewStringObj(msg.c_str(), static_cast<int>(msg.size())));
  return TCL_ERROR;
}

// Runs statement_from_command and turns its diagnostics into the Tcl error message.
std::optional<slf::Statement> build(Session& s, Tcl_Interp* interp, const std::string& type,
                                    const Words& words, std::string* error) {
  Diagnostics local(nullptr);
  auto st = slf::statement_from_command(type, words, s.command_location(), local);
  std::string msg;
  for (const Diagnostic& d : local.all()) {
    if (d.severity == Severity::Error) msg += (msg.empty() ? "" : "; ") + d.message;
    else s.diags().add(d);
  }
  (void)interp;
  if (!st || local.has_errors()) {
    *error = msg.empty() ? "slide create " + type + ": invalid arguments" : msg;
    return std::nullopt;
  }
  return st;
}

int cmd_create(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() < 2) return fail(interp, "wrong # args: should be \"slide create TYPE ID ?arg ...?\"");
  std::string type = w[0];
  Words rest(w.begin() + 1, w.end());
  std::string error;
  s.count_created();
  if (type == "instance") {
    // slide create instance IID GROUP TARGET ?-xforms {...}? ?-surface S? ...
    if (rest.size() < 3)
      return fail(interp, "wrong # args: should be \"slide create instance IID GROUP TARGET ?-xforms {...}?\"");
    auto st = build(s, interp, type, rest, &error);
    if (!st) return fail(interp, error);
    // statement_from_command gives the instance its target as the positional argument
    // and its id as the `id` field, which read_instance takes as the file form.
    if (!s.scene().add_instance(rest[1], *st, &error))
      return fail(interp, "slide create instance " + rest[0] + ": " + error);
    Tcl_SetObjResult(interp, Tcl_NewStringObj(rest[0].c_str(), -1));
    return TCL_OK;
  }
  if (type == "mesh") return fail(interp, "slide create mesh: meshes have no Tcl form (write them in the .slf file)");
  auto st = build(s, interp, type, rest, &error);
  if (!st) return fail(interp, error);
  if (!s.scene().add(*st)) return fail(interp, "slide create " + type + " " + rest[0] + ": not created");
  Tcl_SetObjResult(interp, Tcl_NewStringObj(rest[0].c_str(), -1));
  return TCL_OK;
}

int cmd_delete(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() < 2) return fail(interp, "wrong # args: should be \"slide delete TYPE ID\"");
  if (w[0] == "instance") {
    if (w.size() < 3) return fail(interp, "wrong # args: should be \"slide delete instance IID GROUP\"");
    if (!s.scene().remove_instance(w[2], w[1]))
      return fail(interp, "slide delete instance: no instance '" + w[1] + "' in '" + w[2] + "'");
    return TCL_OK;
  }
  std::string error;
  if (!s.scene().remove(w[0], w[1], &error)) return fail(interp, "slide delete " + w[0] + " " + w[1] + ": " + error);
  return TCL_OK;
}

int cmd_set(Session& s, Tcl_Interp* interp, const Words& w) {
  // An option takes the words up to the next option, as in `slide create`: `slide set
  // camera cam -frustum {-1 -1 -10} {1 1 -0.1}` gives frustum both of its lists.
  if (w.size() < 4 || w[2].size() < 2 || w[2][0] != '-')
    return fail(interp, "wrong # args: should be \"slide set TYPE ID -option value ?value ...? ?-option ...?\"");
  scene::Node* n = s.scene().find(w[0], w[1]);
  const slf::Statement* old = n ? s.scene().statement_of(n) : nullptr;
  if (!old) return fail(interp, "slide set: no " + w[0] + " named '" + w[1] + "'");
  Words opts = {w[1]};
  opts.insert(opts.end(), w.begin() + 2, w.end());
  std::string error;
  auto upd = build(s, interp, w[0], opts, &error);
  if (!upd) {
    // The statement builder names the command it was made for: say `slide set` once.
    const std::string made_for = "slide create " + w[0] + " " + w[1] + ": ";
    if (error.rfind(made_for, 0) == 0) error.erase(0, made_for.size());
    return fail(interp, "slide set " + w[0] + " " + w[1] + ": " + error);
  }
  slf::Statement merged = slf::with_fields_replaced(*old, upd->fields);
  s.scene().add(merged);
  return TCL_OK;
}

std::string scalar_text(const slf::Scalar& sc) {
  switch (sc.kind) {
    case slf::Scalar::Kind::Number: {
      std::ostringstream o;
      o.precision(17);
      o << sc.number;
      return o.str();
    }
    case slf::Scalar::Kind::Dynamic: return "{" + sc.text + "}";
    case slf::Scalar::Kind::Macro: return "%{" + sc.text + "}%";
    default: return sc.text;
  }
}

int cmd_get(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() != 3) return fail(interp, "wrong # args: should be \"slide get TYPE ID -option\"");
  scene::Node* n = s.scene().find(w[0], w[1]);
  const slf::Statement* st = n ? s.scene().statement_of(n) : nullptr;
  if (!st) return fail(interp, "slide get: no " + w[0] + " named '" + w[1] + "'");
  std::string name = w[2].size() > 1 && w[2][0] == '-' ? w[2].substr(1) : w[2];
  const slf::Field* f = st->field(name);
  if (!f) return fail(interp, "slide get " + w[0] + " " + w[1] + ": field '" + name + "' is not set");
  Tcl_Obj* out = Tcl_NewListObj(0, nullptr);
  for (const slf::Arg& a : f->args) {
    if (a.is_list) {
      Tcl_Obj* l = Tcl_NewListObj(0, nullptr);
      for (const slf::Scalar& sc : a.elems)
        Tcl_ListObjAppendElement(interp, l, Tcl_NewStringObj(scalar_text(sc).c_str(), -1));
      Tcl_ListObjAppendElement(interp, out, l);
    } else {
      for (const slf::Scalar& sc : a.elems)
        Tcl_ListObjAppendElement(interp, out, Tcl_NewStringObj(scalar_text(sc).c_str(), -1));
    }
  }
  int len = 0;
  Tcl_ListObjLength(interp, out, &len);
  if (len == 1) {
    Tcl_Obj* only = nullptr;
    Tcl_ListObjIndex(interp, out, 0, &only);
    Tcl_SetObjResult(interp, only);
  } else {
    Tcl_SetObjResult(interp, out);
  }
  return TCL_OK;
}

int cmd_list(Session& s, Tcl_Interp* interp, const Words& w) {
  Tcl_Obj* out = Tcl_NewListObj(0, nullptr);
  for (scene::Node* n : s.scene().nodes()) {
    if (!w.empty() && n->keyword() != w[0]) continue;
    if (n->id().empty()) continue;
    Tcl_ListObjAppendElement(interp, out, Tcl_NewStringObj(n->id().c_str(), -1));
  }
  Tcl_SetObjResult(interp, out);
  return TCL_OK;
}

int cmd_stats(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() != 1) return fail(interp, "wrong # args: should be \"slide stats ID\"");
  scene::GeometryNode* g = s.scene().find_geometry(w[0]);
  if (!g) return fail(interp, "slide stats: no geometry node named '" + w[0] + "'");
  // Bring the node up to date with the current values, so a script that changed a
  // variable and asks again sees the new counts without waiting for a frame; during a
  // long evaluation (a panel asking while it runs) the counts of the last one.
  if (!s.scene_busy()) {
    s.scene().evaluate(s.engine());
    s.scene().refresh();
  }
  const scene::NodeStats& st = g->stats();
  Tcl_Obj* d = Tcl_NewDictObj();
  auto put = [&](const char* k, Tcl_Obj* v) { Tcl_DictObjPut(interp, d, Tcl_NewStringObj(k, -1), v); };
  put("type", Tcl_NewStringObj(g->keyword().c_str(), -1));
  put("vertices", Tcl_NewWideIntObj(static_cast<Tcl_WideInt>(st.vertices)));
  put("edges", Tcl_NewWideIntObj(static_cast<Tcl_WideInt>(st.edges)));
  put("facets", Tcl_NewWideIntObj(static_cast<Tcl_WideInt>(st.facets)));
  put("boundary_edges", Tcl_NewWideIntObj(static_cast<Tcl_WideInt>(st.boundary_edges)));
  if (st.genus >= 0) put("genus", Tcl_NewWideIntObj(st.genus));
  put("topology_builds", Tcl_NewWideIntObj(static_cast<Tcl_WideInt>(st.topology_builds)));
  put("geometry_updates", Tcl_NewWideIntObj(static_cast<Tcl_WideInt>(st.geometry_updates)));
  put("eval_ms", Tcl_NewDoubleObj(st.eval_ms));
  Tcl_Obj* bbox = Tcl_NewListObj(0, nullptr);
  for (const glm::dvec3& c : {st.bbox_min, st.bbox_max}) {
    Tcl_Obj* p = Tcl_NewListObj(0, nullptr);
    for (int i = 0; i < 3; ++i) Tcl_ListObjAppendElement(interp, p, Tcl_NewDoubleObj(c[i]));
    Tcl_ListObjAppendElement(interp, bbox, p);
  }
  put("bbox", bbox);
  for (const auto& [k, v] : st.extra) put(k.c_str(), Tcl_NewDoubleObj(v));
  Tcl_SetObjResult(interp, d);
  return TCL_OK;
}

int cmd_export(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() != 2) return fail(interp, "wrong # args: should be \"slide export ID FILE\"");
  std::string path, error;
  if (!s.allowed_file(w[1], true, &path, &error)) return fail(interp, "slide export " + w[0] + ": " + error);
  s.scene().evaluate(s.engine());
  s.scene().refresh();
  if (!scene::export_node(s.scene(), w[0], path, &error)) return fail(interp, "slide export " + w[0] + ": " + error);
  return TCL_OK;
}

int cmd_import(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() != 3 || w[0] != "object")
    return fail(interp, "wrong # args: should be \"slide import object ID FILE\"");
  std::string path, error;
  if (!s.allowed_file(w[2], false, &path, &error)) return fail(interp, "slide import object " + w[1] + ": " + error);
  if (!scene::import_object(s.scene(), w[1], path, &error))
    return fail(interp, "slide import object " + w[1] + ": " + error);
  Tcl_SetObjResult(interp, Tcl_NewStringObj(w[1].c_str(), -1));
  return TCL_OK;
}

int cmd_screenshot(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() != 1) return fail(interp, "wrong # args: should be \"slide screenshot FILE\"");
  // --safe: in the scene's folder (relative names from there), never over a file the
  // run did not write.
  std::string target = w[0], error;
  if (s.options().safe && !s.allowed_file(w[0], true, &target, &error))
    return fail(interp, "slide screenshot: " + error);
  if (!s.host() || !s.host()->screenshot(target, &error))
    return fail(interp, "slide screenshot: " + (error.empty() ? std::string("no renderer") : error));
  // The result is the file written, absolute: a relative name went to the folder
  // slideview was started in, which the script may not know.
  const std::string written = s.host()->output_path(target);
  if (s.options().verbose) std::fprintf(stderr, "slideview: wrote %s\n", written.c_str());
  Tcl_SetObjResult(interp, Tcl_NewStringObj(written.c_str(), -1));
  return TCL_OK;
}

int cmd_export_scene(Session& s, Tcl_Interp* interp, const Words& w) {
  if (w.size() != 1) return fail(interp, "wrong # args: should be \"slide export-scene FILE\"");
  std::string path, error;
  if (!s.allowed_file(w[0], true, &path, &error)) return fail(interp, "slide export-scene: " + error);
  if (!s.host() || !s.host()->export_scene(path, &error))
    return fail(interp, "slide export-scene: " + (error.empty() ? std::string("no scene to export") : error));
  return TCL_OK;
}

int cmd_frames(Session& s, Tcl_Interp* interp, const Words& w) {
  int n = 1;
  if (w.size() > 1 || (w.size() == 1 && Tcl_GetInt(interp, w[0].c_str(), &n) != TCL_OK))
    return fail(interp, "wrong # args: should be \"slide frames ?N?\"");
  std::string error;
  if (!s.host() || !s.host()->run_frames(n, &error))
    return fail(interp, "slide frames: " + (error.empty() ? std::string("no main loop") : error));
  return TCL_OK;
}

// `slide implemented KEYWORD FIELD`: 1 when the statement kind declares the field and
// the viewer acts on it, 0 when it is not declared or only parsed and kept (slideui
// leaves such controls out of a panel: a control that does nothing is not shown).
int cmd_implemented(Tcl_Interp* interp, const Words& w) {
  if (w.size() != 2) return fail(interp, "wrong # args: should be \"slide implemented KEYWORD FIELD\"");
  const slf::StatementSpec* spec = slf::find_statement(w[0]);
  bool acts = false;
  if (spec && spec->implemented)
    for (const slf::FieldSpec& f : spec->fields)
      if (f.name == w[1]) acts = f.role != slf::Role::Kept;
  Tcl_SetObjResult(interp, Tcl_NewBooleanObj(acts));
  return TCL_OK;
}

int SlideCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto& s = *static_cast<Session*>(cd);
  if (objc < 2)
    return fail(interp, "wrong # args: should be \"slide create|delete|set|get|list|stats|export|export-scene|import|screenshot|frames ...\"");
  std::string sub = Tcl_GetString(objv[1]);
  if (s.scene_busy() && sub != "get" && sub != "list" && sub != "stats" && sub != "implemented") {
    s.defer(interp, objc, objv);  // a panel clicked during a long evaluation: after it
    return TCL_OK;
  }
  Words w;
  for (int i = 2; i < objc; ++i) w.emplace_back(Tcl_GetString(objv[i]));
  if (sub == "create") return cmd_create(s, interp, w);
  if (sub == "delete") return cmd_delete(s, interp, w);
  if (sub == "set") return cmd_set(s, interp, w);
  if (sub == "get") return cmd_get(s, interp, w);
  if (sub == "list") return cmd_list(s, interp, w);
  if (sub == "stats") return cmd_stats(s, interp, w);
  if (sub == "export") return cmd_export(s, interp, w);
  if (sub == "import") return cmd_import(s, interp, w);
  if (sub == "export-scene") return cmd_export_scene(s, interp, w);
  if (sub == "screenshot") return cmd_screenshot(s, interp, w);
  if (sub == "frames") return cmd_frames(s, interp, w);
  if (sub == "implemented") return cmd_implemented(interp, w);
  return fail(interp, "bad option \"" + sub +
                          "\": must be create, delete, set, get, list, stats, export, export-scene, import, screenshot, frames or implemented");
}

// `slfwin handleWriteRIB`: the command SLIDE's viewer gave its Tcl for the window,
// of which the movie helper (MOVIE.tcl's WriteRibFile) uses this one subcommand.
int SlfwinCmd(ClientData cd, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto& s = *static_cast<Session*>(cd);
  if (objc != 2 || std::string(Tcl_GetString(objv[1])) != "handleWriteRIB")
    return fail(interp, "slfwin: the one subcommand is \"slfwin handleWriteRIB\" (writes the frame as RIB)");
  if (s.scene_busy()) {
    s.defer(interp, objc, objv);
    return TCL_OK;
  }
  std::string written, error;
  if (!s.host() || !s.host()->write_frame_rib(&written, &error))
    return fail(interp, "slfwin handleWriteRIB: " + (error.empty() ? std::string("no viewer") : error));
  Tcl_SetObjResult(interp, Tcl_NewStringObj(written.c_str(), -1));
  return TCL_OK;
}

}  // namespace

void install_slide_command(Session& session) {
  Tcl_CreateObjCommand(session.interp(), "slide", SlideCmd, &session, nullptr);
  Tcl_CreateObjCommand(session.interp(), "slfwin", SlfwinCmd, &session, nullptr);
}

}  // namespace slv::tcl
