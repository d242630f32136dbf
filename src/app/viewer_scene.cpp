#include "og/app/viewer_scene.h"

#include <algorithm>
#include <exception>

#include "og/app/settings.h"

namespace og {

ViewerScene::ViewerScene(const SceneInfo& info, const SceneLimits& limits) : runner_(OpenScene(info, limits)) {}

// Runs a scene phase with the pending key; an error pauses the scene with its message.
template <class F>
bool ViewerScene::Guard(F&& f) {
  if (Failed()) return false;
  runner_->PressKey(pending_key_);
  pending_key_ = 0;
  try {
    f();
  } catch (const std::exception& e) {
    error_ = e.what();  // the host has put the scene's name in front
  }
  runner_->PressKey(0);
  return !Failed();
}

void ViewerScene::DrawWithView() {
  // Projection::Def sets the view only the first time: afterwards the viewer's copy (which the
  // user may have turned or zoomed) is what the scene keeps drawing with.
  if (has_view_) runner_->UseView(view_);
  runner_->Draw();
  runner_->SwapFrame(frame_);
  scene_light_ = frame_.light;
  scene_lamp_ = frame_.light_point;
  scene_items_ = frame_.items.size();
  ApplyLight();
  view_ = runner_->SceneView();  // a scene that sets its view in every frame still wins
  has_view_ = true;
  ++revision_;
}

bool ViewerScene::Restart() {
  error_.clear();
  has_view_ = false;
  light_.reset();
  lamp_.reset();
  return Guard([&] {
    runner_->Start();
    DrawWithView();
  });
}

bool ViewerScene::Resume(const ViewerScene& old) {
  error_.clear();
  has_view_ = false;
  light_ = old.light_;
  lamp_ = old.lamp_;
  const int frame = old.Failed() ? 1 : old.FrameNum();
  return Guard([&] {
    runner_->Start();
    if (frame > 1) {
      runner_->DrawFrame(frame - 1);  // every frame on the way, as DrawFrame( frame ) would
      runner_->Advance();
    }
    DrawWithView();  // the scene's own view: which kind it is
    if (old.has_view_ && old.view_.kind == view_.kind && !(old.view_.window == view_.window && old.view_.camera == view_.camera)) {
      view_ = old.view_;
      DrawWithView();
    }
  });
}

bool ViewerScene::Redraw() {
  return Guard([&] { DrawWithView(); });
}

bool ViewerScene::Step() {
  return Guard([&] {
    runner_->Advance();
    DrawWithView();
  });
}

void ViewerScene::SetView(const View& view) {
  view_ = view;
  has_view_ = true;
}

bool ViewerScene::SetImageSize(int width, int height) {
  try {
    runner_->SetImageSize(width, height);
  } catch (const std::exception& e) {
    if (error_.empty()) error_ = e.what();  // a worker found gone: shown as any error of the scene
    return false;
  }
  return frame_.uses_size && (frame_.width != width || frame_.height != height);
}

void ViewerScene::ApplyLight() {
  frame_.items.erase(frame_.items.begin() + static_cast<std::ptrdiff_t>(scene_items_), frame_.items.end());
  frame_.light = scene_light_;
  frame_.light_point = scene_lamp_;
  if (!frame_.central_light) {
    if (light_) frame_.light = *light_;
    return;
  }
  if (!lamp_) return;
  frame_.light_point = *lamp_;
  // As PointLight sets it: the direction from the target toward the lamp.
  const V3d toward = *lamp_ - frame_.view.camera.target;
  if (toward.Length() > 0) frame_.light = toward;
  // The mark: three axis-parallel arms of a fortieth of the lamp's distance from the target.
  const Real arm = std::max<Real>(0.025 * toward.Length(), 1e-3);
  for (const V3d& d : {V3d(arm, 0, 0), V3d(0, arm, 0), V3d(0, 0, arm)})
    frame_.AddSegment(*lamp_ - d, *lamp_ + d, Style{Orange, static_cast<float>(THICK)});
}

void ViewerScene::SetLight(const V3d& light) {
  light_ = light;
  ApplyLight();
  ++revision_;
}

void ViewerScene::SetLamp(const P3d& lamp) {
  lamp_ = lamp;
  ApplyLight();
  ++revision_;
}

void ViewerScene::ResetLight() {
  light_.reset();
  lamp_.reset();
  ApplyLight();
  ++revision_;
}

int ViewerScene::FrameNum() const { return runner_->FrameNum(); }
// og.ini's allow_restart makes every scene restartable, as if it called AllowRestart( ).
bool ViewerScene::AllowsRestart() const { return runner_->AllowsRestart() || Settings::Current().allow_restart; }

}  // namespace og
