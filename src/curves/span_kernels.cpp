// Chooses the batch kernel's instruction set at run time with the project's one processor check
// (og_fractals' SupportedFractalIsa), and exposes the kernels to the spline classes.
#include <atomic>
#include <cstring>

#include "og/core/error.h"
#include "og/curves/spline_core.h"
#include "og/fractals/fractal_isa.h"
#include "span_kernel.h"

namespace og::curves {

namespace {

std::atomic<int> forced{static_cast<int>(FractalIsa::kBest)};

const detail::KernelTable& Table() {
  switch (ResolveFractalIsa(static_cast<FractalIsa>(forced.load(std::memory_order_relaxed)))) {
    case FractalIsa::kAvx512: return detail::Avx512Kernels();
    case FractalIsa::kAvx2: return detail::Avx2Kernels();
    default: return detail::PortableKernels();
  }
}

}  // namespace

template <int D, bool Rational>
void EvaluatePolynomial(const Real* coef, int degree, Real center, const Real* u, int m, Real* out) {
  Table().array[detail::KindIndex(D, Rational)](coef, degree, center, u, m, out);
}

template <int D, bool Rational>
void EvaluatePolynomialGrid(const Real* coef, int degree, Real center, Real u0, Real h, long i0, int m, Real* out) {
  Table().grid[detail::KindIndex(D, Rational)](coef, degree, center, u0, h, i0, m, out);
}

template <int D, bool Rational>
void EvaluatePolynomialDerivative(const Real* coef, int degree, Real center, const Real* u, int m, Real* out) {
  Table().derivative[detail::KindIndex(D, Rational)](coef, degree, center, u, m, out);
}

template <int D, bool Rational>
void EvaluatePolynomialNormals(const Real* coef, const Real* coef_u, int degree, Real center, const Real* v, int m,
                               Real* points, Real* normals) {
  Table().normals[Rational ? 1 : 0](coef, coef_u, degree, center, v, m, points, normals);
}

template void EvaluatePolynomialNormals<3, false>(const Real*, const Real*, int, Real, const Real*, int, Real*, Real*);
template void EvaluatePolynomialNormals<4, true>(const Real*, const Real*, int, Real, const Real*, int, Real*, Real*);
template void EvaluatePolynomialDerivative<2, false>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomialDerivative<3, false>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomialDerivative<3, true>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomialDerivative<4, false>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomialDerivative<4, true>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomial<2, false>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomial<3, false>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomial<3, true>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomial<4, false>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomial<4, true>(const Real*, int, Real, const Real*, int, Real*);
template void EvaluatePolynomialGrid<2, false>(const Real*, int, Real, Real, Real, long, int, Real*);
template void EvaluatePolynomialGrid<3, false>(const Real*, int, Real, Real, Real, long, int, Real*);
template void EvaluatePolynomialGrid<3, true>(const Real*, int, Real, Real, Real, long, int, Real*);
template void EvaluatePolynomialGrid<4, false>(const Real*, int, Real, Real, Real, long, int, Real*);
template void EvaluatePolynomialGrid<4, true>(const Real*, int, Real, Real, Real, long, int, Real*);

const char* SplineKernelIsa() {
  return FractalIsaName(ResolveFractalIsa(static_cast<FractalIsa>(forced.load(std::memory_order_relaxed))));
}

void ForceSplineKernelIsa(const char* isa) {
  FractalIsa value;
  if (std::strcmp(isa, "best") == 0) value = FractalIsa::kBest;
  else if (std::strcmp(isa, "portable") == 0) value = FractalIsa::kPortable;
  else if (std::strcmp(isa, "avx2") == 0) value = FractalIsa::kAvx2;
  else if (std::strcmp(isa, "avx512") == 0) value = FractalIsa::kAvx512;
  else throw Error(std::string("ForceSplineKernelIsa: unknown instruction set \"") + isa + "\"");
  forced.store(static_cast<int>(value), std::memory_order_relaxed);
}

}  // namespace og::curves
