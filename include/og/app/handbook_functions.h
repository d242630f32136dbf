// The handbook's scene-level functions: window and camera set-up, frame number, program options.
#pragma once
#include "og/core/p3d.h"
#include "og/core/real.h"
#include "og/geo3d/str_l3d.h"

namespace og {

// Projection::Def
bool VeryFirstTime();  // true only in the first call of Projection::Def after a (re)start
void xyCoordinates(Real x1, Real x2, Real y1, Real y2);  // a 2D window showing at least that rectangle
void DefaultCamera(Real x, Real y, Real z);     // perspective from (x, y, z) toward the origin
void DefaultOrthoProj(Real x, Real y, Real z);  // normal projection in direction (x, y, z)

// The camera of a 3D view (handbook 3.2); angles in degrees. Each throws og::Error for a 2D view
// or degenerate input (eye at the target, zero or negative factors).
void ChangeTarget(Real x, Real y, Real z);
void ChangeFocus(Real focal_length);      // millimetres of a 24 mm high film: the opening angle
void SwitchToNormalProjection();          // orthographic, same direction
void SwitchToPerspective();
void ZoomIn(Real factor = 1.1);           // closer (perspective) or a smaller window (ortho)
void ZoomOut(Real factor = 1.1);
void RotateHorizontally(Real degrees);    // the eye about the vertical line through the target
void RotateVertically(Real degrees);      // the eye up or down about the horizontal axis
// Depth range (handbook 3.2): signed distances from the plane through the target normal to the
// principal ray, positive toward the eye; throws og::Error unless min < max.
void SetDepthRange(Real min, Real max);
void ParallelLight(Real x, Real y, Real z);  // light from the direction (x, y, z)
void PointLight(Real x, Real y, Real z);     // a central light at the point (x, y, z), until ParallelLight
void PointLight(const P3d& light_point);
// Cast shadows (on by default with the argument true): every renderer darkens what the light
// does not reach — from the scene on, or for the frames drawn while it is on.
void CastShadows(bool on_off = true);
P3d LightPoint();                            // the central light's point
P3d GetPosition();                        // the eye point

/// The camera functions as members, callable anywhere (handbook 3.2: TheCamera.ZoomIn( 1.02 )).
struct CameraAccess {
  void ChangeTarget(Real x, Real y, Real z) const { og::ChangeTarget(x, y, z); }
  void ChangeFocus(Real focal_length) const { og::ChangeFocus(focal_length); }
  void SwitchToNormalProjection() const { og::SwitchToNormalProjection(); }
  void SwitchToPerspective() const { og::SwitchToPerspective(); }
  void ZoomIn(Real factor = 1.1) const { og::ZoomIn(factor); }
  void ZoomOut(Real factor = 1.1) const { og::ZoomOut(factor); }
  void RotateHorizontally(Real degrees) const { og::RotateHorizontally(degrees); }
  void RotateVertically(Real degrees) const { og::RotateVertically(degrees); }
  void SetDepthRange(Real min, Real max) const { og::SetDepthRange(min, max); }
  P3d GetPosition() const { return og::GetPosition(); }
};
inline constexpr CameraAccess TheCamera{};

/// The direction toward the parallel light, as the handbook's global LightDirection:
/// LightDirection( ) reads it, LightDirection.Rotate( Zaxis, 5 ) turns it.
struct LightDirectionAccess {
  V3d operator()() const;
  operator V3d() const { return (*this)(); }  // NOLINT: used where the handbook reads the vector
  // Turns the direction about the axis's direction (its position does not matter for a direction).
  void Rotate(const StrL3d& axis, Real degrees) const;
};
inline constexpr LightDirectionAccess LightDirection{};

// Scene
int FrameNum();        // 1 for the first frame, +1 after each Animate
void HiQuality();      // accepted: output is always of high quality
void AllowRestart();   // the scene may be restarted (menu, <Ctrl+Shift+R>)
void Silent();         // Write( ) and Print( ) stay quiet
int TheKeyPressed();   // the key handed to the scene in this frame, 0 for none
// Not in the handbook: Essential( true ) … Essential( false ) brackets what the picture is about
// (the curve, the mechanism, the solid the caption names). The gallery's checks require these
// items to lie whole inside the picture at 4:3 and 16:9 on every sampled frame; the drawing is
// unchanged. Lines running off to infinity, axes and backgrounds stay outside the brackets.
void Essential(bool on_off);
// printf-style message to the console (the handbook's message window); quiet after Silent( ).
void Write(const char* format, ...) __attribute__((format(printf, 1, 2)));
// Stops the scene with a message: the runtime reports it as an error and exits cleanly.
[[noreturn]] void SafeExit(const char* message);

}  // namespace og
