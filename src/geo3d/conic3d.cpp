#include "og/geo3d/conic3d.h"
#include <algorithm>
#include <cmath>

#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {

void Conic3d::SetPlane(const P3d& a, const P3d& b, const P3d& c) {
  const V3d normal = (b - a) ^ (c - a);
  if (!(normal.Length() > 1e-12 * ((b - a).SquaredLength() + (c - a).SquaredLength())))
    throw Error("Conic3d::Def: the points are collinear, they span no plane");
  origin_ = a;
  e1_ = (b - a).Normalized();
  e2_ = (normal ^ e1_).Normalized();
}

Conic3d& Conic3d::Def(const Color& col, int n, const P3d& P, const P3d& F1, const P3d& F2, TypeOfConic type) {
  SetPlane(F1, F2, P);
  color_ = col;
  conic_.Def(col, n, To2d(P), To2d(F1), To2d(F2), type);
  return *this;
}

Conic3d& Conic3d::Def(const Color& col, int n, const P3d Q[5]) {
  SetPlane(Q[0], Q[1], Q[2]);
  color_ = col;
  P2d q[5];
  for (int i = 0; i < 5; ++i) q[i] = To2d(Q[i]);
  conic_.Def(col, n, q);
  return *this;
}

StrL3d Conic3d::MajorAxis() const {
  const StrL2d a = conic_.MajorAxis();
  return StrL3d(To3d(a.GetPoint()), a.GetDir().x * e1_ + a.GetDir().y * e2_);
}

StrL3d Conic3d::MinorAxis() const {
  const StrL2d a = conic_.MinorAxis();
  return StrL3d(To3d(a.GetPoint()), a.GetDir().x * e1_ + a.GetDir().y * e2_);
}

int Conic3d::GetFoci(P3d& f1, P3d& f2) const {
  P2d a, b;
  const int n = conic_.GetFoci(a, b);
  f1 = To3d(a);
  f2 = To3d(b);
  return n;
}

void Conic3d::Draw(ThinOrThick weight) const {
  // Draw the plane conic into a scratch frame whose window covers the neighbourhood of the conic
  // (for its sampling tolerance), then lift the lines. An unbounded branch would run as far as the
  // 2D drawing reaches, which in space is anywhere: it ends on the square of half side `reach`
  // about the centre (the vertex of a parabola), twice the larger semi-axis and at least 10.
  Frame scratch;
  const P2d m = conic_.GetM();
  const Real reach = 2 * std::max({conic_.DistMA(), conic_.DistMC(), Real(5)});
  scratch.view.window = {m.x - reach, m.x + reach, m.y - reach, m.y + reach};
  {
    ScopedFrame scope(scratch);
    conic_.Draw(color_, weight);
  }
  const bool bounded = conic_.type() == ELLIPSE;
  auto inside = [&](const P2d& p) { return std::fabs(p.x - m.x) <= reach && std::fabs(p.y - m.y) <= reach; };
  // Where the chord from the inside point p to the outside point q leaves the square.
  auto exit = [&](const P2d& p, const P2d& q) {
    Real t = 1;
    for (int axis = 0; axis < 2; ++axis) {
      const Real pc = axis == 0 ? p.x - m.x : p.y - m.y, qc = axis == 0 ? q.x - m.x : q.y - m.y;
      if (std::fabs(qc) > reach) t = std::min(t, ((qc > 0 ? reach : -reach) - pc) / (qc - pc));
    }
    return p + t * (q - p);
  };
  Frame& frame = CurrentFrame();
  for (auto& item : scratch.items) {
    auto* line = std::get_if<Polyline>(&item);
    if (!line) continue;
    if (bounded) {
      for (P3d& p : line->points) p = To3d(p.XY());
      frame.AddPolyline(std::move(line->points), line->closed, line->style);
      continue;
    }
    std::vector<P3d> piece;
    for (std::size_t i = 0; i < line->points.size(); ++i) {
      const P2d p = line->points[i].XY();
      if (inside(p)) {
        if (piece.empty() && i > 0) piece.push_back(To3d(exit(p, line->points[i - 1].XY())));
        piece.push_back(To3d(p));
      } else if (!piece.empty()) {
        piece.push_back(To3d(exit(line->points[i - 1].XY(), p)));
        frame.AddPolyline(std::move(piece), false, line->style);
        piece.clear();
      }
    }
    if (piece.size() > 1) frame.AddPolyline(std::move(piece), false, line->style);
  }
}

}  // namespace og
