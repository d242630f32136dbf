#include "frame_painter.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "../frontend/arc_tessellation.h"
#include "../frontend/shadow_polygons.h"
#include "../frontend/utf8.h"
#include "clipped_path.h"
#include "fragment_merge.h"

namespace og::vector {

namespace {

bool Visible(const Color& c) { return !c.none && c.a > 0; }

// Beyond this distance from the origin (in pixels) Cairo's 24.8 fixed point overflows (and viewers
// of the other formats have similar limits), so larger circles are tessellated and clipped
// instead of written as arcs.
constexpr Real kMaxArcExtent = 1e6;

// Layers kept open at once (each shape is tested against all of them), and the pieces of a
// translucent run (a run's border shows: as many as a surface has, within reason).
constexpr std::size_t kMaxLayers = 16, kMaxRunPieces = std::size_t{1} << 18;

// Lines among surfaces are cut into pieces this long (see DepthList::SetMaxSegmentPixels).
constexpr Real kMaxSortedSegmentPx = 8;

const Style& StyleOf(const Primitive& item) {
  return std::visit([](const auto& p) -> const Style& { return p.style; }, item);
}

bool IsSurface(const Primitive& item) {
  if (const CircleArc* arc = std::get_if<CircleArc>(&item)) return arc->filled;
  return std::holds_alternative<Mesh>(item) || std::holds_alternative<FilledPolygon>(item);
}

// Whether a loop turns one way only (collinear corners allowed), so that it fans into triangles.
bool IsConvex(std::span<const PixelPoint> loop) {
  bool left = false, right = false;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i) {
    const PixelPoint &a = loop[i], &b = loop[(i + 1) % n], &c = loop[(i + 2) % n];
    const Real turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    left = left || turn > 0;
    right = right || turn < 0;
  }
  return !(left && right);
}

// Whether two convex loops overlap by more than `touch` across every edge direction of either
// (separating axes): loops that share an edge or a corner only do not.
bool ConvexOverlap(std::span<const PixelPoint> a, std::span<const PixelPoint> b, Real touch) {
  for (const std::span<const PixelPoint> loop : {a, b})
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const PixelPoint &p = loop[i], &q = loop[(i + 1) % loop.size()];
      const Real nx = q.y - p.y, ny = p.x - q.x, length = std::sqrt(nx * nx + ny * ny);  // sqrt: hypot is slow, and pixels do not overflow
      if (!(length > 0)) continue;
      Real a0 = HUGE_VAL, a1 = -HUGE_VAL, b0 = HUGE_VAL, b1 = -HUGE_VAL;
      for (const PixelPoint& v : a) a0 = std::min(a0, (v.x * nx + v.y * ny) / length), a1 = std::max(a1, (v.x * nx + v.y * ny) / length);
      for (const PixelPoint& v : b) b0 = std::min(b0, (v.x * nx + v.y * ny) / length), b1 = std::max(b1, (v.x * nx + v.y * ny) / length);
      if (a1 <= b0 + touch || b1 <= a0 + touch) return false;
    }
  return true;
}

// Whether some depth-sorted item is a surface that lines could pass in front of and behind.
bool HasSortedSurfaces(const Frame& frame) {
  return std::any_of(frame.items.begin(), frame.items.end(),
                     [](const Primitive& item) { return IsSurface(item) && StyleOf(item).zbuffer; });
}

}  // namespace

FramePainter::FramePainter(VectorSink& sink, const Frame& frame, int width, int height)
    : sink_(sink),
      frame_(frame),
      width_(width),
      height_(height),
      mapper_(frame.view, width, height),
      guard_(width, height),
      batch_(sink) {}

void FramePainter::Paint() {
  // An invisible background is transparent (PNG) or no background at all (vector formats).
  sink_.Begin(width_, height_, Visible(frame_.background) ? frame_.background : NoColor);
  if (frame_.view.Is2d()) Paint2d();
  else Paint3d();
  batch_.Flush();
  sink_.End();
}

