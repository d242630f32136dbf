#include "og/app/handbook_functions.h"

#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <string>

#include "og/app/scene_state.h"
#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {

bool VeryFirstTime() { return CurrentSceneState().very_first_time; }

void xyCoordinates(Real x1, Real x2, Real y1, Real y2) {
  if (!(x2 > x1) || !(y2 > y1) || !std::isfinite(x2 - x1) || !std::isfinite(y2 - y1))
    throw Error("xyCoordinates: the window needs x1 < x2 and y1 < y2");
  View& view = CurrentSceneState().view;
  view.kind = View::TwoD;
  view.window = {x1, x2, y1, y2};
}

namespace {
void SetCamera(Real x, Real y, Real z, bool ortho) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || (x == 0 && y == 0 && z == 0))
    throw Error("DefaultCamera: the eye point must differ from the target (the origin)");
  View& view = CurrentSceneState().view;
  view.kind = View::ThreeD;
  view.camera = Camera();
  view.camera.eye = P3d(x, y, z);
  view.camera.ortho = ortho;
}
}  // namespace

void DefaultCamera(Real x, Real y, Real z) { SetCamera(x, y, z, false); }
void DefaultOrthoProj(Real x, Real y, Real z) { SetCamera(x, y, z, true); }

namespace {
Camera& CameraOf(const char* what) {
  View& view = CurrentSceneState().view;
  if (view.Is2d()) throw Error(std::string(what) + ": the scene has a 2D view, no camera (use DefaultCamera in Projection::Def)");
  return view.camera;
}
}  // namespace

void ChangeTarget(Real x, Real y, Real z) {
  Camera& c = CameraOf("ChangeTarget");
  if (c.eye == P3d(x, y, z)) throw Error("ChangeTarget: the target equals the eye point");
  c.target = P3d(x, y, z);
}

void ChangeFocus(Real focal_length) {
  if (!(focal_length > 0)) throw Error("ChangeFocus: the focal length must be positive");
  CameraOf("ChangeFocus").fov_degrees = Deg(2 * std::atan(12 / focal_length));
}

void SwitchToNormalProjection() {
  Camera& c = CameraOf("SwitchToNormalProjection");
  if (!c.ortho) c.ortho_height = 2 * c.eye.Distance(c.target) * std::tan(Arc(c.fov_degrees) / 2);  // the same picture size
  c.ortho = true;
}

void SwitchToPerspective() { CameraOf("SwitchToPerspective").ortho = false; }

void ZoomIn(Real factor) {
  if (!(factor > 0)) throw Error("ZoomIn: the factor must be positive");
  Camera& c = CameraOf("ZoomIn");
  if (c.ortho) {
    c.ortho_height /= factor;
  } else {
    c.eye = c.target + (c.eye - c.target) / factor;
  }
}

void ZoomOut(Real factor) {
  if (!(factor > 0)) throw Error("ZoomOut: the factor must be positive");
  ZoomIn(1 / factor);
}

void RotateHorizontally(Real degrees) {
  Camera& c = CameraOf("RotateHorizontally");
  const Real a = Arc(degrees), s = std::sin(a), co = std::cos(a);
  const V3d d = c.eye - c.target;
  c.eye = c.target + V3d(co * d.x - s * d.y, s * d.x + co * d.y, d.z);
}

void RotateVertically(Real degrees) {
  Camera& c = CameraOf("RotateVertically");
  const V3d d = c.eye - c.target;
  const V3d right = (d ^ c.up);
  if (!(right.Length() > 0)) throw Error("RotateVertically: the eye looks straight along the vertical");
  const V3d k = right.Normalized();
  const Real a = Arc(degrees);
  // Rodrigues' rotation of d about k; stop short of the vertical so that the view stays defined
  V3d r = std::cos(a) * d + std::sin(a) * (k ^ d) + ((1 - std::cos(a)) * (k * d)) * k;
  if ((r ^ c.up).Length() < 1e-6 * r.Length()) return;
  c.eye = c.target + r;
}

void ParallelLight(Real x, Real y, Real z) {
  if (x == 0 && y == 0 && z == 0) throw Error("ParallelLight: the light direction is the zero vector");
  CurrentSceneState().light = V3d(x, y, z);
  CurrentSceneState().central_light = false;
}

void PointLight(Real x, Real y, Real z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) throw Error("PointLight: the light point must be finite");
  SceneState& state = CurrentSceneState();
  state.central_light = true;
  state.light_point = P3d(x, y, z);
  // The direction the viewer turns and LightDirection( ) reads: from the target toward the lamp.
  const V3d toward = state.light_point - state.view.camera.target;
  if (toward.Length() > 0) state.light = toward;
}

void PointLight(const P3d& light_point) { PointLight(light_point.x, light_point.y, light_point.z); }

void CastShadows(bool on_off) { CurrentSceneState().shadows = on_off; }

P3d LightPoint() { return CurrentSceneState().light_point; }

void SetDepthRange(Real min, Real max) {
  if (!(min < max) || !std::isfinite(min) || !std::isfinite(max))
    throw Error("SetDepthRange: the range needs finite min < max");
  Camera& c = CameraOf("SetDepthRange");
  c.has_depth_range = true;
  c.depth_min = min;
  c.depth_max = max;
}

P3d GetPosition() { return CameraOf("GetPosition").eye; }

V3d LightDirectionAccess::operator()() const { return CurrentSceneState().light; }

void LightDirectionAccess::Rotate(const StrL3d& axis, Real degrees) const {
  V3d& light = CurrentSceneState().light;
  light = Rotated(light, axis.GetDir(), degrees);
}

int FrameNum() { return CurrentSceneState().frame_num; }
void HiQuality() { CurrentSceneState().hi_quality = true; }
void AllowRestart() { CurrentSceneState().allow_restart = true; }
void Silent() { CurrentSceneState().silent = true; }
int TheKeyPressed() { return CurrentSceneState().key_pressed; }
void Essential(bool on_off) { CurrentFrame().SetEssential(on_off); }

void Write(const char* format, ...) {
  if (CurrentSceneState().silent) return;
  va_list args;
  va_start(args, format);
  std::vprintf(format, args);
  va_end(args);
  std::printf("\n");
}

void SafeExit(const char* message) { throw Error(message ? message : "SafeExit"); }

}  // namespace og
