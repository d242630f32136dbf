// ColorBands: a Gouraud-shaded piece split into the cells where its 8-bit colour is one.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "depth_list.h"
#include "vector_sink.h"

namespace og::vector {

// A piece's colour is affine inside it (Gouraud shading), so each channel written with 8 bits,
// round(255 v), is constant between the level lines 255 v = k + ½, which are parallel within the
// piece. The piece is clipped by every level line of one `primary` channel (the one that changes
// most, chosen for a whole run so that neighbouring pieces cut along the same lines), which
// leaves convex cells of one 8-bit value of it, exact; a cell is cut further by the level lines
// of another channel only while that channel's corners span more than one level (the lit colour
// of a surface is mostly one scalar times its base, so the channels change together and this is
// rare). A cell takes the primary's level and the others' at the middle of their range over its
// corners: each channel within one and a half 8-bit levels of the exact shading everywhere, the
// primary within half a level (as the rounding itself is).
// A piece of more than three corners is fanned from its first corner (the fan's inner edges
// cancel where the cells are merged again, see FragmentMerge).
//
// Cells come out counter-clockwise on the page whatever way the piece winds, so that the cells
// of one colour from many pieces can be merged. Points where a level line cuts an edge are
// computed from the edge's ends in one order, so that the pieces on either side of the edge
// agree on them to the bit.
class ColorBands {
 public:
  struct Cell {
    std::uint32_t rgb;  // 0xrrggbb
    PointRange loop;    // in Points()
  };

  // Appends the cells of the piece (its corners' colours are used, its flat paint is not);
  // `primary`: 0, 1 or 2 for red, green or blue.
  void Split(const ShadedPiece& piece, int primary);
  // How many level lines of its most changing channel cross the piece (0: one 8-bit colour).
  static int Levels(const ShadedPiece& piece);
  // The channel whose 8-bit levels span most over the pieces' corners.
  static int Primary(std::span<const ShadedPiece> pieces);
  const std::vector<PixelPoint>& Points() const { return points_; }
  const std::vector<Cell>& Cells() const { return cells_; }
  // Forgets every cell (keeps the memory).
  void Clear();

  // The colour of an 8-bit value as the sinks write it back (Hex rounds it to itself).
  static Color ColorOf(std::uint32_t rgb);

 private:
  struct Vertex {
    Real x, y;
    std::array<Real, 3> level;  // 255 × the channel
  };
  using Polygon = std::vector<Vertex>;
  // Cuts `polygon` along the channels not yet `fixed` (their levels in `levels`).
  void Cut(const Polygon& polygon, unsigned fixed, std::array<int, 3> levels, int depth);
  // Cuts `polygon` by every level line of `channel` between `low` and `high`.
  void Slice(const Polygon& polygon, int channel, int low, int high, unsigned fixed, std::array<int, 3> levels, int depth);
  void Emit(const Polygon& polygon, const std::array<int, 3>& levels);

  int primary_ = 0;
  std::vector<PixelPoint> points_;
  std::vector<Cell> cells_;
  std::array<Polygon, 6> below_, above_, rest_;  // reused, one set a depth of Slice
};

}  // namespace og::vector