void FramePainter::Paint2d() {
  for (const Primitive& item : frame_.items) {
    std::visit(
        [this](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, Polyline>) PaintPolyline(p);
          if constexpr (std::is_same_v<T, FilledPolygon>) PaintPolygon(p);
          if constexpr (std::is_same_v<T, CircleArc>) PaintArc(p);
          if constexpr (std::is_same_v<T, Text>) PaintText(p);
          if constexpr (std::is_same_v<T, Mesh>) PaintMesh(p);
          if constexpr (std::is_same_v<T, PixelImage>) PaintImage(p);
        },
        item);
  }
}

void FramePainter::Paint3d() {
  // Meshes and lines that use the z-buffer are ordered together (BspOrder); the others follow
  // in drawing order, as they would in OpenGL with the depth test off; texts come last. Images are not
  // sorted: those that use the z-buffer lie beneath everything, like a floor in z = 0, the
  // others beneath what is drawn on top.
  DepthList sorted(mapper_, frame_.light), on_top(mapper_, frame_.light);
  if (frame_.central_light) {
    sorted.SetLightPoint(frame_.light_point);
    on_top.SetLightPoint(frame_.light_point);
  }
  if (HasSortedSurfaces(frame_)) sorted.SetMaxSegmentPixels(kMaxSortedSegmentPx);
  // Cast shadows on planes: polygons on their receiver, right after it, so that the order of
  // coplanar shapes paints them over it and the objects in front over them.
  const std::vector<frontend::ShadowPolygon> shadows = frontend::ShadowPolygons(frame_);
  // On curved receivers: their triangles split into the parts in light and in shade.
  const frontend::SurfaceShadowMap surface_shadows = frontend::SurfaceShadows(frame_);
  std::size_t next_shadow = 0;
  for (std::size_t i = 0; i < frame_.items.size(); ++i) {
    const Primitive& item = frame_.items[i];
    if (std::holds_alternative<Text>(item) || std::holds_alternative<PixelImage>(item)) continue;
    const auto split = surface_shadows.find(i);
    (StyleOf(item).zbuffer ? sorted : on_top).Add(item, split == surface_shadows.end() ? nullptr : &split->second);
    for (; next_shadow < shadows.size() && shadows[next_shadow].receiver == i; ++next_shadow)
      sorted.Add(Primitive(shadows[next_shadow].polygon));
  }
  sorted.OrderBackToFront();
  for (const bool zbuffer : {true, false}) {
    for (const Primitive& item : frame_.items)
      if (const PixelImage* image = std::get_if<PixelImage>(&item); image && image->style.zbuffer == zbuffer)
        PaintImage(*image);
    PaintShapes(zbuffer ? sorted : on_top);
  }
  for (const Primitive& item : frame_.items)
    if (const Text* text = std::get_if<Text>(&item)) PaintText(*text);
}

// The pixels a 2D item's points may paint: their box mapped, widened by `margin` pixels.
BatchedPath::Box FramePainter::BoxOf(const std::vector<P3d>& points, Real margin) const {
  Real x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const P3d& p : points)
    if (std::isfinite(p.x) && std::isfinite(p.y)) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  if (!(x0 <= x1)) return {};
  const PixelPoint a = mapper_.ToPixel(P3d(x0, y0, 0)), b = mapper_.ToPixel(P3d(x1, y1, 0));
  return {std::min(a.x, b.x) - margin, std::min(a.y, b.y) - margin, std::max(a.x, b.x) + margin, std::max(a.y, b.y) + margin};
}

