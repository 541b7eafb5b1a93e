// The overlay's panels, built straight from the OverlayModel each frame (ImGui is
// immediate-mode: nothing here is retained but the inspector's edit buffers).
#include "overlay/overlay.h"

#include <imgui.h>

#include <cstdio>
#include <cstring>

namespace slv::overlay {

struct Panels {
  static void tree(Overlay&, OverlayModel& m) {
    if (m.tree.empty()) {
      ImGui::TextDisabled("(empty scene)");
      return;
    }
    for (const TreeEntry& e : m.tree) {
      ImGui::PushID(e.id.c_str());
      ImGui::Indent(14.0f * static_cast<float>(e.depth) + 1.0f);
      if (ImGui::Selectable(e.label.c_str(), m.selected == e.id)) m.selected = e.id;
      ImGui::Unindent(14.0f * static_cast<float>(e.depth) + 1.0f);
      ImGui::PopID();
    }
  }

  static void inspector(Overlay& o, OverlayModel& m) {
    if (m.selected.empty()) {
      ImGui::TextDisabled("select a node in the scene tree");
      return;
    }
    ImGui::Text("%s", m.selected.c_str());
    if (!ImGui::BeginTable("fields", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV))
      return;
    for (const Field& f : m.fields) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(f.name.c_str());
      ImGui::TableSetColumnIndex(1);
      if (f.dynamic) {
        ImGui::TextColored(ImVec4(0.6f, 0.9f, 1.0f, 1.0f), "%s", f.value.c_str());
        ImGui::SameLine();
        ImGui::TextDisabled("{Tcl}");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.source.c_str());
      } else if (f.editable) {
        // The text follows the model except while the user is typing in it.
        const std::string key = m.selected + "." + f.name;
        std::string& text = o.edit_buffers_[key];
        if (o.editing_ != key) text = f.value;
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s", text.c_str());
        ImGui::PushID(key.c_str());
        ImGui::SetNextItemWidth(-1.0f);
        const bool entered = ImGui::InputText("##v", buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue);
        const bool active = ImGui::IsItemActive();
        text = buf;
        if (entered) m.edits.push_back({m.selected, f.name, text});
        if (active) o.editing_ = key;
        else if (o.editing_ == key) o.editing_.clear();
        ImGui::PopID();
      } else {
        ImGui::TextUnformatted(f.value.c_str());
      }
    }
    ImGui::EndTable();
  }

  static void stats(Overlay&, OverlayModel& m) {
    // The rate the windows are redrawn at (an idle scene is not redrawn: it then shows
    // the rate of the last busy stretch), and the mean cost of a frame step.
    if (m.fps > 0) ImGui::Text("%.0f fps, frame step %.2f ms", m.fps, m.frame_ms);
    else ImGui::Text("frame step %.2f ms", m.frame_ms);
    if (m.stats.empty()) return;
    const ImGuiTableFlags flags =
        ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit;
    if (!ImGui::BeginTable("stats", 8, flags)) return;
    // Explicit widths: auto-fit needs a few frames to settle, and a headless
    // screenshot of the first frames would show squashed columns.
    const float digit = ImGui::CalcTextSize("0").x;
    const struct { const char* name; float chars; } cols[] = {
        {"node", 8}, {"type", 7}, {"V", 6}, {"F", 6}, {"bnd", 4}, {"topo", 4}, {"geom", 4}, {"ms t/g", 10}};
    for (const auto& c : cols) ImGui::TableSetupColumn(c.name, ImGuiTableColumnFlags_WidthFixed, c.chars * digit);
    ImGui::TableHeadersRow();
    for (const NodeStats& s : m.stats) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn(); ImGui::TextUnformatted(s.id.c_str());
      ImGui::TableNextColumn(); ImGui::TextUnformatted(s.type.c_str());
      ImGui::TableNextColumn(); ImGui::Text("%zu", s.vertices);
      ImGui::TableNextColumn(); ImGui::Text("%zu", s.facets);
      ImGui::TableNextColumn(); ImGui::Text("%zu", s.boundary_edges);
      ImGui::TableNextColumn(); ImGui::Text("%llu", static_cast<unsigned long long>(s.topology_builds));
      ImGui::TableNextColumn(); ImGui::Text("%llu", static_cast<unsigned long long>(s.geometry_updates));
      ImGui::TableNextColumn(); ImGui::Text("%.2f / %.2f", s.topology_ms, s.geometry_ms);
    }
    ImGui::EndTable();
  }

  static void diagnostics(Overlay&, OverlayModel& m) {
    if (m.diagnostics.empty()) {
      ImGui::TextDisabled("no diagnostics");
      return;
    }
    ImGui::BeginChild("diag", ImVec2(0, 120), true, ImGuiWindowFlags_HorizontalScrollbar);
    for (const std::string& d : m.diagnostics) {
      ImVec4 c(0.85f, 0.85f, 0.85f, 1.0f);
      if (d.find("error") != std::string::npos) c = ImVec4(1.0f, 0.45f, 0.4f, 1.0f);
      else if (d.find("warning") != std::string::npos) c = ImVec4(1.0f, 0.85f, 0.3f, 1.0f);
      ImGui::TextColored(c, "%s", d.c_str());
    }
    ImGui::EndChild();
  }

  static void toggles(Overlay& o, OverlayModel& m) {
    if (!m.toggles) {
      ImGui::TextDisabled("(no render toggles)");
      return;
    }
    render::RenderToggles& t = *m.toggles;
    struct Item { const char* label; bool* value; };
    const Item items[] = {{"Wireframe overlay", &t.wireframe}, {"Control meshes", &t.control_meshes},
                          {"Boundary highlight", &t.boundary}, {"Normals", &t.normals},
                          {"Delaunay", &t.delaunay},           {"Voronoi", &t.voronoi},
                          {"Sites", &t.sites},                 {"Contours", &t.contours},
                          {"Offsets", &t.offsets},             {"Other overlays", &t.other}};
    int i = 0;
    for (const Item& it : items) {
      if (i++ % 2) ImGui::SameLine(220.0f);
      ImGui::Checkbox(it.label, it.value);
      o.record(it.label);
    }
    bool msaa = t.msaa_samples > 1;
    if (ImGui::Checkbox("4x MSAA", &msaa)) t.msaa_samples = msaa ? 4 : 0;
    o.record("4x MSAA");
  }
};

