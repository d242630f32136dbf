// The items of a frame that the vector path orders by depth, added to a DepthList as
// FramePainter::Paint3d adds them (text, pictures and items drawn on top left out).
#pragma once

#include <variant>

#include "../src/render/vector/depth_list.h"
#include "og/draw/frame.h"

namespace og::bench {

inline void AddDepthTestedItems(const Frame& frame, vector::DepthList& list) {
  for (const Primitive& item : frame.items)
    if (!std::holds_alternative<Text>(item) && !std::holds_alternative<PixelImage>(item) &&
        std::visit([](const auto& p) { return p.style.zbuffer; }, item))
      list.Add(item);
}

}  // namespace og::bench
