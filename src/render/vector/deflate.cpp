#include "deflate.h"

#ifdef OG_WITH_ZLIB
#include <zlib.h>
#endif

#include "og/core/error.h"

namespace og::vector {

#ifdef OG_WITH_ZLIB

namespace {

constexpr std::size_t kBufferBytes = 64 * 1024;

}  // namespace

bool CanDeflate() { return true; }

struct Deflater::State {
  z_stream z{};
  bool open = false;
};

Deflater::Deflater(frontend::ByteSink& out, int level) : out_(out), state_(std::make_unique<State>()), buffer_(kBufferBytes, '\0') {
  if (deflateInit(&state_->z, level) != Z_OK) throw Error("zlib cannot be initialised");
  state_->open = true;
}

Deflater::~Deflater() {
  if (state_->open) deflateEnd(&state_->z);
}

void Deflater::Run(int flush) {
  z_stream& z = state_->z;
  for (;;) {
    z.next_out = reinterpret_cast<Bytef*>(buffer_.data());
    z.avail_out = static_cast<uInt>(buffer_.size());
    const int status = deflate(&z, flush);
    if (status == Z_STREAM_ERROR) throw Error("zlib cannot compress");
    out_.Write(std::string_view(buffer_.data(), buffer_.size() - z.avail_out));
    if (flush == Z_FINISH ? status == Z_STREAM_END : z.avail_out != 0) return;
  }
}

void Deflater::Write(std::string_view bytes) {
  z_stream& z = state_->z;
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));  // zlib does not write it
  z.avail_in = static_cast<uInt>(bytes.size());
  Run(Z_NO_FLUSH);
}

void Deflater::Finish() {
  state_->z.avail_in = 0;
  Run(Z_FINISH);
  deflateEnd(&state_->z);
  state_->open = false;
}

#else

bool CanDeflate() { return false; }

struct Deflater::State {};

Deflater::Deflater(frontend::ByteSink& out, int) : out_(out) { throw Error("this build has no zlib"); }
Deflater::~Deflater() = default;
void Deflater::Run(int) {}
void Deflater::Write(std::string_view) {}
void Deflater::Finish() {}

#endif

}  // namespace og::vector
