// TrochoidalSea: the batch grid equals the point-by-point evaluation, the exact derivatives equal
// the extrapolated ones, and the water height under a point is found on the surface.
#include <gtest/gtest.h>

#include <cmath>

#include "og/core/error.h"
#include "og/surfaces/trochoidal_sea.h"

namespace og {
namespace {

std::vector<TrochoidalWave> Waves() { return {{0.5, 10, 0, 0}, {0.3, 6, 30, 1}, {0.15, 3, -50, 2}}; }

// The same sea, but with the library's numerical derivatives.
class NumericSea : public TrochoidalSea {
 public:
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override { NumericFirstDerivatives(u, v, su, sv); }
  void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) override {
    NumericSecondDerivatives(u, v, suu, suv, svv);
  }
};

TEST(TrochoidalSea, GridPointsEqualSurfacePointsAndNormals) {
  TrochoidalSea sea;
  sea.Def(Blue, Waves(), 20, -10, 10, -10, 10);
  sea.SetTime(1.7);
  const std::vector<Real> us = {-10, -3.3, 0, 4.1, 10}, vs = {-9, -1, 2.5, 7};
  std::vector<P3d> points(us.size() * vs.size());
  std::vector<V3d> normals(points.size());
  sea.GridPoints(us, vs, points.data(), normals.data());
  for (std::size_t i = 0; i < us.size(); ++i)
    for (std::size_t j = 0; j < vs.size(); ++j) {
      const std::size_t k = i * vs.size() + j;
      EXPECT_LT(points[k].Distance(sea.SurfacePoint(us[i], vs[j])), 1e-12);
      EXPECT_LT((normals[k] - sea.NormalVector(us[i], vs[j])).Length(), 1e-12);
    }
}

TEST(TrochoidalSea, ExactDerivativesAgreeWithExtrapolatedOnes) {
  TrochoidalSea exact;
  NumericSea numeric;
  exact.Def(Blue, Waves(), 20, -10, 10, -10, 10);
  numeric.Def(Blue, Waves(), 20, -10, 10, -10, 10);
  exact.SetTime(0.8);
  numeric.SetTime(0.8);
  for (const Real u : {-7.0, 0.3, 5.5})
    for (const Real v : {-2.0, 6.0}) {
      const SurfaceDerivatives a = exact.Derivatives(u, v), b = numeric.Derivatives(u, v);
      EXPECT_LT((a.su - b.su).Length(), 1e-10);
      EXPECT_LT((a.sv - b.sv).Length(), 1e-10);
      EXPECT_LT((a.suu - b.suu).Length(), 1e-8);
      EXPECT_LT((a.suv - b.suv).Length(), 1e-8);
      EXPECT_LT((a.svv - b.svv).Length(), 1e-8);
    }
}

TEST(TrochoidalSea, HeightUnderAPoint) {
  TrochoidalSea sea;
  sea.Def(Blue, Waves(), 20, -10, 10, -10, 10);
  sea.SetTime(2.2);
  for (const Real x : {-4.0, 1.0, 3.7}) {
    const P2d q = sea.RestPositionAbove(x, 0.5);
    const P3d p = sea.SurfacePoint(q.x, q.y);
    EXPECT_NEAR(p.x, x, 1e-12);
    EXPECT_NEAR(p.y, 0.5, 1e-12);
    EXPECT_NEAR(sea.HeightAt(x, 0.5), p.z, 1e-15);
    EXPECT_LT(std::fabs(p.z), 0.5 + 0.3 + 0.15);
  }
}

TEST(TrochoidalSea, BadInput) {
  TrochoidalSea sea;
  EXPECT_THROW(sea.Def(Blue, {{0.5, 0, 0, 0}}, 20, -1, 1, -1, 1), Error);  // no wavelength
  EXPECT_THROW(sea.Def(Blue, {{2, 6, 0, 0}}, 20, -1, 1, -1, 1), Error);    // folds over
}

}  // namespace
}  // namespace og
