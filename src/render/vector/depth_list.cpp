#include "depth_list.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <type_traits>
#include <variant>

#include "../frontend/arc_tessellation.h"
#include "../frontend/shadow_polygons.h"
#include "bsp_order.h"
#include "flat_shading.h"
#include "near_clip.h"
#include "occlusion_cull.h"

namespace og::vector {

namespace {

// Width of the outline stroked in the fill colour around opaque triangles: without it the
// anti-aliased edges of neighbouring triangles let the background shine through as hairlines.
constexpr Real kSeamPx = 0.5;

bool Visible(const Color& c) { return !c.none && c.a > 0; }

// Room for `more` elements, growing at least twofold (a reserve of the exact size for every one of
// many small meshes would copy the whole array each time).
template <class T>
void Reserve(std::vector<T>& v, std::size_t more) {
  const std::size_t needed = v.size() + more;
  if (needed > v.capacity()) v.reserve(std::max(needed, 2 * v.capacity()));
}

// The normal a triangle is shaded by: the mean of its vertex normals where the mesh has them
// (flat shading of a smooth mesh), else its face's; zero for a degenerate triangle.
V3d ShadingNormal(const Mesh& mesh, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2) {
  const P3d &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
  const V3d face = (b - a) ^ (c - a);
  if (!(face.Length() > 0)) return V3d(0, 0, 0);
  V3d normal = face;
  if (mesh.normals.size() == mesh.vertices.size()) {
    const V3d mean = mesh.normals[i0] + mesh.normals[i1] + mesh.normals[i2];
    if (mean.Length() > 0) normal = mean;
  }
  return normal / normal.Length();
}

// Under a lamp a triangle is lit by the direction from a point of it; were that its own centroid,
// the triangles of one flat face (a floor of two) would take different shades and show the seam
// between them. For every triangle, the area-weighted centroid of all the triangles of the mesh
// in its plane with its shading normal (normals and offsets equal to 2⁻²⁴ of the mesh's size).
std::vector<P3d> FaceCentroids(const Mesh& mesh) {
  const std::size_t n = mesh.vertices.size(), triangles = mesh.indices.size() / 3;
  P3d low(HUGE_VAL, HUGE_VAL, HUGE_VAL), high(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
  for (const P3d& p : mesh.vertices) {
    low = P3d(std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z));
    high = P3d(std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z));
  }
  const Real size = std::max<Real>((high - low).Length(), 1e-300);
  constexpr Real kGrid = 16777216;  // 2^24
  using Key = std::array<std::int64_t, 4>;
  struct Sum {
    V3d moment;
    Real area = 0;
  };
  std::map<Key, Sum> faces;
  std::vector<const Key*> key_of(triangles, nullptr);
  std::vector<P3d> centroid(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
    if (i0 >= n || i1 >= n || i2 >= n) continue;
    const P3d &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
    centroid[t] = (1.0 / 3) * (a + b + c);
    const V3d normal = ShadingNormal(mesh, i0, i1, i2);
    if (!(normal.Length() > 0) || !std::isfinite(centroid[t].x + centroid[t].y + centroid[t].z)) continue;
    const Key key{std::llround(normal.x * kGrid), std::llround(normal.y * kGrid), std::llround(normal.z * kGrid),
                  std::llround(normal * centroid[t].ToVector() / size * kGrid)};
    auto [it, added] = faces.try_emplace(key);
    const Real area = ((b - a) ^ (c - a)).Length();
    it->second.moment += area * centroid[t].ToVector();
    it->second.area += area;
    key_of[t] = &it->first;
  }
  for (std::size_t t = 0; t < triangles; ++t)
    if (key_of[t]) {
      const Sum& sum = faces.at(*key_of[t]);
      centroid[t] = P3d(sum.moment / sum.area);
    }
  return centroid;
}

}  // namespace

DepthList::DepthList(const PixelMapper& mapper, const V3d& light)
    : mapper_(mapper), light_(light), has_light_(light.Length() > 0) {
  if (has_light_) light_ = light / light.Length();
}

