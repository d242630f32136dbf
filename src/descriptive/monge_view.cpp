#include "og/descriptive/monge_view.h"

#include <cmath>

#include "og/core/error.h"

namespace og {

MongeView MongeView::Make(const V3d& d, const V3d& r, const V3d& u, const V2d& e, const V2d& n, const P2d& G0, const P3d& Q0,
                          const StrL2d& ground) {
  MongeView v;
  v.d_ = d, v.r_ = r, v.u_ = u, v.e_ = e, v.n_ = n, v.g0_ = G0, v.q0_ = Q0, v.ground_ = ground;
  return v;
}

P2d MongeView::Image(const P3d& p) const {
  const V3d w = p - q0_;
  return g0_ + (w * r_) * e_ + (w * u_) * n_;
}

MongeView MongeView::Auxiliary(const StrL2d& ground) const {
  const V2d e = ground.GetDir();
  const V2d n = e.Normal();  // the new view lies on the left of the ground line
  // The ground line's direction in space, in this view's image plane.
  const V3d r = (e * e_) * r_ + (e * n_) * u_;
  // The new images measure the distance from this image plane toward its eye.
  const V3d u = -1.0 * d_;
  // The new rays are normal to the new image plane, which contains r and is normal to this one:
  // they run toward the side of the ground line the new view is drawn on (the object lies on
  // the other side, between the eye and the new image plane).
  const V3d d = (n * e_) * r_ + (n * n_) * u_;
  const P2d G0 = ground.GetPoint();
  // Q0: the point of this image plane shown at G0 in this view.
  const V2d off = G0 - g0_;
  const P3d Q0 = q0_ + (off * e_) * r_ + (off * n_) * u_;
  if (!(r.Length() > 0.5)) throw Error("MongeView::Auxiliary: the ground line has no direction");
  return Make(d, r, u, e, n, G0, Q0, ground);
}

}  // namespace og
