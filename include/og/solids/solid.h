/// Solid: a closed, oriented 2-manifold triangle mesh without self-intersections — the boundary of a
/// volume — with colours (handbook chapter 4). Made from the polyhedra, the members of Cad3Data,
/// closed surfaces, extrusions and revolutions; combined by the Boolean operations + * −, which
/// CGAL's corefinement computes with exact predicates (and exact constructions where rounding would
/// break the result); measured, cut by planes, shaded with contours, read from and written to mesh
/// files. Every result is a valid solid again, possibly empty or of several pieces.
/// Lengths are world units, angles degrees (as the handbook's Rotate).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "og/core/color.h"
#include "og/core/p3d.h"
#include "og/geo2d/fill.h"
#include "og/geo3d/param_surface.h"
#include "og/geo3d/plane.h"
#include "og/geo3d/rot_matrix.h"
#include "og/geo3d/str_l3d.h"
#include "og/solids/solid_section.h"
#include "og/solids/triangle_mesh.h"

namespace og {

class O3d;
class Box;
class Cad3Data;
class L2d;
class ParamCurve2d;

/// How finely a curved surface or curve is approximated: the largest distance between it and its
/// triangles (chords), in world units, or in reference pixels (1/720 of the image height) of the
/// current view's camera at the object (the default camera when no 3D view is set yet).
struct MeshTolerance {
  Real value = 0.5;
  bool in_pixels = true;
  static MeshTolerance Pixels(Real pixels) { return {pixels, true}; }
  static MeshTolerance Length(Real length) { return {length, false}; }
};

namespace solids_detail {
struct SolidData;
struct DrawCache;
}  // namespace solids_detail

class Solid {
 public:
  Solid();  // the empty solid: no volume, draws nothing
  ~Solid();
  Solid(const Solid&);
  Solid(Solid&&) noexcept;
  Solid& operator=(const Solid&);
  Solid& operator=(Solid&&) noexcept;

  // --- Definitions. Each replaces the solid; og::Error names the solid's source and the fault
  // (an open surface: "12 border edges", a self-intersecting surface, a non-finite coordinate).
  // A polyhedron (RegPrism, RegFrustum, RegDodecahedron, a member of Cad3Data) in its colour; a
  // polyhedron made of several closed parts that overlap (as models are) becomes their union.
  Solid& Def(const O3d& polyhedron);
  Solid& Def(const Color& col, const O3d& polyhedron);
  Solid& Def(const Color& col, const Box& box);
  // Every member of the model, united, in the colour of its first member.
  Solid& Def(const Cad3Data& model);
  // A closed parametrised surface (Sphere, Torus, a closed SurfOfRevol, any ParamSurface whose
  // parameter grid closes: rows or columns that meet, or shrink to a point), at that tolerance.
  Solid& Def(const Color& col, ParamSurface& surface, MeshTolerance tol = MeshTolerance::Pixels(0.5));
  // A triangle mesh; `name` names it in errors.
  Solid& Def(const Color& col, TriangleMesh mesh, const std::string& name = "the mesh");
  // The prism over a closed polygon of the plane z = 0 (either orientation), from z = 0 to z = height
  // (or moved by `direction`, which must not be parallel to z = 0).
  Solid& DefByExtrusion(const Color& col, const L2d& base, Real height);
  Solid& DefByExtrusion(const Color& col, const L2d& base, const V3d& direction);
  // The prism over a closed curve (CurvePoint( u1 ) = CurvePoint( u2 )), sampled to the tolerance.
  Solid& DefByExtrusion(const Color& col, ParamCurve2d& base, Real height, MeshTolerance tol = MeshTolerance::Pixels(0.5));
  // The solid swept by a profile turning about `axis`: the profile's points are (distance from the
  // axis ≥ 0, height along the axis from its point). An open profile must begin and end on the
  // axis (x = 0); a closed one must not touch it. n steps around the axis (n ≥ 3).
  Solid& DefByRevolution(const Color& col, const L2d& profile, int n, const StrL3d& axis = Zaxis);
  Solid& DefByRevolution(const Color& col, ParamCurve2d& profile, MeshTolerance tol = MeshTolerance::Pixels(0.5),
                         const StrL3d& axis = Zaxis);

  // --- Mesh files: STL (text or binary), OBJ, PLY, OFF. ReadFile looks for a relative path as
  // Cad3Data::ReadNewMember does and scales the coordinates; the model must be closed. WriteFile
  // chooses the format by the extension (.stl binary, .obj, .ply, .off) and writes atomically.
  // Both throw og::Error (one line naming the file) for what they cannot do.
  Solid& ReadFile(const std::string& path, Real scale = 1);
  void WriteFile(const std::string& path) const;

