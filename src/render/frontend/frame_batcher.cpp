#include "frame_batcher.h"

#include <algorithm>
#include <cmath>

#include "arc_tessellation.h"
#include "utf8.h"

namespace og::frontend {

namespace {

constexpr Real kChainTolerancePixels = 0.33;
constexpr int kMaxTextPixels = 512;

std::uint8_t ToByte(float c) {
  const float clamped = c > 0 ? (c < 1 ? c : 1) : 0;  // NaN becomes 0
  return static_cast<std::uint8_t>(std::lround(clamped * 255.0f));
}

// Line weights are in reference pixels (1/720 of the image height); 0 when nothing should show.
float HalfWidthPixels(const Style& style, int height) {
  const float half = style.weight * static_cast<float>(height) / static_cast<float>(kReferenceHeight) / 2;
  return half > 0 && std::isfinite(half) ? half : 0.0f;
}

bool IsFinite(const Mat4& m) {
  for (const auto& row : m.m)
    for (const Real x : row)
      if (!std::isfinite(x)) return false;
  return true;
}

// Stores a point as floats; false when it does not fit (NaN, infinity, or beyond float range).
bool ToFloats(const P3d& p, float (&out)[3]) {
  out[0] = static_cast<float>(p.x);
  out[1] = static_cast<float>(p.y);
  out[2] = static_cast<float>(p.z);
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]);
}

}  // namespace

const FrameBatches& FrameBatcher::Build(const Frame& frame, int width, int height, GlyphAtlas& atlas) {
  batches_.Clear();
  world_to_clip_ = frame.view.WorldToClip(width, height);
  width_ = width;
  height_ = height;
  is_2d_ = frame.view.Is2d();
  translucent_below_ = false;
  item_count_ = frame.items.size();
  atlas_ = &atlas;
  atlas.BeginFrame();
  ++frame_count_;
  std::erase_if(known_pixels_, [&](const auto& entry) { return entry.second.frame + 1 < frame_count_; });
  if (!IsFinite(world_to_clip_)) return batches_;  // a broken camera: show the background only
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    std::visit(
        [&](const auto& item) {
          ItemStyle s;
          if (!MakeStyle(item.style, i, s)) return;
          // Opaque items are drawn before translucent ones, and the blended rims of an opaque
          // line on top of a translucent picture would blend with what lies beneath the picture
          // (which then fails the depth test there): in 2D everything after the first
          // translucent item (text aside) is drawn with the translucent ones, in frame order.
          if (is_2d_ && translucent_below_) s.translucent = true;
          Add(item, s, item.style);
        },
        frame.items[i]);
  }
  return batches_;
}

bool FrameBatcher::MakeStyle(const Style& style, std::size_t index, ItemStyle& out) const {
  const Color& c = style.color;
  if (c.none || !(c.a > 0)) return false;
  out.color[0] = ToByte(c.r);
  out.color[1] = ToByte(c.g);
  out.color[2] = ToByte(c.b);
  out.color[3] = ToByte(c.a);
  if (out.color[3] == 0) return false;
  out.translucent = out.color[3] < 255;
  out.layered = is_2d_ || !style.zbuffer;
  out.offset = std::isfinite(style.offset) && !is_2d_ ? style.offset : 0.0f;
  // Later items get smaller depths, so with GL_LEQUAL they cover earlier ones whatever the batch
  // order. In 3D, items on top use [-1, 0) and true depth is squeezed into [0, 1] by the shaders.
  const float t = static_cast<float>(index + 1) / static_cast<float>(item_count_ + 1);
  out.layer = !out.layered ? kTrueDepth : is_2d_ ? 1.0f - 2.0f * t : -t;
  return true;
}

void FrameBatcher::NoteTranslucent(BatchKind kind, bool layered, std::size_t before) {
  const std::size_t after = kind == BatchKind::Segments    ? batches_.translucent_segments.size()
                            : kind == BatchKind::Triangles ? batches_.translucent_triangles.size()
                            : kind == BatchKind::Images    ? batches_.translucent_images.size()
                                                           : batches_.glyphs.size();
  if (after == before) return;
  translucent_below_ = translucent_below_ || kind != BatchKind::Glyphs;
  auto& runs = batches_.translucent_runs;
  if (!runs.empty() && runs.back().kind == kind && runs.back().layered == layered &&
      runs.back().first + runs.back().count == before) {
    runs.back().count += after - before;
  } else {
    runs.push_back({kind, layered, before, after - before});
  }
}

// ---- lines ----

