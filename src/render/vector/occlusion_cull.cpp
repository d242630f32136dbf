#include "occlusion_cull.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace og::vector {

namespace {

// A shape is hidden only behind occluders nearer by this fraction of the frame's depth range.
constexpr Real kDepthMargin = 0.01;
// Beyond its box (and its seam or stroke), the pixels a shape's antialiased edge may touch.
constexpr Real kEdgePx = 1.5;
// Larger images (a 64 MB buffer) are left to the order alone.
constexpr std::size_t kMaxPixels = std::size_t{1} << 24;

// Twice the signed area of the triangle a, b, p (> 0 when p is left of a→b, y down).
Real Edge(const PixelPoint& a, const PixelPoint& b, Real px, Real py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

}  // namespace

OcclusionCull::OcclusionCull(std::span<const PointRange> loops, std::span<const PixelPoint> points,
                             std::span<const PathPaint> paints, int width, int height, Real line_reach)
    : loops_(loops),
      points_(points),
      paints_(paints),
      width_(std::max(width, 1)),
      height_(std::max(height, 1)),
      line_reach_(std::max<Real>(line_reach, 0)) {}

std::vector<DepthShape> OcclusionCull::Visible(const std::vector<DepthShape>& shapes) {
  Real low = INFINITY, high = -INFINITY;
  for (const DepthShape& s : shapes)
    for (const PointRange& r : loops_.subspan(s.first_loop, s.loop_count))
      for (const PixelPoint& p : points_.subspan(r.first, r.count)) low = std::min(low, p.z), high = std::max(high, p.z);
  if (!(high > low) || !std::isfinite(high - low)) return shapes;  // all at one depth: nothing is behind
  if (static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) > kMaxPixels) return shapes;
  margin_ = static_cast<float>(kDepthMargin * (high - low));
  depth_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_),
                std::numeric_limits<float>::infinity());
  const bool strokes = std::any_of(shapes.begin(), shapes.end(), [this](const DepthShape& s) {
    return paints_[s.paint].op == PathPaint::Stroke;
  });
  if (line_reach_ > 0 && strokes) line_depth_.assign(depth_.size(), std::numeric_limits<float>::infinity());
  else line_depth_.clear();
  for (const DepthShape& s : shapes) {
    if (!IsOccluder(s)) continue;
    const PointRange& r = loops_[s.first_loop];
    const PixelPoint* p = &points_[r.first];
    for (std::uint32_t k = 1; k + 1 < r.count; ++k) Rasterise(p[0], p[k], p[k + 1]);  // a fan: the loop is convex
  }
  std::vector<DepthShape> visible;
  visible.reserve(shapes.size());
  for (const DepthShape& s : shapes)
    if (!Hidden(s)) visible.push_back(s);
  return visible;
}

// Opaque, filled, one convex loop: a fan of its points covers exactly its inside.
bool OcclusionCull::IsOccluder(const DepthShape& s) const {
  const PathPaint& paint = paints_[s.paint];
  if (paint.op == PathPaint::Stroke || paint.color.none || paint.color.a < 1 || s.loop_count != 1) return false;
  const PointRange& r = loops_[s.first_loop];
  if (r.count < 3) return false;
  if (r.count == 3) return true;
  int sign = 0;
  for (std::uint32_t k = 0; k < r.count; ++k) {
    const PixelPoint &a = points_[r.first + k], &b = points_[r.first + (k + 1) % r.count],
                     &c = points_[r.first + (k + 2) % r.count];
    const Real turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    const int t = turn > 0 ? 1 : turn < 0 ? -1 : 0;
    if (t != 0 && sign != 0 && t != sign) return false;
    if (t != 0) sign = t;
  }
  return true;
}

