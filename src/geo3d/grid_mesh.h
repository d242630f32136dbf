// TriangulateGrid: the triangles of a surface's grid of points, with gaps where it is not finite.
#pragma once
#include "og/draw/frame.h"

namespace og {

// `mesh` holds m1 × m2 grid points row by row (and as many normals and colours, or none). Appends
// two triangles for each quad of the grid whose four corners are finite, leaves out the others (a
// gap, as curves have where they are not finite), and then drops the vertices no triangle uses, so
// that the frame holds finite numbers only. A normal that is not finite becomes the zero vector.
void TriangulateGrid(Mesh& mesh, int m1, int m2);

}  // namespace og
