// SceneRunner on a scene made here, whose phases count their calls: frame K is drawn as a run
// through all frames draws it, a frame is never drawn twice, and the image size reaches Draw.
#include <gtest/gtest.h>

#include "og/app/scene_runner.h"
#include "og/app/scene_state.h"
#include "og/core/error.h"

namespace og {
namespace {

struct Calls {
  int init = 0, draw = 0, animate = 0;
  int pulse = 0;         // state that Draw changes, like a PulsingReal
  bool reads_size = false;
};
Calls calls;

SceneInfo CountingScene() {
  SceneInfo info;
  info.name = "counting";
  info.frames = 10;
  info.init = [] {
    ++calls.init;
    calls.pulse = 0;
  };
  info.draw = [] {
    ++calls.draw;
    ++calls.pulse;
    Frame& frame = CurrentFrame();
    if (calls.reads_size) frame.uses_size = true;
    frame.AddText(P3d(0, 0, 0), std::to_string(calls.pulse) + " " + std::to_string(frame.width), 16, TextAlign::Left,
                  Style());
  };
  info.animate = [] { ++calls.animate; };
  info.projection = [] {};
  return info;
}

const std::string& Label(const Frame& frame) { return std::get<Text>(frame.items.at(0)).text; }

TEST(SceneRunner, DrawsEveryFrameOnTheWayToFrameK) {
  calls = Calls();
  SceneRunner runner(CountingScene());
  EXPECT_EQ(Label(runner.DrawFrame(5)), "5 1280");  // Draw ran five times, as in the window
  EXPECT_EQ(calls.init, 1);
  EXPECT_EQ(calls.draw, 5);
  EXPECT_EQ(calls.animate, 4);
  EXPECT_EQ(runner.FrameNum(), 5);
}

TEST(SceneRunner, ReturnsAFrameDrawnAlreadyWithoutDrawingItAgain) {
  calls = Calls();
  SceneRunner runner(CountingScene());
  runner.DrawFrame(3);
  EXPECT_EQ(Label(runner.DrawFrame(3)), "3 1280");
  EXPECT_EQ(calls.draw, 3);
  EXPECT_EQ(Label(runner.DrawFrame(4)), "4 1280");  // the next frame: one Animate, one Draw
  EXPECT_EQ(calls.draw, 4);
  EXPECT_EQ(calls.animate, 3);
}

TEST(SceneRunner, GoesBackToAnEarlierFrameByRunningAgainFromTheStart) {
  calls = Calls();
  SceneRunner runner(CountingScene());
  runner.DrawFrame(6);
  EXPECT_EQ(Label(runner.DrawFrame(2)), "2 1280");
  EXPECT_EQ(calls.init, 2);
  EXPECT_EQ(calls.draw, 8);
}

TEST(SceneRunner, FramesAreDrawnForTheImageSize) {
  calls = Calls();
  SceneRunner runner(CountingScene());
  runner.SetImageSize(640, 480);
  const Frame& frame = runner.DrawFrame(2);
  EXPECT_EQ(frame.width, 640);
  EXPECT_EQ(frame.height, 480);
  EXPECT_FALSE(frame.uses_size);
  // A frame that does not depend on the size is the same at another one: not drawn again.
  runner.SetImageSize(320, 240);
  EXPECT_EQ(runner.DrawFrame(2).width, 320);
  EXPECT_EQ(calls.draw, 2);
  EXPECT_THROW(runner.SetImageSize(0, 240), Error);
}

TEST(SceneRunner, AFrameThatReadTheSizeIsDrawnAgainForAnotherSize) {
  calls = Calls();
  calls.reads_size = true;
  SceneRunner runner(CountingScene());
  runner.SetImageSize(640, 480);
  EXPECT_EQ(Label(runner.DrawFrame(3)), "3 640");
  runner.SetImageSize(320, 240);
  // Drawing frame 3 once more would pulse a fourth time: the scene runs again from the start.
  EXPECT_EQ(Label(runner.DrawFrame(3)), "3 320");
  EXPECT_EQ(calls.init, 2);
  EXPECT_EQ(calls.draw, 6);
}

}  // namespace
}  // namespace og