void FramePainter::PaintPolyline(const Polyline& line) {
  const Real width = mapper_.FromReference(line.style.weight);
  if (!Visible(line.style.color) || !(width > 0) || line.points.empty()) return;
  batch_.Begin({PathPaint::Stroke, line.style.color, width, 0}, BoxOf(line.points, 0.5 * width + 1));
  ClippedPath path(sink_, guard_);
  PixelPoint last = mapper_.ToPixel(line.points.front());
  path.MoveTo(last);
  // Points within a tenth of a pixel of the last one written add nothing a viewer can see at
  // 10× zoom; dropping them keeps huge curves (a level-12 Koch curve) to a sensible file size.
  constexpr Real kTolerance = 0.1;
  for (std::size_t i = 1; i < line.points.size(); ++i) {
    const PixelPoint p = mapper_.ToPixel(line.points[i]);
    if (i + 1 < line.points.size() && std::fabs(p.x - last.x) < kTolerance && std::fabs(p.y - last.y) < kTolerance) continue;
    path.LineTo(p);
    last = p;
  }
  if (line.closed) path.Close();
}

void FramePainter::PaintPolygon(const FilledPolygon& polygon) {
  if (!Visible(polygon.style.color)) return;
  batch_.Begin({PathPaint::FillEvenOdd, polygon.style.color, 0, 0});
  for (const std::vector<P3d>& world : polygon.loops) {
    loop_.clear();
    for (const P3d& p : world) loop_.push_back(mapper_.ToPixel(p));
    AppendClosedLoop(sink_, guard_, loop_);
  }
}

void FramePainter::PaintArc(const CircleArc& arc) {
  const Real width = mapper_.FromReference(arc.style.weight);
  if (!Visible(arc.style.color) || (!arc.filled && !(width > 0))) return;
  const PixelPoint c = mapper_.ToPixel(P3d(arc.center));
  const Real r = std::abs(arc.radius) * mapper_.PixelsPerUnit();
  if (!c.IsFinite() || !std::isfinite(r) || !std::isfinite(arc.start) || !std::isfinite(arc.sweep)) return;
  if (arc.sweep == 0 || !guard_.Meets(c.x - r, c.y - r, c.x + r, c.y + r)) return;
  if (std::max(std::abs(c.x), std::abs(c.y)) + r > kMaxArcExtent) {
    PaintArcAsPolyline(arc);
    return;
  }
  // World y points up and pixel y down, so world angles change sign; the sinks' arcs run toward
  // increasing angles, and running every arc that way makes all discs and sectors wind alike
  // (which the batched non-zero fill needs).
  const bool full = arc.IsFullCircle();
  const Real a1 = -arc.start, a2 = -(arc.start + arc.sweep);
  const Real low = full ? 0 : std::min(a1, a2), high = full ? 2 * PI : std::max(a1, a2);
  const Real reach = r + (arc.filled ? 0 : 0.5 * width) + 1;
  batch_.Begin({arc.filled ? PathPaint::FillNonZero : PathPaint::Stroke, arc.style.color, arc.filled ? 0 : width, 0},
               {c.x - reach, c.y - reach, c.x + reach, c.y + reach});
  if (full) {
    sink_.Circle(c.x, c.y, r);
    return;
  }
  if (arc.filled) sink_.MoveTo(c.x, c.y);  // a sector
  sink_.Arc(c.x, c.y, r, low, high, arc.filled);
  if (arc.filled) sink_.ClosePath();
}

void FramePainter::PaintArcAsPolyline(const CircleArc& arc) {
  std::vector<P3d> points = frontend::ArcPoints(
      arc, frontend::ArcSegmentCount(arc.IsFullCircle() ? 2 * PI : arc.sweep, std::abs(arc.radius) * mapper_.PixelsPerUnit()));
  if (arc.IsFullCircle()) points.pop_back();  // closed below
  if (arc.filled) {
    if (!arc.IsFullCircle()) points.push_back(P3d(arc.center));
    PaintPolygon({{std::move(points)}, arc.style});
    return;
  }
  PaintPolyline({std::move(points), arc.IsFullCircle(), arc.style});
}

void FramePainter::PaintText(const Text& text) {
  const Color& c = text.style.color;
  const Real size = mapper_.FromReference(text.size);
  if (!Visible(c) || !(size > 0) || text.text.empty()) return;
  const PixelPoint anchor = mapper_.ToPixel(text.position);
  if (!anchor.IsFinite() || !guard_.Contains(anchor)) return;
  batch_.Flush();  // text is painted at once; what came before must be painted first
  const std::string utf8 = frontend::ValidUtf8(text.text);
  sink_.Text({anchor.x, anchor.y, size, utf8, text.align, c});
}