void DepthList::Add(const Primitive& item, const frontend::SplitTriangles* split) {
  std::visit(
      [this, split](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        offset_ = p.style.offset;
        if constexpr (std::is_same_v<T, Polyline>) AddPolyline(p);
        if constexpr (std::is_same_v<T, FilledPolygon>) AddPolygon(p);
        if constexpr (std::is_same_v<T, CircleArc>) AddArc(p);
        if constexpr (std::is_same_v<T, Mesh>) AddMesh(p, split);
      },
      item);
}

void DepthList::OrderBackToFront() {
  const Real reach = LineReach();
  // What opaque areas hide wholly is dropped first: it would only be painted over.
  shapes_ = OcclusionCull(loops_, points_, paints_, mapper_.Width(), mapper_.Height(), reach).Visible(shapes_);
  Compact();
  BspOrder order(loops_, points_, paints_, std::max(mapper_.Width(), mapper_.Height()));
  order.SetLineReach(reach);
  shapes_ = order.Order(shapes_);
}

// As FrameBatcher::AddSegment finds FrameBatches::polygon_offset: how far the widest line's
// fragments reach from its centre (its half width, at least half a pixel) and half a pixel more.
Real DepthList::LineReach() const {
  Real reach = 0;
  for (const DepthShape& s : shapes_)
    if (const PathPaint& paint = paints_[s.paint]; paint.op == PathPaint::Stroke)
      reach = std::max(reach, std::max<Real>(0.5 * paint.width, 0.5) + 1);
  return reach;
}

// The loops and points of the hidden shapes go, and the arrays get room for the pieces that the
// order cuts, so that they grow in place instead of doubling (these are the largest arrays of a
// large frame).
void DepthList::Compact() {
  std::size_t loop_count = 0, point_count = 0;
  for (const DepthShape& s : shapes_)
    for (const PointRange& r : LoopsOf(s)) ++loop_count, point_count += r.count;
  std::vector<PointRange> loops;
  std::vector<PixelPoint> points;
  loops.reserve(loop_count + loop_count / 4 + 16);
  points.reserve(point_count + point_count / 4 + 64);
  for (DepthShape& s : shapes_) {
    const auto first_loop = static_cast<std::uint32_t>(loops.size());
    for (const PointRange& r : LoopsOf(s)) {
      loops.push_back({static_cast<std::uint32_t>(points.size()), r.count});
      points.insert(points.end(), points_.begin() + r.first, points_.begin() + r.first + r.count);
    }
    s.first_loop = first_loop;
  }
  loops_ = std::move(loops);
  points_ = std::move(points);
}

Vec4 DepthList::ToClip(const P3d& world, Real offset) const {
  // Moving a point toward the eye leaves its image in place and only brings it forward in depth.
  if (offset == 0) return mapper_.ToClip(world);
  return mapper_.ToClip(world + offset * mapper_.TowardEye(world));
}

void DepthList::AddPolyline(const Polyline& line) { AddChain(line.points, line.closed, line.style); }

void DepthList::AddChain(const std::vector<P3d>& points, bool closed, const Style& style) {
  const Real width = mapper_.FromReference(style.weight);
  if (!Visible(style.color) || !(width > 0) || points.size() < 2) return;
  const PathPaint paint{PathPaint::Stroke, style.color, width, 0};
  // Points within a tenth of a pixel of the last one kept add nothing a viewer can see (the
  // writers drop them from 2D paths too), but a segment each: a curve traced with a fine step
  // (the curvature lines of an ellipsoid, to 1e-8) gives millions of them, so many in a few
  // pixels that the order's search for overlapping pairs gives up and leaves the whole frame to
  // the BSP tree, which orders what it cannot separate by mean depth.
  constexpr Real kTolerance = 0.1;
  std::size_t last = 0;
  PixelPoint last_pixel = mapper_.FromClip(ToClip(points[0], offset_));
  for (std::size_t i = 1; i < points.size(); ++i) {
    const PixelPoint pixel = mapper_.FromClip(ToClip(points[i], offset_));
    if (i + 1 < points.size() && pixel.IsFinite() && last_pixel.IsFinite() &&
        std::fabs(pixel.x - last_pixel.x) < kTolerance && std::fabs(pixel.y - last_pixel.y) < kTolerance)
      continue;
    AddSegment(points[last], points[i], paint);
    last = i, last_pixel = pixel;
  }
  if (closed && points.size() > 2) AddSegment(points.back(), points.front(), paint);
}

