// The bytes a scene worker hands over as a frame: any bytes decode to a frame or an og::Error,
// and a decoded frame encodes to the same bytes again.
#include <cstring>

#include "og/core/error.h"
#include "og/draw/frame_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  og::Frame frame;
  og::ByteReader in(data, size);
  try {
    og::DecodeFrame(in, frame);
  } catch (const og::Error&) {
    return 0;
  }
  std::vector<std::uint8_t> again;
  og::ByteWriter out(again);
  og::EncodeFrame(frame, out);
  // Padding bytes before arrays are not read back, so compare by decoding once more.
  og::Frame second;
  og::ByteReader in2(again.data(), again.size());
  og::DecodeFrame(in2, second);
  std::vector<std::uint8_t> third;
  og::ByteWriter out3(third);
  og::EncodeFrame(second, out3);
  if (third != again) std::abort();
  return 0;
}
