// FrameCodec: a frame as bytes and back, for handing frames between processes (a scene worker
// writes its frames into shared memory, og reads them). Native byte order: both ends are the same
// program. Reading checks every count against the bytes there are, so damaged bytes give an
// og::Error, never a read out of bounds.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "og/draw/frame.h"

namespace og {

/// Appends values to memory given (which must be large enough: count first with a writer that
/// has none), to a growing byte vector, or only counts them.
class ByteWriter {
 public:
  ByteWriter() = default;  // counts only
  explicit ByteWriter(std::uint8_t* out) : out_(out) {}
  explicit ByteWriter(std::vector<std::uint8_t>& out) : vector_(&out) {}

  void PutBytes(const void* data, std::size_t size);
  template <class T>
  void Put(T value) {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    PutBytes(&value, sizeof value);
  }
  void PutString(const std::string& s);
  void Align(std::size_t alignment);  // zero bytes up to the next multiple of `alignment`
  std::size_t Size() const { return size_; }

 private:
  std::uint8_t* out_ = nullptr;
  std::vector<std::uint8_t>* vector_ = nullptr;
  std::size_t size_ = 0;
};
/// Reads what ByteWriter wrote, checking every count against the bytes there are.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  // `count` items of `item_size` bytes at the next multiple of `alignment`; og::Error when the
  // bytes end before them.
  const std::uint8_t* Take(std::size_t count, std::size_t item_size, std::size_t alignment = 1);
  template <class T>
  T Get() {
    static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
    T value;
    std::memcpy(&value, Take(1, sizeof value), sizeof value);
    return value;
  }
  bool GetBool();  // 0 or 1, og::Error otherwise
  std::string GetString(std::size_t max_size);
  std::size_t Left() const { return size_ - at_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, at_ = 0;
};

void WriteView(ByteWriter& out, const View& view);
View ReadView(ByteReader& in);  // og::Error for a kind that does not exist

// The bytes of the whole frame: its view, background, number and light and every item.
void EncodeFrame(const Frame& frame, ByteWriter& out);
std::size_t EncodedSize(const Frame& frame);
// Replaces what `frame` holds with the frame in `in`, reusing its point storage. Throws og::Error
// ("malformed frame: …") for bytes that are not a frame, leaving `frame` cleared.
void DecodeFrame(ByteReader& in, Frame& frame);

}  // namespace og
