#include "viewer_input.h"

#include <imgui.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>

namespace og {

namespace {

struct KeyBinding {
  int key;
  bool ctrl, shift;  // shift counts only together with ctrl
  ViewerCommand command;
};

// The handbook's keys (Help menu lists the same).
constexpr KeyBinding kBindings[] = {
    {GLFW_KEY_R, true, true, ViewerCommand::Restart},
    {GLFW_KEY_R, true, false, ViewerCommand::ToggleRotation},
    {GLFW_KEY_F, true, false, ViewerCommand::ToggleAnimation},
    {GLFW_KEY_N, true, false, ViewerCommand::NextFrame},
    {GLFW_KEY_W, true, false, ViewerCommand::WindowDimensions},
    {GLFW_KEY_Q, true, false, ViewerCommand::Quit},
    {GLFW_KEY_1, true, false, ViewerCommand::WriteCamera},
    {GLFW_KEY_ESCAPE, false, false, ViewerCommand::Cancel},
    {GLFW_KEY_PAGE_DOWN, false, false, ViewerCommand::NextScene},
    {GLFW_KEY_PAGE_UP, false, false, ViewerCommand::PreviousScene},
    {GLFW_KEY_LEFT, false, false, ViewerCommand::MoveLeft},
    {GLFW_KEY_RIGHT, false, false, ViewerCommand::MoveRight},
    {GLFW_KEY_UP, false, false, ViewerCommand::MoveUp},
    {GLFW_KEY_DOWN, false, false, ViewerCommand::MoveDown},
};

constexpr double kDegreesPerPixel = 0.3;
constexpr double kZoomPerPixel = 0.005;
constexpr double kZoomPerWheelStep = 1.1;

void ReadKeys(const std::vector<ViewerKeyPress>& keys, ViewerRequests& requests) {
  for (const ViewerKeyPress& k : keys)
    for (const KeyBinding& b : kBindings)
      if (b.key == k.key && b.ctrl == k.ctrl && (!b.ctrl || b.shift == k.shift)) requests.Add(b.command);
}

// Plain typed characters belong to the scene (with Ctrl or Alt they are the viewer's).
void ReadCharacters(const ImGuiIO& io, ViewerRequests& requests) {
  if (io.KeyCtrl || io.KeyAlt) return;
  for (const ImWchar c : io.InputQueueCharacters)
    if (c >= 32 && c != 127) requests.scene_key = c;
}

void ReadMouse(const ImGuiIO& io, ViewerRequests& requests) {
  const double dx = io.MouseDelta.x * io.DisplayFramebufferScale.x;
  const double dy = io.MouseDelta.y * io.DisplayFramebufferScale.y;
  // A button released in this frame still counts: its last movement came before the release.
  const auto held = [&](int button) { return io.MouseDown[button] || io.MouseReleased[button]; };
  if (held(ImGuiMouseButton_Left)) {
    requests.drag_x += dx;
    requests.drag_y += dy;
    requests.orbit_x -= dx * kDegreesPerPixel;  // dragging right turns the scene to the right
    requests.orbit_y += dy * kDegreesPerPixel;
  }
  if (held(ImGuiMouseButton_Right)) requests.zoom *= std::exp(-dy * kZoomPerPixel);
  if (io.MouseWheel != 0) requests.zoom *= std::pow(kZoomPerWheelStep, io.MouseWheel);
}

}  // namespace

void ReadViewerInput(const std::vector<ViewerKeyPress>& keys, ViewerRequests& requests) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantTextInput) {  // typing into a dialog's field is not a command
    ReadKeys(keys, requests);
    ReadCharacters(io, requests);
  }
  if (!io.WantCaptureMouse) ReadMouse(io, requests);
}

}  // namespace og