// Writes the nearer of the triangle's depth (its plane's, exact after the perspective divide) and
// the buffer's at every pixel centre inside it.
void OcclusionCull::Rasterise(const PixelPoint& a, const PixelPoint& b, const PixelPoint& c) {
  const Real area = Edge(a, b, c.x, c.y);
  if (!(std::abs(area) > 0)) return;
  const Real x0 = std::min({a.x, b.x, c.x}), x1 = std::max({a.x, b.x, c.x});
  const Real y0 = std::min({a.y, b.y, c.y}), y1 = std::max({a.y, b.y, c.y});
  const int i0 = std::max(0, static_cast<int>(std::ceil(std::max(x0 - 0.5, -1.0))));
  const int i1 = std::min(width_ - 1, static_cast<int>(std::floor(std::min(x1 - 0.5, static_cast<Real>(width_)))));
  const int j0 = std::max(0, static_cast<int>(std::ceil(std::max(y0 - 0.5, -1.0))));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::floor(std::min(y1 - 0.5, static_cast<Real>(height_)))));
  if (i0 > i1 || j0 > j1) return;
  // The edge functions (each 1 at the opposite corner, 0 on the edge) and the depth are affine in
  // x and y: evaluated at the first centre of a row and stepped along it.
  const Real inv = 1 / area;
  struct Affine {
    Real at, dx, dy;  // the value at the pixel centre (i0, j0), and its steps
  };
  const Real x = i0 + 0.5, y = j0 + 0.5;
  const auto edge = [&](const PixelPoint& p, const PixelPoint& q) {
    return Affine{Edge(p, q, x, y) * inv, -(q.y - p.y) * inv, (q.x - p.x) * inv};
  };
  const Affine e0 = edge(a, b), e1 = edge(b, c), e2 = edge(c, a);
  const Real dzdx = ((b.z - a.z) * (c.y - a.y) - (c.z - a.z) * (b.y - a.y)) * inv;
  const Real dzdy = ((c.z - a.z) * (b.x - a.x) - (b.z - a.z) * (c.x - a.x)) * inv;
  const Affine z{a.z + (x - a.x) * dzdx + (y - a.y) * dzdy, dzdx, dzdy};
  // For strokes, the depth moved back as BspOrder::ForSegments moves the plane (at most to the
  // far plane, z = 1).
  const float shift = static_cast<float>(line_reach_ * std::max(std::abs(dzdx), std::abs(dzdy)));
  for (int j = j0; j <= j1; ++j) {
    const Real rows = j - j0;
    Real w0 = e0.at + rows * e0.dy, w1 = e1.at + rows * e1.dy, w2 = e2.at + rows * e2.dy, depth = z.at + rows * z.dy;
    const std::size_t first = static_cast<std::size_t>(j) * static_cast<std::size_t>(width_);
    float* row = &depth_[first];
    float* line_row = line_depth_.empty() ? nullptr : &line_depth_[first];
    for (int i = i0; i <= i1; ++i, w0 += e0.dx, w1 += e1.dx, w2 += e2.dx, depth += z.dx) {
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      row[i] = std::min(row[i], static_cast<float>(depth));
      if (line_row) line_row[i] = std::min(line_row[i], std::min(static_cast<float>(depth) + shift, 1.0f));
    }
  }
}

bool OcclusionCull::Hidden(const DepthShape& s) const {
  const PathPaint& paint = paints_[s.paint];
  const Real reach = kEdgePx + 0.5 * (paint.op == PathPaint::Stroke ? paint.width : paint.seam);
  Real x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY, z0 = INFINITY;
  for (const PointRange& r : loops_.subspan(s.first_loop, s.loop_count))
    for (const PixelPoint& p : points_.subspan(r.first, r.count)) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
      z0 = std::min(z0, p.z);
    }
  // The pixel centres within reach of the box; none: the shape lies wholly outside the image.
  const int i0 = static_cast<int>(std::max<Real>(0, std::ceil(x0 - reach - 0.5)));
  const int i1 = static_cast<int>(std::min<Real>(width_ - 1, std::floor(x1 + reach - 0.5)));
  const int j0 = static_cast<int>(std::max<Real>(0, std::ceil(y0 - reach - 0.5)));
  const int j1 = static_cast<int>(std::min<Real>(height_ - 1, std::floor(y1 + reach - 0.5)));
  if (i0 > i1 || j0 > j1) return true;
  const float limit = static_cast<float>(z0) - margin_;
  const std::vector<float>& buffer = paint.op == PathPaint::Stroke && !line_depth_.empty() ? line_depth_ : depth_;
  for (int j = j0; j <= j1; ++j) {
    const float* row = &buffer[static_cast<std::size_t>(j) * static_cast<std::size_t>(width_)];
    for (int i = i0; i <= i1; ++i)
      if (!(row[i] < limit)) return false;
  }
  return true;
}

}  // namespace og::vector
