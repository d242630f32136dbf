#include "viewer_bars.h"

#include <imgui.h>

namespace og {

namespace {

constexpr ImGuiWindowFlags kBarFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                                       ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoNav;

void Item(const char* label, const char* shortcut, ViewerCommand command, ViewerRequests& r, bool enabled = true,
          bool selected = false) {
  if (ImGui::MenuItem(label, shortcut, selected, enabled)) r.Add(command);
}

void ProgramMenu(const ViewerUiState& s, ViewerRequests& r) {
  if (!ImGui::BeginMenu("Program")) return;
  Item("Restart program", "Ctrl+Shift+R", ViewerCommand::Restart, r, s.can_restart);
  Item("Show source code", nullptr, ViewerCommand::ShowSource, r);
  ImGui::Separator();
  Item("Animation", "Ctrl+F", ViewerCommand::ToggleAnimation, r, true, s.animating && !s.rotating);
  Item("Animation with rotation", "Ctrl+R", ViewerCommand::ToggleRotation, r, true, s.animating && s.rotating);
  Item("Next frame", "Ctrl+N", ViewerCommand::NextFrame, r);
  ImGui::Separator();
  Item("Next scene", "PageDown", ViewerCommand::NextScene, r);
  Item("Previous scene", "PageUp", ViewerCommand::PreviousScene, r);
  ImGui::Separator();
  Item("Quit", "Ctrl+Q", ViewerCommand::Quit, r);
  ImGui::EndMenu();
}

void ImageMenu(const ViewerUiState& s, ViewerRequests& r) {
  if (!ImGui::BeginMenu("Image")) return;
  Item("Export PNG", nullptr, ViewerCommand::ExportPng, r);
  Item("Export SVG", nullptr, ViewerCommand::ExportSvg, r);
  Item("Export PDF", nullptr, ViewerCommand::ExportPdf, r);
  Item("Export EPS", nullptr, ViewerCommand::ExportEps, r);
  ImGui::Separator();
  // The exports to other programs need a 3D frame.
  Item("Export POV-Ray scene", nullptr, ViewerCommand::ExportPov, r, s.is3d);
  Item("Render with POV-Ray (PNG)", nullptr, ViewerCommand::ExportPovPng, r, s.is3d);
  ImGui::Separator();
  Item("Window dimensions...", "Ctrl+W", ViewerCommand::WindowDimensions, r);
  ImGui::EndMenu();
}

void SpecialViewsMenu(const ViewerUiState& s, ViewerRequests& r) {
  if (!ImGui::BeginMenu("Special views", s.is3d)) return;  // a 2D window has no views to choose
  Item("Top view", nullptr, ViewerCommand::TopView, r);
  Item("Front view", nullptr, ViewerCommand::FrontView, r);
  Item("Right side view", nullptr, ViewerCommand::RightSideView, r);
  ImGui::EndMenu();
}

void CameraMenu(const ViewerUiState& s, ViewerRequests& r) {
  if (!ImGui::BeginMenu("Camera")) return;
  Item("Zoom in", "+ button, wheel", ViewerCommand::ZoomIn, r);
  Item("Zoom out", "- button, wheel", ViewerCommand::ZoomOut, r);
  ImGui::Separator();
  Item(s.is3d ? "Turn left 5 deg" : "Move left", "Left", ViewerCommand::MoveLeft, r);
  Item(s.is3d ? "Turn right 5 deg" : "Move right", "Right", ViewerCommand::MoveRight, r);
  Item(s.is3d ? "Turn up 5 deg" : "Move up", "Up", ViewerCommand::MoveUp, r);
  Item(s.is3d ? "Turn down 5 deg" : "Move down", "Down", ViewerCommand::MoveDown, r);
  ImGui::Separator();
  Item("Write camera as code (og_camera.txt)", "Ctrl+1", ViewerCommand::WriteCamera, r);
  ImGui::EndMenu();
}

void LightMenu(const ViewerUiState& s, ViewerRequests& r) {
  if (!ImGui::BeginMenu("Light", s.is3d)) return;
  // A lamp turns about the camera's target, keeping its distance; a parallel light turns its rays.
  Item(s.lamp ? "Turn lamp left 15 deg" : "Turn light left 15 deg", nullptr, ViewerCommand::LightLeft, r);
  Item(s.lamp ? "Turn lamp right 15 deg" : "Turn light right 15 deg", nullptr, ViewerCommand::LightRight, r);
  Item(s.lamp ? "Turn lamp up 15 deg" : "Turn light up 15 deg", nullptr, ViewerCommand::LightUp, r);
  Item(s.lamp ? "Turn lamp down 15 deg" : "Turn light down 15 deg", nullptr, ViewerCommand::LightDown, r);
  Item("Lamp nearer", nullptr, ViewerCommand::LampNearer, r, s.lamp);
  Item("Lamp farther", nullptr, ViewerCommand::LampFarther, r, s.lamp);
  ImGui::Separator();
  Item("Scene's light", nullptr, ViewerCommand::LightReset, r);
  ImGui::EndMenu();
}

void HelpMenu(ViewerRequests& r) {
  if (!ImGui::BeginMenu("Help")) return;
  Item("Keys and mouse", nullptr, ViewerCommand::Help, r);
  ImGui::EndMenu();
}

// A short text button with a tooltip; `active` shows it pressed (a running animation).
void Button(const char* label, const char* tip, ViewerCommand command, ViewerRequests& r, bool enabled = true,
            bool active = false) {
  ImGui::SameLine();
  if (!enabled) ImGui::BeginDisabled();
  if (active) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
  if (ImGui::Button(label)) r.Add(command);
  if (active) ImGui::PopStyleColor();
  if (!enabled) ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tip);
}

void Gap() {
  ImGui::SameLine();
  ImGui::TextDisabled("|");
}

}  // namespace