namespace {

// Joints turning by more than this keep round caps on both segments (their overlap blends twice);
// gentler ones are cut, below the 60° of a hexagon or a Koch curve, so that those are one or the
// other wholly and not by rounding.
const Real kCosMaxCutTurn = std::cos(50 * PI / 180);
constexpr Real kMinCutLength = 1e-3;  // pixels: shorter segments have no direction to cut along

}  // namespace

// The chain's points are on screen with y down, the cut is with y up. A cut line leans from the
// perpendicular at b by half the turn, so `reach` pixels from the line (its rim included) it lies
// reach · tan(turn / 2) further along one segment and as much back along the other: it must stay
// within half of each, so that the cuts at a segment's two ends never cross inside its strip.
std::array<float, 2> FrameBatcher::JointCut(const ChainPoint& a, const ChainPoint& b, const ChainPoint& c, Real reach) {
  if (!a.ok || !b.ok || !c.ok) return {};
  const Real ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;
  const Real lu = std::sqrt(ux * ux + uy * uy), lv = std::sqrt(vx * vx + vy * vy);
  if (!(lu > kMinCutLength) || !(lv > kMinCutLength)) return {};
  const Real dot = ux * vx + uy * vy, cross = ux * vy - uy * vx;
  if (!(dot >= kCosMaxCutTurn * lu * lv)) return {};
  const Real tan_half_turn = std::fabs(cross) / (lu * lv + dot);
  if (reach * tan_half_turn > 0.5 * std::min(lu, lv)) return {};
  const Real nx = ux / lu + vx / lv, ny = uy / lu + vy / lv, length = std::sqrt(nx * nx + ny * ny);
  return {static_cast<float>(nx / length), static_cast<float>(-ny / length)};
}

void FrameBatcher::AddSegment(const P3d& a, const P3d& b, const ItemStyle& s, float half_width, std::array<float, 2> cut0,
                              std::array<float, 2> cut1) {
  SegmentInstance seg;
  if (!ToFloats(a, seg.p0) || !ToFloats(b, seg.p1)) return;
  std::copy(std::begin(s.color), std::end(s.color), seg.color);
  seg.half_width = half_width;
  if (s.layer == kTrueDepth)  // how far the line's fragments reach: the shader's coverage > 0
    batches_.polygon_offset = std::max(batches_.polygon_offset, std::max(half_width, 0.5f) + 1.0f);
  seg.layer = s.layer;
  seg.offset = s.offset;
  std::copy(cut0.begin(), cut0.end(), seg.cut0);
  std::copy(cut1.begin(), cut1.end(), seg.cut1);
  (s.translucent ? batches_.translucent_segments : batches_.opaque_segments).push_back(seg);
}

FrameBatcher::ChainPoint FrameBatcher::MakeChainPoint(const P3d& p) const {
  ChainPoint c{p, 0, 0, false};
  Real z;
  c.ok = Project(p, c.x, c.y, z);
  return c;
}

// Where two capsules of a chain overlap, their antialiased rims blend twice: beads every few
// pixels along a curve. So neighbours meet at the line halving the joint's angle, each painting
// its own side; each keeps its round end beyond the other's cut, which fills the outside of the
// joint as the vector files' round join does.
void FrameBatcher::AddKeptChain(bool closed, const ItemStyle& s, float half_width) {
  const std::size_t n = chain_.size();
  if (n < 2) return;
  const Real reach = std::max(half_width, 0.5f) + 1.0;
  const P3d &first = chain_.front().p, &last = chain_.back().p;
  const bool cyclic = closed && n > 3 && first.x == last.x && first.y == last.y && first.z == last.z;
  const std::array<float, 2> start = cyclic ? JointCut(chain_[n - 2], chain_[0], chain_[1], reach) : std::array<float, 2>{};
  std::array<float, 2> in = start;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::array<float, 2> out = i + 2 < n ? JointCut(chain_[i], chain_[i + 1], chain_[i + 2], reach)
                                     : cyclic  ? start
                                               : std::array<float, 2>{};
    AddSegment(chain_[i].p, chain_[i + 1].p, s, half_width, in, out);
    in = out;
  }
}

