/// O3d: a polyhedral object in space — vertices and planar faces — the common ancestor of the
/// solids (RegFrustum, RegPrism, RegDodecahedron) and of the members of Cad3Data. It is shaded
/// flat with smooth normals across edges flatter than its crease angle, and transformed in place.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/param_surface.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"

namespace og {

class O3d {
 public:
  using Face = std::vector<std::uint32_t>;  // vertex indices (from 0), counter-clockwise from outside
  virtual ~O3d() = default;

  // Transformations change the coordinates (handbook 3.2: undo a rotation with the inverse).
  O3d& Translate(const V3d& v);
  O3d& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  O3d& Rotate(const StrL3d& axis, Real degrees);
  // p → m·p (about the origin); any invertible matrix (normals come from the faces).
  // Throws og::Error for a singular matrix.
  O3d& MatrixMult(const RotMatrix& m);
  O3d& Scale(Real factor);  // about the origin; throws og::Error unless factor ≠ 0 and finite

  void SetColor(const Color& col) { color_ = col; }
  const Color& GetColor() const { return color_; }
  // Edges between faces whose normals differ by less than this are shaded smoothly (degrees).
  void SetCreaseAngle(Real degrees) { crease_degrees_ = degrees; }

  // Faces in the object's colour; SMOOTH averages the normals across edges flatter than the
  // crease angle, FLAT lights every face by its own normal.
  void Shade(ShadeMode mode = SMOOTH, Reflection reflection = NOT_REFLECTING) const;
  // The outline as seen from the current camera: border edges, sharp edges (beyond the crease
  // angle) and the silhouette edges between a face turned toward the eye and one turned away.
  void Contour(const Color& col, ThinOrThick weight, Real offset = -1) const;  // offset < 0: 10·DefaultOffset( )
  void ShadeWithContour(const Color& col, ThinOrThick weight) const;
  void WireFrame(const Color& col, ThinOrThick weight, Real offset = -1) const;  // every edge
  // What the solid is, in world coordinates, when renderers know it and it is shaded so that it
  // looks like it (RegFrustum: a cone or cylinder of revolution): Shade hands it on with the mesh,
  // so that POV-Ray draws the exact object. None by default.
  virtual std::optional<Shape> NativeShape(ShadeMode mode) const;

  int NumberOfVertices() const { return static_cast<int>(vertices_.size()); }
  int NumberOfFaces() const { return static_cast<int>(faces_.size()); }
  const std::vector<P3d>& Vertices() const { return vertices_; }
  const std::vector<Face>& Faces() const { return faces_; }
  // The smallest box parallel to the axes holding every vertex; og::Error when there is none.
  void GetBoundingBox(P3d& min, P3d& max) const;
  P3d GetCenterOfBoundingBox() const;

 protected:
  // Replaces the geometry; throws og::Error (naming `who`) for an index out of range, a face
  // of fewer than three vertices or a non-finite coordinate.
  void SetGeometry(const char* who, std::vector<P3d> vertices, std::vector<Face> faces);
  V3d FaceNormal(std::size_t f) const;  // unit (Newell's method), zero for a degenerate face

  Color color_ = Gray;
  Real crease_degrees_ = 30;
  std::vector<P3d> vertices_;
  std::vector<Face> faces_;
};

}  // namespace og
