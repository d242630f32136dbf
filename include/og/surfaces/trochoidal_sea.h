/// TrochoidalSea: a sea of summed trochoidal (Gerstner) waves — every water particle runs on a
/// circle, so crests are sharp and troughs flat — animated by its time. u, v are the particles'
/// rest positions x, y. Its derivatives are exact, and GridPoints evaluates a whole grid with the
/// addition theorems (one sine and cosine per row and column and wave), for real-time frames.
#pragma once
#include <span>
#include <vector>

#include "og/core/p2d.h"
#include "og/geo3d/param_surface.h"

namespace og {
/// One trochoidal (Gerstner) wave: amplitude, wavelength, direction.
struct TrochoidalWave {
  Real amplitude = 0.3;   // radius of the particles' circles
  Real wavelength = 6;
  Real direction = 0;     // degrees, of the wave's travel in the xy-plane
  Real phase = 0;         // radians
};

class TrochoidalSea : public ParamSurface {
 public:
  // The square [x1, x2] × [y1, y2] on an n × n grid; og::Error for a wave with a non-positive
  // wavelength, or one so steep (amplitude · wave number summed over the waves ≥ 1) that the
  // surface would fold over itself.
  void Def(const Color& col, std::vector<TrochoidalWave> waves, int n, Real x1, Real x2, Real y1, Real y2);
  void SetTime(Real t) { time_ = t; }
  Real GetTime() const { return time_; }
  const std::vector<TrochoidalWave>& Waves() const { return waves_; }

  P3d SurfacePoint(Real u, Real v) override;
  void FirstDerivatives(Real u, Real v, V3d& su, V3d& sv) override;
  void SecondDerivatives(Real u, Real v, V3d& suu, V3d& suv, V3d& svv) override;
  void GridPoints(std::span<const Real> us, std::span<const Real> vs, P3d* points, V3d* normals) override;
  V3d NormalVector(Real u, Real v) override;

  // The rest position (u, v) of the particle now above the point (x, y), by Newton's method, and
  // the height of the water there.
  P2d RestPositionAbove(Real x, Real y);
  Real HeightAt(Real x, Real y);

 private:
  struct Wave {
    Real kx, ky, k, amplitude, omega, phase;
  };
  std::vector<TrochoidalWave> waves_;
  std::vector<Wave> w_;
  Real time_ = 0;
  std::vector<Real> scratch_;
};

}  // namespace og
