// The progress panel a long evaluation shows in every window (overlay or not): what is
// evaluated, how far, how long, and how to stop it. Drawn over the last picture while
// the evaluation pumps events (util/progress.h), so it must not touch the scene.
#include <imgui.h>

#include <cstdio>

#include "overlay/overlay.h"

namespace slv::overlay {

bool Overlay::build_progress(const ProgressView& p) {
  if (!initialised_) return false;
  ImGui::SetCurrentContext(ctx_);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y - 12.0f), ImGuiCond_Always,
                          ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  bool cancel = false;
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
  if (ImGui::Begin("##progress", nullptr, flags)) {
    // Wrapped to the bar's width: a long stage name would widen the panel past a
    // small window.
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + 320.0f);
    ImGui::TextUnformatted(p.subject.empty() ? "Evaluating" : p.subject.c_str());
    if (!p.stage.empty()) ImGui::TextDisabled("%s", p.stage.c_str());
    ImGui::PopTextWrapPos();
    char label[64];
    if (p.fraction >= 0) std::snprintf(label, sizeof label, "%.0f%%  %.1f s", 100.0 * p.fraction, p.seconds);
    else std::snprintf(label, sizeof label, "%.1f s", p.seconds);
    // Without a count the bar moves back and forth, so a live evaluation looks live.
    float f = p.fraction >= 0 ? static_cast<float>(p.fraction)
                              : static_cast<float>(p.seconds - 2.0 * static_cast<int>(p.seconds / 2.0)) * 0.5f;
    ImGui::ProgressBar(f, ImVec2(320.0f, 0.0f), label);
    if (ImGui::Button("Cancel (Esc)")) cancel = true;
    record("Cancel (Esc)");
    ImGui::SameLine();
    ImGui::TextDisabled("keeps the last picture");
  }
  ImGui::End();
  return cancel;
}

}  // namespace slv::overlay