void FrameBatcher::AddChain(const std::vector<P3d>& points, bool closed, const ItemStyle& s, float half_width) {
  const std::size_t before = batches_.translucent_segments.size();
  if (points.empty()) return;
  if (points.size() == 1) {
    AddSegment(points[0], points[0], s, half_width);  // a dot
    NoteTranslucent(BatchKind::Segments, s.layered, before);
    return;
  }
  closed = closed && points.size() > 2;
  if (!is_2d_) {
    AddChain3d(points);
  } else {
    // In 2D, points closer than a third of a pixel to the last one drawn add nothing visible: a
    // level-12 Koch curve (16 million points) becomes a few hundred thousand segments.
    const Real skip = kChainTolerancePixels / std::max(std::fabs(world_to_clip_.m[0][0]) * 0.5 * width_, 1e-300);
    chain_.clear();
    chain_.push_back(MakeChainPoint(points[0]));
    for (std::size_t i = 1; i < points.size(); ++i) {
      const bool final_point = i + 1 == points.size();
      const P3d& last = chain_.back().p;
      if (!final_point && std::fabs(points[i].x - last.x) < skip && std::fabs(points[i].y - last.y) < skip) continue;
      chain_.push_back(MakeChainPoint(points[i]));
    }
  }
  const P3d &first = chain_.front().p, &last = chain_.back().p;
  if (closed && !(first.x == last.x && first.y == last.y && first.z == last.z)) {
    const ChainPoint start = chain_.front();
    chain_.push_back(start);
  }
  AddKeptChain(closed, s, half_width);
  NoteTranslucent(BatchKind::Segments, s.layered, before);
}

// Points traced with a fine step (dozens a pixel, as a curvature line to 1e-8 is) would make
// segments shorter than their width, and cuts need room (JointCut), so points within a tenth of a
// pixel of the last one kept are dropped, and then a run of points becomes one segment while
// every point of it lies within a tenth of a pixel of the segment on screen and near its depth
// there (the depth after the divide is affine along a projected line, so interpolating it is
// exact), for at most kChainRun points.
//  kDepthDeviation, in clip-space depth, is a few steps of a 24-bit depth buffer: a chord of a
// line traced on a convex surface runs inside it, and deeper than that it would be hidden there.
// kChainRun bounds the fit test, which checks the whole run for each point added (the cost grows
// with the square of the run). Since the segments are cut at their joints, the run's length no
// longer shows; a longer one only trades that test for fewer segments (bench/README.md: 64 and
// 128 points give 39% and 51% fewer, for 19% and 48% more time on the drawing thread, and no gain
// in the frame's time that stood out of the noise).
void FrameBatcher::AddChain3d(const std::vector<P3d>& points) {
  constexpr Real kDeviation = 0.1, kDepthDeviation = 1e-6;
  constexpr std::size_t kChainRun = 32;
  const std::size_t n = points.size();
  projected_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    Projected p;
    p.ok = Project(points[i], p.x, p.y, p.z);
    p.index = i;
    const Projected* back = projected_.empty() ? nullptr : &projected_.back();
    if (i + 1 < n && back && p.ok && back->ok && std::fabs(p.x - back->x) < kDeviation && std::fabs(p.y - back->y) < kDeviation)
      continue;
    projected_.push_back(p);
  }
  // Whether the points strictly between `a` and `b` lie on the segment a b.
  const auto fits = [&](std::size_t a, std::size_t b) {
    const Projected &p = projected_[a], &q = projected_[b];
    if (!p.ok || !q.ok) return false;
    const Real dx = q.x - p.x, dy = q.y - p.y, length2 = dx * dx + dy * dy;
    for (std::size_t j = a + 1; j < b; ++j) {
      const Projected& r = projected_[j];
      if (!r.ok) return false;
      const Real t = length2 > 0 ? std::clamp(((r.x - p.x) * dx + (r.y - p.y) * dy) / length2, Real{0}, Real{1}) : 0;
      const Real ex = p.x + t * dx - r.x, ey = p.y + t * dy - r.y;
      if (ex * ex + ey * ey > kDeviation * kDeviation || std::fabs(p.z + t * (q.z - p.z) - r.z) > kDepthDeviation) return false;
    }
    return true;
  };
  const std::size_t m = projected_.size();
  chain_.clear();
  const auto keep = [&](std::size_t a) {
    const Projected& p = projected_[a];
    chain_.push_back({points[p.index], p.x, p.y, p.ok});
  };
  keep(0);
  std::size_t last = 0;
  for (std::size_t i = 2; i < m; ++i)
    if (i - last > kChainRun || !fits(last, i)) {
      keep(i - 1);
      last = i - 1;
    }
  if (m > 1) keep(m - 1);
}

void FrameBatcher::Add(const Polyline& line, const ItemStyle& s, const Style& style) {
  const float half_width = HalfWidthPixels(style, height_);
  if (half_width > 0) AddChain(line.points, line.closed, s, half_width);
}

// ---- triangles ----

