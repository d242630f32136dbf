// Every construction class of the geometry layer, each built from Numbers and drawn into the
// current frame: the property test feeds them near-degenerate numbers, the fuzzer any numbers.
// A construction may refuse its numbers with og::Error; what it draws must be finite.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "numbers.h"
#include "og/core/error.h"
#include "og/canvas/canvas.h"
#include "og/canvas/clip_segment.h"
#include "og/canvas/l_system.h"
#include "og/curves/b_spline_curve.h"
#include "og/curves/bezier_curve.h"
#include "og/geo2d/circ2d.h"
#include "og/geo2d/complex_poly2d.h"
#include "og/geo2d/conic.h"
#include "og/geo2d/drawing2d.h"
#include "og/geo2d/function_curve2d.h"
#include "og/geo2d/implicit_curve2d.h"
#include "og/geo2d/koch_fractal.h"
#include "og/geo2d/l2d.h"
#include "og/geo2d/path_curve2d.h"
#include "og/geo2d/poly2d.h"
#include "og/geo2d/rect2d.h"
#include "og/geo2d/reg_poly2d.h"
#include "og/geo2d/sector2d.h"
#include "og/geo2d/str_l2d.h"
#include "og/geo3d/box.h"
#include "og/geo3d/conic3d.h"
#include "og/geo3d/cubic_spline3d.h"
#include "og/geo3d/drawing3d.h"
#include "og/geo3d/l3d.h"
#include "og/geo3d/param_curve3d.h"
#include "og/geo3d/path_curve3d.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/poly3d.h"
#include "og/geo3d/reg_dodecahedron.h"
#include "og/geo3d/reg_frustum.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/kinematics/equiangular_spiral.h"
#include "og/kinematics/four_bar_linkage.h"
#include "og/kinematics/kinematic_map.h"
#include "og/kinematics/maltese_gear.h"
#include "og/kinematics/motion2d.h"

namespace og::test {

struct Construction {
  const char* name;
  bool is3d;
  std::function<void(Numbers&)> build;  // constructs and draws into the current frame
};

namespace constructions {

inline void Line2(const StrL2d& l) { l.Draw(Black, -5, 5, THIN); }
inline void Mark2(const P2d& p) { StraightLine2d(Red, p, p + V2d(0.1, 0), THIN); }
inline void Mark3(const P3d& p) { StraightLine3d(Red, p, p + V3d(0.1, 0, 0), THIN); }

// A parametrised circle of the numbers' centre and radius: the curve tools of ParamCurve2d.
class NumberCircle : public ParamCurve2d {
 public:
  NumberCircle(const P2d& c, Real r) : c_(c), r_(r) {}
  P2d CurvePoint(Real u) override { return P2d(c_.x + r_ * std::cos(u), c_.y + r_ * std::sin(u)); }

 private:
  P2d c_;
  Real r_;
};

class NumberHelix : public ParamCurve3d {
 public:
  NumberHelix(Real r, Real h) : r_(r), h_(h) {}
  P3d CurvePoint(Real u) override { return P3d(r_ * std::cos(u), r_ * std::sin(u), h_ * u); }

