// The two raster renderers behind one face, for the tests typed over both: OpenGL (headless, on
// Mesa) and the CPU rasteriser that follows its rules. A test names its size once:
//   using Targets = RendererTargets<kWidth, kHeight>;
//   TYPED_TEST_SUITE(MyTest, Targets, TargetNames);
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "og/render/cpu_renderer.h"
#include "og/render/headless_gl.h"
#include "og/render/image.h"

namespace og {

template <int Width, int Height>
struct GlTarget {
  static constexpr const char* kName = "Gl";
  HeadlessGl gl{Width, Height};
  Image Render(const Frame& frame) { return gl.Render(frame); }
  void Draw(const Frame& frame) { gl.Draw(frame); }
  void Resize(int width, int height) { gl.Resize(width, height); }
};

template <int Width, int Height>
struct CpuTarget {
  static constexpr const char* kName = "Cpu";
  CpuRenderer cpu;
  int width = Width, height = Height;
  Image Render(const Frame& frame) { return cpu.Render(frame, width, height); }
  void Draw(const Frame& frame) { Render(frame); }
  void Resize(int w, int h) {
    width = w;
    height = h;
  }
};

template <int Width, int Height>
using RendererTargets = ::testing::Types<GlTarget<Width, Height>, CpuTarget<Width, Height>>;

// The typed tests' names end in /Gl and /Cpu.
class TargetNames {
 public:
  template <class T>
  static std::string GetName(int) {
    return T::kName;
  }
};

}  // namespace og