void FrameBatcher::AddTriangle(const P3d (&corners)[3], const V3d (&normals)[3], const ItemStyle& s, float shading,
                               const Color* colors) {
  TriangleVertex v[3];
  for (int k = 0; k < 3; ++k) {
    float n[3];
    if (!ToFloats(corners[k], v[k].position) || !ToFloats(P3d(normals[k]), n)) return;
    std::copy(n, n + 3, v[k].normal);
    std::copy(std::begin(s.color), std::end(s.color), v[k].color);
    if (colors) {
      v[k].color[0] = ToByte(colors[k].r);
      v[k].color[1] = ToByte(colors[k].g);
      v[k].color[2] = ToByte(colors[k].b);
    }
    v[k].layer = s.layer;
    v[k].offset = s.offset;
    v[k].shading = shading;
  }
  auto& out = s.translucent ? batches_.translucent_triangles : batches_.opaque_triangles;
  out.insert(out.end(), v, v + 3);
}

Real FrameBatcher::PixelRadius(const CircleArc& arc) const {
  const P3d c(arc.center);
  const Real r = std::abs(arc.radius);
  Real cx, cy, cz, x, y, z;
  if (!Project(c, cx, cy, cz)) return 0;
  Real best = 0;
  for (const V3d& d : {V3d(r, 0, 0), V3d(0, r, 0)})
    if (Project(c + d, x, y, z)) best = std::max(best, std::hypot(x - cx, y - cy));
  return best;
}

void FrameBatcher::Add(const CircleArc& arc, const ItemStyle& s, const Style& style) {
  if (!(std::abs(arc.radius) > 0) || !std::isfinite(arc.radius) || !std::isfinite(arc.start) ||
      !std::isfinite(arc.sweep) || !std::isfinite(arc.center.x) || !std::isfinite(arc.center.y))
    return;
  const Real pixels = PixelRadius(arc);
  ArcPoints(arc, ArcSegmentCount(arc.IsFullCircle() ? 2 * PI : arc.sweep, pixels), points_);
  if (!arc.filled) {
    const float half_width = HalfWidthPixels(style, height_);
    if (half_width > 0) AddChain(points_, false, s, half_width);
    return;
  }
  // A fan from the centre fills both discs and sectors; its triangles never overlap, so even a
  // translucent disc is blended exactly once.
  const std::size_t before = batches_.translucent_triangles.size();
  const P3d centre(arc.center);
  const V3d none(0, 0, 0);
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) AddTriangle({centre, points_[i], points_[i + 1]}, {none, none, none}, s, 0);
  NoteTranslucent(BatchKind::Triangles, s.layered, before);
}

void FrameBatcher::Add(const FilledPolygon& polygon, const ItemStyle& s, const Style&) {
  tessellator_.Triangulate(polygon.loops, is_2d_ ? V3d(0, 0, 1) : V3d(0, 0, 0), points_);
  const std::size_t before = batches_.translucent_triangles.size();
  const V3d none(0, 0, 0);
  for (std::size_t i = 0; i + 2 < points_.size(); i += 3)
    AddTriangle({points_[i], points_[i + 1], points_[i + 2]}, {none, none, none}, s, 0);
  NoteTranslucent(BatchKind::Triangles, s.layered, before);
}

void FrameBatcher::Add(const Mesh& mesh, const ItemStyle& s, const Style&) {
  const std::size_t before = batches_.translucent_triangles.size();
  const bool smooth = mesh.normals.size() == mesh.vertices.size();
  const bool colored = mesh.colors.size() == mesh.vertices.size();
  const float shading = mesh.reflecting ? 2.0f : 1.0f;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    if (std::max({a, b, c}) >= mesh.vertices.size()) continue;
    const P3d corners[3] = {mesh.vertices[a], mesh.vertices[b], mesh.vertices[c]};
    Color corner_colors[3];
    if (colored) corner_colors[0] = mesh.colors[a], corner_colors[1] = mesh.colors[b], corner_colors[2] = mesh.colors[c];
    const Color* colors = colored ? corner_colors : nullptr;
    if (smooth) {
      AddTriangle(corners, {mesh.normals[a], mesh.normals[b], mesh.normals[c]}, s, shading, colors);
      continue;
    }
    const V3d n = (corners[1] - corners[0]) ^ (corners[2] - corners[0]);
    const Real length = n.Length();
    if (!(length > 0) || !std::isfinite(length)) continue;  // degenerate: nothing to see
    const V3d unit = n / length;
    AddTriangle(corners, {unit, unit, unit}, s, shading, colors);
  }
  NoteTranslucent(BatchKind::Triangles, s.layered, before);
}

// ---- text ----

