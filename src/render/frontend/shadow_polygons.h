// ShadowPolygons: the cast shadows of a frame's meshes on its plane meshes (a floor, a wall), as
// filled polygons — the exact projection of every caster's triangles from the light onto the
// receiver's plane (parallel or central), joined into the outline of their union and cut to the
// receiver's own outline. The vector output paints them right after their receiver, on it; the
// raster renderers use the shadow map instead. Curved receivers are SurfaceShadows'.
#pragma once
#include <cstddef>
#include <vector>

#include "og/draw/frame.h"

namespace og::frontend {

struct ShadowPolygon {
  std::size_t receiver;  // the index of the receiving mesh in frame.items
  FilledPolygon polygon;  // on the receiver's plane, in its colour in the shade (ambient light only)
};

// Nothing unless the frame is 3D and casts shadows.
std::vector<ShadowPolygon> ShadowPolygons(const Frame& frame);

// Whether all the mesh's vertices lie in one plane (within 1e-9 of its size): the receivers of
// ShadowPolygons; the others are SurfaceShadows' (surface_shadows.h).
bool IsPlaneMesh(const Mesh& mesh);

// The colour of a surface of colour `base` where the light does not reach: ambient light only,
// as the renderers shade it.
Color InTheShade(const Color& base);

}  // namespace og::frontend
