// The Mandelbrot set as an escape-time image: a vectorised multi-threaded kernel and the plain
// scalar loop it must match count for count.
#pragma once
#include "og/fractals/escape_image.h"
#include "og/fractals/fractal_isa.h"

namespace og {

/// Pixel (i, j) samples the centre of its cell: c = (x_min + (i + ½)·dx, y_max − (j + ½)·dy) with
/// dx = (x_max − x_min) / width and dy = (y_max − y_min) / height; y decreases downwards.
struct MandelbrotParams {
  double x_min = -2.5, x_max = 1, y_min = -1.3125, y_max = 1.3125;
  int width = 640, height = 480;
  int max_iterations = 256;  // 1 … 65535 (counts are 16 bit)
  int threads = 0;           // 0: all cores
  FractalIsa isa = FractalIsa::kBest;
};

// count = the number of iterations z ← z² + c done from z = 0 before |z|² > 4 (max_iterations
// for points that never escape within it). Vectorised (AVX-512 / AVX2 chosen at run time) over
// interleaved rows on several threads; bit-identical to MandelbrotScalar.
EscapeImage Mandelbrot(const MandelbrotParams& params);

// The straightforward reference: one thread, one pixel at a time, doubles.
EscapeImage MandelbrotScalar(const MandelbrotParams& params);

// The sum of all counts: the iterations actually done (for iterations-per-second figures).
long long TotalIterations(const EscapeImage& image);

}  // namespace og
