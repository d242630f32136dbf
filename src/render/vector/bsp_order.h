// BspOrder: the visibility order of a DepthList's shapes: a topological sort, then a binary space
// partition for what it cannot order.
#pragma once
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "depth_list.h"

namespace og::vector {

// Lists of successors of the nodes 0 … n − 1 of a graph, all in one array (compressed rows):
// large frames have a list for every shape, and a vector each cost more than the constraints.
struct Adjacency {
  std::vector<std::uint32_t> start;  // node i's successors are to[start[i] … start[i + 1])
  std::vector<std::uint32_t> to;
  // From the edges (from, to) of n nodes, each list in the order of the edges.
  void Build(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges);
  std::size_t size() const { return start.empty() ? 0 : start.size() - 1; }
  std::span<const std::uint32_t> operator[](std::size_t i) const {
    return std::span(to).subspan(start[i], start[i + 1] - start[i]);
  }
};

// Orders projected shapes back to front exactly, splitting those that no order can paint right
// (triangles piercing each other, cyclic overlaps).
//
// Everything happens in pixel/depth space (x, y in pixels, z the depth after the perspective
// divide). The projective map keeps planes planar, and it turns every view ray into a line
// parallel to the z axis with the eye at z → −∞, for perspective and orthographic views alike;
// so of two half-spaces of a plane a·x + b·y + c·z + d = 0 the far one is the side c points to,
// and nothing on one side of a plane with c = 0 can hide anything on the other.
//
// Two stages. A BSP tree alone cuts a smooth closed surface into about twice its triangles (the
// planes of its saddle-shaped parts cross it everywhere), although from most viewpoints the
// triangles of a surface have an order without any cut. So first every pair of shapes that
// overlap on screen (found through a grid of their boxes; overlap decided exactly, by separating
// axes, for convex outlines) gets the constraint "the one behind first": apart in depth, or one
// wholly in front of the other's plane, or in the same plane (drawing order); pairs that pierce
// each other conflict (a constraint both ways). The strongly connected components of these
// constraints (Tarjan's) are painted in topological order (Kahn's, farthest mean depth first among
// the free ones): a single shape as it is, the shapes of a cycle or a conflict in the order of a
// BSP tree over them alone, which is exact for any set. A piece of a cut shape lies where the
// shape lies, so the constraints between the components hold for the pieces too.
//
// The BSP tree: planar filled shapes (triangles, polygons, discs) are the splitters: each node
// takes the plane of one of them, cuts the shapes that straddle it, and is painted far side,
// shapes in the plane (in drawing order: coplanar shapes stay stable), near side. Segments and
// non-planar polygons never split anything; they are cut by the planes they cross and end in
// leaves, painted by mean depth. A split piece keeps its parent's paint (colour, shade, seam),
// so no new edges show.
//
// Splitting planes: a few candidates, scored on a sample of the cell by the shapes they would cut.
// Tangent planes of a convex patch cut nothing but leave everything on one side, which makes a
// chain of nodes whose cost grows with the square of the patch; large cells therefore also try
// a plane through the median of the sample parallel to the view rays, scored by cuts and balance,
// which halves the cell. Order across such a plane does not matter, so the two sides' orders are
// merged by mean depth (each side's own order kept): painted one side after the other, hidden
// shapes of the second side would show along the cut through their antialiased edges and seams.
//
// Segments are moved toward the eye by a small depth (about a step of a 16-bit depth buffer) before
// they are placed, as a depth buffer's finite resolution does: a curve drawn on a surface without an
// offset (its chords and the surface's triangles each a little inside the true surface) then
// shows whole, as in OpenGL, instead of in dashes. And as the renderers push their triangles back
// by glPolygonOffset( reach, 0 ) (FrameBatches::polygon_offset), a segment is placed against a
// filled shape's plane moved back by `reach` pixels' worth of that plane's depth slope: a thick
// line on a steep face, or a contour on the faces beside a silhouette, is in front of them.
class BspOrder {
 public:
  // `loops` and `points` are the DepthList's: the pieces of split shapes are appended to them.
  // `paints` tells segments (strokes) from areas. `image_size` (the larger side in pixels) sets
  // the scale of the tolerances.
  BspOrder(std::vector<PointRange>& loops, std::vector<PixelPoint>& points, std::span<const PathPaint> paints,
           Real image_size);
  // Segments are placed against the planes of the filled shapes moved back by this many pixels'
  // worth of their depth slope (LineReach), as the renderers' glPolygonOffset( reach, 0 ) moves
  // their triangles: a line on a steep face is in front of it over its whole width.
  void SetLineReach(Real pixels) { line_reach_ = pixels; }

  // The shapes (in drawing order) back to front, those that straddle a splitting plane replaced
  // by their pieces.
  std::vector<DepthShape> Order(const std::vector<DepthShape>& shapes);

