// The batch kernel: Horner's scheme for one span's Taylor polynomial at many parameters, written
// once over a lane type L (Scalar, Avx2, Avx512) and instantiated in one file per instruction set.
// Include after the lane type is defined (and inside that file's target pragma).
#pragma once
#include "og/core/real.h"

namespace og::curves::detail {

using ArrayFn = void (*)(const Real* coef, int degree, Real center, const Real* u, int m, Real* out);
using GridFn = void (*)(const Real* coef, int degree, Real center, Real u0, Real h, long i0, int m, Real* out);

// The kinds of point: 0 = 2 integral, 1 = 3 integral, 2 = 3 rational, 3 = 4 integral, 4 = 4 rational.
constexpr int KindIndex(int d, bool rational) { return d == 2 ? 0 : d == 3 ? (rational ? 2 : 1) : (rational ? 4 : 3); }

struct KernelTable {
  ArrayFn array[5];
  GridFn grid[5];
  ArrayFn derivative[5];  // the first derivative (of the projected curve for the rational kinds)
};

const KernelTable& PortableKernels();
const KernelTable& Avx2Kernels();
const KernelTable& Avx512Kernels();

#ifdef OG_SPAN_KERNEL_LANES
// Internal linkage: each instruction-set file gets its own copies, so the linker can never hand
// an AVX build of a function to a processor without AVX.
namespace {

// One point's coordinates at parameter u by the same Horner scheme (the tail of a lane loop).
template <int D, bool Rational>
inline void ScalarPoint(const Real* coef, int degree, Real s, Real* out) {
  Real acc[D];
  for (int c = 0; c < D; ++c) acc[c] = coef[degree * D + c];
  for (int j = degree - 1; j >= 0; --j)
    for (int c = 0; c < D; ++c) acc[c] = acc[c] * s + coef[j * D + c];
  if constexpr (Rational) {
    const Real inv = 1 / acc[D - 1];
    for (int c = 0; c < D - 1; ++c) out[c] = acc[c] * inv;
  } else {
    for (int c = 0; c < D; ++c) out[c] = acc[c];
  }
}

template <class L, int D, bool Rational, bool Grid>
void SpanKernel(const Real* coef, int degree, Real center, const Real* u, Real u0, Real h, long i0, int m, Real* out) {
  constexpr int W = L::kWidth;
  constexpr int O = Rational ? D - 1 : D;
  int i = 0;
  const typename L::V c0 = L::Set(center);
  for (; i + W <= m; i += W) {
    typename L::V s;
    if constexpr (Grid)
      s = L::Sub(L::Fma(L::Add(L::Set(static_cast<Real>(i0 + i)), L::Iota()), L::Set(h), L::Set(u0)), c0);
    else
      s = L::Sub(L::Load(u + i), c0);
    typename L::V acc[D];
    for (int c = 0; c < D; ++c) acc[c] = L::Set(coef[degree * D + c]);
    for (int j = degree - 1; j >= 0; --j)
      for (int c = 0; c < D; ++c) acc[c] = L::Fma(acc[c], s, L::Set(coef[j * D + c]));
    if constexpr (Rational) {
      const typename L::V inv = L::Div(L::Set(1), acc[D - 1]);
      for (int c = 0; c < O; ++c) acc[c] = L::Mul(acc[c], inv);
    }
    // Points are stored x, y[, z] one after the other: transpose through a small buffer.
    alignas(64) Real lanes[O][W];
    for (int c = 0; c < O; ++c) L::Store(acc[c], lanes[c]);
    Real* p = out + static_cast<long>(i) * O;
    for (int l = 0; l < W; ++l)
      for (int c = 0; c < O; ++c) p[l * O + c] = lanes[c][l];
  }
  for (; i < m; ++i) {
    const Real x = Grid ? u0 + static_cast<Real>(i0 + i) * h : u[i];
    ScalarPoint<D, Rational>(coef, degree, x - center, out + static_cast<long>(i) * O);
  }
}

// The first derivative by Horner's scheme for the polynomial and its derivative at once; for a
// rational curve C = A / w it is C' = (A' − w' C) / w.
template <class L, int D, bool Rational>
void DerivativeKernel(const Real* coef, int degree, Real center, const Real* u, int m, Real* out) {
  constexpr int W = L::kWidth;
  constexpr int O = Rational ? D - 1 : D;
  const typename L::V c0 = L::Set(center);
  int i = 0;
  for (; i + W <= m; i += W) {
    const typename L::V s = L::Sub(L::Load(u + i), c0);
    typename L::V p[D], d[D];
    for (int c = 0; c < D; ++c) {
      p[c] = L::Set(coef[degree * D + c]);
      d[c] = L::Set(0);
    }
    for (int j = degree - 1; j >= 0; --j)
      for (int c = 0; c < D; ++c) {
        d[c] = L::Fma(d[c], s, p[c]);
        p[c] = L::Fma(p[c], s, L::Set(coef[j * D + c]));
      }
    if constexpr (Rational) {
      const typename L::V inv = L::Div(L::Set(1), p[D - 1]);
      const typename L::V dw = L::Mul(d[D - 1], inv);
      for (int c = 0; c < O; ++c) d[c] = L::Mul(L::Sub(d[c], L::Mul(dw, p[c])), inv);
    }
    alignas(64) Real lanes[O][W];
    for (int c = 0; c < O; ++c) L::Store(d[c], lanes[c]);
    Real* q = out + static_cast<long>(i) * O;
    for (int l = 0; l < W; ++l)
      for (int c = 0; c < O; ++c) q[l * O + c] = lanes[c][l];
  }
  for (; i < m; ++i) {
    const Real s = u[i] - center;
    Real p[D], d[D];
    for (int c = 0; c < D; ++c) {
      p[c] = coef[degree * D + c];
      d[c] = 0;
    }
    for (int j = degree - 1; j >= 0; --j)
      for (int c = 0; c < D; ++c) {
        d[c] = d[c] * s + p[c];
        p[c] = p[c] * s + coef[j * D + c];
      }
    Real* q = out + static_cast<long>(i) * O;
    if constexpr (Rational) {
      const Real inv = 1 / p[D - 1], dw = d[D - 1] * inv;
      for (int c = 0; c < O; ++c) q[c] = (d[c] - dw * p[c]) * inv;
    } else {
      for (int c = 0; c < O; ++c) q[c] = d[c];
    }
  }
}

template <class L, int D, bool Rational>
void ArrayKernel(const Real* coef, int degree, Real center, const Real* u, int m, Real* out) {
  SpanKernel<L, D, Rational, false>(coef, degree, center, u, 0, 0, 0, m, out);
}
template <class L, int D, bool Rational>
void GridKernel(const Real* coef, int degree, Real center, Real u0, Real h, long i0, int m, Real* out) {
  SpanKernel<L, D, Rational, true>(coef, degree, center, nullptr, u0, h, i0, m, out);
}

template <class L>
KernelTable MakeTable() {
  return {{ArrayKernel<L, 2, false>, ArrayKernel<L, 3, false>, ArrayKernel<L, 3, true>, ArrayKernel<L, 4, false>,
           ArrayKernel<L, 4, true>},
          {GridKernel<L, 2, false>, GridKernel<L, 3, false>, GridKernel<L, 3, true>, GridKernel<L, 4, false>,
           GridKernel<L, 4, true>},
          {DerivativeKernel<L, 2, false>, DerivativeKernel<L, 3, false>, DerivativeKernel<L, 3, true>,
           DerivativeKernel<L, 4, false>, DerivativeKernel<L, 4, true>}};
}

}  // namespace
#endif

}  // namespace og::curves::detail
