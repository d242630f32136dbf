#include "worker_protocol.h"

#include <errno.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <new>
#include <utility>

#include "og/core/error.h"

namespace og::worker {

const char* CallName(Call call) {
  switch (call) {
    case Call::None: return "the scene";
    case Call::Globals: return "the scene's global objects";
    case Call::Init: return "Scene::Init";
    case Call::Projection: return "Projection::Def";
    case Call::Draw: return "Scene::Draw";
    case Call::Animate: return "Scene::Animate";
    case Call::CleanUp: return "Scene::CleanUp";
  }
  return "the scene";
}

SharedMemory SharedMemory::Create() {
  SharedMemory memory;
  memory.fd_ = memfd_create("og-scene-frame", MFD_CLOEXEC);
  if (memory.fd_ < 0) throw Error(std::string("cannot make the scene worker's shared memory: ") + std::strerror(errno));
  memory.Grow(kFrameOffset);
  new (memory.data_) Status();
  return memory;
}

SharedMemory::SharedMemory(int fd) : fd_(fd) {
  const off_t end = lseek(fd, 0, SEEK_END);
  if (end < static_cast<off_t>(kFrameOffset)) throw Error("the scene worker's shared memory is missing");
  Remap(static_cast<std::size_t>(end));
}

SharedMemory::~SharedMemory() {
  if (data_) munmap(data_, size_);
  if (fd_ >= 0) close(fd_);
}

SharedMemory::SharedMemory(SharedMemory&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)) {}

SharedMemory& SharedMemory::operator=(SharedMemory&& other) noexcept {
  std::swap(fd_, other.fd_);
  std::swap(data_, other.data_);
  std::swap(size_, other.size_);
  return *this;
}

void SharedMemory::Remap(std::size_t bytes) {
  void* p = data_ ? mremap(data_, size_, bytes, MREMAP_MAYMOVE) : mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
  if (p == MAP_FAILED)
    throw Error("cannot map " + std::to_string(bytes >> 20) + " MB of shared memory for the frame: " + std::strerror(errno));
  data_ = static_cast<std::uint8_t*>(p);
  size_ = bytes;
}

void SharedMemory::Grow(std::size_t bytes) {
  if (bytes <= size_) return;
  // A frame that grows a little each time should not remap each time: grow by half at least.
  const std::size_t page = 4096;
  std::size_t wanted = std::max(bytes, size_ + size_ / 2);
  wanted = (wanted + page - 1) / page * page;
  if (ftruncate(fd_, static_cast<off_t>(wanted)) != 0)
    throw Error("cannot grow the shared memory to " + std::to_string(wanted >> 20) + " MB: " + std::strerror(errno));
  Remap(wanted);
}

void SharedMemory::Follow(std::size_t bytes) {
  if (bytes <= size_) return;
  const off_t end = lseek(fd_, 0, SEEK_END);
  if (end < 0 || static_cast<std::size_t>(end) < bytes) throw Error("the scene worker's frame is larger than its shared memory");
  Remap(static_cast<std::size_t>(end));
}

namespace {

bool WriteAll(int fd, const std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = send(fd, data, size, MSG_NOSIGNAL);  // a worker that is gone is an error, not SIGPIPE
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool ReadAll(int fd, std::uint8_t* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = read(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

bool SendMessage(int fd, const std::vector<std::uint8_t>& message) {
  const std::uint32_t size = static_cast<std::uint32_t>(message.size());
  return message.size() <= kMaxMessage && WriteAll(fd, reinterpret_cast<const std::uint8_t*>(&size), sizeof size) &&
         WriteAll(fd, message.data(), message.size());
}

bool ReceiveMessage(int fd, std::vector<std::uint8_t>& message) {
  std::uint32_t size = 0;
  if (!ReadAll(fd, reinterpret_cast<std::uint8_t*>(&size), sizeof size) || size > kMaxMessage) return false;
  message.resize(size);
  return ReadAll(fd, message.data(), size);
}

}  // namespace og::worker
