// The handbook's drawing functions in space: lines, angle marks, axes.
#pragma once
#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"

namespace og {

// The default move of lines toward the eye (world units) that keeps them visible on surfaces
// (handbook 3.2); ChangeDefaultOffset( 2 ) doubles it for the rest of the program run.
inline constexpr Real STD_OFFSET = 0.001;
void ChangeDefaultOffset(Real factor);  // throws og::Error unless factor > 0
Real DefaultOffset();                   // STD_OFFSET times the factor

// The handbook's Zbuffer( on_off ): what is drawn while it is off is not hidden by what was drawn
// before (and hides it), in drawing order — the trick of the impossible figures.
void Zbuffer(bool on_off);

// The segment PQ; `offset` moves it toward the eye (world units) so that it shows on surfaces.
void StraightLine3d(const Color& col, const P3d& p, const P3d& q, ThinOrThick weight, Real offset = 0);
// The angle at `vertex` between the rays to a and b, as an arc of radius r in their plane;
// returns it in degrees (0 … 180).
Real MarkAngle(const Color& col, const P3d& a, const P3d& vertex, const P3d& b, Real r, int n, ThinOrThick weight);
// The coordinate axes up to (x, 0, 0), (0, y, 0), (0, 0, z) with arrows and the letters x, y, z.
void ShowAxes3d(const Color& col, Real x, Real y, Real z);

}  // namespace og