  // --- Boolean operations: new solids, in the colours of the faces they keep.
  Solid Union(const Solid& other) const;
  Solid Intersection(const Solid& other) const;
  Solid Difference(const Solid& other) const;  // this minus other
  Solid& operator+=(const Solid& other) { return *this = Union(other); }
  Solid& operator*=(const Solid& other) { return *this = Intersection(other); }
  Solid& operator-=(const Solid& other) { return *this = Difference(other); }
  // The part on the side of the plane its normal points to, and the part on the other side.
  void SplitByPlane(const Plane& plane, Solid& front, Solid& back) const;
  // The cut of the surface with the plane, as closed polygons (empty where they do not meet).
  // Faces lying in the plane count as cut when the solid lies behind them (on the side away from
  // the plane's normal), so a plane through the top face of a box gives that face.
  SolidSection SectionWithPlane(const Plane& plane) const;

  // --- Transformations change the coordinates, as the polyhedra's do. Rotations by multiples of
  // 90° are exact, so faces parallel to the axes stay parallel to them. Coordinates of solids
  // made by Def, and translations, are rounded to multiples of 2^-32 (about 2.3·10^-10), so that
  // faces meant to be coplanar are, and moving a solid is exact.
  Solid& Translate(const V3d& v);
  Solid& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  Solid& Rotate(const StrL3d& axis, Real degrees);
  // p → m·p about the origin, any invertible matrix (a reflection keeps the faces outward);
  // og::Error for a singular one.
  Solid& MatrixMult(const RotMatrix& m);
  Solid& Scale(Real factor);  // about the origin; og::Error unless finite and not zero

  // --- Measures (of the empty solid: 0; its bounding box and centroid are og::Error).
  Real Volume() const;
  Real Area() const;
  P3d Centroid() const;  // of the volume
  void GetBoundingBox(P3d& min, P3d& max) const;
  bool IsEmpty() const;
  // Every edge has two triangles that run through it in opposite directions.
  bool IsClosed() const;
  // The total genus of the pieces: V − E + F = 2·pieces − 2·genus.
  int Genus() const;
  int NumberOfPieces() const;  // connected parts of the surface (a cavity is one too)
  std::vector<Solid> Pieces() const;
  int NumberOfVertices() const;
  int NumberOfTriangles() const;
  const TriangleMesh& Mesh() const;
  // CGAL's checks: closed, manifold, bounding a volume, outward, without self-intersections.
  // Returns true, or false with the first fault in *why.
  bool IsValid(std::string* why = nullptr) const;

  // --- Drawing. Faces keep the colour of the solid they came from; SetColor paints them all.
  void SetColor(const Color& col);
  const Color& GetColor() const { return colors_.front(); }
  // The colours of the parts: a triangle of part k (Mesh( ) order) is drawn in Colors( )[k].
  const std::vector<Color>& Colors() const { return colors_; }
  const std::vector<std::uint16_t>& Parts() const;
  // Edges whose faces' normals differ by more than this are sharp: shaded with separate normals
  // and drawn by Contour (degrees, 30 by default).
  void SetCreaseAngle(Real degrees);
  Real GetCreaseAngle() const { return crease_degrees_; }
  void Shade(ShadeMode mode = SMOOTH, Reflection reflection = NOT_REFLECTING) const;
  // The sharp edges and the silhouette for the current camera; `offset` < 0: 10·DefaultOffset( ).
  void Contour(const Color& col, ThinOrThick weight, Real offset = -1) const;
  void ShadeWithContour(const Color& col, ThinOrThick weight, ShadeMode mode = SMOOTH,
                        Reflection reflection = NOT_REFLECTING) const;
  void WireFrame(const Color& col, ThinOrThick weight, Real offset = -1) const;  // every edge

 private:
  Solid(std::shared_ptr<const solids_detail::SolidData> data, std::vector<Color> colors, Real crease);
  void SetData(std::shared_ptr<const solids_detail::SolidData> data);
  Solid Combined(const Solid& other, int op) const;
  const solids_detail::DrawCache& Cache() const;

  std::shared_ptr<const solids_detail::SolidData> data_;
  std::vector<Color> colors_{Gray};
  Real crease_degrees_ = 30;
  mutable std::shared_ptr<const solids_detail::DrawCache> cache_;  // normals and edges, made when first drawn
};

inline Solid operator+(const Solid& a, const Solid& b) { return a.Union(b); }
inline Solid operator*(const Solid& a, const Solid& b) { return a.Intersection(b); }
inline Solid operator-(const Solid& a, const Solid& b) { return a.Difference(b); }

}  // namespace og