 private:
  Real r_, h_;
};

class NumberKoch : public KochFractal {
 public:
  void Generator() override {
    // Each segment AB becomes A, the two thirds, and the apex of an equilateral triangle.
    std::vector<P2d> next;
    const auto& p = Points();
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const P2d a = p[i], b = p[i + 1];
      const V2d d = (b - a) / 3;
      next.push_back(a);
      next.push_back(a + d);
      next.push_back(a + 1.5 * d + (std::sqrt(3.0) / 2) * V2d(-d.y, d.x));
      next.push_back(a + 2 * d);
    }
    if (!p.empty()) next.push_back(p.back());
    O2d::Def(NoColor, static_cast<int>(next.size()));
    for (std::size_t i = 0; i < next.size(); ++i) pPoints[i] = next[i];
    IncreaseStep();
  }
};

inline std::vector<P2d> Points2(Numbers& n, int count) {
  std::vector<P2d> p;
  for (int i = 0; i < count; ++i) p.push_back(n.Point2());
  return p;
}

inline std::vector<P3d> Points3(Numbers& n, int count) {
  std::vector<P3d> p;
  for (int i = 0; i < count; ++i) p.push_back(n.Point3());
  return p;
}

inline std::vector<Real> Knots(Numbers& n, int count) {
  std::vector<Real> k;
  Real t = n.Scalar();
  for (int i = 0; i < count; ++i) {
    k.push_back(t);
    t += n.Count(0, 2) == 0 ? 0 : n.Length();  // repeated knots are common
  }
  return k;
}

inline std::vector<Real> Weights(Numbers& n, int count) {
  std::vector<Real> w;
  for (int i = 0; i < count; ++i) w.push_back(n.Length());
  return w;
}

inline TypeOfConic ConicType(Numbers& n) { return n.Count(0, 1) ? ELLIPSE : HYPERBOLA; }

// One independent step of a construction: a refusal (og::Error) ends the step, not the
// construction, so the later steps are tried with what there is. Anything else thrown goes on.
template <class F>
void Step(F&& f) {
  try {
    f();
  } catch (const Error&) {
  }
}

}  // namespace constructions

