// FrameBatcher: turns a Frame into FrameBatches — tessellates arcs and polygons, lays out text,
// and gives every item the depth that keeps the frame's drawing order. CPU only.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "frame_batches.h"
#include "glyph_atlas.h"
#include "og/core/mat4.h"
#include "og/draw/frame.h"
#include "polygon_tessellator.h"

namespace og::frontend {

class FrameBatcher {
 public:
  // Rebuilds the batches for a width × height image. The arrays are reused between frames,
  // so a steady scene allocates nothing.
  const FrameBatches& Build(const Frame& frame, int width, int height, GlyphAtlas& atlas);

 private:
  // What every part of one item shares.
  struct ItemStyle {
    std::uint8_t color[4];
    float layer;
    float offset;
    bool translucent;
    bool layered;
  };

  bool MakeStyle(const Style& style, std::size_t index, ItemStyle& out) const;
  void Add(const Polyline& line, const ItemStyle& s, const Style& style);
  void Add(const CircleArc& arc, const ItemStyle& s, const Style& style);
  void Add(const FilledPolygon& polygon, const ItemStyle& s, const Style& style);
  void Add(const Mesh& mesh, const ItemStyle& s, const Style& style);
  void Add(const Text& text, const ItemStyle& s, const Style& style);
  void Add(const PixelImage& image, const ItemStyle& s, const Style& style);
  // Whether all pixels are opaque, remembered for the pixels of the last frame.
  bool Opaque(const PixelImage& image);

  void AddChain(const std::vector<P3d>& points, bool closed, const ItemStyle& s, float half_width);
  // The open chain of points in space as the fewest segments that leave none of its points off
  // by more than a tenth of a pixel on screen, or off in depth.
  // Leaves the segments' ends in chain_.
  void AddChain3d(const std::vector<P3d>& points);
  // A point of a chain as drawn: where it lies, and on screen (pixels, y down; ok false when it
  // does not project).
  struct ChainPoint {
    P3d p;
    Real x, y;
    bool ok;
  };
  ChainPoint MakeChainPoint(const P3d& p) const;
  // The cut at the joint b of the chain a b c (SegmentInstance's cut1 of a b and cut0 of b c), or
  // none; `reach` is how far the line's fragments reach from its centre, in pixels.
  static std::array<float, 2> JointCut(const ChainPoint& a, const ChainPoint& b, const ChainPoint& c, Real reach);
  // The segments between consecutive points of chain_, cut where they meet at gentle joints; a
  // closed chain (its last point its first) is cut at that joint too.
  void AddKeptChain(bool closed, const ItemStyle& s, float half_width);
  // cut0 and cut1 as SegmentInstance's; none (0, 0) by default.
  void AddSegment(const P3d& a, const P3d& b, const ItemStyle& s, float half_width, std::array<float, 2> cut0 = {},
                  std::array<float, 2> cut1 = {});
  // `colors`, when given, replaces the style's red, green and blue at the three corners.
  void AddTriangle(const P3d (&corners)[3], const V3d (&normals)[3], const ItemStyle& s, float shading,
                   const Color* colors = nullptr);
  void AddGlyph(const Glyph& glyph, float pen_x, float baseline, float depth, const ItemStyle& s);
  // Records that the translucent array of `kind` grew from `before`, merging with the last run.
  void NoteTranslucent(BatchKind kind, bool layered, std::size_t before);

  // Projects to pixels (x right, y down) and clip-space depth; false behind the eye or non-finite.
  bool Project(const P3d& p, Real& x, Real& y, Real& z) const;
  Real PixelRadius(const CircleArc& arc) const;

  Mat4 world_to_clip_;
  struct Projected {
    Real x, y, z;
    std::size_t index;  // into the chain's points
    bool ok;
  };
  std::vector<Projected> projected_;  // AddChain3d's, kept to allocate once
  std::vector<ChainPoint> chain_;      // the points of a chain that become segment ends
  int width_ = 0, height_ = 0;
  bool is_2d_ = true;
  bool translucent_below_ = false;  // a translucent item other than text was added
  std::size_t item_count_ = 0;
  GlyphAtlas* atlas_ = nullptr;
  FrameBatches batches_;
  PolygonTessellator tessellator_;
  std::vector<P3d> points_;  // scratch: arc points, polygon triangles
  std::vector<char32_t> code_points_;
  // Opacity of the images' pixels, by their address; holding the pixels keeps the address unique.
  struct KnownPixels {
    std::shared_ptr<const std::vector<std::uint8_t>> pixels;
    bool opaque;
    std::uint64_t frame;
  };
  std::unordered_map<const void*, KnownPixels> known_pixels_;
  std::uint64_t frame_count_ = 0;
};

}  // namespace og::frontend
