// DepthList: the projected segments and filled areas of a frame, in painting order.
#pragma once
#include <optional>
#include <cstdint>
#include <span>
#include <vector>

#include "../frontend/surface_shadows.h"
#include "og/draw/frame.h"
#include "path_paint.h"
#include "pixel_mapper.h"

namespace og::vector {

// A run of points: the two ends of a segment, or one closed loop of a filled area.
struct PointRange {
  std::uint32_t first, count;
};

// One projected segment or filled area (a triangle, a polygon with holes, a disc).
struct DepthShape {
  Real depth;                            // mean pixel depth of its points; larger is farther
  std::uint32_t paint;                   // index of its PathPaint
  std::uint32_t first_loop, loop_count;  // its PointRanges
  std::uint32_t order;                   // its place in drawing order (shared by its pieces)
  std::uint32_t smooth = kNoSmooth;      // a smooth mesh's lit triangle: its DepthList::SmoothTriangle
  static constexpr std::uint32_t kNoSmooth = UINT32_MAX;
};

// Vector formats have no depth buffer, so 3D frames are painted back to front. Lines are cut into
// single segments and meshes into triangles, and these are ordered together (BspOrder) so that a
// line in front of a surface is painted after it.
class DepthList {
 public:
  // `light` points toward the frame's parallel light.
  DepthList(const PixelMapper& mapper, const V3d& light);
  // A central light: each triangle is shaded for the direction to the point from its centroid, or
  // from the common centroid of the coplanar triangles of its mesh (one shade a flat face).
  void SetLightPoint(const P3d& light_point) { light_point_ = light_point; }

  // Cuts segments into pieces at most this long on screen (0: never). The order cuts segments
  // where they cross a surface's plane anyway; short pieces relate to fewer triangles (a long
  // line over a curved surface is in front of some and behind others), and where a cycle leaves
  // lines to the BSP tree's leaves, which order them by mean depth, short pieces come out right.
  void SetMaxSegmentPixels(Real length) { max_segment_px_ = length; }

  // Projects an item and appends its shapes in drawing order. Text is not a shape and is ignored.
  // A mesh's triangles that `split` (SurfaceShadows) splits become its pieces, lit or in shade.
  void Add(const Primitive& item, const frontend::SplitTriangles* split = nullptr);
  // Drops the shapes that opaque areas hide wholly (OcclusionCull) and puts the others in visibility
  // order, back to front (BspOrder): exact among filled shapes, which are split where no order is
  // right; coplanar shapes keep their drawing order.
  void OrderBackToFront();

  const std::vector<DepthShape>& Shapes() const { return shapes_; }
  const PathPaint& PaintOf(const DepthShape& s) const { return paints_[s.paint]; }
  std::span<const PointRange> LoopsOf(const DepthShape& s) const {
    return std::span(loops_).subspan(s.first_loop, s.loop_count);
  }
  std::span<const PixelPoint> PointsOf(const PointRange& r) const {
    return std::span(points_).subspan(r.first, r.count);
  }
  // For a shape of a smooth mesh's triangle (or a piece of it), the colour at each of `points`:
  // the shading of its triangle (the same light and rules) with the normal, the position and the
  // vertex colour interpolated there (barycentric in the triangle, perspective-correct). False
  // for other shapes. The mesh must still exist.
  bool SmoothColors(const DepthShape& s, std::span<const PixelPoint> points, std::vector<Color>& colors) const;

 private:
  void AddPolyline(const Polyline& line);
  void AddPolygon(const FilledPolygon& polygon);
  void AddArc(const CircleArc& arc);
  void AddMesh(const Mesh& mesh, const frontend::SplitTriangles* split);
  // `lit_at`: where the lamp's direction is taken (the triangle's face's centroid), when there is one.
  // `pieces`: what the triangle is split into by the shadows (none: it is painted whole).
  void AddTriangle(const Mesh& mesh, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, const P3d* lit_at,
                   const std::vector<frontend::ShadowPiece>* pieces);
  void AddChain(const std::vector<P3d>& points, bool closed, const Style& style);
  void AddSegment(const P3d& a, const P3d& b, const PathPaint& paint);

  // Building a shape: StartShape, one or more AddLoop (of the points in clip_), FinishShape
  // (which computes the depth).
  void StartShape(const PathPaint& paint);
  void AddLoop(bool orient);
  void FinishShape();

  void Compact();
  // The slope-scaled offset of surfaces behind lines, in pixels (FrameBatches::polygon_offset).
  Real LineReach() const;
  Vec4 ToClip(const P3d& world, Real offset) const;
  Real RadiusInPixels(const CircleArc& arc) const;

  // A triangle of a smooth mesh (normals at the vertices), shaded across by SmoothColors.
  struct SmoothTriangle {
    const Mesh* mesh;
    std::uint32_t i0, i1, i2;
  };

  const PixelMapper& mapper_;
  V3d light_;
  bool has_light_;
  std::optional<P3d> light_point_;
  Real offset_ = 0;  // Style::offset of the item being added
  Real max_segment_px_ = 0;
  std::vector<DepthShape> shapes_;
  std::vector<PathPaint> paints_;
  std::vector<PointRange> loops_;
  std::vector<PixelPoint> points_;
  std::vector<SmoothTriangle> smooth_;
  // A loop being added, in clip space and in pixels (kept to allocate once, not once a triangle).
  std::vector<Vec4> clip_;
  std::vector<PixelPoint> loop_;
};

}  // namespace og::vector
