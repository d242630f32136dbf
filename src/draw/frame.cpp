#include "og/draw/frame.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "og/core/error.h"
#include "og/core/finite.h"

namespace og {
namespace {
Frame g_default_frame;
Frame* g_current = &g_default_frame;
}  // namespace

Frame& CurrentFrame() { return *g_current; }
void SetCurrentFrame(Frame* frame) { g_current = frame ? frame : &g_default_frame; }

ScopedFrame::ScopedFrame(Frame& frame) : previous_(&CurrentFrame()) { SetCurrentFrame(&frame); }
ScopedFrame::~ScopedFrame() { SetCurrentFrame(previous_); }

}  // namespace og

namespace og {

ShadowLight Frame::Light() const {
  if (central_light) return ShadowLight::Central(light_point);
  const Real length = light.Length();
  return ShadowLight::Parallel(length > 0 && std::isfinite(length) ? light : V3d(0, 0, 1));
}

void Frame::Clear() {
  for (Primitive& item : items)
    if (auto* polyline = std::get_if<Polyline>(&item)) buffers.Keep(std::move(polyline->points));
  items.clear();
  zbuffer_off_from_ = kZbufferOn;
  essential_from_ = kEssentialOff;
  essential_.clear();
  uses_size = false;
}

void Frame::SetEssential(bool on) {
  if (on) {
    if (essential_from_ == kEssentialOff) essential_from_ = items.size();
    return;
  }
  if (essential_from_ == kEssentialOff) return;
  const std::size_t first = std::min(essential_from_, items.size());
  if (first < items.size()) {
    if (!essential_.empty() && essential_.back().second == first)
      essential_.back().second = items.size();
    else
      essential_.emplace_back(first, items.size());
  }
  essential_from_ = kEssentialOff;
}

bool Frame::HasEssential() const { return !essential_.empty() || essential_from_ < items.size(); }

bool Frame::IsEssential(std::size_t i) const {
  if (essential_from_ != kEssentialOff && i >= essential_from_ && i < items.size()) return true;  // still open
  const auto after = std::upper_bound(essential_.begin(), essential_.end(), i,
                                      [](std::size_t j, const auto& range) { return j < range.first; });
  return after != essential_.begin() && i < std::prev(after)->second;
}

void Frame::AddSegment(const P3d& a, const P3d& b, const Style& style) {
  if (style.color.none || !Finite(a) || !Finite(b)) return;
  items.push_back(Polyline{{a, b}, false, style});
}

void Frame::AddPolyline(std::vector<P3d> points, bool closed, const Style& style) {
  if (style.color.none || points.size() < 2) return;
  const auto bad = std::find_if_not(points.begin(), points.end(), [](const P3d& p) { return Finite(p); });
  if (bad == points.end()) {
    items.push_back(Polyline{std::move(points), closed, style});
    return;
  }
  // The runs of finite points, each open: a gap at every point that is not finite.
  for (auto first = points.begin(); first != points.end();) {
    first = std::find_if(first, points.end(), [](const P3d& p) { return Finite(p); });
    const auto last = std::find_if_not(first, points.end(), [](const P3d& p) { return Finite(p); });
    if (last - first >= 2) items.push_back(Polyline{std::vector<P3d>(first, last), false, style});
    first = last;
  }
}

namespace {
bool AllFinite(const std::vector<P3d>& loop) {
  return std::all_of(loop.begin(), loop.end(), [](const P3d& p) { return Finite(p); });
}
}  // namespace

void Frame::AddPolygon(std::vector<P3d> loop, const Style& style) {
  if (style.color.none || loop.size() < 3 || !AllFinite(loop)) return;
  FilledPolygon polygon;
  polygon.loops.push_back(std::move(loop));
  polygon.style = style;
  items.push_back(std::move(polygon));
}

void Frame::AddPolygon(std::vector<std::vector<P3d>> loops, const Style& style) {
  if (style.color.none || loops.empty() || !std::all_of(loops.begin(), loops.end(), AllFinite)) return;
  FilledPolygon polygon;
  polygon.loops = std::move(loops);
  polygon.style = style;
  items.push_back(std::move(polygon));
}

void Frame::AddArc(const P2d& center, Real radius, Real start, Real sweep, bool filled, const Style& style) {
  if (style.color.none || !(radius > 0) || !std::isfinite(radius) || !std::isfinite(center.x) || !std::isfinite(center.y) ||
      !std::isfinite(start) || !std::isfinite(sweep))
    return;
  items.push_back(CircleArc{center, radius, start, sweep, filled, style});
}

void Frame::AddText(const P3d& position, std::string text, float size, TextAlign align, const Style& style) {
  if (style.color.none || text.empty() || !Finite(position) || !std::isfinite(size)) return;
  items.push_back(Text{position, std::move(text), size, align, style});
}

bool PixelImage::IsValid() const {
  return width > 0 && height > 0 && rgba &&
         rgba->size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4 && std::isfinite(x1) &&
         std::isfinite(x2) && std::isfinite(y1) && std::isfinite(y2) && x1 != x2 && y1 != y2;
}

bool PixelImage::IsOpaque() const {
  if (!rgba) return false;
  const std::uint8_t* p = rgba->data();
  const std::size_t n = rgba->size();
  std::uint8_t all = 255;
  for (std::size_t i = 3; i < n; i += 4) all &= p[i];
  return all == 255;
}

void Frame::AddImage(int width, int height, std::vector<std::uint8_t> rgba, Real x1, Real x2, Real y1, Real y2,
                     const Style& style) {
  AddImage(width, height, std::make_shared<const std::vector<std::uint8_t>>(std::move(rgba)), x1, x2, y1, y2, style);
}

void Frame::AddImage(int width, int height, std::shared_ptr<const std::vector<std::uint8_t>> rgba, Real x1, Real x2,
                     Real y1, Real y2, const Style& style) {
  const std::size_t expected =
      width > 0 && height > 0 ? static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4 : 0;
  if (expected == 0 || !rgba || rgba->size() != expected)
    throw Error("Frame::AddImage: a " + std::to_string(width) + "x" + std::to_string(height) + " image needs " +
                std::to_string(expected) + " bytes of RGBA, got " + std::to_string(rgba ? rgba->size() : 0));
  if (style.color.none) return;
  items.push_back(PixelImage{width, height, std::move(rgba), x1, x2, y1, y2, style});
}

}  // namespace og
