// ViewerCommand and ViewerRequests: what the window's keys, mouse, menus, buttons and dialogs ask
// for in one pass of the loop; the viewer carries them out afterwards, in one place.
#pragma once
#include <vector>

namespace og {

enum class ViewerCommand {
  Restart, ShowSource, NextScene, PreviousScene, Quit, Cancel,
  ExportPng, ExportSvg, ExportPdf, ExportEps, ExportPov, ExportPovPng, WindowDimensions,
  TopView, FrontView, RightSideView,
  ZoomIn, ZoomOut,
  MoveLeft, MoveRight, MoveUp, MoveDown,  // arrow keys: move the 2D image, turn the 3D camera by 5°
  LightLeft, LightRight, LightUp, LightDown, LampNearer, LampFarther, LightReset,
  ToggleAnimation, ToggleRotation, NextFrame, WriteCamera, Help,
};

struct ViewerRequests {
  std::vector<ViewerCommand> commands;
  int scene_key = 0;               // a character for the scene's TheKeyPressed( )
  int width = 0, height = 0;       // a new window size (0: unchanged)
  double orbit_x = 0, orbit_y = 0;  // degrees to turn a 3D camera (left drag)
  double drag_x = 0, drag_y = 0;    // pixels to move a 2D image (left drag; y down)
  double zoom = 1;                  // zoom factor (right drag, wheel)

  void Add(ViewerCommand c) { commands.push_back(c); }
};

}  // namespace og
