/// MongeView: one view of Monge's method — the normal projection onto an image plane, laid into the
/// drawing sheet by turning the image plane about its ground line. The top, front and side views
/// come from MongeSheet; every further (auxiliary) view is derived from one that exists: its image
/// plane is normal to that view's, their common line drawn as the new ground line, and the
/// distances of the new images from it are those of the old view's images from the older ground
/// line (handbook 5.1, descriptive geometry).
#pragma once
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/geo2d/str_l2d.h"

namespace og {

class MongeView {
 public:
  // The image of a point on the sheet.
  P2d Image(const P3d& p) const;
  // The direction of the projection rays (from the eye toward the image plane), and the
  // directions in space of the sheet's image axes.
  const V3d& ViewDirection() const { return d_; }
  const V3d& Right() const { return r_; }
  const V3d& Up() const { return u_; }
  // The ground line this view was laid down about (oriented: the view lies on its left).
  const StrL2d& GroundLine() const { return ground_; }

  // The auxiliary view on a new image plane normal to this view's image plane, with `ground`
  // (a line of the sheet) for its ground line; the new view appears on the left of the oriented
  // line. The new projection direction is the one of this view's sheet normal to the line.
  MongeView Auxiliary(const StrL2d& ground) const;

  // Built by MongeSheet: directions in space of the projection and of the sheet axes e, n (unit
  // vectors of the sheet) at the sheet point G0, which shows the point Q0 of space.
  static MongeView Make(const V3d& d, const V3d& r, const V3d& u, const V2d& e, const V2d& n, const P2d& G0, const P3d& Q0,
                        const StrL2d& ground);

 private:
  V3d d_, r_, u_;  // projection direction; the directions in space shown along e_ and n_
  V2d e_{1, 0}, n_{0, 1};
  P2d g0_;
  P3d q0_;
  StrL2d ground_;
};

}  // namespace og
