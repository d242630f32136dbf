/// View: how world coordinates reach the image — a 2D world window or a 3D camera.
#pragma once
#include "og/core/mat4.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"

namespace og {

/// The world rectangle [x1, x2] × [y1, y2] that must be visible (handbook: xyCoordinates).
struct Window2d {
  Real x1 = -12, x2 = 12, y1 = -10, y2 = 10;
  bool operator==(const Window2d&) const = default;
};

/// A camera looking from `eye` at `target`; orthographic when `ortho` (handbook: Ortho3d).
struct Camera {
  P3d eye{28, 18, 12};
  P3d target{0, 0, 0};
  V3d up{0, 0, 1};
  Real fov_degrees = 30;   // vertical opening angle of the perspective
  bool ortho = false;
  Real ortho_height = 20;  // visible height of an orthographic view in world units
  // The handbook's SetDepthRange( min, max ): what lies nearer than `depth_max` or farther than
  // `depth_min` from the plane through the target normal to the principal ray (distances
  // positive toward the eye) is clipped, and the depth buffer's precision spans only that slab.
  // Without it the range reaches from just in front of the eye to far behind the target.
  bool has_depth_range = false;
  Real depth_min = -40, depth_max = 40;
  bool operator==(const Camera&) const = default;
  // The unit directions of the image: right, up, and forward (from the eye to the target);
  // throws og::Error when the eye equals the target.
  void Basis(V3d& right, V3d& top, V3d& forward) const;
  // Half the visible height at the target, in world units.
  Real HalfHeightAtTarget() const;
  // The distances from the eye along the principal ray where the view begins and ends.
  void NearFar(Real& near, Real& far) const;
};

class View {
 public:
  enum Kind { TwoD, ThreeD };
  // The requested 2D window "fits nicely" (handbook 1.5): 5% margin on each side.
  static constexpr Real kWindowMargin = 1.1;

  Kind kind = TwoD;
  Window2d window;
  Camera camera;

  bool Is2d() const { return kind == TwoD; }
  // "2D", "Perspective" or "Ortho3d", as in the handbook's status bar.
  const char* Name() const;

  // World → clip coordinates for an image of width × height pixels. In 2D the window is centred
  // and keeps its aspect ratio with a 5% margin, so the whole window is visible.
  Mat4 WorldToClip(int width, int height) const;
  // World → pixel coordinates (x right, y down) for that image; z is depth in [-1, 1].
  P3d ToPixel(const P3d& world, int width, int height) const;
  // Pixels per world unit in 2D (the matched viewport's scale).
  Real PixelsPerUnit(int width, int height) const;
  // The world rectangle visible in a 2D image of that size (wider or taller than the window).
  Window2d VisibleWindow(int width, int height) const;
};

}  // namespace og
