// The batch kernel in plain C++, one parameter at a time (any processor).
#include <cmath>

#define OG_SPAN_KERNEL_LANES
#include "span_kernel.h"

namespace og::curves::detail {

namespace {
struct Scalar {
  static constexpr int kWidth = 1;
  using V = Real;
  static V Set(Real v) { return v; }
  static V Iota() { return 0; }
  static V Load(const Real* p) { return *p; }
  static V Add(V a, V b) { return a + b; }
  static V Sub(V a, V b) { return a - b; }
  static V Mul(V a, V b) { return a * b; }
  static V Div(V a, V b) { return a / b; }
  static V Fma(V a, V b, V c) { return a * b + c; }
  static V Sqrt(V a) { return std::sqrt(a); }
  static V Max(V a, V b) { return a > b ? a : b; }
  static void Store(V v, Real* p) { *p = v; }
};
}  // namespace

const KernelTable& PortableKernels() {
  static const KernelTable table = MakeTable<Scalar>();
  return table;
}

}  // namespace og::curves::detail
