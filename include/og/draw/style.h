// Style of a drawn primitive: colour (with opacity in alpha), line weight, z-buffer, offset.
#pragma once
#include "og/core/color.h"
#include "og/core/real.h"

namespace og {

// Line weights in reference pixels: 1/720 of the image height, so a picture looks the same
// at every output size.
inline constexpr Real THIN = 1.0;
inline constexpr Real MEDIUM = 2.0;
inline constexpr Real THICK = 3.0;
inline constexpr Real VERY_THICK = 4.5;

inline constexpr Real kReferenceHeight = 720;
/// How an item is drawn: colour, line weight, depth test, line style.
struct Style {
  Color color = Black;
  float weight = 1;       // line width in reference pixels
  bool zbuffer = true;    // 3D: hidden by nearer surfaces
  float offset = 0;       // 3D: moved toward the eye, in world units, so lines on surfaces show
  bool operator==(const Style&) const = default;
};

}  // namespace og
