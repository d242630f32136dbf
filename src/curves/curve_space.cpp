#include "og/curves/curve_space.h"

#include <algorithm>
#include <cmath>

#include "og/draw/frame.h"
#include "og/geo2d/l2d.h"

namespace og::curves {

Real DrawTolerance() {
  const View& view = CurrentFrame().view;
  const Real per_pixel = view.Is2d() ? (view.window.y2 - view.window.y1) / kReferenceHeight
                                     : 2 * view.camera.HalfHeightAtTarget() / kReferenceHeight;
  return 0.1 * per_pixel;
}

void DrawChain(const std::vector<P3d>& points, const Color& col, ThinOrThick weight) {
  std::vector<P3d> piece;
  auto flush = [&] {
    if (piece.size() >= 2) CurrentFrame().AddPolyline(piece, false, Style{col, static_cast<float>(weight)});
    piece.clear();
  };
  for (const P3d& p : points) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) piece.push_back(p);
    else flush();
  }
  flush();
}

int IntervalsFor(std::span<const Real> coarse, int dim, Real tolerance) {
  const int n = static_cast<int>(coarse.size()) / dim;
  // The chord of a step δ deviates by about |x''| δ² / 8; the second difference of the coarse
  // samples is |x''| δ_c², so a span needs (n − 1)·sqrt(Δ² / (8 tol)) intervals.
  Real worst = 0;
  for (int i = 1; i + 1 < n; ++i) {
    Real s = 0;
    for (int c = 0; c < dim; ++c) {
      const Real d = coarse[(i - 1) * dim + c] - 2 * coarse[i * dim + c] + coarse[(i + 1) * dim + c];
      s += d * d;
    }
    worst = std::max(worst, std::sqrt(s));
  }
  if (!std::isfinite(worst)) return 4096;  // a point at infinity: sample densely, gaps break the chain
  const Real needed = std::ceil((n - 1) * std::sqrt(worst / (8 * std::max(tolerance, 1e-12))));
  // Compared before the conversion: a huge or NaN count (a NaN tolerance) is no int.
  if (!(needed < 20000)) return std::max(n - 1, 20000);
  return std::max(static_cast<int>(needed), n - 1);
}

}  // namespace og::curves