// 2D images are cropped to the page (so a huge or far zoomed image writes only what shows); in
// 3D each image is placed by the affine map of its projected corners, exact for orthographic
// views, and split into tiles with maps of their own where a perspective bends it by more than a
// fraction of a pixel.
void FramePainter::PaintImage(const PixelImage& image) {
  if (!Visible(image.style.color) || !image.IsValid()) return;
  const int w = image.width, h = image.height;
  const auto project = [&](Real u, Real v) {
    const Real x = image.x1 + (image.x2 - image.x1) * u / w, y = image.y2 - (image.y2 - image.y1) * v / h;
    return mapper_.ToPixel(P3d(x, y, 0));
  };
  const PixelPoint p00 = project(0, 0), p10 = project(w, 0), p01 = project(0, h), p11 = project(w, h);
  if (!p00.IsFinite() || !p10.IsFinite() || !p01.IsFinite() || !p11.IsFinite()) return;
  if (frame_.view.Is2d()) {
    const Real a = (p10.x - p00.x) / w, d = (p01.y - p00.y) / h;
    if (!(a != 0) || !(d != 0) || !std::isfinite(a) || !std::isfinite(d)) return;
    // The columns and rows that show on the page (one more on each side for the viewers' filters).
    const auto range = [](Real origin, Real scale, int page, int count, int& first, int& last) {
      Real t0 = (0 - origin) / scale, t1 = (page - origin) / scale;
      if (t0 > t1) std::swap(t0, t1);
      first = static_cast<int>(std::clamp(std::floor(t0) - 1, 0.0, static_cast<Real>(count)));
      last = static_cast<int>(std::clamp(std::ceil(t1) + 1, 0.0, static_cast<Real>(count)));
    };
    int u0, u1, v0, v1;
    range(p00.x, a, width_, w, u0, u1);
    range(p00.y, d, height_, h, v0, v1);
    if (u0 >= u1 || v0 >= v1) return;
    PaintImagePart(image, u0, u1, v0, v1, a, 0, 0, d, p00.x + a * u0, p00.y + d * v0);
    return;
  }
  // The distance of the fourth corner from where an affine map puts it.
  const Real bend = std::hypot(p11.x - (p10.x + p01.x - p00.x), p11.y - (p10.y + p01.y - p00.y));
  const int tiles = static_cast<int>(std::clamp(std::ceil(std::sqrt(bend / 0.25)), 1.0, 32.0));
  for (int tj = 0; tj < tiles; ++tj)
    for (int ti = 0; ti < tiles; ++ti) {
      const int u0 = w * ti / tiles, u1 = w * (ti + 1) / tiles, v0 = h * tj / tiles, v1 = h * (tj + 1) / tiles;
      if (u0 >= u1 || v0 >= v1) continue;
      const PixelPoint q00 = project(u0, v0), q10 = project(u1, v0), q01 = project(u0, v1), q11 = project(u1, v1);
      bool inside = true;
      for (const PixelPoint& q : {q00, q10, q01, q11}) inside = inside && q.IsFinite() && guard_.Contains(q);
      if (!inside || !guard_.Meets(std::min({q00.x, q10.x, q01.x, q11.x}), std::min({q00.y, q10.y, q01.y, q11.y}),
                                   std::max({q00.x, q10.x, q01.x, q11.x}), std::max({q00.y, q10.y, q01.y, q11.y})))
        continue;
      PaintImagePart(image, u0, u1, v0, v1, (q10.x - q00.x) / (u1 - u0), (q10.y - q00.y) / (u1 - u0),
                     (q01.x - q00.x) / (v1 - v0), (q01.y - q00.y) / (v1 - v0), q00.x, q00.y);
    }
}

