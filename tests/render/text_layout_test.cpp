// TextLayout places glyphs where the renderers draw them: every inked pixel of a rendered label
// lies in one of its glyph boxes, every box holds ink, and the boxes follow size and alignment.
#include "og/render/text_layout.h"

#include <gtest/gtest.h>

#include "og/render/cpu_renderer.h"

namespace og {
namespace {

constexpr int kWidth = 320, kHeight = 180;

Frame TextFrame(TextAlign align, float size) {
  Frame frame;
  frame.view.kind = View::TwoD;
  frame.view.window = {-10, 10, -5, 5};
  frame.AddText(P3d(-2, 1, 0), "Agy = 7", size, align, Style());
  frame.AddText(P3d(-6, -3, 0), "second", size, TextAlign::Left, Style());
  return frame;
}

bool InAny(const std::vector<GlyphBox>& boxes, int x, int y) {
  for (const GlyphBox& g : boxes)
    if (x + 1 > g.box.x1 && x < g.box.x2 && y + 1 > g.box.y1 && y < g.box.y2) return true;
  return false;
}

TEST(TextLayout, GlyphBoxesHoldExactlyTheInkTheRendererDraws) {
  TextLayout layout;
  CpuRenderer cpu;
  const Frame frame = TextFrame(TextAlign::Left, 24);
  const std::vector<GlyphBox> boxes = layout.Glyphs(frame, kWidth, kHeight);
  ASSERT_EQ(boxes.size(), 11u);  // "Agy=7" and "second": the blanks have no ink
  EXPECT_EQ(boxes[0].item, 0u);
  EXPECT_EQ(boxes.back().item, 1u);
  const Image image = cpu.Render(frame, kWidth, kHeight);
  std::vector<int> ink(boxes.size(), 0);
  int outside = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (image.Pixel(x, y)[0] > 200) continue;  // black text on white
      outside += !InAny(boxes, x, y);
      for (std::size_t k = 0; k < boxes.size(); ++k)
        ink[k] += x + 1 > boxes[k].box.x1 && x < boxes[k].box.x2 && y + 1 > boxes[k].box.y1 && y < boxes[k].box.y2;
    }
  EXPECT_EQ(outside, 0);
  for (std::size_t k = 0; k < boxes.size(); ++k) EXPECT_GT(ink[k], 0) << "glyph " << k;
}

TEST(TextLayout, FollowsSizeAndAlignment) {
  TextLayout layout;
  const auto width = [&](TextAlign align, float size, Real& left) {
    const auto boxes = layout.Glyphs(TextFrame(align, size), kWidth, kHeight);
    PixelBox first;
    for (const GlyphBox& g : boxes)
      if (g.item == 0) first.Add(g.box);
    left = first.x1;
    return first.Width();
  };
  Real left_l, left_c, left_r, left_big;
  const Real w = width(TextAlign::Left, 24, left_l);
  EXPECT_NEAR(width(TextAlign::Center, 24, left_c), w, 1);
  width(TextAlign::Right, 24, left_r);
  EXPECT_NEAR(left_l - left_c, w / 2, 2);
  EXPECT_NEAR(left_l - left_r, w, 3);
  EXPECT_NEAR(width(TextAlign::Left, 48, left_big), 2 * w, 4);
  // Twice the picture's height: twice the pixels (sizes are in 1/720 of the height).
  const auto tall = layout.Glyphs(TextFrame(TextAlign::Left, 24), 2 * kWidth, 2 * kHeight);
  PixelBox t;
  for (const GlyphBox& g : tall)
    if (g.item == 0) t.Add(g.box);
  EXPECT_NEAR(t.Width(), 2 * w, 4);
}

}  // namespace
}  // namespace og
