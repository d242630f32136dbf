// The rule every drawn frame keeps: its points, sizes, angles and view hold finite numbers only
// (the property test of near-degenerate constructions and the fuzz harnesses check it).
#pragma once
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

#include "og/draw/frame.h"

namespace og::test {

// "" when every number of the frame is finite, else which item holds the first one that is not.
inline std::string FirstNonFinite(const Frame& frame) {
  const auto finite2 = [](const P2d& p) { return std::isfinite(p.x) && std::isfinite(p.y); };
  const auto finite3 = [](const auto& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); };
  const auto all3 = [&](const auto& points) {
    for (const auto& p : points)
      if (!finite3(p)) return false;
    return true;
  };
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const bool ok = std::visit(
        [&](const auto& item) {
          using T = std::decay_t<decltype(item)>;
          if constexpr (std::is_same_v<T, Polyline>) return all3(item.points) && std::isfinite(item.style.weight);
          if constexpr (std::is_same_v<T, FilledPolygon>) {
            for (const auto& loop : item.loops)
              if (!all3(loop)) return false;
            return true;
          }
          if constexpr (std::is_same_v<T, CircleArc>)
            return finite2(item.center) && std::isfinite(item.radius) && std::isfinite(item.start) &&
                   std::isfinite(item.sweep) && std::isfinite(item.style.weight);
          if constexpr (std::is_same_v<T, Text>) return finite3(item.position) && std::isfinite(item.size);
          if constexpr (std::is_same_v<T, Mesh>) return all3(item.vertices) && all3(item.normals);
          if constexpr (std::is_same_v<T, PixelImage>)
            return std::isfinite(item.x1) && std::isfinite(item.x2) && std::isfinite(item.y1) && std::isfinite(item.y2);
        },
        frame.items[i]);
    if (!ok) {
      static const char* kinds[] = {"polyline", "polygon", "arc", "text", "mesh", "image"};
      return "item " + std::to_string(i) + " (a " + kinds[frame.items[i].index()] + ")";
    }
  }
  return "";
}

}  // namespace og::test
