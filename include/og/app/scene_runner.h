/// SceneRunner: drives a scene frame by frame — Init, then Projection::Def + Draw for each frame,
/// Animate between frames — for the command line, the tests and the window alike.
#pragma once
#include <utility>
#include <string>
#include <vector>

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
  // Frame k (1-based) as a run from the start shows it — Draw and Animate of frames 1 … k − 1
  // in turn, then Draw — restarting when k lies behind the current frame. The frames on the way
  // are drawn too (a scene may change its state in Draw); a frame already drawn is returned as
  // it is, not drawn twice (unless it depends on the image size and that changed: then the
  // scene runs again from the start).
  const Frame& DrawFrame(int k);
  int FrameNum() const;
  // A scripted keyboard: keys[k − 1] is pressed while frame k is shown — TheKeyPressed( ) returns
  // it in that frame's Draw and in the Animate after it (0: no key). Without a script the runner
  // leaves the key to its caller (the window).
  void SetKeys(std::vector<int> keys) { keys_ = std::move(keys); }
  // The size of the picture the frames are drawn for (default 1280 × 720): Draw finds it in the
  // frame (Frame::width, height), and pixel pictures are computed at it (PixelCanvas::Fit( )).
  void SetImageSize(int width, int height);
  const SceneInfo& Info() const { return info_; }
  const Frame& LastFrame() const { return frame_; }
  // Exchanges the frame drawn last with `other`: a caller that keeps frames (the window) takes the
  // new one without copying it and hands back its old one, whose storage the next Draw reuses.
  void SwapFrame(Frame& other) {
    std::swap(frame_, other);
    drawn_frame_ = 0;  // frame_ is the caller's old frame now
  }

 private:
  template <class F>
  void Call(const char* phase, F&& f);
  void Project();  // Projection::Def for the current frame
  int projected_frame_ = 0;  // the frame whose Projection::Def ran last
  int drawn_frame_ = 0;      // the frame whose Draw made frame_ (0: none)
  SceneInfo info_;
  Frame frame_;
  bool started_ = false;
  std::vector<int> keys_;
  int width_ = 1280, height_ = 720;
  void PressScriptedKey() const;
};

// "k k j ." → {'k', 'k', 'j', 0}: keys of one character separated by spaces, "." for no key.
// Throws og::Error naming the bad token.
std::vector<int> ParseKeys(const std::string& text);

}  // namespace og
