// What the windows show over the picture whether the overlay is on or not: the
// progress panel of a long evaluation (what is evaluated, how far, how long, how to
// stop it; drawn over the last picture while the evaluation pumps events,
// util/progress.h, so it must not touch the scene), and a notice such as a reload
// that kept the last good scene.
#include <imgui.h>

#include <algorithm>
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

void Overlay::build_notice(const std::string& text) {
  if (!initialised_) return;
  ImGui::SetCurrentContext(ctx_);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, 8.0f), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.9f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                 ImGuiWindowFlags_NoInputs;
  if (ImGui::Begin("##notice", nullptr, flags)) {
    ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + std::max(200.0f, io.DisplaySize.x - 48.0f));
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.45f, 1.0f), "%s", text.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

}  // namespace slv::overlay
