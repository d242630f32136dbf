/// Conic: a conic section in the plane, from any of the handbook's six definitions or its equation
/// a x² + 2b xy + c y² + 2d x + 2e y + f = 0; type, centre, axes, foci, polarity and intersections.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/geo2d/fill.h"
#include "og/geo2d/str_l2d.h"

namespace og {

enum TypeOfConic { ELLIPSE, PARABOLA, HYPERBOLA, IRREGULAR };

class Conic {
 public:
  Conic() = default;

  // Through five points; throws og::Error when four of them are collinear or two coincide.
  Conic& Def(const Color& col, int numPoints, const P2d P[5]);
  // Through P with foci F1, F2, an ELLIPSE or a HYPERBOLA.
  Conic& Def(const Color& col, int numPoints, const P2d& P, const P2d& F1, const P2d& F2, TypeOfConic type);
  // Through P, Q, R with focus F.
  Conic& Def(const Color& col, int numPoints, const P2d& P, const P2d& Q, const P2d& R, const P2d& F);
  // Touching five lines; throws og::Error when they determine no proper conic.
  Conic& Def(const Color& col, int numPoints, const StrL2d t[5]);
  // Through P[0..2] and T, touching the line t in T.
  Conic& Def(const Color& col, int numPoints, const P2d P[3], const P2d& T, const StrL2d& t);
  // Centre M and the end points A, B of two conjugate semi-diameters.
  Conic& Def(const Color& col, int numPoints, const P2d& M, const P2d& A, const P2d& B);
  // The six coefficients d[0] x² + d[1] xy + d[2] y² + d[3] x + d[4] y + d[5] = 0.
  Conic& Def(const Color& col, int numPoints, const Real d[6]);

  TypeOfConic type() const { return type_; }
  TypeOfConic GetType() const { return type_; }
  const char* TypeName() const;
  // Value of the normalised equation at p (zero on the conic).
  Real Value(const P2d& p) const;
  bool ContainsPoint(const P2d& p, Real tolerance = 1e-9) const;

  P2d GetM() const;   // centre (the vertex of a parabola)
  P2d GetA() const { return a_; }  // vertices on the major (transverse) axis
  P2d GetB() const { return b_; }
  P2d GetC() const { return c_; }  // end points of the minor (conjugate) semi-axis
  P2d GetD() const { return d_; }
  Real DistMA() const { return semi_a_; }  // major (transverse) semi-axis
  Real DistMC() const { return semi_b_; }  // minor (conjugate) semi-axis; the parameter p of a parabola
  StrL2d MajorAxis() const;  // through M (the axis of a parabola)
  StrL2d MinorAxis() const;  // through M, perpendicular
  // The foci: two for ellipse and hyperbola, one for a parabola (returned in f1), none otherwise.
  int GetFoci(P2d& f1, P2d& f2) const;
  // The asymptotes of a hyperbola: returns 2, or 0 for other types.
  int GetAsymptotes(StrL2d& s1, StrL2d& s2) const;

  // Polarity: the polar of a point, the pole of a line (og::Error when the pole is at infinity).
  StrL2d GetPolar(const P2d& p) const;
  P2d GetPole(const StrL2d& line) const;
  StrL2d GetTangent(const P2d& p) const { return GetPolar(p); }  // for p on the conic

  // Real intersection points: the count and the points (tangential ones once).
  int SectionWithStraightLine(const StrL2d& line, P2d& s1, P2d& s2) const;
  int SectionWithConic(const Conic& other, P2d s[4]) const;
  std::vector<P2d> SectionWithConic(const Conic& other) const;

  // "a x^2 + b xy + ... = 0" with the normalised coefficients.
  std::string ImplicitEquation() const;
  void WriteImplicitEquation() const;
  // The normalised coefficients a, b, c, d, e, f of a x² + 2b xy + c y² + 2d x + 2e y + f = 0.
  const std::array<Real, 6>& Coefficients() const { return k_; }

  // Both branches of a hyperbola, a parabola across the visible window; degenerate conics as lines.
  void Draw(ThinOrThick weight = THIN) const;
  // max_dist is accepted for the handbook's Draw( THICK, 15 ): branches are drawn apart anyway.
  void Draw(ThinOrThick weight, Real /*max_dist*/) const { Draw(weight); }
  void Draw(const Color& col, ThinOrThick weight) const;

 private:
  void SetCoefficients(const Color& col, int n, Real a, Real b, Real c, Real d, Real e, Real f, const char* what);
  void Classify();
  Color color_ = Black;
  int n_ = 100;
  std::array<Real, 6> k_{};  // a b c d e f
  TypeOfConic type_ = IRREGULAR;
  P2d m_, a_, b_, c_, d_;
  V2d e1_{1, 0}, e2_{0, 1};  // unit directions of the major (transverse) and minor axes
  Real semi_a_ = 0, semi_b_ = 0;
};

}  // namespace og