void Overlay::build(OverlayModel& m) {
  m.screenshot_requested = false;
  m.edits.clear();
  if (!initialised_ || !visible) return;
  ImGui::SetCurrentContext(ctx_);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(440, io.DisplaySize.y - 16 > 200 ? io.DisplaySize.y - 16 : 200),
                           ImGuiCond_FirstUseEver);
  if (ImGui::Begin("slideview")) {
    if (ImGui::Button("Screenshot")) m.screenshot_requested = true;
    record("Screenshot");
    ImGui::SameLine();
    ImGui::TextDisabled("F1 hides this overlay");
    // Render toggles first: they are what is used most while looking at a scene.
    if (ImGui::CollapsingHeader("Render", ImGuiTreeNodeFlags_DefaultOpen)) Panels::toggles(*this, m);
    if (ImGui::CollapsingHeader("Scene tree", ImGuiTreeNodeFlags_DefaultOpen)) Panels::tree(*this, m);
    if (ImGui::CollapsingHeader("Inspector", ImGuiTreeNodeFlags_DefaultOpen)) Panels::inspector(*this, m);
    if (ImGui::CollapsingHeader("Statistics", ImGuiTreeNodeFlags_DefaultOpen)) Panels::stats(*this, m);
    if (ImGui::CollapsingHeader("Diagnostics", ImGuiTreeNodeFlags_DefaultOpen)) Panels::diagnostics(*this, m);
    if (!m.key_help.empty() && ImGui::CollapsingHeader("Keys"))
      for (const std::string& k : m.key_help) ImGui::TextUnformatted(k.c_str());
  }
  ImGui::End();
}

}  // namespace slv::overlay
