#include "og/geo2d/pixel_canvas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "og/core/error.h"
#include "og/draw/frame.h"

namespace og {

namespace {

constexpr int kMaxSide = 16384;

std::uint8_t ToByte(float c) {
  const float clamped = c > 0 ? (c < 1 ? c : 1) : 0;  // NaN becomes 0
  return static_cast<std::uint8_t>(clamped * 255.0f + 0.5f);  // rounded, as lround would
}

std::size_t Bytes(int width, int height) { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4; }

}  // namespace

PixelCanvas::PixelCanvas(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw Error("PixelCanvas: size " + std::to_string(width) + "x" + std::to_string(height) + " is invalid");
  width_ = width;
  height_ = height;
  fit_pending_ = true;
}

PixelCanvas::PixelCanvas(Real x1, Real x2, Real y1, Real y2, int width, int height) { Def(x1, x2, y1, y2, width, height); }

PixelCanvas::PixelCanvas(const PixelCanvas& other)
    : width_(other.width_),
      height_(other.height_),
      fit_pending_(other.fit_pending_),
      x1_(other.x1_),
      x2_(other.x2_),
      y1_(other.y1_),
      y2_(other.y2_),
      pixels_(other.pixels_) {}

PixelCanvas& PixelCanvas::operator=(const PixelCanvas& other) {
  if (this == &other) return *this;
  width_ = other.width_;
  height_ = other.height_;
  fit_pending_ = other.fit_pending_;
  x1_ = other.x1_;
  x2_ = other.x2_;
  y1_ = other.y1_;
  y2_ = other.y2_;
  pixels_ = other.pixels_;
  attached_frame_ = nullptr;
  return *this;
}

void PixelCanvas::Def(Real x1, Real x2, Real y1, Real y2, int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    throw Error("PixelCanvas: size " + std::to_string(width) + "x" + std::to_string(height) + " is invalid");
  if (!std::isfinite(x1) || !std::isfinite(x2) || !std::isfinite(y1) || !std::isfinite(y2) || x1 == x2 || y1 == y2)
    throw Error("PixelCanvas: the rectangle must be finite and have an area");
  width_ = width;
  height_ = height;
  x1_ = x1;
  x2_ = x2;
  y1_ = y1;
  y2_ = y2;
  fit_pending_ = false;
  pixels_ = std::make_shared<std::vector<std::uint8_t>>(Bytes(width, height), 0);
  attached_frame_ = nullptr;
}

bool PixelCanvas::Fit(int width, int height) {
  const Window2d w = CurrentFrame().view.VisibleWindow(width, height);
  if (!fit_pending_ && pixels_ && width == width_ && height == height_ && w.x1 == x1_ && w.x2 == x2_ && w.y1 == y1_ &&
      w.y2 == y2_)
    return false;
  Def(w.x1, w.x2, w.y1, w.y2, width, height);
  return true;
}

bool PixelCanvas::Fit() {
  Frame& frame = CurrentFrame();
  frame.uses_size = true;
  return Fit(frame.width, frame.height);
}

const PixelCanvas& PixelCanvas::Fitted() const {
  if (!fit_pending_) return *this;
  const Window2d w = CurrentFrame().view.VisibleWindow(width_, height_);
  if (!std::isfinite(w.x1) || !std::isfinite(w.x2) || !std::isfinite(w.y1) || !std::isfinite(w.y2) || w.x1 == w.x2 ||
      w.y1 == w.y2)
    throw Error("PixelCanvas: the current view has no visible window to fit");
  x1_ = w.x1;
  x2_ = w.x2;
  y1_ = w.y1;
  y2_ = w.y2;
  pixels_ = std::make_shared<std::vector<std::uint8_t>>(Bytes(width_, height_), 0);
  fit_pending_ = false;
  return *this;
}

P2d PixelCanvas::Center(int i, int j) const {
  Fitted();
  return {x1_ + (i + 0.5) * (x2_ - x1_) / width_, y2_ - (j + 0.5) * (y2_ - y1_) / height_};
}

bool PixelCanvas::PixelOf(const P2d& p, int& i, int& j) const {
  Fitted();
  const Real u = (p.x - x1_) / (x2_ - x1_) * width_, v = (y2_ - p.y) / (y2_ - y1_) * height_;
  if (!(u >= 0 && u < width_ && v >= 0 && v < height_)) return false;  // also false for NaN
  i = std::min(static_cast<int>(u), width_ - 1);
  j = std::min(static_cast<int>(v), height_ - 1);
  return true;
}

void PixelCanvas::CheckPixel(int i, int j) const {
  if (i < 0 || j < 0 || i >= width_ || j >= height_)
    throw Error("PixelCanvas: pixel (" + std::to_string(i) + ", " + std::to_string(j) + ") is outside the " +
                std::to_string(width_) + "x" + std::to_string(height_) + " canvas");
}

std::uint8_t* PixelCanvas::Writable(int i, int j) {
  Fitted();
  CheckPixel(i, j);
  if (pixels_.use_count() > 1 && !IsAttached()) pixels_ = std::make_shared<std::vector<std::uint8_t>>(*pixels_);
  return pixels_->data() + (static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i)) * 4;
}

