// What the shaded meshes say they are (Mesh::shape, for POV-Ray): the shape placed by its map
// passes through the mesh's vertices — spheres, tori, surfaces of revolution, frusta of many
// sides, boxes and marks, after the moves of their objects — and there is none where the mesh is
// not the whole object or is meant to show its facets.
#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "og/draw/frame.h"
#include "og/geo3d/box.h"
#include "og/geo3d/reg_frustum.h"
#include "og/geo3d/surf_of_revol.h"

namespace og {
namespace {

// The mesh that `draw` shades into a fresh frame.
template <class Draw>
Mesh Shaded(Draw draw) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  ScopedFrame current(frame);
  draw();
  for (const Primitive& item : frame.items)
    if (const Mesh* m = std::get_if<Mesh>(&item)) return *m;
  ADD_FAILURE() << "nothing shaded";
  return {};
}

// World → the shape's own coordinates (the inverse of its affine map).
P3d ToOwn(const Shape& s, const P3d& p) {
  const auto& m = s.to_world.m;
  const V3d c0(m[0][0], m[1][0], m[2][0]), c1(m[0][1], m[1][1], m[2][1]), c2(m[0][2], m[1][2], m[2][2]);
  const V3d d = p - P3d(m[0][3], m[1][3], m[2][3]);
  const Real det = c0 * (c1 ^ c2);
  return {d * (c1 ^ c2) / det, c0 * (d ^ c2) / det, c0 * (c1 ^ d) / det};
}

// The largest distance of a vertex from the shape's surface, in its own coordinates.
Real Deviation(const Mesh& mesh) {
  const Shape& s = *mesh.shape;
  Real worst = 0;
  for (const P3d& world : mesh.vertices) {
    const P3d p = ToOwn(s, world);
    const Real d = std::visit(
        [&](const auto& f) -> Real {
          using T = std::decay_t<decltype(f)>;
          if constexpr (std::is_same_v<T, SphereShape>) return std::abs(p.Distance(f.center) - f.radius);
          if constexpr (std::is_same_v<T, TorusShape>) return std::abs(std::hypot(std::hypot(p.x, p.y) - f.major, p.z) - f.minor);
          if constexpr (std::is_same_v<T, ConeShape>) {
            // On the mantle at its height, or on a cap.
            const Real t = p.z / f.height, r = f.base_radius + t * (f.top_radius - f.base_radius);
            const Real mantle = std::abs(std::hypot(p.x, p.y) - r);
            const Real cap = std::min(std::abs(p.z), std::abs(p.z - f.height));
            return std::min(mantle, cap);
          }
          if constexpr (std::is_same_v<T, BoxShape>) {
            // On the surface of [min, max]: inside it and on one of its faces.
            const Real outside = std::max({f.min.x - p.x, p.x - f.max.x, f.min.y - p.y, p.y - f.max.y, f.min.z - p.z, p.z - f.max.z, 0.0});
            const Real face = std::min({std::abs(p.x - f.min.x), std::abs(p.x - f.max.x), std::abs(p.y - f.min.y),
                                        std::abs(p.y - f.max.y), std::abs(p.z - f.min.z), std::abs(p.z - f.max.z)});
            return std::max(outside, face);
          }
          if constexpr (std::is_same_v<T, RevolutionShape>) {
            // The nearest meridian chord in the (r, z) half plane.
            const P2d q(std::hypot(p.x, p.y), p.z);
            Real best = INFINITY;
            for (std::size_t i = 0; i + 1 < f.meridian.size(); ++i) {
              const P2d a = f.meridian[i], b = f.meridian[i + 1];
              const V2d ab = b - a;
              const Real t = std::clamp(((q - a) * ab) / std::max(ab * ab, 1e-300), 0.0, 1.0);
              best = std::min(best, q.Distance(a + t * ab));
            }
            return best;
          }
          return INFINITY;
        },
        s.form);
    worst = std::max(worst, d);
  }
  return worst;
}

template <class T>
bool Is(const Mesh& m) {
  return m.shape && std::holds_alternative<T>(m.shape->form);
}

TEST(NativeShape, SphereMovedAndTurned) {
  Sphere s;
  s.Def(Red, P3d(1, 2, 3), 1.5, 20);
  s.Rotate(Zaxis, 30);
  s.Translate(0, 0, 2);
  const Mesh m = Shaded([&] { s.Shade(SMOOTH); });
  ASSERT_TRUE(Is<SphereShape>(m));
  EXPECT_LT(Deviation(m), 1e-9);
  EXPECT_FALSE(Shaded([&] { s.Shade(FLAT); }).shape) << "a flat-shaded sphere shows its facets";
  s.u2 = 0;  // only the lower half
  EXPECT_FALSE(Shaded([&] { s.Shade(SMOOTH); }).shape) << "half a sphere is not a sphere";
}

TEST(NativeShape, TorusWithItsCentre) {
  Torus t;
  t.Def(Blue, P3d(2, -1, 0.5), 3, 0.8, 40, 20);
  t.Rotate(Xaxis, 90);
  const Mesh m = Shaded([&] { t.Shade(SMOOTH, REFLECTING); });
  ASSERT_TRUE(Is<TorusShape>(m));
  EXPECT_LT(Deviation(m), 1e-9);
}

TEST(NativeShape, SurfaceOfRevolutionOnlyForAFullTurn) {
  CubicSpline3d meridian;
  meridian.Def(Black, {P3d(1, 0, 0), P3d(2, 0, 1), P3d(1.5, 0, 2), P3d(0.5, 0, 3)});
  SurfOfRevol s;
  s.Def(Green, false, 36, meridian, 0, 360, StrL3d(P3d(0, 0, 0), V3d(0.2, 0.1, 1)));
  const Mesh m = Shaded([&] { s.Shade(SMOOTH); });
  ASSERT_TRUE(Is<RevolutionShape>(m));
  // Four times as dense as the mesh along the meridian: the chords stay within a hair of the
  // mesh's points (which lie on the spline itself).
  EXPECT_LT(Deviation(m), 1e-3);
  SurfOfRevol part;
  part.Def(Green, false, 36, meridian, 0, 270, Zaxis);
  EXPECT_FALSE(Shaded([&] { part.Shade(SMOOTH); }).shape);
}

TEST(NativeShape, FrustumOfManySidesIsAConeEvenAfterAMatrix) {
  RegFrustum f;
  f.Def(Orange, 2, 1, 3, 48, SOLID, StrL3d(P3d(1, 1, 0), V3d(1, 0, 1)));
  RotMatrix m;
  m.Def(0.3, V3d(0, 1, 1));
  f.MatrixMult(m);
  f.Translate(0, 0, -1);
  const Mesh mesh = Shaded([&] { f.Shade(SMOOTH); });
  ASSERT_TRUE(Is<ConeShape>(mesh));
  EXPECT_TRUE(std::get<ConeShape>(mesh.shape->form).capped);
  EXPECT_LT(Deviation(mesh), 1e-9);
  RegPrism hexagon;
  hexagon.Def(Orange, 1, 2, 6);
  EXPECT_FALSE(Shaded([&] { hexagon.Shade(SMOOTH); }).shape) << "a hexagonal prism is a prism";
  RegPrism pipe;
  pipe.Def(Orange, 1, 2, 30, HOLLOW);
  const Mesh hollow = Shaded([&] { pipe.Shade(SMOOTH); });
  ASSERT_TRUE(Is<ConeShape>(hollow));
  EXPECT_FALSE(std::get<ConeShape>(hollow.shape->form).capped);
  EXPECT_FALSE(Shaded([&] { pipe.Shade(FLAT); }).shape);
}

TEST(NativeShape, BoxAndMark) {
  Box b;
  b.Def(Yellow, P3d(-1, -2, 0), P3d(3, 1, 0.5));
  b.Rotate(Zaxis, 20);
  const Mesh box = Shaded([&] { b.Shade(); });
  ASSERT_TRUE(Is<BoxShape>(box));
  EXPECT_LT(Deviation(box), 1e-12);
  const Mesh mark = Shaded([&] { P3d(1, 2, 3).Mark(Red, 0.2); });
  ASSERT_TRUE(Is<SphereShape>(mark));
  EXPECT_LT(Deviation(mark), 1e-12);
}

}  // namespace
}  // namespace og
