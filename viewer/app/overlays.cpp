// The overlays drawn over the viewport: stats (top right), help (centre), the false-colour
// legend of the error map (bottom).
#include <imgui.h>

#include "ui_panels.h"

namespace envlight::view {

const std::vector<std::pair<std::string, std::string>>& shortcuts() {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"F1 / H", "show or hide this help"},
      {"Tab", "show or hide the panels"},
      {"S", "show or hide the stats overlay"},
      {"left drag", "orbit"},
      {"right drag / shift + left drag", "pan"},
      {"wheel / middle drag", "zoom"},
      {"F", "frame the mesh (reset zoom and pan)"},
      {"R", "reset the camera"},
      {"1 / 2 / 3 / 4", "mode none / ao / aniso / reference"},
      {"[ / ]", "turn the environment by -15 / +15 degrees"},
      {"- / =", "exposure -0.5 / +0.5 EV"},
      {"B", "background: map, SH reconstruction, black"},
      {"C", "compare: off, split, error map"},
      {"Space", "play / pause the animation"},
      {", / .", "previous / next keyframe"},
      {"P / F12", "screenshot (PNG + EXR in the working directory)"},
      {"Esc", "quit"},
      {"drop a file", "load a mesh or an environment map (by extension)"},
  };
  return keys;
}

void drawStatsOverlay(const FrameStats& s, const ViewState& state) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x - 10, vp->WorkPos.y + 10),
                          ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.55f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoInputs;
  if (ImGui::Begin("##stats", nullptr, flags)) {
    ImGui::Text("%.1f fps  %.2f ms/frame", s.fps, s.frameMs);
    ImGui::Text("mode %s (%s)", viewModeName(state.mode).c_str(), s.backend.c_str());
    ImGui::Separator();
    ImGui::Text("shade   %8.2f ms", s.shadeMs);
    ImGui::Text("  tree  %8.2f ms", s.treeMs);
    if (s.cullMs > 0 || s.deformMs > 0) {
      ImGui::Text("  deform%8.2f ms", s.deformMs);
      ImGui::Text("  cull  %8.2f ms", s.cullMs);
    }
    ImGui::Text("  occl. %8.2f ms", s.occlusionMs);
    ImGui::Text("  shade %8.2f ms", s.lightShadeMs);
    ImGui::Text("draw    %8.2f ms", s.drawMs);
    ImGui::Text("display %8.2f ms", s.presentMs);
    ImGui::Text("ui      %8.2f ms", s.uiMs);
    ImGui::Separator();
    ImGui::Text("vertices %zu  triangles %zu", s.vertices, s.triangles);
    ImGui::Text("receivers %zu (visible)", s.receivers);
    ImGui::Text("nodes visited %llu", static_cast<unsigned long long>(s.nodesVisited));
  }
  ImGui::End();
}

void drawHelpOverlay(bool& open) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(
      ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.5f),
      ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.85f);
  if (ImGui::Begin("Shortcuts (F1 / H)", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                       ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (const auto& [key, what] : shortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(key.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(what.c_str());
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

void drawErrorLegend(float scale) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(
      ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y - 10),
      ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoInputs;
  if (ImGui::Begin("##legend", nullptr, flags)) {
    ImGui::Text("relative luminance error against the reference");
    // The ramp of compare.frag.glsl: black, blue, cyan, green, yellow, red.
    const ImU32 stops[6] = {IM_COL32(0, 0, 0, 255),     IM_COL32(0, 0, 255, 255),
                            IM_COL32(0, 255, 255, 255), IM_COL32(0, 255, 0, 255),
                            IM_COL32(255, 255, 0, 255), IM_COL32(255, 0, 0, 255)};
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float w = 300.0f, h = 14.0f;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    for (int i = 0; i < 5; ++i) {
      dl->AddRectFilledMultiColor(ImVec2(p.x + w * i / 5, p.y),
                                  ImVec2(p.x + w * (i + 1) / 5, p.y + h), stops[i], stops[i + 1],
                                  stops[i + 1], stops[i]);
    }
    ImGui::Dummy(ImVec2(w, h));
    ImGui::Text("0%%");
    ImGui::SameLine(w * 0.5f - 10);
    ImGui::Text("%.3g%%", 50.0 * scale);
    ImGui::SameLine(w - 30);
    ImGui::Text(">= %.3g%%", 100.0 * scale);
  }
  ImGui::End();
}

}  // namespace envlight::view