void DepthList::AddSegment(const P3d& a, const P3d& b, const PathPaint& paint) {
  Vec4 ca = ToClip(a, offset_), cb = ToClip(b, offset_);
  if (!NearClipSegment(ca, cb)) return;
  const PixelPoint pa = mapper_.FromClip(ca), pb = mapper_.FromClip(cb);
  if (!pa.IsFinite() || !pb.IsFinite()) return;
  const Real length = std::hypot(pb.x - pa.x, pb.y - pa.y);
  const int pieces = max_segment_px_ > 0 ? static_cast<int>(std::clamp(std::ceil(length / max_segment_px_), 1.0, 256.0)) : 1;
  PixelPoint start = pa;
  for (int k = 1; k <= pieces; ++k) {
    // Dividing in clip space keeps the pieces on the projected line in perspective too.
    const Real t = static_cast<Real>(k) / pieces;
    const PixelPoint end = k == pieces ? pb
                                       : mapper_.FromClip({ca.x + t * (cb.x - ca.x), ca.y + t * (cb.y - ca.y),
                                                           ca.z + t * (cb.z - ca.z), ca.w + t * (cb.w - ca.w)});
    StartShape(paint);
    loops_.push_back({static_cast<std::uint32_t>(points_.size()), 2});
    points_.push_back(start);
    points_.push_back(end);
    FinishShape();
    start = end;
  }
}

void DepthList::AddPolygon(const FilledPolygon& polygon) {
  if (!Visible(polygon.style.color)) return;
  StartShape({PathPaint::FillEvenOdd, polygon.style.color, 0, 0});
  for (const std::vector<P3d>& loop : polygon.loops) {
    clip_.clear();
    for (const P3d& p : loop) clip_.push_back(ToClip(p, offset_));
    AddLoop(false);
  }
  FinishShape();
}

Real DepthList::RadiusInPixels(const CircleArc& arc) const {
  // The largest projected distance of four circle points from the projected centre.
  const PixelPoint c = mapper_.ToPixel(P3d(arc.center));
  Real radius = 0;
  for (int i = 0; i < 4; ++i) {
    const Real t = i * PI_2;
    const PixelPoint p = mapper_.ToPixel({arc.center.x + arc.radius * std::cos(t), arc.center.y + arc.radius * std::sin(t), 0});
    if (c.IsFinite() && p.IsFinite()) radius = std::max(radius, std::hypot(p.x - c.x, p.y - c.y));
  }
  return radius > 0 ? radius : 100;  // partly behind the eye: a moderate default
}

void DepthList::AddArc(const CircleArc& arc) {
  if (!std::isfinite(arc.radius) || !std::isfinite(arc.start) || !std::isfinite(arc.sweep) || arc.sweep == 0) return;
  std::vector<P3d> points =
      frontend::ArcPoints(arc, frontend::ArcSegmentCount(arc.IsFullCircle() ? 2 * PI : arc.sweep, RadiusInPixels(arc)));
  if (arc.IsFullCircle()) points.pop_back();  // closed below
  if (!arc.filled) {
    AddChain(points, arc.IsFullCircle(), arc.style);
    return;
  }
  if (!Visible(arc.style.color)) return;
  if (!arc.IsFullCircle()) points.push_back(P3d(arc.center));  // a sector
  clip_.clear();
  for (const P3d& p : points) clip_.push_back(ToClip(p, offset_));
  StartShape({PathPaint::FillNonZero, arc.style.color, 0, 0});
  AddLoop(true);
  FinishShape();
}

