// Newton fractals: which root of a polynomial Newton's method reaches from each pixel.
#pragma once
#include <complex>
#include <cstdint>
#include <vector>

#include "og/fractals/fractal_isa.h"

namespace og {

/// Pixel (i, j) starts at the centre of its cell, as for MandelbrotParams; y decreases downwards.
struct NewtonParams {
  std::vector<std::complex<double>> coefficients;  // low to high, degree ≥ 1
  double x_min = -2, x_max = 2, y_min = -1.5, y_max = 1.5;
  int width = 640, height = 480;
  int max_iterations = 64;  // 1 … 65535 (counts are 16 bit)
  // A pixel has converged when |z − root| < tolerance; it must be below half the distance of the
  // two closest roots.
  double tolerance = 1e-6;
  int threads = 0;  // 0: all cores
  FractalIsa isa = FractalIsa::kBest;
  bool keep_final_z = false;  // fill NewtonImage::final_z
};
/// A Newton fractal's picture: for each pixel the root it converges to and the steps it takes.
struct NewtonImage {
  int width = 0, height = 0;
  std::vector<std::complex<double>> roots;  // PolynomialRoots(coefficients)
  // Pixel (i, j) at [j * width + i], row 0 at the top.
  std::vector<std::int16_t> root_index;       // index into roots, −1: no convergence
  std::vector<std::uint16_t> iterations;      // Newton steps done (max_iterations if not converged)
  std::vector<std::complex<double>> final_z;  // the last z, if keep_final_z
};

// z ← z − p(z)/p'(z) from every pixel until z is within the tolerance of a root, vectorised
// (AVX-512 / AVX2 chosen at run time; Horner unrolled for degrees 1 … 8) on several threads over
// interleaved rows. Throws og::Error for degree 0 (or all coefficients zero).
NewtonImage NewtonFractal(const NewtonParams& params);

// The reference: one thread, one pixel at a time, the same arithmetic in the same order.
NewtonImage NewtonFractalScalar(const NewtonParams& params);

// RGBA8 pixels (top row first, opaque): one hue per root, darker the more steps it took; black
// where Newton's method did not converge.
std::vector<std::uint8_t> NewtonImageRgba(const NewtonImage& image);

}  // namespace og