float ViewerBars::MenuHeight() { return ImGui::GetFrameHeight(); }
float ViewerBars::ButtonBarHeight() { return ImGui::GetFrameHeight() + 2 * ImGui::GetStyle().WindowPadding.y; }
float ViewerBars::StatusBarHeight() { return ImGui::GetTextLineHeight() + 2 * ImGui::GetStyle().WindowPadding.y; }

ViewerArea ViewerBars::Area(float window_width, float window_height) {
  const float top = MenuHeight() + ButtonBarHeight();
  const float height = window_height - top - StatusBarHeight();
  return {0, top, window_width, height > 1 ? height : 1};
}

void ViewerBars::DrawMenuBar(const ViewerUiState& s, ViewerRequests& r) const {
  if (!ImGui::BeginMainMenuBar()) return;
  ProgramMenu(s, r);
  ImageMenu(s, r);
  SpecialViewsMenu(s, r);
  CameraMenu(s, r);
  LightMenu(s, r);
  HelpMenu(r);
  ImGui::EndMainMenuBar();
}

void ViewerBars::DrawButtonBar(const ViewerUiState& s, ViewerRequests& r) const {
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(screen->Pos.x, screen->Pos.y + MenuHeight()));
  ImGui::SetNextWindowSize(ImVec2(screen->Size.x, ButtonBarHeight()));
  if (ImGui::Begin("##buttons", nullptr, kBarFlags)) {
    ImGui::Dummy(ImVec2(0, 0));  // lets every button start with SameLine
    Button("Fps", "start/stop the animation (Ctrl+F)", ViewerCommand::ToggleAnimation, r, true, s.animating && !s.rotating);
    Button("R", "animation with rotation about z (Ctrl+R)", ViewerCommand::ToggleRotation, r, true, s.animating && s.rotating);
    Button("N", "next frame (Ctrl+N)", ViewerCommand::NextFrame, r);
    Button("Rst", "restart the program (Ctrl+Shift+R)", ViewerCommand::Restart, r, s.can_restart);
    Gap();
    Button("+", "zoom in", ViewerCommand::ZoomIn, r);
    Button("-", "zoom out", ViewerCommand::ZoomOut, r);
    Button("Top", "top view", ViewerCommand::TopView, r, s.is3d);
    Button("Front", "front view", ViewerCommand::FrontView, r, s.is3d);
    Button("Side", "right side view", ViewerCommand::RightSideView, r, s.is3d);
    Button("Cam", "write the camera as code to og_camera.txt (Ctrl+1)", ViewerCommand::WriteCamera, r);
    Gap();
    Button("PNG", "export the image as PNG", ViewerCommand::ExportPng, r);
    Button("SVG", "export the image as SVG", ViewerCommand::ExportSvg, r);
    Gap();
    Button("<", "previous scene (PageUp)", ViewerCommand::PreviousScene, r);
    Button(">", "next scene (PageDown)", ViewerCommand::NextScene, r);
    Button("Src", "show the source code", ViewerCommand::ShowSource, r);
    Button("?", "keys and mouse", ViewerCommand::Help, r);
  }
  ImGui::End();
}

void ViewerBars::DrawStatusBar(const std::string& line) const {
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  const float height = StatusBarHeight();
  ImGui::SetNextWindowPos(ImVec2(screen->Pos.x, screen->Pos.y + screen->Size.y - height));
  ImGui::SetNextWindowSize(ImVec2(screen->Size.x, height));
  if (ImGui::Begin("##status", nullptr, kBarFlags)) ImGui::TextUnformatted(line.c_str());
  ImGui::End();
}

}  // namespace og
