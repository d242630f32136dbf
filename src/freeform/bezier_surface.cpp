#include "og/freeform/bezier_surface.h"

#include <cmath>
#include <string>

#include "og/core/error.h"

namespace og::freeform {

namespace {

// The knots of a Bézier patch of `count` points in one direction: count-fold 0 and 1.
std::vector<Real> BezierKnots(int count) {
  std::vector<Real> t(static_cast<std::size_t>(2 * count), 0);
  for (int i = count; i < 2 * count; ++i) t[i] = 1;
  return t;
}

}  // namespace

template <bool Rational>
void BezierSurf<Rational>::Redefine(int rows, int cols, std::vector<H> net) {
  this->core_.Def(this->Name() + "::Def", rows, cols, BezierKnots(rows), BezierKnots(cols), rows, cols, std::move(net));
  this->core_.SetUnbounded(true);
  this->core_.SetName(this->Name());
  this->Changed();
}

template <bool Rational>
void BezierSurf<Rational>::Def(const Color& col, int n1, int n2, const Net& net, const NetWeights& weights) {
  const std::string name = this->Name() + "::Def";
  int rows = 0, cols = 0;
  auto h = this->Homogeneous(name, net, weights, rows, cols);
  if (rows < 2 || cols < 2)
    throw Error(name + ": a Bézier patch needs at least 2 × 2 control points, got " + std::to_string(rows) + " × " +
                std::to_string(cols));
  ParamSurface::Def(col, n1, n2, 0, 1, 0, 1);
  Redefine(rows, cols, std::move(h));
}

template <bool Rational>
void BezierSurf<Rational>::Def(const Color& col, int n1, int n2, const Net& net) {
  Def(col, n1, n2, net, NetWeights{});
}

template <bool Rational>
void BezierSurf<Rational>::Def(const Color& col, int n1, int n2, int pnum1, int pnum2, const P3d points[],
                               const Real weights[]) {
  Net net;
  NetWeights w;
  NetFromArray(pnum1, pnum2, points, weights, net, w);
  Def(col, n1, n2, net, w);
}

template <bool Rational>
P3d BezierSurf<Rational>::SurfacePoint(Real u, Real v) {
  this->CheckDefined("SurfacePoint");
  // de Casteljau along v in every row, then along u through the row points.
  thread_local curves::BezierCore<SplineSurface<Rational>::kH> line, across;
  const auto& core = this->core_;
  across.b.resize(static_cast<std::size_t>(core.Rows()));
  for (int i = 0; i < core.Rows(); ++i) {
    line.b.assign(core.Net().begin() + i * core.Cols(), core.Net().begin() + (i + 1) * core.Cols());
    across.b[i] = line.Point(v);
  }
  return this->FromH(across.Point(u), false);
}

template <bool Rational>
template <class F>
void BezierSurf<Rational>::ForEachLine(bool columns, F change) {
  const auto& core = this->core_;
  const int rows = core.Rows(), cols = core.Cols();
  std::vector<std::vector<H>> lines;
  curves::BezierCore<SplineSurface<Rational>::kH> line;
  for (int k = 0; k < (columns ? cols : rows); ++k) {
    line.b.clear();
    for (int s = 0; s < (columns ? rows : cols); ++s) line.b.push_back(columns ? core.Point(s, k) : core.Point(k, s));
    change(line);
    lines.push_back(line.b);
  }
  const int new_rows = columns ? static_cast<int>(lines.front().size()) : rows;
  const int new_cols = columns ? cols : static_cast<int>(lines.front().size());
  std::vector<H> net(static_cast<std::size_t>(new_rows * new_cols));
  for (int i = 0; i < new_rows; ++i)
    for (int j = 0; j < new_cols; ++j) net[i * new_cols + j] = columns ? lines[j][i] : lines[i][j];
  Redefine(new_rows, new_cols, std::move(net));
}

template <bool Rational>
void BezierSurf<Rational>::SplitU(Real u, bool second_half) {
  this->CheckDefined("SplitU");
  if (!std::isfinite(u)) throw Error(this->Name() + "::SplitU: the parameter is not finite");
  // The curves' Split starts the second half at the old end point; turned back, the patch keeps
  // its orientation (and its normals).
  ForEachLine(true, [&](auto& line) {
    line.Split(u, second_half);
    if (second_half) line.Reverse();
  });
}

template <bool Rational>
void BezierSurf<Rational>::SplitV(Real v, bool second_half) {
  this->CheckDefined("SplitV");
  if (!std::isfinite(v)) throw Error(this->Name() + "::SplitV: the parameter is not finite");
  ForEachLine(false, [&](auto& line) {
    line.Split(v, second_half);
    if (second_half) line.Reverse();
  });
}

template <bool Rational>
void BezierSurf<Rational>::ElevateDegreeU(int times) {
  this->CheckDefined("ElevateDegreeU");
  if (times < 0)
    throw Error(this->Name() + "::ElevateDegreeU: cannot lower the degree (got " + std::to_string(times) + ")");
  ForEachLine(true, [&](auto& line) { line.ElevateDegree(times); });
}

template <bool Rational>
void BezierSurf<Rational>::ElevateDegreeV(int times) {
  this->CheckDefined("ElevateDegreeV");
  if (times < 0)
    throw Error(this->Name() + "::ElevateDegreeV: cannot lower the degree (got " + std::to_string(times) + ")");
  ForEachLine(false, [&](auto& line) { line.ElevateDegree(times); });
}

template class BezierSurf<false>;
template class BezierSurf<true>;

}  // namespace og::freeform
