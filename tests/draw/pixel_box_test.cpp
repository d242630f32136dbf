// PixelBox: an item's box in a picture's pixels, against the view's own projection; and the
// essential items a frame records between Essential( true ) and Essential( false ).
#include <gtest/gtest.h>

#include <cmath>

#include "og/draw/pixel_box.h"

namespace og {
namespace {

Frame TwoDFrame() {
  Frame frame;
  frame.view.kind = View::TwoD;
  frame.view.window = {-10, 10, -5, 5};
  return frame;
}

TEST(PixelBox, OfASegmentIsItsProjectedEndsWithHalfTheLineWidth) {
  Frame frame = TwoDFrame();
  Style style;
  style.weight = 4;  // reference pixels: 2 pixels at 360 rows
  frame.AddSegment(P3d(-5, -2, 0), P3d(5, 3, 0), style);
  const PixelBox b = PixelBoxOf(frame.items[0], frame.view, 640, 360);
  const P3d p = frame.view.ToPixel(P3d(-5, -2, 0), 640, 360), q = frame.view.ToPixel(P3d(5, 3, 0), 640, 360);
  EXPECT_NEAR(b.x1, p.x - 1, 1e-9);
  EXPECT_NEAR(b.x2, q.x + 1, 1e-9);
  EXPECT_NEAR(b.y1, q.y - 1, 1e-9);  // y grows downward
  EXPECT_NEAR(b.y2, p.y + 1, 1e-9);
}

TEST(PixelBox, OfAnArcReachesItsExtremesOnly) {
  Frame frame = TwoDFrame();
  Style style;
  style.weight = 0;
  frame.AddArc(P2d(0, 0), 4, 0, PI / 2, false, style);  // the quarter from (4, 0) to (0, 4)
  const PixelBox b = PixelBoxOf(frame.items[0], frame.view, 640, 360);
  const P3d east = frame.view.ToPixel(P3d(4, 0, 0), 640, 360), north = frame.view.ToPixel(P3d(0, 4, 0), 640, 360);
  EXPECT_NEAR(b.x1, north.x, 1e-9);
  EXPECT_NEAR(b.x2, east.x, 1e-9);
  EXPECT_NEAR(b.y1, north.y, 1e-9);
  EXPECT_NEAR(b.y2, east.y, 1e-9);
}

TEST(PixelBox, LeavesOutPointsBehindThePerspectiveEye) {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.view.camera.eye = P3d(10, 0, 0);
  frame.view.camera.target = P3d(0, 0, 0);
  frame.AddSegment(P3d(0, 1, 1), P3d(20, 5, 5), Style());  // its far end lies behind the eye
  const PixelBox b = PixelBoxOf(frame.items[0], frame.view, 400, 300);
  const P3d p = frame.view.ToPixel(P3d(0, 1, 1), 400, 300);
  EXPECT_NEAR(b.x1, p.x - 0.5 * 300 / 720.0, 1e-9);
  EXPECT_NEAR(b.x2, p.x + 0.5 * 300 / 720.0, 1e-9);
}

TEST(PixelBox, ClipsToThePictureAndTellsWhetherItLiesInside) {
  PixelBox b;
  EXPECT_TRUE(b.Empty());
  EXPECT_TRUE(b.InsidePicture(10, 10, 0));
  b.Add(-3, 2);
  b.Add(8, 12, 1);
  EXPECT_DOUBLE_EQ(b.x1, -3);
  EXPECT_DOUBLE_EQ(b.y2, 13);
  EXPECT_FALSE(b.InsidePicture(10, 10, 2.9));
  EXPECT_TRUE(b.InsidePicture(10, 10, 3));
  const PixelBox c = b.Clipped(10, 10);
  EXPECT_DOUBLE_EQ(c.x1, 0);
  EXPECT_DOUBLE_EQ(c.x2, 9);
  EXPECT_DOUBLE_EQ(c.y2, 10);
}

TEST(Frame, RecordsTheItemsDrawnWhileEssentialIsOn) {
  Frame frame = TwoDFrame();
  frame.AddSegment(P3d(0, 0, 0), P3d(1, 0, 0), Style());
  EXPECT_FALSE(frame.HasEssential());
  frame.SetEssential(true);
  frame.AddSegment(P3d(0, 0, 0), P3d(2, 0, 0), Style());
  EXPECT_TRUE(frame.IsEssential(1));  // known while the block is still open
  frame.AddSegment(P3d(0, 0, 0), P3d(3, 0, 0), Style());
  frame.SetEssential(false);
  frame.AddSegment(P3d(0, 0, 0), P3d(4, 0, 0), Style());
  frame.SetEssential(true);
  frame.SetEssential(true);  // nested calls do not start a second block
  frame.AddSegment(P3d(0, 0, 0), P3d(5, 0, 0), Style());
  frame.EndRecording();  // closes what Draw left open
  const bool expected[] = {false, true, true, false, true};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(frame.IsEssential(i), expected[i]) << i;
  EXPECT_FALSE(frame.IsEssential(5));
  EXPECT_TRUE(frame.HasEssential());
  frame.Clear();
  EXPECT_FALSE(frame.HasEssential());
  frame.AddSegment(P3d(0, 0, 0), P3d(1, 0, 0), Style());
  EXPECT_FALSE(frame.IsEssential(0));
}

}  // namespace
}  // namespace og
