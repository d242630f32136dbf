/// HiddenLines: the classic line drawing of descriptive geometry — for polyhedra, triangle meshes,
/// planar polygons and the silhouettes of surfaces, the visible and the invisible parts of every
/// edge, computed exactly for one view (a perspective or orthographic camera, or any parallel
/// projection, oblique ones included).
///
/// Every edge is cut where its image crosses the image of a contour (silhouette or border) that
/// lies in front of it, or where it pierces a face; on each piece the quantitative invisibility
/// (the number of front faces between it and the eye) is constant and is found at its midpoint.
/// Visible parts are drawn solid, hidden parts dashed or left out — as polylines of the frame, so
/// every renderer and file format carries them.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "og/core/color.h"
#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/draw/view.h"
#include "og/geo2d/fill.h"

namespace og {

class O3d;
class ParamSurface;

enum HiddenMode { HIDDEN_DASHED, HIDDEN_OMITTED };

class HiddenLines {
 public:
  /// One visible or hidden stretch of a line: from a to b (in space), with its invisibility.
  struct Piece {
    int line = 0;          // the index of the line (in the order the objects' lines were found)
    P3d a, b;
    int invisibility = 0;  // 0: visible
  };

  // Forgets every object (the view stays).
  HiddenLines& Clear();

  // Content. Each call adds one object; its faces hide, its lines are drawn in `col`, `weight`.
  // A polyhedron: faces convex or not (planar), counter-clockwise from outside; drawn are its
  // borders, the edges sharper than `crease_degrees` and the silhouette edges of the view.
  HiddenLines& Add(const O3d& solid, const Color& col, ThinOrThick weight, Real crease_degrees = 30);
  // A closed or open triangle mesh (three indices a triangle), drawn like a polyhedron.
  HiddenLines& Add(const std::vector<P3d>& vertices, const std::vector<std::uint32_t>& triangles, const Color& col,
                   ThinOrThick weight, Real crease_degrees = 30);
  // A planar polygon (both sides hide); its border is drawn.
  HiddenLines& AddPolygon(const std::vector<P3d>& loop, const Color& col, ThinOrThick weight);
  // A surface: its n1 × n2 grid hides, its silhouette for the view and (with border) its border
  // curves that are not seams are drawn; n1, n2 = 0 take 120 × 60.
  HiddenLines& Add(ParamSurface& surface, const Color& col, ThinOrThick weight, int n1 = 0, int n2 = 0, bool border = true);
  // A line that hides nothing but is drawn with its visibility (a section curve, an axis).
  HiddenLines& AddLine(const std::vector<P3d>& points, const Color& col, ThinOrThick weight, bool closed = false);

  // Draws the union of the closed polyhedra: the parts of their edges inside another of them are
  // left out (they are no edges of the union), as the drawing of a penetration wants.
  HiddenLines& SetUnion(bool on) { union_ = on; computed_ = false; return *this; }

  // The visibility for a camera (the current frame's when none is given), or for the parallel
  // projection along `direction` (toward the scene) onto the plane spanned by `right` and `up`
  // (oblique when direction is not normal to them); og::Error when the direction is parallel to
  // the image plane, or when an object reaches behind the eye of a perspective.
  const std::vector<Piece>& Compute();
  const std::vector<Piece>& Compute(const Camera& camera);
  const std::vector<Piece>& Compute(const V3d& direction, const V3d& right, const V3d& up);
  const std::vector<Piece>& Pieces() const { return pieces_; }

  // Draws the last computation (Compute( ) for the current view first when there was none since
  // the content changed) into the current frame, in space, without the depth test (the
  // visibility is decided): hidden parts dashed in the line's colour and `hidden_weight`, or
  // left out. Dashes and gaps in reference pixels.
  void Draw(HiddenMode mode = HIDDEN_DASHED, ThinOrThick hidden_weight = THIN, Real dash = 7, Real gap = 4);
  // The same through a map of space into the plane (a Monge view, an axonometry): the 2D frame
  // gets the mapped pieces, dashes measured in the plane's reference pixels.
  void Draw(const std::function<P2d(const P3d&)>& map, HiddenMode mode = HIDDEN_DASHED,
            ThinOrThick hidden_weight = THIN, Real dash = 7, Real gap = 4) const;

  // Statistics of the last computation, for tests and benchmarks.
  std::size_t NumberOfSegments() const { return segment_count_; }
  std::size_t NumberOfOccluders() const { return occluder_count_; }

  HiddenLines();
  ~HiddenLines();
  HiddenLines(const HiddenLines&);
  HiddenLines& operator=(const HiddenLines&);

  struct Object;  // what Add recorded (internal)
  struct Line;
  struct Projector;

 private:
  const std::vector<Piece>& Run(const Projector& projector, const Camera& camera);
  std::vector<Object> objects_;
  std::vector<Line> lines_;
  std::vector<Piece> pieces_;
  bool computed_ = false;
  bool union_ = false;
  std::size_t segment_count_ = 0, occluder_count_ = 0;
};

}  // namespace og