void FramePainter::PaintImagePart(const PixelImage& image, int u0, int u1, int v0, int v1, Real a, Real b, Real c,
                                  Real d, Real e, Real f) {
  const int w = u1 - u0, h = v1 - v0;
  ImageRun run;
  run.width = w;
  run.height = h;
  if (w == image.width && h == image.height) {
    run.rgba = image.rgba->data();
  } else {
    crop_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    for (int v = 0; v < h; ++v)
      std::copy_n(image.Pixel(u0, v0 + v), static_cast<std::size_t>(w) * 4, crop_.data() + static_cast<std::size_t>(v) * w * 4);
    run.rgba = crop_.data();
  }
  std::uint8_t all = 255;
  const std::size_t bytes = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
  for (std::size_t i = 3; i < bytes; i += 4) all &= run.rgba[i];
  run.opaque = all == 255;
  run.a = a;
  run.b = b;
  run.c = c;
  run.d = d;
  run.e = e;
  run.f = f;
  run.opacity = std::clamp(image.style.color.a, 0.0f, 1.0f);
  batch_.Flush();  // an image is painted at once; what came before must be painted first
  sink_.Image(run);
}

void FramePainter::PaintMesh(const Mesh& mesh) {
  DepthList list(mapper_, frame_.light);
  if (frame_.central_light) list.SetLightPoint(frame_.light_point);
  list.Add(Primitive(std::in_place_type<Mesh>, mesh));  // a temporary copy would not outlive the list
  list.OrderBackToFront();
  PaintShapes(list);
}

bool FramePainter::AddShaded(const DepthList& list, const DepthShape& shape, std::size_t under) {
  if (shape.smooth == DepthShape::kNoSmooth || shape.loop_count != 1) return false;
  const std::span<const PixelPoint> points = list.PointsOf(list.LoopsOf(shape)[0]);
  if (points.size() < 3 || !IsConvex(points)) return false;
  for (const PixelPoint& p : points)
    if (!guard_.Contains(p)) return false;
  // A sliver amid a run is dropped (it would end the run); otherwise MergeOrDrop takes it.
  if (LoopArea(points) < kSliverArea) return !run_.Empty();
  if (!list.SmoothColors(shape, points, colors_)) return false;
  // Under a level's change it is written flat, as it was (bytes), unless it continues a run of
  // shaded pieces (where it costs less than ending the run; SVG still writes it flat).
  constexpr float kLevel = 1.0f / 255;
  Color low = colors_[0], high = colors_[0], mean{0, 0, 0, colors_[0].a};
  for (const Color& c : colors_) {
    low = {std::min(low.r, c.r), std::min(low.g, c.g), std::min(low.b, c.b)};
    high = {std::max(high.r, c.r), std::max(high.g, c.g), std::max(high.b, c.b)};
    mean.r += c.r / static_cast<float>(colors_.size());
    mean.g += c.g / static_cast<float>(colors_.size());
    mean.b += c.b / static_cast<float>(colors_.size());
  }
  PathPaint flat = list.PaintOf(shape);
  flat.color = mean;
  // A translucent piece joins the first open run of its opacity after the layers under it.
  const bool blended = sink_.BlendsShadedRuns() && !replaying_ && mean.a < 1;
  std::size_t index = under;
  while (index < layers_.size() && !(layers_[index].run && layers_[index].area.ranges.front().flat.color.a == mean.a &&
                                      layers_[index].area.ranges.size() < kMaxRunPieces))
    ++index;
  const bool continues = blended ? index < layers_.size() : !run_.Empty();
  if (std::max({high.r - low.r, high.g - low.g, high.b - low.b}) <= kLevel && !continues) return false;
  if (blended) {
    if (index == layers_.size()) index = NewLayer(list, true);
    layers_[index].area.Add(points, colors_, flat, true);
    return true;
  }
  // Pieces of one call are opaque, or there is one (a translucent overlap is blended twice). A
  // piece in front of another of the run starts a new one, so that the other's shading does not
  // cover the anti-aliased rim of its underlay.
  Real x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  for (const PixelPoint& p : points) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  // Where the sink reorders a run's pieces, likewise.
  const bool disjoint = sink_.UnderlaysShadings() || sink_.ReordersShadedRuns();
  if (!run_.Empty() && (mean.a < 1 || run_.ranges.back().flat.color.a < 1 || (disjoint && run_.Overlaps(points, x0, y0, x1, y1))))
    PaintShaded();
  run_.Add(points, colors_, flat, disjoint);
  if (static_cast<int>(run_.ranges.size()) >= sink_.MaxShadedPieces()) PaintShaded();
  return true;
}

