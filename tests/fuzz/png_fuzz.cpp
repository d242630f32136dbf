// PNG files as textures read them (TextureMap::LoadFromBitmapFile through ReadPng), and the
// picture drawn on a rectangle by the CPU renderer.
#include "fuzz_tools.h"
#include "og/core/error.h"
#include "og/geo2d/poly2d.h"
#include "og/geo2d/texture_map.h"
#include "og/render/cpu_renderer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = og::fuzz::TempFile("texture.png", data, size);
  og::TextureMap texture;
  try {
    texture.LoadFromBitmapFile(path);
  } catch (const og::Error&) {
    return 0;
  }
  og::Frame frame;
  frame.AddImage(texture.Width(), texture.Height(), texture.Pixels(), -1, 1, -1, 1);
  static og::CpuRenderer cpu;
  const og::Image image = cpu.Render(frame, 48, 32);
  if (image.width != 48 || image.height != 32) std::abort();
  return 0;
}