void DepthList::AddMesh(const Mesh& mesh, const frontend::SplitTriangles* split) {
  if (!Visible(mesh.style.color)) return;
  const std::size_t n = mesh.vertices.size();
  // One shape, loop and paint (its shade) a triangle, three points: grown once, not by doubling.
  const std::size_t triangles = mesh.indices.size() / 3;
  Reserve(shapes_, triangles);
  Reserve(loops_, triangles);
  Reserve(paints_, triangles);
  Reserve(points_, 3 * triangles);
  const std::vector<P3d> lit_at = light_point_ ? FaceCentroids(mesh) : std::vector<P3d>{};
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    const std::vector<frontend::ShadowPiece>* pieces = split && t / 3 < split->size() ? &(*split)[t / 3] : nullptr;
    if (i0 < n && i1 < n && i2 < n) AddTriangle(mesh, i0, i1, i2, lit_at.empty() ? nullptr : &lit_at[t / 3], pieces);
  }
}

void DepthList::AddTriangle(const Mesh& mesh, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2,
                            const P3d* lit_at, const std::vector<frontend::ShadowPiece>* pieces) {
  const P3d &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
  // Flat shading of a smooth mesh: the mean of the vertex normals.
  const V3d normal = ShadingNormal(mesh, i0, i1, i2);
  if (!(normal.Length() > 0)) return;  // degenerate: invisible
  const P3d centroid = (1.0 / 3) * (a + b + c);
  const V3d eye = mapper_.TowardEye(centroid);
  Color base = mesh.style.color;
  if (mesh.colors.size() == mesh.vertices.size()) {
    // Vertex colours: the triangle takes their mean (a vector file has no colour gradients here).
    const Color &ca = mesh.colors[i0], &cb = mesh.colors[i1], &cc = mesh.colors[i2];
    base.r = (ca.r + cb.r + cc.r) / 3;
    base.g = (ca.g + cb.g + cc.g) / 3;
    base.b = (ca.b + cb.b + cc.b) / 3;
  }
  V3d light = has_light_ ? light_ : eye;
  const P3d& lit = lit_at ? *lit_at : centroid;
  if (light_point_ && (*light_point_ - lit).Length() > 0) light = (*light_point_ - lit).Normalized();
  const Color color = FlatShade(base, normal, eye, light, mesh.reflecting);
  // A smooth mesh's triangle also keeps where it came from, to be shaded across (SmoothColors).
  std::uint32_t smooth = DepthShape::kNoSmooth;
  if (mesh.normals.size() == mesh.vertices.size()) {
    smooth = static_cast<std::uint32_t>(smooth_.size());
    smooth_.push_back({&mesh, i0, i1, i2});
  }
  if (pieces && !pieces->empty()) {
    // In shade a surface has its ambient light only, as in the raster renderers.
    const Color shade = frontend::InTheShade(base);
    for (const frontend::ShadowPiece& piece : *pieces) {
      const Color& c = piece.lit ? color : shade;
      StartShape({PathPaint::FillNonZero, c, 0, c.a >= 1 ? kSeamPx : 0});
      if (piece.lit) shapes_.back().smooth = smooth;
      clip_.clear();
      for (const P3d& p : piece.polygon) clip_.push_back(ToClip(p, offset_));
      AddLoop(true);
      FinishShape();
    }
    return;
  }
  StartShape({PathPaint::FillNonZero, color, 0, color.a >= 1 ? kSeamPx : 0});
  shapes_.back().smooth = smooth;
  clip_.assign({ToClip(a, offset_), ToClip(b, offset_), ToClip(c, offset_)});
  AddLoop(true);
  FinishShape();
}

