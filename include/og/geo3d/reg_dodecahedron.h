/// RegDodecahedron: the regular dodecahedron centred at the origin (handbook 3.2, "dodecahedron.h").
#pragma once
#include "og/geo3d/o3d.h"

namespace og {

class RegDodecahedron : public O3d {
 public:
  // Edge length `side`; two faces are parallel to z = 0. Throws og::Error unless side > 0.
  RegDodecahedron& Def(const Color& col, Real side);
};

}  // namespace og
