/// Polyhedron: a polyhedral object (an O3d) made from any vertices and planar faces, or copied
/// from another O3d, and cut by a plane: the section polygons, and the part on one side with the
/// section as its new face (handbook 5.1, sections of polyhedra).
#pragma once
#include <vector>

#include "og/geo3d/o3d.h"
#include "og/geo3d/plane.h"

namespace og {

class Box;

class Polyhedron : public O3d {
 public:
  // Faces of vertex indices (from 0), counter-clockwise from outside; og::Error (naming the
  // polyhedron) for an index out of range, a face of fewer than three vertices or a non-finite
  // coordinate.
  Polyhedron& Def(const Color& col, std::vector<P3d> vertices, std::vector<Face> faces);
  Polyhedron& Def(const Color& col, const O3d& solid);  // a copy of any polyhedral object
  Polyhedron& Def(const Color& col, const Box& box);    // the box as six faces
  // The prism over a polygon of the plane z = 0 (counter-clockwise, convex or not) up to height h.
  Polyhedron& DefPrism(const Color& col, const std::vector<P2d>& base, Real height);

  // Keeps the part on the side of the plane opposite to its normal (n · X < d), closed by the
  // section polygons as new faces. Faces must be convex. og::Error when nothing is left.
  Polyhedron& CutByPlane(const Plane& plane);
};

// The section of a polyhedral object with a plane: closed loops (in the order of the faces they
// cross), each oriented counter-clockwise seen from the side the plane's normal points to. Faces
// may be convex or not; an empty result when the plane misses the object.
std::vector<std::vector<P3d>> SectionWithPlane(const O3d& solid, const Plane& plane);

// The penetration of two polyhedral objects: the closed or open chains along which their
// surfaces meet (segments of face against face, joined where they share an end).
std::vector<std::vector<P3d>> Penetration(const O3d& a, const O3d& b);

}  // namespace og
