/// The arithmetic under every spline surface: a tensor-product B-spline of orders (k_u, k_v) over a
/// net of rows × cols D-tuples (homogeneous, the weight last, for the rational kinds) — de Boor,
/// partial derivatives from the basis-function derivatives (The NURBS Book, A3.6), Boehm's knot
/// insertion in u or v, and batch evaluation of whole grids patch by patch on vector lanes. The
/// Bézier and B-spline surface classes are thin wrappers over it, as the curves are over
/// og::curves::BSplineCore; the one-dimensional pieces (basis functions, knot spans, the lane
/// kernels) are the curves' own.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "og/curves/spline_core.h"

namespace og::freeform {

using curves::HPoint;

/// A tensor-product B-spline of D-tuples: the evaluation under every spline surface.
template <int D>
class TensorCore {
 public:
  using H = HPoint<D>;

  // rows × cols points, net[i · cols + j] (i along u, j along v); both knot vectors obey the
  // curves' rules (CheckKnots), and og::Error starts with `name` and names the direction.
  void Def(const std::string& name, int order_u, int order_v, std::vector<Real> knots_u, std::vector<Real> knots_v,
           int rows, int cols, std::vector<H> net);
  // Bézier patches continue their polynomial beyond [0, 1] (enlarging); B-spline surfaces accept
  // a hundredth of the domain beyond each end, as the curves do, and refuse the rest.
  void SetUnbounded(bool unbounded) { unbounded_ = unbounded; }
  bool Unbounded() const { return unbounded_; }

  int OrderU() const { return ku_; }
  int OrderV() const { return kv_; }
  int Rows() const { return rows_; }
  int Cols() const { return cols_; }
  bool Empty() const { return net_.empty(); }
  const std::vector<Real>& KnotsU() const { return tu_; }
  const std::vector<Real>& KnotsV() const { return tv_; }
  const std::vector<H>& Net() const { return net_; }
  const H& Point(int i, int j) const { return net_[static_cast<std::size_t>(i * cols_ + j)]; }
  void SetPoint(int i, int j, const H& p);
  Real LoU() const { return tu_[static_cast<std::size_t>(ku_ - 1)]; }
  Real HiU() const { return tu_[static_cast<std::size_t>(rows_)]; }
  Real LoV() const { return tv_[static_cast<std::size_t>(kv_ - 1)]; }
  Real HiV() const { return tv_[static_cast<std::size_t>(cols_)]; }
  const std::string& Name() const { return name_; }
  void SetName(const std::string& name) { name_ = name; }  // what later errors start with

  // The point by de Boor's algorithm: along v in the k_u rows that matter, then along u.
  H DeBoor(Real u, Real v) const;
  // The mixed partial derivatives ∂^(a+b) / ∂u^a ∂v^b for a + b ≤ nd at out[a · (nd + 1) + b]
  // (zero beyond the degrees; entries with a + b > nd are left alone).
  void Derivatives(Real u, Real v, int nd, H* out) const;
  // The basis functions N_i^{k_u}( u ) and N_j^{k_v}( v ) of this surface's knots.
  Real BasisU(int i, Real u) const;
  Real BasisV(int j, Real v) const;
  // Inserts a knot once (Boehm, applied to every column or row); the surface is unchanged.
  void InsertKnotU(Real u);
  void InsertKnotV(Real v);

  // The surface over [u1, u2] × [v1, v2] (within the domain) as Bézier patches of degrees
  // (k_u − 1, k_v − 1): on a copy, Boehm's insertion raises the knots in between and both ends to
  // multiplicity k − 1, after which each span's k_u × k_v control points are its Bézier net
  // (k_u · k_v points, [i · k_v + j], i along u). The patches come u-span by u-span, the v-spans
  // within each; exact up to rounding.
  std::vector<std::vector<H>> BezierNets(Real u1, Real u2, Real v1, Real v2) const;

  // Batch evaluation of the grid us × vs: 3 reals a point (divided by the weight when rational)
  // at points[3 (i · vs.size( ) + j)], and, where `normals` is not null, the unit normals
  // S_u × S_v there (zero where they vanish). Every patch is converted once to Taylor
  // coefficients about its centre (cached until the surface changes); each grid row collapses
  // them in u to a polynomial in v, which the curves' lane kernels evaluate. us may be in any
  // order, vs too (sorted ones go straight through); no allocation per point. Rows are shared
  // among GridThreads( ) threads when the grid is large.
  void Grid(std::span<const Real> us, std::span<const Real> vs, bool rational, Real* points, Real* normals) const;

  // Throws og::Error (naming the surface) for a parameter outside the domain and its slack.
  void CheckU(Real u) const;
  void CheckV(Real v) const;

 private:
  struct Run {
    int span;             // index of the v-span in the cache
    std::size_t first;    // first sorted parameter in it
    std::size_t count;
  };
  void BuildCache() const;
  int CacheSpanU(Real u) const;
  void Row(Real u, const std::vector<Run>& runs, const Real* v, bool rational, Real* points, Real* normals,
           std::vector<Real>& scratch) const;
  int ku_ = 0, kv_ = 0, rows_ = 0, cols_ = 0;
  bool unbounded_ = false;
  std::string name_ = "spline surface";
  std::vector<Real> tu_, tv_;
  std::vector<H> net_;
  // Taylor coefficients c_ab of every non-empty patch about its centre (k_u · k_v · D reals).
  mutable std::vector<Real> cache_;
  mutable std::vector<int> span_u_, span_v_;        // knot index r of each cached span
  mutable std::vector<Real> center_u_, center_v_;
  mutable bool cache_valid_ = false;
};

// Threads the batch grids use (0: one a core, the default), for grids of 65,536 points or more;
// smaller grids stay on the calling thread.
void SetGridThreads(int threads);
int GridThreads();

}  // namespace og::freeform