void FramePainter::ShadedRun::Add(std::span<const PixelPoint> piece, std::span<const Color> piece_colors,
                                  const PathPaint& flat, bool index, const Extent* extent) {
  Real x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
  if (extent) x0 = extent->x0, y0 = extent->y0, x1 = extent->x1, y1 = extent->y1;
  for (const PixelPoint& p : piece) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  if (index) {
    const auto number = static_cast<std::uint32_t>(ranges.size());
    ForCells(cell, x0, y0, x1, y1, [&](std::uint64_t key) { cells[key].push_back(number); });
  }
  ranges.push_back({points.size(), piece.size(), flat, x0, y0, x1, y1});
  points.insert(points.end(), piece.begin(), piece.end());
  colors.insert(colors.end(), piece_colors.begin(), piece_colors.end());
}

void FramePainter::ShadedRun::Clear() {
  ranges.clear();
  cells.clear();
  points.clear();
  colors.clear();
}

template <class F>
void FramePainter::ForCells(Real size, Real x0, Real y0, Real x1, Real y1, F f) {
  const auto cell = [size](Real v) { return static_cast<std::int64_t>(std::floor(v / size)); };
  for (std::int64_t i = cell(x0); i <= cell(x1); ++i)
    for (std::int64_t j = cell(y0); j <= cell(y1); ++j)
      f(static_cast<std::uint64_t>(i) << 32 ^ static_cast<std::uint32_t>(j));
}

bool FramePainter::ShadedRun::Overlaps(std::span<const PixelPoint> piece, Real x0, Real y0, Real x1, Real y1) const {
  constexpr Real kTouch = 0.05;  // pixels: pieces that share an edge only touch
  bool overlaps = false;
  ForCells(cell, x0, y0, x1, y1, [&](std::uint64_t key) {
    const auto found = cells.find(key);
    if (overlaps || found == cells.end()) return;
    for (const std::uint32_t index : found->second) {
      const Range& r = ranges[index];
      if (r.x0 >= x1 - kTouch || x0 >= r.x1 - kTouch || r.y0 >= y1 - kTouch || y0 >= r.y1 - kTouch) continue;
      if (piece.empty() || r.count == 0 || ConvexOverlap(piece, std::span(points).subspan(r.first, r.count), kTouch)) {
        overlaps = true;
        return;
      }
    }
  });
  return overlaps;
}

void FramePainter::PaintShaded() {
  if (run_.Empty()) return;
  FlushMerge();
  batch_.Flush();
  shaded_pieces_.clear();
  for (const ShadedRun::Range& r : run_.ranges)
    shaded_pieces_.push_back({std::span(run_.points).subspan(r.first, r.count), std::span(run_.colors).subspan(r.first, r.count), r.flat});
  sink_.Shaded(shaded_pieces_);
  run_.Clear();
}