inline std::vector<Construction> AllConstructions() {
  using namespace constructions;
  return {
      // ------------------------------------------------------------------ lines and circles
      {"StrL2d: two points, intersection", false,
       [](Numbers& n) {
         const P2d a = n.Point2(), b = n.Point2(), c = n.Point2(), d = n.Point2();
         StrL2d g, h;
         Step([&] { g.Def(a, b); });
         Step([&] { h.Def(c, d); });
         Line2(g);
         Line2(h);
         Step([&] { if (const auto s = g.Intersection(h)) Mark2(*s); });
         Step([&] { Mark2(g * h); });
         Step([&] { Line2(g.GetParallel(n.Scalar())); });
         Step([&] {
           StrL2d refracted;
           if (g.Refract(h, n.Length(), refracted)) Line2(refracted);
         });
         Step([&] {
           P2d p = n.Point2();
           p.Reflect(g);
           Mark2(p);
         });
       }},
      {"StrL2d: point and direction", false,
       [](Numbers& n) {
         const P2d a = n.Point2();
         const V2d v = n.Vector2();
         StrL2d g;
         Step([&] { g.Def(a, v); });
         Step([&] {
           const auto arg0 = n.Point2();
           const auto arg1 = n.Scalar();
           g.Rotate(arg0, arg1);
         });
         Line2(g);
         Step([&] { Mark2(g.NormalProjectionOfPoint(n.Point2())); });
       }},
      {"Circ2d: centre and radius, sections", false,
       [](Numbers& n) {
         Circ2d c, d;
         const P2d m = n.Point2(), m2 = n.Point2();
         Step([&] { c.Def(Black, m, n.Length()); });
         Step([&] { d.Def(Blue, m2, n.Length(), FILLED); });
         c.Draw(THIN);
         d.Draw(THIN);
         d.Shade();
         P2d s1, s2;
         const P2d a = n.Point2(), b = n.Point2();
         Step([&] { if (c.SectionWithStraightLine(StrL2d(a, b), s1, s2) > 0) Mark2(s1), Mark2(s2); });
         Step([&] { if (c.SectionWithCircle(d, s1, s2) > 0) Mark2(s1), Mark2(s2); });
         Step([&] { if (c.TangentsFromPoint(n.Point2(), s1, s2) > 0) Mark2(s1), Mark2(s2); });
         Step([&] { Mark2(c.InvertPoint(n.Point2())); });
         Step([&] { Mark2(c.PointOnCircle(n.Scalar())); });
         Step([&] { Line2(c.GetTangent(n.Point2())); });
       }},
      {"Circ2d: through three points", false,
       [](Numbers& n) {
         const P2d a = n.Point2(), b = n.Point2(), c = n.Point2();
         Circ2d k;
         k.Def(Black, a, b, c);
         k.Draw(MEDIUM);
         Mark2(k.GetCenter());
       }},
      // ------------------------------------------------------------------ conics
      {"Conic: five points", false,
       [](Numbers& n) {
         const std::vector<P2d> p = Points2(n, 5);
         Conic c;
         c.Def(Black, 100, p.data());
         c.Draw(THIN);
         Step([&] {
           P2d f1, f2;
           if (c.GetFoci(f1, f2) > 0) Mark2(f1);
         });
         Step([&] {
           StrL2d s1, s2;
           if (c.GetAsymptotes(s1, s2) == 2) Line2(s1), Line2(s2);
         });
         Step([&] { Line2(c.GetPolar(n.Point2())); });
         Step([&] {
           const P2d a = n.Point2(), b = n.Point2();
           Mark2(c.GetPole(StrL2d(a, b)));
         });
       }},
      {"Conic: point and foci", false,
       [](Numbers& n) {
         const P2d p = n.Point2(), f1 = n.Point2(), f2 = n.Point2();
         Conic c;
         c.Def(Black, 100, p, f1, f2, ConicType(n));
         c.Draw(THIN);
         Step([&] {
           P2d s1, s2;
           const P2d a = n.Point2(), b = n.Point2();
           if (c.SectionWithStraightLine(StrL2d(a, b), s1, s2) > 0) Mark2(s1), Mark2(s2);
         });
       }},
      {"Conic: three points and a focus", false,
       [](Numbers& n) {
         const P2d p = n.Point2(), q = n.Point2(), r = n.Point2(), f = n.Point2();
         Conic c;
         c.Def(Black, 100, p, q, r, f);
         c.Draw(THIN);
       }},
      {"Conic: five tangents", false,
       [](Numbers& n) {
         StrL2d t[5];
         for (StrL2d& line : t) {
           const P2d a = n.Point2(), b = n.Point2();
           Step([&] { line.Def(a, b); });
         }
         Conic c;
         c.Def(Black, 100, t);
         c.Draw(THIN);
       }},
      {"Conic: three points, a point and its tangent", false,
       [](Numbers& n) {
         const std::vector<P2d> p = Points2(n, 3);
         const P2d t = n.Point2(), q = n.Point2();
         StrL2d tangent;
         Step([&] { tangent.Def(t, q); });
         Conic c;
         c.Def(Black, 100, p.data(), t, tangent);
         c.Draw(THIN);
       }},
      {"Conic: centre and conjugate semi-diameters", false,
       [](Numbers& n) {
         const P2d m = n.Point2(), a = n.Point2(), b = n.Point2();
         Conic c;
         c.Def(Black, 100, m, a, b);
         c.Draw(THIN);
       }},
      {"Conic: six coefficients, two conics meet", false,
       [](Numbers& n) {
         Real d[6], e[6];
         for (Real& x : d) x = n.Scalar();
         for (Real& x : e) x = n.Scalar();
         Conic c, k;
         Step([&] {
           c.Def(Black, 100, d);
           c.Draw(THIN);
         });
         Step([&] {
           k.Def(Blue, 100, e);
           k.Draw(THIN);
         });
         Step([&] { for (const P2d& s : c.SectionWithConic(k)) Mark2(s); });
       }},
      // ------------------------------------------------------------------ polygons and marks
      {"Poly2d, L2d, PathCurve2d, ComplexPoly2d", false,
       [](Numbers& n) {
         const int count = n.Count(1, 7);
         const std::vector<P2d> p = Points2(n, count);
         Step([&] {
           Poly2d poly;
           poly.Def(Black, count, p.data(), FILLED);
           poly.Draw(THIN);
           poly.Shade();
         });
         Step([&] {
           L2d chain;
           chain.Def(Blue, count, p.data());
           const auto arg0 = n.Point2();
           const auto arg1 = n.Scalar();
           chain.Rotate(arg0, arg1);
           chain.Draw(THIN);
         });
         Step([&] {
           PathCurve2d path;
           path.Def(Green, n.Count(1, 20));
           for (const P2d& q : p) path.AddPoint(q, n.Length());
           path.Draw(THIN);
         });
         Step([&] {
           ComplexPoly2d holes;
           Poly2d loops[2];
           loops[0].Def(Black, count, p.data());
           const std::vector<P2d> q = Points2(n, 3);
           loops[1].Def(Black, 3, q.data());
           holes.Def(Gray, 2, loops);
           holes.Draw(THIN);
         });
       }},
      {"RegPoly2d, Rect2d, Sector2d", false,
       [](Numbers& n) {
         Step([&] {
           RegPoly2d r;
           const P2d c = n.Point2();
           const auto arg0 = n.Length();
           const auto arg1 = n.Count(1, 12);
           r.Def(Black, c, arg0, arg1, FILLED);
           r.Draw(THIN);
         });
         Step([&] {
           Rect2d rect;
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           rect.Def(Blue, arg0, arg1, FILLED);
           rect.Draw(THIN);
         });
         const P2d a = n.Point2(), m = n.Point2(), b = n.Point2();
         Step([&] {
           Sector2d s;
           const auto arg0 = n.Scalar();
           const auto arg1 = n.Count(1, 50);
           s.Def(Black, a, m, arg0, arg1, FILLED);
           s.Draw(false, THIN);
           s.Shade();
         });
         Step([&] {
           Sector2d t;
           t.Def(Green, a, m, b, n.Count(1, 50));
           t.Draw(true, THIN);
         });
       }},
      {"StraightLine2d, MarkAngle, DrawArrow2d, ShowAxes2d, PrintString", false,
       [](Numbers& n) {
         const P2d a = n.Point2(), v = n.Point2(), b = n.Point2();
         Step([&] { StraightLine2d(Black, a, b, THICK); });
         Step([&] {
           const auto arg0 = n.Length();
           const auto arg1 = n.Count(1, 20);
           MarkAngle(Blue, a, v, b, arg0, arg1, THIN);
         });
         Step([&] {
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           DrawArrow2d(Red, a, b, arg0, arg1, FILLED, THIN);
         });
         Step([&] {
           const auto arg0 = n.Scalar();
           const auto arg1 = n.Scalar();
           const auto arg2 = n.Scalar();
           const auto arg3 = n.Scalar();
           ShowAxes2d(Black, arg0, arg1, arg2, arg3);
         });
         Step([&] {
           const auto arg0 = n.Scalar();
           const auto arg1 = n.Scalar();
           const auto arg2 = n.Scalar();
           PrintString(Black, arg0, arg1, "%g", arg2);
         });
         Step([&] {
           const auto arg0 = n.Scalar();
           const auto arg1 = n.Scalar();
           const auto arg2 = n.Scalar();
           const auto arg3 = n.Length();
           WriteNice(Black, "text", arg0, arg1, arg2, arg3);
         });
       }},
      // ------------------------------------------------------------------ curves
      {"ParamCurve2d: the associated curves", false,
       [](Numbers& n) {
         const P2d c = n.Point2();
         NumberCircle k(c, n.Length());
         const Real u1 = n.Scalar(), u2 = u1 + n.Length();
         Step([&] { k.Def(Black, n.Count(2, 60), u1, u2); });
         Step([&] { k.Draw(THIN); });
         const P2d pole = n.Point2();
         const Real a = n.Parameter(u1, u2), b = n.Parameter(a, u2);
         L2d out;
         out.Def(Blue, n.Count(0, 40));
         Step([&] { k.GetEvolute(a, b, out), out.Draw(THIN); });
         Step([&] { k.GetCata(pole, a, b, out), out.Draw(THIN); });
         Step([&] { k.GetPedal(pole, a, b, out), out.Draw(THIN); });
         Step([&] { k.GetAntiPedal(pole, a, b, out), out.Draw(THIN); });
         Step([&] { k.GetOffset(n.Scalar(), a, b, out), out.Draw(THIN); });
         Step([&] { k.GetInvolute(n.Parameter(a, b), a, b, out), out.Draw(THIN); });
         Step([&] { k.OsculatingCircle(Red, n.Parameter(u1, u2)).Draw(THIN); });
         Step([&] { Mark2(k.CurvatureCenter(n.Parameter(u1, u2))); });
       }},
      {"FunctionCurve2d, ImplicitCurve2d, KochFractal", false,
       [](Numbers& n) {
         const Real p = n.Scalar(), q = n.Scalar(), r = n.Scalar();
         Step([&] {
           FunctionCurve2d f([=](Real u) { return P2d(u, p * u * u + q); });
           const Real u1 = n.Scalar();
           const auto arg0 = n.Count(2, 40);
           const auto arg1 = n.Length();
           f.Def(Black, arg0, u1, u1 + arg1);
           f.Draw(THIN);
         });
         Step([&] {
           ImplicitCurve2d i;
           const Real x1 = n.Scalar(), y1 = n.Scalar();
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           const auto arg2 = n.Count(1, 40);
           const auto arg3 = n.Count(1, 40);
           i.Def(Blue, [=](Real x, Real y) { return x * x + p * y * y - r; }, x1, x1 + arg0, y1, y1 + arg1, arg2, arg3);
           i.Draw(THIN);
         });
         Step([&] {
           const std::vector<P2d> start = Points2(n, n.Count(1, 4));
           NumberKoch koch;
           koch.Def(static_cast<int>(start.size()), start.data());
           for (int step = n.Count(0, 3); step > 0; --step) koch.NextStep();
           koch.Draw(Black, THIN);
         });
       }},
      {"Bezier and rational Bezier curves", false,
       [](Numbers& n) {
         const int count = n.Count(1, 6);
         const std::vector<P2d> p = Points2(n, count);
         Step([&] {
           BezierCurve2d b;
           b.Def(Black, n.Count(2, 100), p);
           b.Draw(THIN);
           Mark2(b.CurvePoint(n.Parameter(0, 1)));
         });
         Step([&] {
           RatBezierCurve2d r;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = Weights(n, count);
           r.Def(Blue, arg0, p, arg1);
           r.Draw(THIN);
         });
       }},
      {"NUBS2d and NURBS2d: knots, continuity, interpolation", false,
       [](Numbers& n) {
         const int count = n.Count(1, 7), order = n.Count(1, 5);
         const std::vector<P2d> p = Points2(n, count);
         Step([&] {
           NUBS2d a;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = Knots(n, count + order);
           a.Def(Black, arg0, order, arg1, p);
           a.Draw(THIN);
           const Real lo = a.GetKnot(order - 1), hi = a.GetKnot(count);
           Step([&] { Mark2(a.CurvePoint(n.Parameter(lo, hi))); });
           Step([&] {
             a.InsertKnot(n.Parameter(lo, hi));
             a.Draw(THIN);
           });
         });
         Step([&] {
           NUBS2d b;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = n.Count(0, 4);
           const auto arg2 = n.Count(0, 1);
           b.Def(Blue, arg0, count, p.data(), arg1, arg2 == 1);
           b.Draw(THIN);
         });
         Step([&] {
           NURBS2d c;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = Knots(n, count + order);
           const auto arg2 = Weights(n, count);
           c.Def(Green, arg0, order, arg1, p, arg2);
           c.Draw(THIN);
         });
         Step([&] {
           NUBS2d d;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = n.Count(0, 3);
           d.DefInterpolating(Red, arg0, count, p.data(), arg1);
           d.Draw(THIN);
         });
       }},
      // ------------------------------------------------------------------ kinematics
      {"FourBarLinkage, Motion2d", false,
       [](Numbers& n) {
         const P2d l = n.Point2(), m = n.Point2(), a = n.Point2(), b = n.Point2();
         Step([&] {
           FourBarLinkage f;
           f.Def(l, m, a, b);
           f.Rotate(n.Scalar());
           f.Draw(Black, THIN);
           L2d curve;
           const auto arg0 = n.Point2();
           const auto arg1 = n.Count(2, 100);
           f.GetCouplerCurve(Blue, arg0, arg1, curve);
           curve.Draw(THIN);
         });
         Step([&] {
           const P2d a0 = n.Point2(), b0 = n.Point2(), a1 = n.Point2(), b1 = n.Point2();
           const Motion2d motion = Motion2d::FromTwoPoints(a0, b0, a1, b1);
           if (const auto pole = motion.Pole()) Mark2(*pole);
           Mark2(motion.Inverse().Apply(n.Point2()));
         });
       }},
      {"EquiangularSpiral, MalteseGear, KinematicMap", false,
       [](Numbers& n) {
         Step([&] {
           EquiangularSpiral s;
           const Real t0 = n.Scalar();
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = n.Length();
           const auto arg2 = n.Length();
           const auto arg3 = n.Length();
           s.Def(Black, arg0, arg1, arg2, t0, t0 + arg3);
           s.Draw(THIN);
           const Real at = n.Scalar();
           const P2d fixed = n.Point2();
           const V2d along = n.Vector2();
           const Motion2d roll = s.RollingMotion(at, fixed, along);
           Mark2(roll.Apply(n.Point2()));
         });
         Step([&] {
           MalteseGear g;
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           g.Def(arg0, arg1);
           g.Rotate(n.Scalar());
           Mark2(g.PinCenter());
         });
         Step([&] {
           KinematicMap k(n.Scalar());
           const P2d a0 = n.Point2(), a1 = n.Point2(), b0 = n.Point2(), b1 = n.Point2();
           if (const auto image = k.CounterImage(a0, a1, b0, b1)) Mark2(k.TransformPoint(*image, n.Point2()));
         });
       }},
      // ------------------------------------------------------------------ the lecture's canvas
      {"Canvas, clipSegment, LSystem", false,
       [](Numbers& n) {
         Canvas canvas(640, 480);
         Step([&] {
           const auto arg0 = n.Scalar();
           const auto arg1 = n.Scalar();
           const auto arg2 = n.Scalar();
           const auto arg3 = n.Scalar();
           canvas.setWindow(arg0, arg1, arg2, arg3);
         });
         Step([&] {
           const auto arg0 = n.Scalar();
           const auto arg1 = n.Scalar();
           const auto arg2 = n.Scalar();
           const auto arg3 = n.Scalar();
           canvas.setViewport(arg0, arg1, arg2, arg3);
         });
         Step([&] {
           canvas.moveTo(n.Point2());
           canvas.lineTo(n.Point2());
         });
         Step([&] {
           const auto arg0 = n.Count(1, 12);
           const auto arg1 = n.Scalar();
           const auto arg2 = n.Scalar();
           const auto arg3 = n.Length();
           const auto arg4 = n.Scalar();
           canvas.ngon(arg0, arg1, arg2, arg3, arg4);
         });
         Step([&] {
           const auto arg0 = n.Count(1, 12);
           const auto arg1 = n.Count(1, 6);
           const auto arg2 = n.Scalar();
           const auto arg3 = n.Scalar();
           const auto arg4 = n.Length();
           canvas.stellation(arg0, arg1, arg2, arg3, arg4);
         });
         Step([&] {
           const auto arg0 = n.Point2();
           const auto arg1 = n.Length();
           const auto arg2 = n.Scalar();
           const auto arg3 = n.Scalar();
           canvas.drawArc(arg0, arg1, arg2, arg3);
         });
         Step([&] { canvas.forward(n.Scalar(), true); });
         Step([&] {
           P2d a = n.Point2(), b = n.Point2();
           if (clipSegment(a, b, canvas.getWindow())) canvas.drawPolyline({a, b});
         });
         Step([&] {
           LSystem plant("F", n.Scalar());
           plant.AddRule('F', "F[+F]F[-F]F");
           plant.Draw(canvas, n.Count(0, 3));
         });
       }},
      // ------------------------------------------------------------------ space
      {"StrL3d, Plane: intersections", true,
       [](Numbers& n) {
         const P3d a = n.Point3(), b = n.Point3(), c = n.Point3(), d = n.Point3(), f = n.Point3();
         StrL3d g, h;
         Plane e, e2, e3;
         Step([&] { g.Def(a, b); });
         Step([&] { h.Def(d, f); });
         Step([&] { e.Def(a, b, c); });
         g.Draw(Black, -5, 5, THIN);
         Step([&] { if (const auto s = e.Intersection(h)) Mark3(*s); });
         Step([&] { if (const auto s = g.Intersection(h)) Mark3(*s); });
         Step([&] {
           const auto arg0 = n.Point3();
           const auto arg1 = n.Vector3();
           e2.Def(arg0, arg1);
         });
         Step([&] { if (const auto s = e.SectionWithPlane(e2)) s->Draw(Blue, -5, 5, THIN); });
         Step([&] {
           const P3d p = n.Point3(), q = n.Point3(), r = n.Point3();
           e3.Def(p, q, r);
         });
         Step([&] {
           P3d s;
           if (e.SectionWithTwoOtherPlanes(e2, e3, s)) Mark3(s);
         });
         Step([&] { Mark3(e * h); });
         Step([&] {
           const auto arg0 = n.Point3();
           const auto arg1 = n.Scalar();
           Mark3(Rotated(arg0, g, arg1));
         });
       }},
      {"Poly3d, RegPoly3d, Circ3d", true,
       [](Numbers& n) {
         Step([&] {
           Poly3d p;
           p.Def(Gray, Points3(n, n.Count(1, 6)));
           p.Shade();
           p.Draw(THIN);
         });
         Step([&] {
           RegPoly3d r;
           const P3d v = n.Point3(), a = n.Point3(), b = n.Point3();
           r.Def(Blue, v, StrL3d(a, b), n.Count(1, 12));
           r.ShadeWithContour(Black, THIN);
         });
         const P3d x = n.Point3(), y = n.Point3(), z = n.Point3();
         Step([&] {
           Circ3d c;
           c.Def(Black, x, y, z, n.Count(1, 100));
           c.Draw(THIN);
           Mark3(c.PointOnCircle(n.Scalar()));
         });
         Step([&] {
           Circ3d k;
           k.Def(Black, x, StrL3d(y, z), n.Count(1, 100), FILLED);
           k.Shade();
         });
       }},
      {"Conic3d: five points, point and foci", true,
       [](Numbers& n) {
         Step([&] {
           const std::vector<P3d> q = Points3(n, 5);
           Conic3d c;
           c.Def(Black, 100, q.data());
           c.Draw(THIN);
         });
         Step([&] {
           const P3d p = n.Point3(), f1 = n.Point3(), f2 = n.Point3();
           Conic3d k;
           k.Def(Blue, 100, p, f1, f2, ConicType(n));
           k.Draw(THIN);
         });
       }},
      {"Box, RegFrustum, RegPrism, RegDodecahedron, RotMatrix", true,
       [](Numbers& n) {
         Step([&] {
           Box b;
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           const auto arg2 = n.Length();
           b.Def(Gray, arg0, arg1, arg2);
           b.ShadeWithContour(Black, THIN);
         });
         Step([&] {
           Box c;
           const P3d p = n.Point3(), q = n.Point3();
           c.Def(Gray, p, q);
           RotMatrix m;
           const auto arg0 = n.Scalar();
           const auto arg1 = n.Vector3();
           m.Def(arg0, arg1);
           c.MatrixMult(m);
           c.Shade();
         });
         Step([&] {
           RegFrustum f;
           const P3d a = n.Point3(), d = n.Point3();
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           const auto arg2 = n.Length();
           const auto arg3 = n.Count(1, 40);
           f.Def(Gray, arg0, arg1, arg2, arg3, SOLID, StrL3d(a, d));
           f.Shade();
           f.Contour(Black, THIN);
         });
         Step([&] {
           RegPrism prism;
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           const auto arg2 = n.Count(1, 40);
           prism.Def(Gray, arg0, arg1, arg2, HOLLOW);
           prism.Shade();
         });
         Step([&] {
           RegDodecahedron dodecahedron;
           dodecahedron.Def(Gray, n.Length());
           const auto arg0 = n.Point3();
           const auto arg1 = n.Vector3();
           const auto arg2 = n.Scalar();
           dodecahedron.Rotate(StrL3d(arg0, arg1), arg2);
           dodecahedron.Shade();
         });
         Step([&] {
           RotMatrix toward;
           toward.Def(n.Vector3());
           Mark3(toward * n.Point3());
         });
       }},
      {"Sphere, Torus, CubicSpline3d, SurfOfRevol", true,
       [](Numbers& n) {
         Step([&] {
           Sphere s;
           const P3d c = n.Point3();
           const auto arg0 = n.Length();
           const auto arg1 = n.Count(1, 20);
           s.Def(Gray, c, arg0, arg1);
           s.Shade();
           s.Contour(Black, THIN);
         });
         Step([&] {
           Torus t;
           const P3d d = n.Point3();
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           const auto arg2 = n.Count(1, 20);
           const auto arg3 = n.Count(1, 20);
           t.Def(Gray, d, arg0, arg1, arg2, arg3);
           t.Shade();
         });
         CubicSpline3d m;
         Step([&] {
           m.Def(Black, Points3(n, n.Count(1, 6)));
           m.Draw(THIN);
         });
         Step([&] {
           SurfOfRevol r;
           const P3d a = n.Point3(), b = n.Point3();
           const Real angle = n.Scalar();
           const auto arg0 = n.Count(1, 30);
           const auto arg1 = n.Length();
           r.Def(Gray, true, arg0, m, angle, angle + arg1, StrL3d(a, b));
           r.Shade();
         });
       }},
      {"L3d, PathCurve3d, ParamCurve3d, StraightLine3d, MarkAngle, ShowAxes3d", true,
       [](Numbers& n) {
         Step([&] {
           L3d chain;
           chain.Def(Black, Points3(n, n.Count(1, 6)));
           chain.Draw(THIN);
         });
         Step([&] {
           PathCurve3d path;
           path.Def(Blue, n.Count(1, 20));
           for (int i = n.Count(0, 6); i > 0; --i) {
             const P3d point = n.Point3();
             path.AddPoint(point, n.Length());
           }
           path.Draw(THIN);
         });
         Step([&] {
           const auto arg0 = n.Length();
           const auto arg1 = n.Scalar();
           NumberHelix h(arg0, arg1);
           const Real u1 = n.Scalar(), u2 = u1 + n.Length();
           h.Def(Black, n.Count(2, 100), u1, u2);
           h.Draw(THIN);
           Step([&] { Mark3(h.CurvatureCenter(n.Parameter(u1, u2))); });
           Step([&] { h.OsculatingPlane(n.Parameter(u1, u2)); });
         });
         const P3d a = n.Point3(), v = n.Point3(), b = n.Point3();
         Step([&] { StraightLine3d(Black, a, b, THIN, n.Length()); });
         Step([&] {
           const auto arg0 = n.Length();
           const auto arg1 = n.Count(1, 20);
           MarkAngle(Blue, a, v, b, arg0, arg1, THIN);
         });
         Step([&] {
           const auto arg0 = n.Length();
           const auto arg1 = n.Length();
           const auto arg2 = n.Length();
           ShowAxes3d(Black, arg0, arg1, arg2);
         });
       }},
      {"Bezier, NUBS and NURBS curves in space", true,
       [](Numbers& n) {
         const int count = n.Count(1, 6), order = n.Count(1, 5);
         const std::vector<P3d> p = Points3(n, count);
         Step([&] {
           BezierCurve3d b;
           b.Def(Black, n.Count(2, 100), p);
           b.Draw(THIN);
         });
         Step([&] {
           RatBezierCurve3d r;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = Weights(n, count);
           r.Def(Blue, arg0, p, arg1);
           r.Draw(THIN);
         });
         Step([&] {
           NURBS3d c;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = Knots(n, count + order);
           const auto arg2 = Weights(n, count);
           c.Def(Green, arg0, order, arg1, p, arg2);
           c.Draw(THIN);
         });
         Step([&] {
           NUBS3d d;
           const auto arg0 = n.Count(2, 100);
           const auto arg1 = n.Count(0, 4);
           const auto arg2 = n.Count(0, 1);
           d.Def(Red, arg0, count, p.data(), arg1, arg2 == 1);
           d.Draw(THIN);
         });
       }},
  };
}

}  // namespace og::test
