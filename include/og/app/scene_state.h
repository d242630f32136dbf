/// SceneState: the handbook's program-wide state — frame number, first-time flag, the view that
/// Projection::Def sets, and the options a scene asks for (HiQuality, AllowRestart, Silent).
#pragma once
#include "og/core/p3d.h"
#include "og/core/v3d.h"
#include "og/draw/view.h"

namespace og {

struct SceneState {
  int frame_num = 1;
  bool very_first_time = true;
  bool hi_quality = false;
  bool allow_restart = false;
  bool silent = false;
  int key_pressed = 0;  // the key handed to the scene for this frame, 0 for none
  View view;
  V3d light{1, 1, 1};  // direction toward the parallel light (ParallelLight)
  bool shadows = false;        // CastShadows
  bool central_light = false;  // PointLight, until the next ParallelLight
  P3d light_point;
};

// The state of the scene that runs now (one at a time; the runner resets it on start).
SceneState& CurrentSceneState();

}  // namespace og