FramePainter::Extent FramePainter::ExtentOf(const DepthList& list, const DepthShape& shape) {
  // A stroke's box grows by half its width and a pixel of anti-aliasing; a convex fill of one
  // loop is tested exactly.
  const PathPaint& paint = list.PaintOf(shape);
  const Real margin = paint.op == PathPaint::Stroke ? paint.width / 2 + 1 : paint.seam / 2;
  Extent e{HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, {}};
  for (const PointRange& range : list.LoopsOf(shape))
    for (const PixelPoint& p : list.PointsOf(range))
      e.x0 = std::min(e.x0, p.x), e.y0 = std::min(e.y0, p.y), e.x1 = std::max(e.x1, p.x), e.y1 = std::max(e.y1, p.y);
  e.x0 -= margin, e.y0 -= margin, e.x1 += margin, e.y1 += margin;
  if (paint.op != PathPaint::Stroke && shape.loop_count == 1 && margin == 0) {
    e.convex = list.PointsOf(list.LoopsOf(shape)[0]);
    if (e.convex.size() < 3 || !IsConvex(e.convex)) e.convex = {};
  }
  return e;
}

std::size_t FramePainter::LayersUnder(const Extent& e) const {
  if (!(e.x0 <= e.x1)) return 0;
  for (std::size_t i = layers_.size(); i > 0; --i)
    if (layers_[i - 1].area.Overlaps(e.convex, e.x0, e.y0, e.x1, e.y1)) return i;
  return 0;
}

std::size_t FramePainter::NewLayer(const DepthList& list, bool run) {
  if (layers_.size() >= kMaxLayers) PaintLayers(list, 1);
  layers_.emplace_back();
  layers_.back().run = run;
  return layers_.size() - 1;
}

void FramePainter::Defer(const DepthList& list, const DepthShape& shape, const Extent& e, std::size_t under) {
  std::size_t index = under;
  while (index < layers_.size() && layers_[index].run) ++index;
  if (index == layers_.size()) index = NewLayer(list, false);
  Layer& layer = layers_[index];
  layer.shapes.push_back(&shape);
  const PathPaint flat;
  layer.area.Add(e.convex, {}, flat, true, &e);
}

void FramePainter::PaintLayers(const DepthList& list, std::size_t count) {
  count = std::min(count, layers_.size());
  if (count == 0) return;
  // Taken off first: the shapes of a layer are painted as they would have been, in order, but
  // none of them joins a later layer (it may lie on one in between).
  std::vector<Layer> taken(std::make_move_iterator(layers_.begin()), std::make_move_iterator(layers_.begin() + static_cast<std::ptrdiff_t>(count)));
  layers_.erase(layers_.begin(), layers_.begin() + static_cast<std::ptrdiff_t>(count));
  replaying_ = true;
  for (const Layer& layer : taken) {
    PaintShaded();  // what was painted at once so far comes first
    FlushMerge();
    batch_.Flush();
    if (!layer.run) {
      for (const DepthShape* shape : layer.shapes) PaintShape(list, *shape);
      continue;
    }
    shaded_pieces_.clear();
    for (const ShadedRun::Range& r : layer.area.ranges)
      shaded_pieces_.push_back({std::span(layer.area.points).subspan(r.first, r.count), std::span(layer.area.colors).subspan(r.first, r.count), r.flat});
    sink_.Shaded(shaded_pieces_);
  }
  replaying_ = false;
}

namespace {

// 8-bit colours (what SVG writes; PDF and EPS write three decimals, finer than this), so that
// pieces whose colours differ by less than a level paint as one.
Color Quantised(const Color& c) {
  const auto level = [](float v) { return std::round(std::clamp(v, 0.0f, 1.0f) * 255) / 255; };
  return {level(c.r), level(c.g), level(c.b), c.a};
}

}  // namespace

void FramePainter::PaintShapes(const DepthList& list) {
  for (const DepthShape& shape : list.Shapes()) {
    const bool translucent = sink_.BlendsShadedRuns() && shape.smooth != DepthShape::kNoSmooth && list.PaintOf(shape).color.a < 1;
    if (layers_.empty() && !translucent) {
      PaintShape(list, shape);
      continue;
    }
    const Extent extent = ExtentOf(list, shape);
    const std::size_t under = LayersUnder(extent);
    if (translucent && AddShaded(list, shape, under)) continue;
    if (under > 0) Defer(list, shape, extent, under);
    else PaintShape(list, shape);
  }
  PaintShaded();
  PaintLayers(list, layers_.size());
  PaintShaded();
  FlushMerge();
}

