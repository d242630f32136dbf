#include "og/app/viewer_camera.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace og {

namespace {

// Closest elevation to a pole an orbit may reach: at the pole the up direction is undefined.
constexpr Real kMaxElevation = 89.0;

Real Elevation(const V3d& d) { return Deg(std::asin(std::clamp(d.z / d.Length(), -1.0, 1.0))); }

// Straight above (or below) the target the azimuth is undefined and turning about the vertical
// would do nothing; a hair toward -y keeps the picture (x right, y up) and makes it turnable.
V3d OffThePole(const V3d& d) {
  const Real r = d.Length();
  if (std::hypot(d.x, d.y) > 1e-6 * r) return d;
  return {0, -1e-5 * r, d.z};
}

std::string Format(const char* pattern, Real a, Real b, Real c) {
  char line[160];
  std::snprintf(line, sizeof line, pattern, a, b, c);
  return line;
}

}  // namespace

void ZoomView(View& view, Real factor) {
  if (!(factor > 0)) return;
  if (view.Is2d()) {
    Window2d& w = view.window;
    const Real cx = (w.x1 + w.x2) / 2, cy = (w.y1 + w.y2) / 2;
    const Real hw = (w.x2 - w.x1) / (2 * factor), hh = (w.y2 - w.y1) / (2 * factor);
    w = {cx - hw, cx + hw, cy - hh, cy + hh};
  } else if (view.camera.ortho) {
    view.camera.ortho_height /= factor;
  } else {
    Camera& c = view.camera;
    c.eye = c.target + (c.eye - c.target) / factor;
  }
}

void PanView(View& view, Real fraction_x, Real fraction_y) {
  if (!view.Is2d()) return;
  Window2d& w = view.window;
  // The content moves right when the window moves left.
  const Real dx = -fraction_x * (w.x2 - w.x1), dy = -fraction_y * (w.y2 - w.y1);
  w = {w.x1 + dx, w.x2 + dx, w.y1 + dy, w.y2 + dy};
}

void DragView(View& view, Real dx, Real dy, int width, int height) {
  if (!view.Is2d() || width <= 0 || height <= 0) return;
  const Real s = view.PixelsPerUnit(width, height);
  const Window2d& w = view.window;
  PanView(view, dx / s / (w.x2 - w.x1), -dy / s / (w.y2 - w.y1));  // pixel y points down
}

V3d TurnDirection(const V3d& d, Real horizontal_degrees, Real vertical_degrees) {
  const Real r = d.Length();
  if (!(r > 0)) return d;
  const Real azimuth = std::atan2(d.y, d.x) + Arc(horizontal_degrees);
  const Real old_elevation = Elevation(d);
  // Tilting stops short of the poles, but never pushes a direction that is already closer to one.
  const Real limit = std::max(kMaxElevation, std::abs(old_elevation));
  const Real e = Arc(std::clamp(old_elevation + vertical_degrees, -limit, limit));
  return {r * std::cos(e) * std::cos(azimuth), r * std::cos(e) * std::sin(azimuth), r * std::sin(e)};
}

void OrbitView(View& view, Real horizontal_degrees, Real vertical_degrees) {
  if (view.Is2d()) return;
  Camera& c = view.camera;
  c.eye = c.target + TurnDirection(OffThePole(c.eye - c.target), horizontal_degrees, vertical_degrees);
}

void SetSpecialView(View& view, SpecialView which) {
  if (view.Is2d()) return;
  Camera& c = view.camera;
  const Real distance = c.eye.Distance(c.target);
  switch (which) {
    case SpecialView::Top: c.eye = c.target + OffThePole(V3d(0, 0, distance)); break;
    case SpecialView::Front: c.eye = c.target + V3d(0, -distance, 0); break;
    case SpecialView::RightSide: c.eye = c.target + V3d(distance, 0, 0); break;
  }
}

std::string ProjectionCode(const View& view) {
  if (view.Is2d()) {
    const Window2d& w = view.window;
    char line[200];
    std::snprintf(line, sizeof line, "xyCoordinates( %.3f, %.3f, %.3f, %.3f );\n", w.x1, w.x2, w.y1, w.y2);
    return line;
  }
  const Camera& c = view.camera;
  std::string code = Format(c.ortho ? "DefaultOrthoProj( %.3f, %.3f, %.3f );\n" : "DefaultCamera( %.3f, %.3f, %.3f );\n",
                            c.eye.x, c.eye.y, c.eye.z);
  if (!(c.target == P3d(0, 0, 0))) code += Format("ChangeTarget( %.3f, %.3f, %.3f );\n", c.target.x, c.target.y, c.target.z);
  if (c.has_depth_range) {
    char line[120];
    std::snprintf(line, sizeof line, "SetDepthRange( %.3f, %.3f );\n", c.depth_min, c.depth_max);
    code += line;
  }
  return code;
}

}  // namespace og