bool FrameBatcher::Project(const P3d& p, Real& x, Real& y, Real& z) const {
  const Vec4 c = world_to_clip_.Apply(p);
  if (!(c.w > 0)) return false;
  x = (c.x / c.w + 1) * 0.5 * width_;
  y = (1 - c.y / c.w) * 0.5 * height_;
  z = c.z / c.w;
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}

void FrameBatcher::AddGlyph(const Glyph& g, float pen_x, float baseline, float depth, const ItemStyle& s) {
  if (g.width == 0 || g.height == 0) return;
  const float x0 = pen_x + static_cast<float>(g.left), y0 = baseline - static_cast<float>(g.top);
  const float x1 = x0 + static_cast<float>(g.width), y1 = y0 + static_cast<float>(g.height);
  const float u0 = static_cast<float>(g.atlas_x), v0 = static_cast<float>(g.atlas_y);
  const float u1 = u0 + static_cast<float>(g.width), v1 = v0 + static_cast<float>(g.height);
  const auto corner = [&](float x, float y, float u, float v) {
    GlyphVertex gv{{x, y}, depth, {u, v}, {s.color[0], s.color[1], s.color[2], s.color[3]}};
    batches_.glyphs.push_back(gv);
  };
  corner(x0, y0, u0, v0);
  corner(x1, y0, u1, v0);
  corner(x0, y1, u0, v1);
  corner(x1, y0, u1, v0);
  corner(x1, y1, u1, v1);
  corner(x0, y1, u0, v1);
}

void FrameBatcher::Add(const Text& text, const ItemStyle& s, const Style&) {
  Real ax, ay, az;
  if (text.text.empty() || !Project(text.position, ax, ay, az) || std::abs(az) > 1) return;
  const Real size = static_cast<Real>(text.size) * height_ / kReferenceHeight;
  if (!(size > 0) || !std::isfinite(size)) return;
  const int pixels = std::clamp(static_cast<int>(std::lround(size)), 1, kMaxTextPixels);
  const float depth = s.layered ? s.layer : static_cast<float>(0.5 * (az + 1));
  const std::size_t before = batches_.glyphs.size();
  DecodeUtf8(text.text, code_points_);
  // Whole-pixel pens keep glyph texels on pixel centres, so the text stays crisp.
  float baseline = static_cast<float>(std::round(ay));
  for (std::size_t begin = 0; begin <= code_points_.size();) {
    std::size_t end = begin;
    while (end < code_points_.size() && code_points_[end] != U'\n') ++end;
    const auto advance = [&](std::size_t i) {
      const float kerning = i + 1 < end ? atlas_->Kerning(code_points_[i], code_points_[i + 1], pixels) : 0.0f;
      return std::round(atlas_->Get(code_points_[i], pixels).advance + kerning);
    };
    float line_width = 0;
    for (std::size_t i = begin; i < end; ++i) line_width += advance(i);
    const float shift = text.align == TextAlign::Left ? 0 : text.align == TextAlign::Center ? line_width / 2 : line_width;
    float pen = static_cast<float>(std::round(ax - shift));
    for (std::size_t i = begin; i < end; ++i) {
      AddGlyph(atlas_->Get(code_points_[i], pixels), pen, baseline, depth, s);
      pen += advance(i);
    }
    baseline += std::round(atlas_->LineHeight(pixels));
    begin = end + 1;
  }
  NoteTranslucent(BatchKind::Glyphs, s.layered, before);
}

// ---- images ----

bool FrameBatcher::Opaque(const PixelImage& image) {
  const auto found = known_pixels_.find(image.rgba.get());
  if (found != known_pixels_.end()) {
    found->second.frame = frame_count_;
    return found->second.opaque;
  }
  const bool opaque = image.IsOpaque();
  known_pixels_.emplace(image.rgba.get(), KnownPixels{image.rgba, opaque, frame_count_});
  return opaque;
}

void FrameBatcher::Add(const PixelImage& image, const ItemStyle& s, const Style&) {
  if (!image.IsValid()) return;
  // The corners must fit floats, as every vertex does.
  float corner[3];
  if (!ToFloats(P3d(image.x1, image.y1, 0), corner) || !ToFloats(P3d(image.x2, image.y2, 0), corner)) return;
  const ImageQuad quad{&image, s.layer, s.offset, static_cast<float>(s.color[3]) / 255.0f};
  if (!s.translucent && Opaque(image)) {
    batches_.opaque_images.push_back(quad);
    return;
  }
  const std::size_t before = batches_.translucent_images.size();
  batches_.translucent_images.push_back(quad);
  NoteTranslucent(BatchKind::Images, s.layered, before);
}

}  // namespace og::frontend