void FramePainter::PaintShape(const DepthList& list, const DepthShape& shape) {
  if (AddShaded(list, shape, layers_.size())) return;
  PaintShaded();
  const PathPaint& paint = list.PaintOf(shape);
  if (paint.op != PathPaint::Stroke && MergeOrDrop(list, shape)) return;
  FlushMerge();
  batch_.Begin(paint);
  for (const PointRange& range : list.LoopsOf(shape)) {
    const std::span<const PixelPoint> points = list.PointsOf(range);
    if (paint.op != PathPaint::Stroke) {
      AppendClosedLoop(sink_, guard_, points);
      continue;
    }
    ClippedPath path(sink_, guard_);
    path.MoveTo(points.front());
    for (std::size_t i = 1; i < points.size(); ++i) path.LineTo(points[i]);
  }
}

bool FramePainter::MergeOrDrop(const DepthList& list, const DepthShape& shape) {
  PathPaint paint = list.PaintOf(shape);
  Real area = 0;
  bool inside = true;
  for (const PointRange& range : list.LoopsOf(shape)) {
    const std::span<const PixelPoint> points = list.PointsOf(range);
    area += LoopArea(points);
    for (const PixelPoint& p : points) inside = inside && guard_.Contains(p);
  }
  const bool sliver = area < kSliverArea;
  if (!inside || paint.op != PathPaint::FillNonZero || !(paint.color.a >= 1)) return sliver;
  paint.color = Quantised(paint.color);
  // A sliver joins the pieces painted just before it, whatever their colour, or else those just
  // after it (it is painted with them: nothing comes between); the others join pieces of their
  // paint. The merge is painted in its first whole piece's paint.
  if (!sliver) {
    if (!merge_.Empty() && merge_whole_ && !(paint == merge_paint_)) FlushMerge();
    if (!merge_whole_) merge_paint_ = paint;
    merge_whole_ = true;
  } else if (merge_.Empty()) {
    merge_paint_ = paint;
  }
  merge_area_ += area;
  for (const PointRange& range : list.LoopsOf(shape)) merge_.Add(list.PointsOf(range));
  return true;
}

void FramePainter::FlushMerge() {
  if (merge_.Empty()) return;
  // Slivers with no whole piece to join: painted together where they add up to more than one.
  const bool drop = !merge_whole_ && merge_area_ < kSliverArea;
  merge_whole_ = false;
  merge_area_ = 0;
  if (drop) {
    merge_.Clear();
    return;
  }
  merge_.Outline(merged_points_, merged_loops_);
  merge_.Clear();
  if (merged_loops_.empty()) return;  // pieces of no area
  // A sliver that joined pieces it does not touch is a loop of its own, and so is a pinhole where
  // pieces do not quite meet: such loops are left out while what is left out adds up to less than
  // a sliver (never the largest loop).
  const auto loop = [&](std::size_t i) {
    return std::span<const PixelPoint>(merged_points_).subspan(merged_loops_[i].first, merged_loops_[i].count);
  };
  std::size_t largest = 0;
  loop_areas_.clear();
  for (std::size_t i = 0; i < merged_loops_.size(); ++i) {
    loop_areas_.push_back(LoopArea(loop(i)));
    if (loop_areas_[i] > loop_areas_[largest]) largest = i;
  }
  Real left_out = 0;
  batch_.Begin(merge_paint_);
  for (std::size_t i = 0; i < merged_loops_.size(); ++i) {
    if (i != largest && loop_areas_[i] < kSliverArea && left_out + loop_areas_[i] < kSliverArea) {
      left_out += loop_areas_[i];
      continue;
    }
    const std::span<const PixelPoint> points = loop(i);
    sink_.MoveTo(points[0].x, points[0].y);
    for (std::size_t k = 1; k < points.size(); ++k) sink_.LineTo(points[k].x, points[k].y);
    sink_.ClosePath();
  }
}

}  // namespace og::vector
