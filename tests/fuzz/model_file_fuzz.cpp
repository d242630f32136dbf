// Model files through Cad3Data::ReadNewMember (the limits, assimp, the welding) and its shading:
// the first byte chooses the format (OBJ, STL, PLY, OFF), the rest is the file.
#include "fuzz_tools.h"
#include "og/core/error.h"
#include "og/geo3d/cad3_data.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kFormats[] = {"obj", "stl", "ply", "off"};
  const std::string path = og::fuzz::TempFile(std::string("model.") + kFormats[data[0] % 4], data + 1, size - 1);
  og::Frame frame;
  og::ScopedFrame scope(frame);
  try {
    og::Cad3Data models;
    models.ReadNewMember(path);
    models.Shade();
    models.Contour(og::Black, og::THIN);
  } catch (const og::Error&) {
    return 0;
  }
  og::fuzz::RequireFinite(frame, "a model");
  return 0;
}