void PixelCanvas::Mark(const P2d& p, const Color& col) {
  int i, j;
  if (col.none || !PixelOf(p, i, j)) return;
  Set(i, j, col);
}

void PixelCanvas::Set(int i, int j, const Color& col) {
  if (col.none) {
    SetRgba(i, j, 0, 0, 0, 0);
    return;
  }
  SetRgba(i, j, ToByte(col.r), ToByte(col.g), ToByte(col.b), ToByte(col.a));
}

void PixelCanvas::SetRgba(int i, int j, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  std::uint8_t* p = Writable(i, j);
  p[0] = r;
  p[1] = g;
  p[2] = b;
  p[3] = a;
}

void PixelCanvas::SetPixels(std::vector<std::uint8_t> rgba) {
  Fitted();
  if (rgba.size() != Bytes(width_, height_))
    throw Error("PixelCanvas: " + std::to_string(rgba.size()) + " bytes for a " + std::to_string(width_) + "x" +
                std::to_string(height_) + " canvas, which needs " + std::to_string(Bytes(width_, height_)));
  if (IsAttached()) *pixels_ = std::move(rgba);  // the frame's image shows them
  else pixels_ = std::make_shared<std::vector<std::uint8_t>>(std::move(rgba));
}

const std::uint8_t* PixelCanvas::Pixel(int i, int j) const {
  Fitted();
  CheckPixel(i, j);
  return pixels_->data() + (static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i)) * 4;
}

void PixelCanvas::Fill(const Color& col) {
  Fitted();
  const std::uint8_t rgba[4] = {col.none ? std::uint8_t{0} : ToByte(col.r), col.none ? std::uint8_t{0} : ToByte(col.g),
                                col.none ? std::uint8_t{0} : ToByte(col.b), col.none ? std::uint8_t{0} : ToByte(col.a)};
  if (!IsAttached() && pixels_.use_count() > 1) pixels_ = std::make_shared<std::vector<std::uint8_t>>(Bytes(width_, height_));
  std::uint8_t* p = pixels_->data();
  for (std::size_t k = 0; k < pixels_->size(); k += 4) std::copy(rgba, rgba + 4, p + k);
}

void PixelCanvas::Draw(Real opacity) const {
  Fitted();
  Style style;
  style.color = Color(1, 1, 1, static_cast<float>(std::clamp(opacity, 0.0, 1.0)));
  CurrentFrame().AddImage(width_, height_, std::shared_ptr<const std::vector<std::uint8_t>>(pixels_), x1_, x2_, y1_,
                          y2_, style);
}

void PixelCanvas::Attach(Real opacity) {
  Fitted();
  if (IsAttached()) return;
  // Pixels that a frame (or a renderer's texture) may still hold are not changed in place.
  if (pixels_.use_count() > 1) pixels_ = std::make_shared<std::vector<std::uint8_t>>(*pixels_);
  Draw(opacity);
  Frame& frame = CurrentFrame();
  attached_frame_ = &frame;
  attached_index_ = frame.items.size() - 1;
}

bool PixelCanvas::IsAttached() const {
  const Frame& frame = CurrentFrame();
  if (attached_frame_ != &frame || attached_index_ >= frame.items.size()) return false;
  const PixelImage* image = std::get_if<PixelImage>(&frame.items[attached_index_]);
  return image != nullptr && image->rgba.get() == pixels_.get();
}

PixelCanvas& FramePixelCanvas() {
  static PixelCanvas canvas;
  if (!canvas.IsAttached()) {
    canvas.Fit();
    canvas.Clear();  // a new frame starts with transparent pixels
    canvas.Attach();
  }
  return canvas;
}

void MarkPixel(const Complex& z, const Color& col) { FramePixelCanvas().Mark(z, col); }

void MarkPixel(const P2d& p, const Color& col) { FramePixelCanvas().Mark(p, col); }

}  // namespace og
