#include "og/descriptive/monge_sheet.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo2d/drawing2d.h"

namespace og {

MongeSheet& MongeSheet::Def(Real y2, Real x3) {
  if (!std::isfinite(y2) || !std::isfinite(x3)) throw Error("MongeSheet::Def: the image planes need finite positions");
  // The front view: x to the right, z up, rays along +y; the others are laid down about x12 and x23.
  front_ = MongeView::Make(V3d(0, 1, 0), V3d(1, 0, 0), V3d(0, 0, 1), V2d(1, 0), V2d(0, 1), P2d(0, 0), P3d(0, y2, 0),
                           StrL2d(P2d(0, 0), V2d(1, 0)));
  top_ = front_.Auxiliary(StrL2d(P2d(0, 0), V2d(-1, 0)));
  side_ = front_.Auxiliary(StrL2d(P2d(x3, 0), V2d(0, -1)));
  x3_ = x3;
  return *this;
}

void MongeSheet::DrawGroundLines(const Color& col, Real x0, Real x1, Real y0, Real y1, ThinOrThick weight) const {
  StraightLine2d(col, P2d(x0, 0), P2d(x1, 0), weight);
  PrintString(col, x0, 0.3, "x12");
  if (y1 > y0) {
    StraightLine2d(col, P2d(x3_, y0), P2d(x3_, y1), weight);
    PrintString(col, x3_ + 0.3, y1 - 0.8, "x23");
    // The mitre line that carries distances from x12 in the top view to x23 in the side view.
    const Real reach = std::min(-y0, x1 - x3_);
    if (reach > 0) StraightLine2d(Gray, P2d(x3_, 0), P2d(x3_ + reach, -reach), THIN);
  }
}

void MongeSheet::DrawOrdinates(const P3d& P, const Color& col, bool side, ThinOrThick weight) const {
  const P2d t = top_.Image(P), f = front_.Image(P);
  StraightLine2d(col, t, f, weight);
  if (!side) return;
  const P2d s = side_.Image(P);
  StraightLine2d(col, f, s, weight);
  // From the top view horizontally to the mitre line y = −(x − x3), then up to the side view.
  const P2d mitre(x3_ - t.y, t.y);
  StraightLine2d(col, t, mitre, weight);
  StraightLine2d(col, mitre, s, weight);
}

void MongeSheet::MarkPoint(const P3d& P, const Color& col, const char* name, bool side, Real r) const {
  const MongeView* views[3] = {&top_, &front_, &side_};
  const char* primes[3] = {"'", "''", "'''"};
  for (int i = 0; i < (side ? 3 : 2); ++i) {
    const P2d p = views[i]->Image(P);
    p.Mark(col, r);
    if (name) p.AttachString(col, 0.25, 0.25, (std::string(name) + primes[i]).c_str());
  }
}

void MongeSheet::Segment(const P3d& A, const P3d& B, const Color& col, ThinOrThick weight, bool side) const {
  StraightLine2d(col, top_.Image(A), top_.Image(B), weight);
  StraightLine2d(col, front_.Image(A), front_.Image(B), weight);
  if (side) StraightLine2d(col, side_.Image(A), side_.Image(B), weight);
}

void MongeSheet::Draw(HiddenLines& hidden, const MongeView& view, HiddenMode mode, ThinOrThick hidden_weight) {
  hidden.Compute(view.ViewDirection(), view.Right(), view.Up());
  hidden.Draw([&](const P3d& p) { return view.Image(p); }, mode, hidden_weight);
}

void MongeSheet::Draw(HiddenLines& hidden, bool side, HiddenMode mode, ThinOrThick hidden_weight) const {
  Draw(hidden, top_, mode, hidden_weight);
  Draw(hidden, front_, mode, hidden_weight);
  if (side) Draw(hidden, side_, mode, hidden_weight);
}

}  // namespace og
