// FrameBatches: a Frame flattened into the few big vertex arrays the GL pipelines draw, plus the
// order in which the semi-transparent parts must be drawn.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "og/draw/frame.h"

namespace og::frontend {

// The `layer` of an item that is hidden by true 3D depth instead of by its place in the frame.
inline constexpr float kTrueDepth = 2.0f;

// One line segment, drawn as an instanced screen-space quad: a capsule with round caps, or, where
// it meets its neighbour in a polyline at a gentle joint, a strip cut at the joint's bisector.
struct SegmentInstance {
  float p0[3];
  float p1[3];
  std::uint8_t color[4];
  float half_width;  // pixels
  float layer;       // clip-space depth in [-1, 1], or kTrueDepth
  float offset;      // world units toward the eye
  // The unit normals (pixels, y up, pointing along the chain) of the lines through p0 and p1 that
  // halve the joints' angles on screen: the segment keeps the pixels whose centre lies on its
  // side, on the line itself at p0 and not at p1, so that the two strips meeting at a joint
  // paint every pixel once. (0, 0) where the end is a round cap: a chain's ends, sharp joints.
  float cut0[2];
  float cut1[2];
};

// One corner of a triangle: flat-coloured (2D fills) or lit (meshes).
struct TriangleVertex {
  float position[3];
  float normal[3];
  std::uint8_t color[4];
  float layer;
  float offset;
  float shading;  // 0 unlit, 1 diffuse, 2 diffuse + specular
};

// One corner of a glyph quad, already placed in pixels (x right, y down).
struct GlyphVertex {
  float pixel[2];
  float depth;    // clip-space depth
  float texel[2];  // position in the atlas, in texels
  std::uint8_t color[4];
};

// One pixel image, drawn as a textured quad with a draw call of its own (one texture each).
struct ImageQuad {
  const PixelImage* image;  // in the frame being drawn
  float layer;
  float offset;
  float opacity;
};

enum class BatchKind { Segments, Triangles, Glyphs, Images };

// A range of the translucent arrays that can be drawn with one call, in frame order.
struct BatchRun {
  BatchKind kind;
  bool layered;  // ordered by frame position (2D, or 3D on top) rather than by true depth
  std::size_t first, count;  // instances for segments, images for images, vertices otherwise
};

struct FrameBatches {
  // Opaque parts are drawn in any order (the depth buffer keeps frame order); translucent ones
  // are drawn afterwards, run by run.
  std::vector<SegmentInstance> opaque_segments, translucent_segments;
  std::vector<TriangleVertex> opaque_triangles, translucent_triangles;
  std::vector<GlyphVertex> glyphs;  // always blended: glyph edges are partial coverage
  // Opaque images (every pixel opaque, full opacity), and the others, which blend.
  std::vector<ImageQuad> opaque_images, translucent_images;
  std::vector<BatchRun> translucent_runs;
  // The depth-tested triangles' slope-scaled depth offset (glPolygonOffset's factor, in pixels):
  // as far as the widest depth-tested line reaches from its centre, plus half a pixel for the
  // samples. A surface that slopes away from the eye then lies behind a line drawn on it (or
  // along the intersection of two surfaces) over the line's whole width, not only at its centre.
  // 0 without such lines, so that frames of surfaces alone are drawn as they are.
  float polygon_offset = 0;

  // Whether opaque lines and a depth-tested (not layered) translucent triangle are both in the
  // frame. Opaque lines in space are then drawn in two parts, what lies behind the nearest such
  // surface before the surfaces (they tint it) and what lies in front of it after them, at full
  // strength; `in_space` is whether the frame's lines are in space (the uniforms' clip_near).
  bool SplitsLinesAtTranslucentSurfaces(bool in_space) const {
    if (!in_space || opaque_segments.empty()) return false;
    for (const BatchRun& run : translucent_runs)
      if (run.kind == BatchKind::Triangles && !run.layered) return true;
    return false;
  }

  void Clear() {
    opaque_segments.clear();
    translucent_segments.clear();
    opaque_triangles.clear();
    translucent_triangles.clear();
    glyphs.clear();
    opaque_images.clear();
    translucent_images.clear();
    translucent_runs.clear();
    polygon_offset = 0;
  }
};

}  // namespace og::frontend
