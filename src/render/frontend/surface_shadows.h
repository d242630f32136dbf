// SurfaceShadows: the shadows on curved receivers for the vector output, as polygons — every
// triangle of an opaque mesh that is not a plane (ShadowPolygons covers those) split into its lit
// part and the parts in shade: the attached shadow, where the normal turns away from the light
// (the triangle cut exactly where n · l = 0 along its edges, n · l interpolated linearly from the
// corners as the renderers interpolate it), and the cast shadow, where another triangle of any
// opaque mesh, the receiver's own included, lies between the triangle and the light (each
// occluder clipped to the light's side of the triangle's plane, cast from the light onto that
// plane and cut out of the lit part, all in convex pieces). The raster renderers get the same
// from their shadow map; the pieces in shade take the colour the renderers give a surface there,
// its ambient light only.
#pragma once
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "og/draw/frame.h"

namespace og::frontend {

struct ShadowPiece {
  std::vector<P3d> polygon;  // convex, in the triangle's plane
  bool lit = false;
};

// For each split mesh (by its index in frame.items), for each of its triangles (by first index
// / 3) the pieces that replace it; an empty list keeps the triangle whole, in its own shade.
using SplitTriangles = std::vector<std::vector<ShadowPiece>>;
using SurfaceShadowMap = std::unordered_map<std::size_t, SplitTriangles>;

// Nothing unless the frame is 3D and casts shadows.
SurfaceShadowMap SurfaceShadows(const Frame& frame);

}  // namespace og::frontend
