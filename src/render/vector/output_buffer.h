// OutputBuffer: the text of a vector file as it is produced, with fast fixed-point number output.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

#include "../frontend/byte_sink.h"
#include "og/core/real.h"

namespace og::vector {

// Given a ByteSink, the buffer hands it its bytes whenever about 128 KiB have gathered and then
// reuses the same memory: files are written in large pieces (never a system call a primitive),
// and the memory stays small and in the cache. Building a whole file in one growing string was
// measured to cost more than producing it, mostly for the page faults of fresh memory. Without
// a ByteSink the buffer keeps everything (for small parts that are assembled later).
//
// Numbers are printed by integer arithmetic with a fixed number of decimals and trailing zeros
// dropped: several times faster than printf or std::to_chars of a double, and never "nan",
// "inf" or an exponent.
class OutputBuffer {
 public:
  explicit OutputBuffer(frontend::ByteSink* target = nullptr);

  OutputBuffer& operator<<(std::string_view s) {
    data_.append(s);
    Check();
    return *this;
  }
  OutputBuffer& operator<<(char c) {
    data_.push_back(c);
    Check();
    return *this;
  }
  // A number with at most `decimals` (0 to 6) decimals. Non-finite values print as 0 and
  // magnitudes beyond 1e12 are clamped (the painter never sends either; this keeps files valid).
  OutputBuffer& Fixed(Real value, int decimals);
  OutputBuffer& Integer(long long value);
  // The number with a space after it: the separator of every format here.
  OutputBuffer& Number(Real value, int decimals) {
    Fixed(value, decimals);
    return *this << ' ';
  }

  // Sends everything buffered to the target (if any); later bytes go there too.
  void Flush();
  void SetTarget(frontend::ByteSink* target);
  // Bytes buffered and not yet handed on.
  std::size_t Size() const { return data_.size(); }
  std::string_view View() const { return data_; }

 private:
  void Check() {
    if (data_.size() >= limit_) Flush();
  }

  std::string data_;
  frontend::ByteSink* target_ = nullptr;
  std::size_t limit_;
};

}  // namespace og::vector
