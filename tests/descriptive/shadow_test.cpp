// Cast shadows on a plane and the self-shadow boundary: the constructions of descriptive geometry
// checked against their defining properties and closed forms.
#include "og/descriptive/shadow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/box.h"
#include "og/geo3d/polyhedron.h"
#include "og/geo3d/surf_of_revol.h"

namespace og {
namespace {

const Plane kFloor(P3d(0, 0, 0), V3d(0, 0, 1));

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// The sphere's shadow under parallel light on a plane is an ellipse about the shadow of the
// centre: the minor semi-axis the radius, the major one the radius over the cosine of the angle
// between the rays and the plane's normal (the light cylinder cut obliquely).
TEST(Shadow, TheSphereUnderParallelLightCastsThePredictedEllipse) {
  std::mt19937 random(16);
  std::uniform_real_distribution<Real> unit(-1, 1);
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const V3d n = V3d(unit(random), unit(random), 2 + unit(random)).Normalized();
    const Plane plane(P3d(unit(random), unit(random), unit(random)), n);
    V3d l(unit(random), unit(random), 1.2 + unit(random));
    if (l * n < 0.2 * l.Length()) continue;
    const Shadow shadow(ShadowLight::Parallel(l), plane);
    const P3d center = plane.GetPoint() + (3 + unit(random)) * n + V3d(unit(random), unit(random), 0);
    const Real r = 1 + 0.5 * unit(random);
    const Conic3d ellipse = shadow.OfSphere(center, r);
    const Real cosine = std::fabs(n * l.Normalized());
    SCOPED_TRACE("trial " + std::to_string(trial) + ": light (" + std::to_string(l.x) + ", " + std::to_string(l.y) +
                 ", " + std::to_string(l.z) + ")");
    EXPECT_EQ(ellipse.type(), ELLIPSE);
    EXPECT_NEAR(std::max(ellipse.DistMA(), ellipse.DistMC()), r / cosine, 1e-9);
    EXPECT_NEAR(std::min(ellipse.DistMA(), ellipse.DistMC()), r, 1e-9);
    EXPECT_LT((ellipse.GetM() - shadow.OfPoint(center)).Length(), 1e-9);
    EXPECT_LT(plane.Distance(ellipse.GetM()), 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

// Under a lamp straight above the centre the shadow is a circle: the tangent cone from L cut
// normal to its axis, of radius h·r / sqrt(d² − r²) at height h of the lamp over the plane.
TEST(Shadow, TheSphereUnderALampAboveItCastsACircleOfTheConesRadius) {
  const Real r = 1, d = 4, h = 7;  // sphere centre at height h − d
  const Shadow shadow(ShadowLight::Central(P3d(0, 0, h)), kFloor);
  const Conic3d circle = shadow.OfSphere(P3d(0, 0, h - d), r);
  const Real expected = h * r / std::sqrt(d * d - r * r);
  EXPECT_NEAR(circle.DistMA(), expected, 1e-9);
  EXPECT_NEAR(circle.DistMC(), expected, 1e-9);
}

TEST(Shadow, APointsShadowLiesOnItsLightRayAndOnThePlane) {
  std::mt19937 random(8);
  std::uniform_real_distribution<Real> unit(-1, 1);
  const Plane plane(P3d(0.3, -0.2, 0.1), V3d(0.1, 0.2, 1));
  for (const bool central : {false, true}) {
    const ShadowLight light = central ? ShadowLight::Central(P3d(2, 1, 12)) : ShadowLight::Parallel(V3d(1, -2, 3));
    const Shadow shadow(light, plane);
    for (int trial = 0; trial < 50; ++trial) {
      const P3d p(3 * unit(random), 3 * unit(random), 2 + 2 * unit(random) + 3);
      const P3d s = shadow.OfPoint(p);
      SCOPED_TRACE((central ? "central, trial " : "parallel, trial ") + std::to_string(trial));
      EXPECT_LT(plane.Distance(s), 1e-12 * 10);
      const V3d ray = light.TowardLight(p), to_shadow = s - p;  // the shadow lies on the ray away from the light
      EXPECT_LT((ray ^ to_shadow).Length(), 1e-12 * 10 * to_shadow.Length());
      EXPECT_LT(ray * to_shadow, 0);
    }
  }
}

TEST(Shadow, SegmentsAndPolygonsCastTheShadowsOfTheirCorners) {
  const Shadow shadow(ShadowLight::Parallel(V3d(0, -1, 1)), kFloor);
  const auto segment = shadow.OfSegment(P3d(0, 0, 2), P3d(1, 0, 3));
  EXPECT_LT((segment[0] - P3d(0, 2, 0)).Length(), 1e-12);
  EXPECT_LT((segment[1] - P3d(1, 3, 0)).Length(), 1e-12);
  // A horizontal square casts a translated copy of itself under parallel light.
  const auto square = shadow.OfPolygon({{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
  ASSERT_EQ(square.size(), 4u);
  EXPECT_LT((square[2] - P3d(1, 2, 0)).Length(), 1e-12);
}

// A unit cube on the floor under light along (1, 1, 1)·(-1): its shadow is the hexagon of the
// bottom square and the top square moved by (−1, −1) — area 1 + 2·1 = 3.
TEST(Shadow, TheCubesShadowIsTheHullOfItsCornersShadows) {
  Box box;
  box.Def(Gray, 1, 1, 1);
  Polyhedron cube;
  cube.Def(Gray, box);
  const Shadow shadow(ShadowLight::Parallel(V3d(1, 1, 1)), kFloor);
  const auto outline = shadow.OfPolyhedron(cube);
  EXPECT_EQ(outline.size(), 6u);
  V3d twice_area;
  for (std::size_t k = 0; k < outline.size(); ++k)
    twice_area += outline[k].ToVector() ^ outline[(k + 1) % outline.size()].ToVector();
  EXPECT_NEAR(0.5 * twice_area.z, 3, 1e-12);
}

// On the self-shadow boundary the surface normal is perpendicular to the light ray.
TEST(Shadow, TheSelfShadowBoundarysNormalsArePerpendicularToTheLight) {
  Torus torus;
  torus.Def(Yellow, P3d(0, 0, 2), 4, 1.5, 48, 24);
  torus.Rotate(Xaxis, 20);
  for (const bool central : {false, true}) {
    const ShadowLight light = central ? ShadowLight::Central(P3d(3, -8, 14)) : ShadowLight::Parallel(V3d(1, -2, 3));
    const auto chains = SelfShadowBoundary(torus, light);
    ASSERT_FALSE(chains.empty());
    std::size_t points = 0;
    for (const auto& chain : chains)
      for (const P2d& uv : chain) {
        const P3d p = torus.Point(uv.x, uv.y);
        EXPECT_LT(std::fabs(torus.Normal(uv.x, uv.y) * light.TowardLight(p)), 1e-9)
            << (central ? "central" : "parallel") << " at (u, v) = (" << uv.x << ", " << uv.y << ")";
        ++points;
      }
    EXPECT_GT(points, 100u);
  }
}

TEST(Shadow, BadLightsAreRefusedInOneLine) {
  const std::string parallel = ErrorOf([] { Shadow(ShadowLight::Parallel(V3d(1, 2, 0)), kFloor); });
  EXPECT_NE(parallel.find("Shadow: the light rays are parallel to the receiving plane"), std::string::npos) << parallel;
  const std::string on_plane = ErrorOf([] { Shadow(ShadowLight::Central(P3d(3, 4, 0)), kFloor); });
  EXPECT_NE(on_plane.find("Shadow: the central light (3, 4, 0) lies on the receiving plane"), std::string::npos) << on_plane;
  Box box;
  box.Def(Gray, 2, 2, 2);
  Polyhedron cube;
  cube.Def(Gray, box);
  const Shadow lamp(ShadowLight::Central(P3d(0.5, 0.5, 0.5)), Plane(P3d(0, 0, -5), V3d(0, 0, 1)));
  const std::string inside = ErrorOf([&] { lamp.OfPolyhedron(cube); });
  EXPECT_NE(inside.find("Shadow::OfPolyhedron: the central light (0.5, 0.5, 0.5) lies inside the polyhedron"),
            std::string::npos) << inside;
  const std::string sphere = ErrorOf([&] { lamp.OfSphere(P3d(0, 0, 0), 2); });
  EXPECT_NE(sphere.find("lies inside the sphere"), std::string::npos) << sphere;
  const std::string behind = ErrorOf([&] { lamp.OfPoint(P3d(0, 0, -6)); });
  EXPECT_NE(behind.find("does not lie between the light and the receiving plane"), std::string::npos) << behind;
  for (const std::string& message : {parallel, on_plane, inside, sphere, behind})
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// A frame that casts shadows from a lamp at `lamp`, current while the test shades into it.
Frame LampFrame(const P3d& lamp) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.shadows = true;
  frame.central_light = true;
  frame.light_point = lamp;
  return frame;
}

TEST(Shadow, ALampInsideAClosedShadowCasterIsRefusedInOneLine) {
  Box box;
  box.Def(Red, P3d(-1, -1, -1), P3d(1, 1, 1));
  Polyhedron cube;
  cube.Def(Green, box);
  Sphere ball;
  ball.Def(Blue, P3d(5, 0, 0), 2, 20);
  Frame frame = LampFrame(P3d(0.25, -0.5, 0.5));
  {
    ScopedFrame scope(frame);
    const std::string in_box = ErrorOf([&] { box.Shade(); });
    EXPECT_NE(in_box.find("Box::Shade: the lamp (PointLight at (0.25, -0.5, 0.5)) lies inside this closed surface"),
              std::string::npos) << in_box;
    const std::string in_cube = ErrorOf([&] { cube.Shade(); });
    EXPECT_NE(in_cube.find("Polyhedron::Shade: the lamp"), std::string::npos) << in_cube;
    EXPECT_EQ(frame.items.size(), 0u);  // refused, not recorded
    for (const std::string& message : {in_box, in_cube}) {
      EXPECT_NE(message.find("CastShadows"), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
    ball.Shade();  // the lamp is outside the ball
    EXPECT_EQ(frame.items.size(), 1u);
  }
  frame = LampFrame(P3d(5.5, 0.5, -1));
  {
    ScopedFrame scope(frame);
    const std::string in_ball = ErrorOf([&] { ball.Shade(); });
    EXPECT_NE(in_ball.find("Sphere::Shade: the lamp (PointLight at (5.5, 0.5, -1)) lies inside"), std::string::npos)
        << in_ball;
    box.Shade();
    cube.Shade();
    EXPECT_EQ(frame.items.size(), 2u);
  }
  // Without shadows, under parallel light, and for translucent or open surfaces the lamp may be anywhere.
  for (int variant = 0; variant < 4; ++variant) {
    frame = LampFrame(P3d(5, 0, 0));
    if (variant == 0) frame.shadows = false;
    if (variant == 1) frame.central_light = false;
    ball.SetColor(variant == 2 ? Color(0, 0, 1, 0.5f) : Blue);
    if (variant == 3) ball.Def(Blue, P3d(5, 0, 0), 2, 20), ball.v2 = PI;  // half a sphere: open
    ScopedFrame scope(frame);
    EXPECT_EQ(ErrorOf([&] { ball.Shade(); }), "no error") << "variant " << variant;
  }
}

}  // namespace
}  // namespace og
