// Frames per second of the animation and kinematics scenes (handbook 2.2, 2.3) headless at
// 1280×720: each iteration is one animation step, the frame built (Projection::Def + Draw) and
// drawn by OpenGL with the read-back of its pixels — what `og render --format mp4` does for each
// frame before ffmpeg. Results: bench/README.md.
#include <benchmark/benchmark.h>

#include "gallery_scene.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/render/headless_gl.h"

namespace og {
namespace {

HeadlessGl& Gl() {
  static HeadlessGl* gl = new HeadlessGl(1280, 720);  // kept for the whole run, as og render does
  return *gl;
}

// read_back: the pixels come back to the program (headless output, video); otherwise the frame is
// only drawn and finished, as in the window.
void SceneFrames(benchmark::State& state, const char* name, bool read_back) {
  SceneRunner runner(bench::GalleryScene(name));
  runner.Start();
  Gl().Render(runner.Draw());  // warm up: shaders, glyph atlas, textures
  std::size_t primitives = 0;
  for (auto _ : state) {
    runner.Advance();
    const Frame& frame = runner.Draw();
    primitives = frame.Size();
    if (read_back) {
      benchmark::DoNotOptimize(Gl().Render(frame).rgba.data());
    } else {
      Gl().Draw(frame);
      Gl().Finish();
    }
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["primitives"] = static_cast<double>(primitives);
}

void BM_SceneFrames(benchmark::State& state, const char* name) { SceneFrames(state, name, true); }
void BM_SceneFramesDrawOnly(benchmark::State& state, const char* name) { SceneFrames(state, name, false); }

#define OG_SCENE_BENCH(name)                                                                                       \
  BENCHMARK_CAPTURE(BM_SceneFrames, name, #name)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200); \
  BENCHMARK_CAPTURE(BM_SceneFramesDrawOnly, name, #name)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(200)

OG_SCENE_BENCH(fourbar);
OG_SCENE_BENCH(wavefront);
OG_SCENE_BENCH(rolling_snail);
OG_SCENE_BENCH(cats_and_dog1);
OG_SCENE_BENCH(cats_and_dog2);
OG_SCENE_BENCH(rabbit_and_dogs);
OG_SCENE_BENCH(comets_fate);
OG_SCENE_BENCH(window);
OG_SCENE_BENCH(perspectograph);
OG_SCENE_BENCH(pulley_block1);
OG_SCENE_BENCH(pulley_block2);
OG_SCENE_BENCH(maltesian_gear);
OG_SCENE_BENCH(kinematic_map1);
OG_SCENE_BENCH(kinematic_map2);

}  // namespace
}  // namespace og
