/// MongeSheet: Monge's method on one drawing sheet, a 2D frame — the top view below the ground line
/// x12 (the sheet's x-axis), the front view above it, the side view (seen from the left) to the
/// right of the second ground line x23, the ordinate lines that join the images of a point
/// (through the 45° mitre line between top and side view), and the labels P', P'', P'''.
/// Objects are drawn into the views with their hidden edges dashed (HiddenLines, per view).
/// Space: z up, the viewer of the front view at −y; the frontal image plane is y = y2 and the
/// profile plane x = x3, both behind the object (world coordinates); x23 is drawn at the sheet's
/// x = x3, where the front view shows the profile plane (handbook 5.1).
#pragma once
#include <vector>

#include "og/core/color.h"
#include "og/descriptive/hidden_lines.h"
#include "og/descriptive/monge_view.h"
#include "og/geo2d/fill.h"

namespace og {

class O3d;

class MongeSheet {
 public:
  // The frontal image plane y = y2 and the profile plane x = x3 (beyond the object in +x: the
  // side view shows it from −x). og::Error for non-finite values.
  MongeSheet& Def(Real y2 = 0, Real x3 = 10);

  const MongeView& Top() const { return top_; }
  const MongeView& Front() const { return front_; }
  const MongeView& Side() const { return side_; }

  // The ground lines x12 (and x23), from x0 to x1 and from y0 to y1 on the sheet, labelled.
  void DrawGroundLines(const Color& col, Real x0, Real x1, Real y0, Real y1, ThinOrThick weight = MEDIUM) const;
  // The ordinate lines of P: top–front vertical, front–side horizontal, top–side through the mitre.
  void DrawOrdinates(const P3d& P, const Color& col, bool side = true, ThinOrThick weight = THIN) const;
  // The images of P marked in each view, with the name followed by ', '' and '''.
  void MarkPoint(const P3d& P, const Color& col, const char* name = nullptr, bool side = true, Real r = 0.12) const;
  // The segment AB in the three views (and in the given extra views).
  void Segment(const P3d& A, const P3d& B, const Color& col, ThinOrThick weight, bool side = true) const;

  // The objects of `hidden` in the top, front (and side) views, hidden edges dashed or left out.
  void Draw(HiddenLines& hidden, bool side = true, HiddenMode mode = HIDDEN_DASHED, ThinOrThick hidden_weight = THIN) const;
  // The objects in one view, any view of this sheet or derived from it.
  static void Draw(HiddenLines& hidden, const MongeView& view, HiddenMode mode = HIDDEN_DASHED, ThinOrThick hidden_weight = THIN);

 private:
  MongeView top_, front_, side_;
  Real x3_ = 10;
};

}  // namespace og