 private:
  // a·x + b·y + c·z + d, with z the raw depth (c includes the depth scale); distances are in
  // pixel-like units: (a, b, c / depth scale) is a unit vector.
  struct Plane {
    Real a = 0, b = 0, c = 0, d = 0;
    Real At(const PixelPoint& p) const { return a * p.x + b * p.y + c * p.z + d; }
  };
  static constexpr std::uint32_t kNoPlane = 0xffffffff;
  struct Piece {
    DepthShape shape;
    std::uint32_t plane;  // of its own, shared with its pieces; kNoPlane for non-splitters
  };
  enum Side { Coplanar, Positive, Negative, Straddles };
  // A cell's splitting plane; `splitter` is kNoPlane for a plane along the view rays.
  struct Choice {
    Plane plane;
    std::uint32_t id = kNoPlane;
  };

  // False when all shapes lie at one depth.
  bool FindDepthScale(const std::vector<DepthShape>& shapes);
  void MoveSegmentsForward(const std::vector<DepthShape>& shapes);
  std::uint32_t MakePlane(const DepthShape& shape);
  bool IsArea(const DepthShape& s) const { return paints_[s.paint].op != PathPaint::Stroke; }
  // A filled shape's plane as segments see it: moved back by the line reach times its depth slope.
  Plane ForSegments(const Plane& plane) const;
  // How far (in raw depth) that moves the plane of `id`; 0 for shapes without a plane.
  Real SegmentShift(std::uint32_t id) const;

  // Paints the shapes: those that overlap on screen get "the one behind first", the strongly
  // connected components of these constraints are painted in topological order, each cycle
  // ordered by the BSP tree.
  void Sort(std::vector<std::uint32_t> ids);
  // after[i]: the shapes (indices into ids) to paint after shape i. False when the shapes pile up
  // so that the pairs would be too many (the BSP tree then orders them all).
  bool OverlapConstraints(const std::vector<std::uint32_t>& ids, Adjacency& after);
  // Paints the strongly connected components in topological order, farthest first among the free.
  void PaintComponents(const std::vector<std::uint32_t>& ids, const Adjacency& after,
                       const std::vector<std::uint32_t>& component, std::uint32_t components);
  // Paints the shapes in the order of a BSP tree over them.
  void Partitioned(std::vector<std::uint32_t> ids);
  struct Box {
    Real x0, y0, x1, y1;  // on screen, strokes widened by half their width and a pixel
    Real z0, z1;          // depth range
    bool convex;          // one convex loop (or a segment): overlap is tested exactly
  };
  Box BoxOf(std::uint32_t id) const;
  enum Relation { Unrelated, FirstBehind, SecondBehind, Conflict };
  Relation Relate(std::uint32_t a, std::uint32_t b, const Box& box_a, const Box& box_b);
  Relation RelateSegments(std::uint32_t a, std::uint32_t b) const;
  bool Overlap(std::uint32_t a, std::uint32_t b, Real margin) const;
  // Where `id` lies relative to the plane of `by`: -1 wholly behind, 1 wholly in front, 0 in it,
  // 2 across or undecided.
  int SideOf(std::uint32_t id, std::uint32_t by);

  // One cell: its pieces are emitted at once (a leaf) or partitioned into sub-cells on `stack_`.
  void Partition(std::vector<std::uint32_t> ids);
  void EmitLeaf(std::vector<std::uint32_t>& ids);
  bool ChoosePlane(const std::vector<std::uint32_t>& ids, Choice& choice);
  bool Separates(const std::vector<std::uint32_t>& ids, const Plane& plane);
  Choice FirstSplitter(const std::vector<std::uint32_t>& ids) const;
  Real Score(const std::vector<std::uint32_t>& sample, const Plane& plane, std::uint32_t plane_id, bool balance);
  Side Classify(std::uint32_t id, const Plane& plane, std::uint32_t plane_id);
  // Cuts piece `id` by the plane it was last classified against (distances in dist_); the
  // pieces, or kNoPlane for one that would be empty.
  void Split(std::uint32_t id, std::uint32_t& positive, std::uint32_t& negative);
  std::uint32_t AddPiece(const Piece& parent, const std::vector<std::vector<PixelPoint>>& loops);

  std::vector<PointRange>& loops_;
  std::vector<PixelPoint>& points_;
  std::span<const PathPaint> paints_;
  Real image_size_;
  Real line_reach_ = 0;
  Real depth_scale_ = 1;
  Real epsilon_ = 0, graze_ = 0;
  std::size_t max_pieces_ = 0;
  std::vector<Plane> planes_;
  std::vector<Piece> pieces_;
  std::vector<DepthShape> out_;
  // What is still to do, the top of the stack next: order a cell; paint pieces as they are;
  // note where the output of a cell begins; merge the outputs of the two sides of a plane along
  // the view rays (which begin at marks `first` and `second` and run to the end of out_).
  struct Task {
    enum Kind { Cell, Emit, Mark, Merge } kind;
    std::vector<std::uint32_t> ids;
    std::size_t first = 0, second = 0;  // Mark: the mark to set; Merge: the two marks
  };
  void MergeSides(std::size_t begin, std::size_t middle);
  std::vector<Task> stack_;
  std::vector<std::size_t> marks_;
  std::vector<DepthShape> merged_;
  std::vector<Real> dist_;  // distances of the points of the piece last classified
  std::vector<std::vector<PixelPoint>> positive_loops_, negative_loops_;
};

}  // namespace og::vector
