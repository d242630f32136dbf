// The batch kernel: Horner's scheme for one span's Taylor polynomial at many parameters, written
// once over a lane type L (Scalar, Avx2, Avx512) and instantiated in one file per instruction set.
// Include after the lane type is defined (and inside that file's target pragma).
#pragma once
#include "og/core/real.h"

namespace og::curves::detail {

using ArrayFn = void (*)(const Real* coef, int degree, Real center, const Real* u, int m, Real* out);
using GridFn = void (*)(const Real* coef, int degree, Real center, Real u0, Real h, long i0, int m, Real* out);
using NormalFn = void (*)(const Real* coef, const Real* coef_u, int degree, Real center, const Real* v, int m,
                          Real* points, Real* normals);

// The kinds of point: 0 = 2 integral, 1 = 3 integral, 2 = 3 rational, 3 = 4 integral, 4 = 4 rational.
constexpr int KindIndex(int d, bool rational) { return d == 2 ? 0 : d == 3 ? (rational ? 2 : 1) : (rational ? 4 : 3); }

struct KernelTable {
  ArrayFn array[5];
  GridFn grid[5];
  ArrayFn derivative[5];  // the first derivative (of the projected curve for the rational kinds)
  NormalFn normals[2];    // surface points and normals: 0 = 3 integral, 1 = 4 rational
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

// Points and unit normals of a surface along v: Horner for the polynomial and its v-derivative
// at once, and for the u-derivative's polynomial. For S = A / w the projected derivatives are
// (A_u − w_u S) / w and (A_v − w_v S) / w; the common 1 / w drops out when the normal is
// normalised. A vanishing normal stays zero (1 / sqrt of a tiny floor times 0).
template <class L, int D, bool Rational>
void NormalKernel(const Real* coef, const Real* coef_u, int degree, Real center, const Real* v, int m, Real* points,
                  Real* normals) {
  static_assert(D == (Rational ? 4 : 3));
  constexpr int W = L::kWidth;
  const typename L::V c0 = L::Set(center), tiny = L::Set(1e-300);
  int i = 0;
  for (; i + W <= m; i += W) {
    const typename L::V s = L::Sub(L::Load(v + i), c0);
    typename L::V p[D], d[D], q[D];
    for (int c = 0; c < D; ++c) {
      p[c] = L::Set(coef[degree * D + c]);
      q[c] = L::Set(coef_u[degree * D + c]);
      d[c] = L::Set(0);
    }
    for (int j = degree - 1; j >= 0; --j)
      for (int c = 0; c < D; ++c) {
        d[c] = L::Fma(d[c], s, p[c]);
        p[c] = L::Fma(p[c], s, L::Set(coef[j * D + c]));
        q[c] = L::Fma(q[c], s, L::Set(coef_u[j * D + c]));
      }
    if constexpr (Rational) {
      const typename L::V inv = L::Div(L::Set(1), p[3]);
      for (int c = 0; c < 3; ++c) {
        p[c] = L::Mul(p[c], inv);
        q[c] = L::Sub(q[c], L::Mul(q[3], p[c]));
        d[c] = L::Sub(d[c], L::Mul(d[3], p[c]));
      }
    }
    typename L::V n[3] = {L::Sub(L::Mul(q[1], d[2]), L::Mul(q[2], d[1])), L::Sub(L::Mul(q[2], d[0]), L::Mul(q[0], d[2])),
                          L::Sub(L::Mul(q[0], d[1]), L::Mul(q[1], d[0]))};
    const typename L::V length2 = L::Fma(n[0], n[0], L::Fma(n[1], n[1], L::Mul(n[2], n[2])));
    const typename L::V inv_length = L::Div(L::Set(1), L::Sqrt(L::Max(length2, tiny)));
    alignas(64) Real lanes[6][W];
    for (int c = 0; c < 3; ++c) {
      L::Store(p[c], lanes[c]);
      L::Store(L::Mul(n[c], inv_length), lanes[3 + c]);
    }
    Real* pp = points + static_cast<long>(i) * 3;
    Real* nn = normals + static_cast<long>(i) * 3;
    for (int l = 0; l < W; ++l)
      for (int c = 0; c < 3; ++c) {
        pp[l * 3 + c] = lanes[c][l];
        nn[l * 3 + c] = lanes[3 + c][l];
      }
  }
  for (; i < m; ++i) {
    const Real s = v[i] - center;
    Real p[D], d[D], q[D];
    for (int c = 0; c < D; ++c) {
      p[c] = coef[degree * D + c];
      q[c] = coef_u[degree * D + c];
      d[c] = 0;
    }
    for (int j = degree - 1; j >= 0; --j)
      for (int c = 0; c < D; ++c) {
        d[c] = d[c] * s + p[c];
        p[c] = p[c] * s + coef[j * D + c];
        q[c] = q[c] * s + coef_u[j * D + c];
      }
    if constexpr (Rational) {
      const Real inv = 1 / p[3];
      for (int c = 0; c < 3; ++c) {
        p[c] *= inv;
        q[c] -= q[3] * p[c];
        d[c] -= d[3] * p[c];
      }
    }
    const Real n[3] = {q[1] * d[2] - q[2] * d[1], q[2] * d[0] - q[0] * d[2], q[0] * d[1] - q[1] * d[0]};
    // A builtin, not std::sqrt: no library function may be compiled for this file's instruction set.
    const Real length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const Real inv_length = length2 > 1e-300 ? 1 / __builtin_sqrt(length2) : 0;
    for (int c = 0; c < 3; ++c) {
      points[static_cast<long>(i) * 3 + c] = p[c];
      normals[static_cast<long>(i) * 3 + c] = n[c] * inv_length;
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
           DerivativeKernel<L, 4, false>, DerivativeKernel<L, 4, true>},
          {NormalKernel<L, 3, false>, NormalKernel<L, 4, true>}};
}

}  // namespace
#endif

}  // namespace og::curves::detail
