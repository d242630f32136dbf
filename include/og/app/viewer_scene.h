/// ViewerScene: the scene as the window runs it — a SceneHost (this process for the gallery's
/// scenes, a worker process for a user's file) whose view the user may change (kept across
/// frames, reset by a restart), a key handed to the scene, and errors kept as messages instead of
/// ending the program: after a crash of a user's scene the last good frame stays.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "og/app/scene_host.h"
#include "og/app/scene_info.h"
#include "og/draw/frame.h"

namespace og {

class ViewerScene {
 public:
  // Does not start the scene: call Restart().
  explicit ViewerScene(const SceneInfo& info, const SceneLimits& limits = {});

  // Each returns false when the scene threw; ErrorMessage() then holds it and the scene
  // stays paused (Redraw and Step do nothing) until the next Restart.
  bool Restart();  // Init, then frame 1 with the scene's own view
  bool Redraw();   // Projection::Def + Draw of the current frame with the viewer's view
  bool Step();     // Animate, then Draw of the next frame
  // Init, then the frame `old` shows (frame 1 when old failed), drawn with old's camera when the
  // scene draws in the same kind of view (2D or 3D), and old's light: the scene reloaded after
  // an edit of its file, where the user left the old one.
  bool Resume(const ViewerScene& old);

  // The key TheKeyPressed() returns during the next Redraw or Step (then 0 again).
  void HandKey(int key) { pending_key_ = key; }
  // The view the next Redraw uses; known after the first frame.
  const View& GetView() const { return view_; }
  void SetView(const View& view);
  // The size of the picture the frames are drawn for (the canvas's pixels). True when the last
  // frame depends on the size (Frame::uses_size) and was drawn for another: Redraw it.
  bool SetImageSize(int width, int height);
  // The light the user moved, put on every frame until the next Restart: the direction of a
  // parallel light, or where the lamp is in frames with a central light (marked there by a small
  // orange star of lines, which cast no shadows). ResetLight gives the scene's own back.
  void SetLight(const V3d& light);
  void SetLamp(const P3d& lamp);
  void ResetLight();

  const Frame& LastFrame() const { return frame_; }   // the last frame drawn without an error
  long Revision() const { return revision_; }          // changes whenever LastFrame() changes
  const std::string& ErrorMessage() const { return error_; }
  bool Failed() const { return !error_.empty(); }
  int FrameNum() const;
  bool AllowsRestart() const;
  const SceneInfo& Info() const { return runner_->Info(); }

 private:
  template <class F>
  bool Guard(F&& f);
  void DrawWithView();
  void ApplyLight();  // the user's light on the scene's frame

  std::unique_ptr<SceneHost> runner_;
  Frame frame_;
  View view_;
  bool has_view_ = false;  // false until the scene's Projection::Def has set the view
  std::optional<V3d> light_;
  std::optional<P3d> lamp_;
  V3d scene_light_;        // the light the scene's last frame came with
  P3d scene_lamp_;
  std::size_t scene_items_ = 0;  // the scene's items in frame_; the lamp's mark follows them
  int pending_key_ = 0;
  long revision_ = 0;
  std::string error_;
};

}  // namespace og
