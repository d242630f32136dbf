// Text as scenes give it — PrintString (with $gamma$ markup and control characters), WriteNice
// at any size, and raw frame text with invalid UTF-8 and zero bytes — through every writer:
// SVG, PDF and EPS, the CPU renderer (the glyph atlas OpenGL shares) and the frame's JSON.
#include <fuzzer/FuzzedDataProvider.h>

#include "fuzz_tools.h"
#include "og/app/frame_json.h"
#include "og/core/error.h"
#include "og/geo2d/drawing2d.h"
#include "og/render/cpu_renderer.h"
#include "og/render/vector_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const int mode = in.ConsumeIntegralInRange(0, 2);
  const double x = in.ConsumeFloatingPointInRange<double>(-20, 20), y = in.ConsumeFloatingPointInRange<double>(-20, 20);
  const double text_size = in.ConsumeFloatingPointInRange<double>(-100, 1000);
  const std::string text = in.ConsumeRemainingBytesAsString();
  og::Frame frame;
  frame.view.kind = og::View::TwoD;
  {
    og::ScopedFrame scope(frame);
    switch (mode) {
      case 0: og::PrintString(og::Black, x, y, "%s", text.c_str()); break;
      case 1: og::WriteNice(og::Blue, text.c_str(), x, y, 0, text_size); break;
      default: frame.AddText(og::P3d(x, y, 0), text, static_cast<float>(text_size), og::TextAlign::Center, og::Style()); break;
    }
  }
  try {
    og::WriteVector(frame, 160, 120, og::VectorFormat::Svg, og::fuzz::TempFile("text.svg", nullptr, 0));
    og::WriteVector(frame, 160, 120, og::VectorFormat::Pdf, og::fuzz::TempFile("text.pdf", nullptr, 0));
    og::WriteVector(frame, 160, 120, og::VectorFormat::Eps, og::fuzz::TempFile("text.eps", nullptr, 0));
    static og::CpuRenderer cpu;
    cpu.Render(frame, 160, 120);
    og::FrameToJson(frame);
  } catch (const og::Error&) {
  }
  return 0;
}
