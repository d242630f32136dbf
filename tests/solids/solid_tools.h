// Tools of the solid tests: boxes, prisms and polyhedral spheres as solids, the validity checks
// every result must pass, and the Menger sponge as Manifold's sample builds it.
#pragma once
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "og/core/error.h"
#include "og/geo3d/box.h"
#include "og/geo3d/reg_frustum.h"
#include "og/solids/solid.h"

namespace og::test {

// The message of the og::Error that f throws; empty when it throws none.
inline std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

inline std::string Str(const V3d& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}
inline std::string Str(const P3d& p) { return Str(p.ToVector()); }

inline Solid BoxSolid(const P3d& a, const P3d& b, const Color& col = Gray) {
  Box box;
  box.Def(col, a, b);
  Solid s;
  s.Def(col, box);
  return s;
}

inline Solid Cube(const P3d& corner, Real side = 1, const Color& col = Gray) { return BoxSolid(corner, corner + V3d(side, side, side), col); }

inline Solid Prism(Real r, Real h, int n, const StrL3d& axis = Zaxis, const Color& col = Gray) {
  RegPrism p;
  p.Def(col, r, h, n, SOLID, axis);
  Solid s;
  s.Def(p);
  return s;
}

// V − E + F of the mesh (every edge has two triangles).
inline long EulerCharacteristic(const Solid& s) {
  const long f = s.NumberOfTriangles();
  return static_cast<long>(s.NumberOfVertices()) - 3 * f / 2 + f;
}

// Closed, manifold, outward, without self-intersections (CGAL's checks), and V − E + F = 2·pieces − 2g.
inline void ExpectValid(const Solid& s, const std::string& what = "") {
  std::string why;
  EXPECT_TRUE(s.IsValid(&why)) << what << ": " << why;
  EXPECT_TRUE(s.IsClosed()) << what;
  EXPECT_EQ(EulerCharacteristic(s), 2L * s.NumberOfPieces() - 2L * s.Genus()) << what;
  if (!s.IsEmpty()) {
    EXPECT_GT(s.Volume(), 0) << what;
  }
}

// The holes of Manifold's Menger sample: boxes (w, w, 1) about the centres of a Sierpinski carpet.
inline void CarpetHoles(std::vector<Solid>& holes, Real w, Real x, Real y, int depth, int max) {
  w /= 3;
  holes.push_back(BoxSolid(P3d(x - w / 2, y - w / 2, -0.5), P3d(x + w / 2, y + w / 2, 0.5)));
  if (depth == max) return;
  const Real offsets[8][2] = {{-w, -w}, {-w, 0}, {-w, w}, {0, w}, {w, w}, {w, 0}, {w, -w}, {0, -w}};
  for (const auto& o : offsets) CarpetHoles(holes, w, x + o[0], y + o[1], depth + 1, max);
}

// The unit cube about the origin minus the holes along z, then along x and y (turned by 90°).
inline Solid MengerSponge(int depth) {
  std::vector<Solid> pieces;
  CarpetHoles(pieces, 1, 0, 0, 1, depth);
  Solid holes;
  for (const Solid& h : pieces) holes += h;
  Solid sponge = BoxSolid(P3d(-0.5, -0.5, -0.5), P3d(0.5, 0.5, 0.5));
  sponge -= holes;
  sponge -= Solid(holes).Rotate(Yaxis, 90);
  sponge -= Solid(holes).Rotate(Xaxis, 90);
  return sponge;
}

}  // namespace og::test
