// The batch kernel on AVX-512F: eight parameters a register. The instruction set comes from the
// target pragma, not from -march, so the library runs on any x86-64 (dispatch in span_kernels.cpp).
#if defined(__x86_64__)
// Everything included comes before the target region: no library code is compiled for this
// instruction set here.
#include <immintrin.h>

#include "og/core/real.h"

#if defined(__clang__)  // clang ignores GCC's target pragma; its own applies to every function
#pragma clang attribute push(__attribute__((target("avx512f,avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,avx2,fma")
#endif
#define OG_SPAN_KERNEL_LANES
#include "span_kernel.h"

namespace og::curves::detail {

namespace {
struct Avx512 {
  static constexpr int kWidth = 8;
  using V = __m512d;
  static V Set(Real v) { return _mm512_set1_pd(v); }
  static V Iota() { return _mm512_setr_pd(0, 1, 2, 3, 4, 5, 6, 7); }
  static V Load(const Real* p) { return _mm512_loadu_pd(p); }
  static V Add(V a, V b) { return _mm512_add_pd(a, b); }
  static V Sub(V a, V b) { return _mm512_sub_pd(a, b); }
  static V Mul(V a, V b) { return _mm512_mul_pd(a, b); }
  static V Div(V a, V b) { return _mm512_div_pd(a, b); }
  static V Fma(V a, V b, V c) { return _mm512_fmadd_pd(a, b, c); }
  // The masked forms: GCC 12's plain _mm512_sqrt_pd and _mm512_max_pd start from an undefined
  // vector and warn that it may be used uninitialized.
  static V Sqrt(V a) { return _mm512_mask_sqrt_pd(a, 0xFF, a); }
  static V Max(V a, V b) { return _mm512_mask_max_pd(a, 0xFF, a, b); }
  static void Store(V v, Real* p) { _mm512_store_pd(p, v); }
};
}  // namespace

const KernelTable& Avx512Kernels() {
  static const KernelTable table = MakeTable<Avx512>();
  return table;
}

}  // namespace og::curves::detail
#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#else
#include "span_kernel.h"
namespace og::curves::detail {
const KernelTable& Avx512Kernels() { return PortableKernels(); }
}  // namespace og::curves::detail
#endif
