// ViewerBars: the handbook window's menu bar, the button bar under it and the status bar at the
// bottom (Dear ImGui); the scene is shown in the area between them.
#pragma once
#include <string>

#include "viewer_command.h"

namespace og {

// What the menus and buttons need to know to enable and label their items.
struct ViewerUiState {
  bool is3d = false;
  bool can_restart = false;
  bool animating = false;
  bool rotating = false;
  bool lamp = false;  // the frame's light is central: the Light menu moves the lamp
};

// The drawing area in window coordinates (as ImGui counts them).
struct ViewerArea {
  float x = 0, y = 0, width = 0, height = 0;
};

class ViewerBars {
 public:
  // The area left for the scene in a window of that size (call inside an ImGui frame).
  static ViewerArea Area(float window_width, float window_height);
  void DrawMenuBar(const ViewerUiState& state, ViewerRequests& requests) const;
  void DrawButtonBar(const ViewerUiState& state, ViewerRequests& requests) const;
  void DrawStatusBar(const std::string& line) const;

 private:
  static float MenuHeight();
  static float ButtonBarHeight();
  static float StatusBarHeight();
};

}  // namespace og
