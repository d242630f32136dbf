// The batch kernel on AVX2 + FMA: four parameters a register. The instruction set comes from the
// target pragma, not from -march, so the library runs on any x86-64 (dispatch in span_kernels.cpp).
#if defined(__x86_64__)
// Everything included comes before the target region: no library code is compiled for this
// instruction set here.
#include <immintrin.h>

#include "og/core/real.h"

#if defined(__clang__)  // clang ignores GCC's target pragma; its own applies to every function
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif
#define OG_SPAN_KERNEL_LANES
#include "span_kernel.h"

namespace og::curves::detail {

namespace {
struct Avx2 {
  static constexpr int kWidth = 4;
  using V = __m256d;
  static V Set(Real v) { return _mm256_set1_pd(v); }
  static V Iota() { return _mm256_setr_pd(0, 1, 2, 3); }
  static V Load(const Real* p) { return _mm256_loadu_pd(p); }
  static V Add(V a, V b) { return _mm256_add_pd(a, b); }
  static V Sub(V a, V b) { return _mm256_sub_pd(a, b); }
  static V Mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V Div(V a, V b) { return _mm256_div_pd(a, b); }
  static V Fma(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }
  static V Sqrt(V a) { return _mm256_sqrt_pd(a); }
  static V Max(V a, V b) { return _mm256_max_pd(a, b); }
  static void Store(V v, Real* p) { _mm256_store_pd(p, v); }
};
}  // namespace

const KernelTable& Avx2Kernels() {
  static const KernelTable table = MakeTable<Avx2>();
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
const KernelTable& Avx2Kernels() { return PortableKernels(); }
}  // namespace og::curves::detail
#endif
