// SceneRunner: drives a scene frame by frame — Init, then Projection::Def + Draw for each frame,
// Animate between frames — for the command line, the tests and the window alike.
#pragma once
#include "og/app/scene_info.h"
#include "og/draw/frame.h"

namespace og {

class SceneRunner {
 public:
  explicit SceneRunner(const SceneInfo& info);
  ~SceneRunner();  // calls CleanUp once if the scene was started
  SceneRunner(const SceneRunner&) = delete;
  SceneRunner& operator=(const SceneRunner&) = delete;

  // Calls Init (again, for a restart) and goes to frame 1. Errors from the scene come as og::Error
  // with the scene's name in front.
  void Start();
  // The frame as drawn now (Projection::Def, then Draw).
  const Frame& Draw();
  // Animate, then the next frame number. A frame that was not drawn still gets its call of
  // Projection::Def first, so the camera exists for Animate and changes made there frame by
  // frame (handbook 3.2, manipulate_camera1) add up as in the window.
  void Advance();
  // Draws frame k (1-based), restarting when k lies behind the current frame.
  const Frame& DrawFrame(int k);
  int FrameNum() const;
  const SceneInfo& Info() const { return info_; }
  const Frame& LastFrame() const { return frame_; }

 private:
  template <class F>
  void Call(const char* phase, F&& f);
  void Project();  // Projection::Def for the current frame
  int projected_frame_ = 0;  // the frame whose Projection::Def ran last
  SceneInfo info_;
  Frame frame_;
  bool started_ = false;
};

}  // namespace og
