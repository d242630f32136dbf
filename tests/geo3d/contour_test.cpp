// ParamSurface::Contour: every silhouette point has a normal perpendicular to the view ray, and
// the silhouettes of a sphere are the circles the geometry predicts.
#include <gtest/gtest.h>

#include <cmath>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/surf_of_revol.h"

namespace og {
namespace {

// A user surface as in the handbook: an elliptic paraboloid-like bump with a saddle.
class Bump : public ParamSurface {
 public:
  P3d SurfacePoint(Real u, Real v) override { return P3d(u, v, 0.3 * u * u - 0.2 * v * v + 0.5 * std::sin(u * v)); }
};

// |n · ray| for the unit ray from the eye (perspective) or the view direction (ortho).
Real Deviation(ParamSurface& s, const Camera& c, const P3d& p, Real u, Real v) {
  const V3d ray = c.ortho ? (c.eye - c.target).Normalized() : (c.eye - p).Normalized();
  return std::fabs(s.Normal(u, v) * ray);
}

TEST(Contour, SphereSilhouetteInPerspectiveIsTheCircleOfTangency) {
  Sphere s;
  s.Def(Orange, P3d(1, 2, 3), 2, 30);
  Camera c;
  c.eye = P3d(11, 2, 3);  // distance d = 10 from the centre
  c.target = P3d(1, 2, 3);
  const auto chains = s.ContourPoints(c);
  ASSERT_FALSE(chains.empty());
  std::size_t count = 0;
  for (const auto& chain : chains)
    for (const P3d& p : chain) {
      ++count;
      // on the sphere, and the tangent from the eye: (p − m)·(e − p) = 0 ⇔ x − 1 = r²/d
      EXPECT_NEAR(p.Distance(P3d(1, 2, 3)), 2, 1e-9);
      EXPECT_NEAR(p.x - 1, 4.0 / 10, 1e-7) << p.x << " " << p.y << " " << p.z;
    }
  EXPECT_GT(count, 40u);
}

TEST(Contour, NormalsArePerpendicularToTheViewRayAfterMoving) {
  Bump b;
  b.Def(Yellow, 30, 30, -2, 2, -2, 2);
  b.Rotate(Xaxis, 35);
  b.Translate(1, -1, 2);
  for (const bool ortho : {false, true}) {
    Camera c;
    c.eye = P3d(12, -9, 6);
    c.ortho = ortho;
    const auto chains = b.ContourParameters(c);
    ASSERT_FALSE(chains.empty()) << ortho;
    std::size_t count = 0;
    for (const auto& chain : chains)
      for (const P2d& uv : chain) {
        ++count;
        EXPECT_LT(Deviation(b, c, b.Point(uv.x, uv.y), uv.x, uv.y), 1e-9) << ortho << " " << uv.x << " " << uv.y;
      }
    EXPECT_GT(count, 20u);
  }
}

TEST(Contour, DrawnAsPolylinesMovedTowardTheEye) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(20, 0, 0);
  ScopedFrame scope(frame);
  Torus t;
  t.Def(Blue, Origin, 3, 1, 40, 20);
  t.Contour(Black, MEDIUM);
  ASSERT_GE(frame.items.size(), 2u);  // seen from the side: at least the outer outline pieces
  for (const auto& item : frame.items) {
    const auto& line = std::get<Polyline>(item);
    EXPECT_GT(line.style.offset, 0);
    EXPECT_GE(line.points.size(), 2u);
  }
}

TEST(Contour, NeedsACameraAndAnEyeOffTheTarget) {
  Sphere s;
  s.Def(Orange, Origin, 1);
  Camera c;
  c.eye = c.target;
  EXPECT_THROW(s.ContourPoints(c), Error);
  Frame frame;  // a 2D view
  ScopedFrame scope(frame);
  EXPECT_THROW(s.Contour(Black, THIN), Error);
}

}  // namespace
}  // namespace og
