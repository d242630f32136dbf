// Arc tessellation for every backend that cannot draw true arcs (OpenGL, the CPU rasteriser,
// 3D projections in vector files, 2D circles too big for a viewer's coordinates): as many chords
// as a tolerance in device pixels requires.
#pragma once
#include <vector>

#include "og/core/p3d.h"
#include "og/draw/frame.h"

namespace og::frontend {

// How far a chord may stray from the true arc, in pixels.
inline constexpr Real kArcTolerancePixels = 0.2;

// Number of chords so that no chord is farther than `tolerance_pixels` from the true arc (at
// least 8, and bounded so that huge circles, mostly off the picture, stay cheap).
int ArcSegmentCount(Real sweep, Real radius_pixels, Real tolerance_pixels = kArcTolerancePixels);

// segments + 1 points from the start angle to the end angle (for a full circle the last repeats
// the first), in the plane z = 0.
void ArcPoints(const CircleArc& arc, int segments, std::vector<P3d>& points);
std::vector<P3d> ArcPoints(const CircleArc& arc, int segments);

}  // namespace og::frontend
