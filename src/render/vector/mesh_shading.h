// MeshShading: the vertex data of a free-form Gouraud-shaded triangle mesh (shading type 4 of PDF
// and PostScript LanguageLevel 3), made of the shaded pieces of smooth surfaces.
#pragma once
#include <span>
#include <string>

#include "vector_sink.h"

namespace og::vector {

// Each piece is fanned into triangles from its first corner, every triangle three vertices of its
// own (flag 0): flag (8 bits), x and y (16 bits each, big-endian, over the Decode ranges below)
// and r, g, b (8 bits each). The ranges are the pieces' bounding box, so that a coordinate is
// within 1/130000 of the box of its exact value (0.02 pixels across 3000).
struct MeshShading {
  // BitsPerCoordinate 16, BitsPerComponent 8, BitsPerFlag 8, DeviceRGB.
  static constexpr int kVertexBytes = 1 + 2 + 2 + 3;

  // Encodes the pieces; `paper`, when given, is what translucent colours are blended with.
  // `grow` > 0: each triangle reaches that many pixels further out from its centre (at most),
  // its colours extrapolated along (the same linear shading on a larger triangle), so that
  // neighbours overlap instead of leaving the gaps some viewers leave between them; for a
  // shading painted under a clip of the pieces' outline, where the overlap does not show.
  MeshShading(std::span<const ShadedPiece> pieces, const Color* paper = nullptr, Real grow = 0);

  Real x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // the Decode array's ranges of x and y
  std::string data;
  std::size_t triangles = 0;
};

}  // namespace og::vector
