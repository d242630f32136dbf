// PixelCanvas: a picture of pixels on a rectangle of the plane, for pictures made point by point
// (the handbook's z.MarkPixel( col ): Newton fractals, the Mandelbrot set).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "og/core/color.h"
#include "og/core/complex.h"
#include "og/core/p2d.h"
#include "og/draw/view.h"

namespace og {

/// A width × height grid of RGBA pixels over a world rectangle, drawn into the frame as one
/// PixelImage. Pixel (i, j) — column i from the left, row j from the top — covers
/// [x1 + i·dx, x1 + (i+1)·dx] × [y2 − (j+1)·dy, y2 − j·dy]. Unmarked pixels are transparent.
///
/// Fitted to the view, the canvas covers exactly what a picture of its own size shows of the
/// current 2D view (the visible window, wider or taller than the xyCoordinates window): at that
/// output size one canvas pixel is one picture pixel, at other sizes it is scaled.
class PixelCanvas {
 public:
  // Fitted to the current frame's view at width × height pixels, when it is first used (so a
  // global canvas fits the view of the Draw that uses it first).
  explicit PixelCanvas(int width = 640, int height = 480);
  // On the rectangle [x1, x2] × [y1, y2] at width × height pixels.
  PixelCanvas(Real x1, Real x2, Real y1, Real y2, int width, int height);
  // A copy shares the pixels until either changes them; it is not attached to a frame.
  PixelCanvas(const PixelCanvas& other);
  PixelCanvas& operator=(const PixelCanvas& other);

  // Fits the canvas to the current frame's view at width × height pixels; true when its
  // rectangle or size changed, and then every pixel is cleared. (Call it in Draw, where the
  // frame knows the view; a fractal need be computed again only when the answer is true.)
  bool Fit(int width, int height);
  // Fits the canvas to the current frame's view at the size of the picture the frame is drawn
  // for (Frame::width × height: the output's or the window's), so that one canvas pixel is one
  // pixel of the picture at any --size; the frame notes that it depends on that size.
  bool Fit();
  // A new rectangle and size; clears every pixel. Throws og::Error for a size outside
  // 1 … 16384 or a rectangle that is not finite or has no area.
  void Def(Real x1, Real x2, Real y1, Real y2, int width, int height);

  int Width() const { return width_; }
  int Height() const { return height_; }
  Real X1() const { return Fitted().x1_; }
  Real X2() const { return Fitted().x2_; }
  Real Y1() const { return Fitted().y1_; }
  Real Y2() const { return Fitted().y2_; }
  Real Dx() const { return (X2() - X1()) / width_; }  // the width of a pixel in world units
  Real Dy() const { return (Y2() - Y1()) / height_; }

  // The centre of pixel (i, j).
  P2d Center(int i, int j) const;
  // The pixel containing p (the half-open cell [x, x + dx) × (y − dy, y]); false outside.
  bool PixelOf(const P2d& p, int& i, int& j) const;

  // Colours the pixel that contains the point (nothing outside the canvas or for NoColor).
  void Mark(const P2d& p, const Color& col);
  void Mark(const Complex& z, const Color& col) { Mark(P2d(z.re, z.im), col); }
  // Colours pixel (i, j); the colour's alpha is the pixel's (NoColor makes it transparent).
  // Throws og::Error outside the canvas.
  void Set(int i, int j, const Color& col);
  void SetRgba(int i, int j, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a = 255);
  // All pixels at once: 4·width·height bytes of RGBA, row 0 at the top (what og_fractals'
  // EscapeImageRgba and NewtonImageRgba return). Throws og::Error for another size.
  void SetPixels(std::vector<std::uint8_t> rgba);
  // The bytes of pixel (i, j): r, g, b, a (throws og::Error outside).
  const std::uint8_t* Pixel(int i, int j) const;
  void Fill(const Color& col);
  void Clear() { Fill(NoColor); }

  // Adds the canvas to the current frame as it is now; marking it later changes only later
  // drawings (the frame keeps these pixels, and drawing again with no change in between shares
  // them, so that a renderer keeps its texture). `opacity` is that of the whole picture.
  void Draw(Real opacity = 1) const;
  // Adds the canvas to the current frame now and keeps it there: pixels marked later in this
  // frame still show, in the canvas's place among the frame's items.
  void Attach(Real opacity = 1);
  // Whether the canvas is attached to the current frame (Attach in this frame).
  bool IsAttached() const;

 private:
  const PixelCanvas& Fitted() const;     // fits to the view first if the constructor asked for it
  std::uint8_t* Writable(int i, int j);  // copies shared pixels first, unless attached here
  void CheckPixel(int i, int j) const;

  int width_ = 0, height_ = 0;
  mutable bool fit_pending_ = false;
  mutable Real x1_ = 0, x2_ = 1, y1_ = 0, y2_ = 1;
  // Shared with the frames the canvas was drawn into (copied before a change, unless attached).
  mutable std::shared_ptr<std::vector<std::uint8_t>> pixels_;
  const void* attached_frame_ = nullptr;
  std::size_t attached_index_ = 0;
};

// The handbook's z.MarkPixel( col ) (Complex lives in the core and cannot draw): colours the
// pixel containing z on the current frame's own pixel canvas, fitted to the view at the size of
// the picture the frame is drawn for (PixelCanvas::Fit( )). The canvas enters the frame at the
// first MarkPixel of a frame, so what is drawn after that first call shows over the pixels.
void MarkPixel(const Complex& z, const Color& col);
void MarkPixel(const P2d& p, const Color& col);
// The canvas MarkPixel writes into, attached to the current frame (created at the first call of
// a frame): its Center(i, j) gives the points of the pixels.
PixelCanvas& FramePixelCanvas();

}  // namespace og
