// The scene worker's protocol (docs/ARCHITECTURE.md, "User scenes in a worker"): og starts
// `og scene-worker` with a stream socket on descriptor 3 and a shared memory file on 4.
// Requests and replies are length-prefixed messages on the socket; frames go through the shared
// memory, after a status block the worker updates around every call of the scene's functions, so
// og can name the function and the frame when the worker crashes or hangs.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace og::worker {

inline constexpr const char* kCommand = "scene-worker";
inline constexpr int kChannelFd = 3, kSharedFd = 4;
inline constexpr std::uint32_t kMaxMessage = 64u << 20;

// The scene function that runs now.
enum class Call : std::uint32_t { None, Globals, Init, Projection, Draw, Animate, CleanUp };
const char* CallName(Call call);  // "Scene::Draw", …; "the scene's global objects" for Globals

// The start of the shared memory. `progress` counts the starts and ends of the scene's calls,
// so og measures its timeout from the last one; `last_words` holds what the worker could say
// before it ended without a reply (an exception thrown out of a global object's constructor).
struct Status {
  std::atomic<std::uint32_t> call{0};
  std::atomic<std::int32_t> frame{0};
  std::atomic<std::uint64_t> progress{0};
  char last_words[1024] = {};
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "the status is shared between processes");
inline constexpr std::size_t kFrameOffset = 4096;  // the frame's bytes, after the status

enum class Request : std::uint8_t {
  Load,       // library, scene name, random seed, memory limit
  SetKeys,    // the key script
  SetImageSize,  // width, height of the picture the frames are drawn for
  Start,      // key
  Draw,       // key, whether a view follows, the view
  Advance,    // key
  DrawFrame,  // key, frame number
  Quit,
};

enum class Reply : std::uint8_t {
  Done,    // frame number, restart allowed, view, bytes of the frame in the shared memory (0: none)
  Failed,  // call, frame, message
};

// A memory file both processes map: the status block, then room for one frame. The worker grows
// it for a larger frame; og follows when a reply says the frame is larger than its mapping.
class SharedMemory {
 public:
  SharedMemory() = default;
  static SharedMemory Create();  // og's side: a new memory file with the status block
  explicit SharedMemory(int fd);  // the worker's side: maps the file it was given
  ~SharedMemory();
  SharedMemory(SharedMemory&& other) noexcept;
  SharedMemory& operator=(SharedMemory&& other) noexcept;
  SharedMemory(const SharedMemory&) = delete;
  SharedMemory& operator=(const SharedMemory&) = delete;

  int Fd() const { return fd_; }
  std::uint8_t* Data() const { return data_; }
  std::size_t Size() const { return size_; }
  Status& GetStatus() const { return *reinterpret_cast<Status*>(data_); }
  // Grows the file and the mapping to hold `bytes` (the writer); og::Error when memory runs out.
  void Grow(std::size_t bytes);
  // Maps `bytes` of a file the other side has grown (the reader).
  void Follow(std::size_t bytes);

 private:
  void Remap(std::size_t bytes);
  int fd_ = -1;
  std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
};

// Writes one message (its length, then its bytes); false when the other side is gone.
bool SendMessage(int fd, const std::vector<std::uint8_t>& message);
// Reads one whole message; false at the end of the stream or for a message over kMaxMessage.
bool ReceiveMessage(int fd, std::vector<std::uint8_t>& message);

}  // namespace og::worker