bool DepthList::SmoothColors(const DepthShape& s, std::span<const PixelPoint> points, std::vector<Color>& colors) const {
  if (s.smooth >= smooth_.size()) return false;
  const SmoothTriangle& t = smooth_[s.smooth];
  const Mesh& mesh = *t.mesh;
  const std::uint32_t index[3] = {t.i0, t.i1, t.i2};
  PixelPoint corner[3];
  Real inverse_w[3];
  for (int k = 0; k < 3; ++k) {
    const Vec4 clip = ToClip(mesh.vertices[index[k]], mesh.style.offset);
    if (!(clip.w > 0)) return false;  // partly behind the eye: no projected triangle to interpolate in
    corner[k] = mapper_.FromClip(clip);
    inverse_w[k] = 1 / clip.w;
  }
  const Real area = (corner[1].x - corner[0].x) * (corner[2].y - corner[0].y) -
                    (corner[2].x - corner[0].x) * (corner[1].y - corner[0].y);
  if (!(std::abs(area) > 0) || !std::isfinite(area)) return false;
  const bool vertex_colors = mesh.colors.size() == mesh.vertices.size();
  colors.clear();
  for (const PixelPoint& p : points) {
    // Barycentric in the image, then weighted by 1/w for the barycentric in space.
    Real weight[3] = {((corner[1].x - p.x) * (corner[2].y - p.y) - (corner[2].x - p.x) * (corner[1].y - p.y)) / area,
                      ((corner[2].x - p.x) * (corner[0].y - p.y) - (corner[0].x - p.x) * (corner[2].y - p.y)) / area, 0};
    weight[2] = 1 - weight[0] - weight[1];
    Real sum = 0;
    for (int k = 0; k < 3; ++k) sum += weight[k] *= inverse_w[k];
    V3d normal(0, 0, 0), position(0, 0, 0);
    Color base = mesh.style.color;
    if (vertex_colors) base.r = base.g = base.b = 0;
    for (int k = 0; k < 3; ++k) {
      const Real w = weight[k] / sum;
      normal += w * mesh.normals[index[k]];
      position += w * mesh.vertices[index[k]].ToVector();
      if (!vertex_colors) continue;
      const Color& c = mesh.colors[index[k]];
      base.r += static_cast<float>(w * c.r);
      base.g += static_cast<float>(w * c.g);
      base.b += static_cast<float>(w * c.b);
    }
    if (!(normal.Length() > 0) || !std::isfinite(normal.Length())) return false;
    const P3d at(position);
    const V3d eye = mapper_.TowardEye(at);
    V3d light = has_light_ ? light_ : eye;
    if (light_point_ && (*light_point_ - at).Length() > 0) light = (*light_point_ - at).Normalized();
    colors.push_back(FlatShade(base, normal.Normalized(), eye, light, mesh.reflecting));
  }
  return true;
}

void DepthList::StartShape(const PathPaint& paint) {
  if (paints_.empty() || !(paints_.back() == paint)) paints_.push_back(paint);
  shapes_.push_back({0, static_cast<std::uint32_t>(paints_.size() - 1), static_cast<std::uint32_t>(loops_.size()), 0,
                     static_cast<std::uint32_t>(shapes_.size())});
}

void DepthList::AddLoop(bool orient) {
  NearClipLoop(clip_);
  std::vector<PixelPoint>& loop = loop_;
  loop.clear();
  for (const Vec4& v : clip_) {
    const PixelPoint p = mapper_.FromClip(v);
    if (p.IsFinite()) loop.push_back(p);
  }
  if (loop.size() < 3) return;
  const Real area = TwiceSignedArea(loop);
  if (orient && area == 0) return;  // seen edge-on
  // Batched fills use the non-zero rule, so all their loops must wind the same way.
  if (orient && area < 0) std::reverse(loop.begin(), loop.end());
  loops_.push_back({static_cast<std::uint32_t>(points_.size()), static_cast<std::uint32_t>(loop.size())});
  points_.insert(points_.end(), loop.begin(), loop.end());
}

void DepthList::FinishShape() {
  DepthShape& shape = shapes_.back();
  shape.loop_count = static_cast<std::uint32_t>(loops_.size()) - shape.first_loop;
  if (shape.loop_count == 0) {
    shapes_.pop_back();
    return;
  }
  const std::uint32_t first = loops_[shape.first_loop].first;
  const std::uint32_t end = static_cast<std::uint32_t>(points_.size());
  Real sum = 0;
  for (std::uint32_t i = first; i < end; ++i) sum += points_[i].z;
  shape.depth = sum / (end - first);
}

}  // namespace og::vector
