#include "output_buffer.h"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace og::vector {

namespace {

constexpr std::int64_t kPowers[] = {1, 10, 100, 1000, 10000, 100000, 1000000};
constexpr Real kMaxMagnitude = 1e12;  // × 10⁶ still fits in 64 bits
constexpr std::size_t kChunk = 128 * 1024;  // fits the L2 cache with room to spare

}  // namespace

OutputBuffer::OutputBuffer(frontend::ByteSink* target) {
  SetTarget(target);
  data_.reserve(target != nullptr ? kChunk + 4096 : 4096);
}

void OutputBuffer::SetTarget(frontend::ByteSink* target) {
  Flush();
  target_ = target;
  limit_ = target != nullptr ? kChunk : std::string::npos;
}

void OutputBuffer::Flush() {
  if (target_ == nullptr || data_.empty()) return;
  target_->Write(data_);
  data_.clear();
}

OutputBuffer& OutputBuffer::Fixed(Real value, int decimals) {
  if (decimals < 0) decimals = 0;
  if (decimals > 6) decimals = 6;
  if (!std::isfinite(value)) value = std::isnan(value) ? 0 : (value > 0 ? kMaxMagnitude : -kMaxMagnitude);
  if (value > kMaxMagnitude) value = kMaxMagnitude;
  if (value < -kMaxMagnitude) value = -kMaxMagnitude;
  const std::int64_t scale = kPowers[decimals];
  const Real scaled = value * static_cast<Real>(scale);
  std::int64_t n = static_cast<std::int64_t>(scaled < 0 ? scaled - 0.5 : scaled + 0.5);
  char text[40];
  char* p = text;
  if (n < 0) {
    *p++ = '-';
    n = -n;
  }
  p = std::to_chars(p, text + sizeof text, n / scale).ptr;
  std::int64_t fraction = n % scale;
  if (fraction != 0) {
    int digits = decimals;
    while (fraction % 10 == 0) {  // drop trailing zeros
      fraction /= 10;
      --digits;
    }
    *p++ = '.';
    for (int i = digits - 1; i >= 0; --i) {
      p[i] = static_cast<char>('0' + fraction % 10);
      fraction /= 10;
    }
    p += digits;
  }
  data_.append(text, p);
  Check();
  return *this;
}

OutputBuffer& OutputBuffer::Integer(long long value) {
  char text[24];
  data_.append(text, std::to_chars(text, text + sizeof text, value).ptr);
  Check();
  return *this;
}

}  // namespace og::vector
