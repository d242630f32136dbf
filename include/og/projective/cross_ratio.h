// CrossRatio and HarmonicConjugate: the fundamental invariant of projective geometry, for four
// collinear points, four concurrent (or parallel) lines, or four parameters on one line.
//   (A, B; C, D) = (AC · BD) / (BC · AD)   with signed distances along the common line,
// and for lines the same with the sines of the oriented angles between them. The value is
// infinite when B = C or A = D; three coinciding elements leave it undefined (og::Error).
#pragma once
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/geo2d/str_l2d.h"

namespace og {

// Four parameters a, b, c, d of points on one line.
Real CrossRatio(Real a, Real b, Real c, Real d);
// Four collinear points in the plane or in space; og::Error when they are not collinear.
Real CrossRatio(const P2d& A, const P2d& B, const P2d& C, const P2d& D);
Real CrossRatio(const P3d& A, const P3d& B, const P3d& C, const P3d& D);
// Four lines of one pencil (through one point, or all parallel); og::Error otherwise.
Real CrossRatio(const StrL2d& a, const StrL2d& b, const StrL2d& c, const StrL2d& d);

// The fourth harmonic point D of C with respect to A and B: (A, B; C, D) = −1. og::Error when A
// and B coincide, when C equals A or B, or when C is the midpoint of AB (then D is at infinity).
Real HarmonicConjugate(Real a, Real b, Real c);
P2d HarmonicConjugate(const P2d& A, const P2d& B, const P2d& C);
P3d HarmonicConjugate(const P3d& A, const P3d& B, const P3d& C);
// The line d of the pencil of a and b with (a, b; c, d) = −1 (through the common point, or
// parallel); og::Error when a, b, c are not lines of one pencil or c equals a or b.
StrL2d HarmonicConjugate(const StrL2d& a, const StrL2d& b, const StrL2d& c);

}  // namespace og
