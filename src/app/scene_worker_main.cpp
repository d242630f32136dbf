#include "og/app/scene_worker_main.h"

#include <cxxabi.h>
#include <dlfcn.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <typeinfo>

#include "og/app/scene_host.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/app/scene_state.h"
#include "og/core/error.h"
#include "og/core/rand_num.h"
#include "og/core/type_name.h"
#include "og/draw/frame_codec.h"
#include "worker_protocol.h"

namespace og {

namespace {

using worker::Call;

// This process runs one scene: the trampolines below stand for its functions in the runner and
// note each call in the shared status, so that og can say which one crashed or hangs.
SceneInfo g_scene;
worker::SharedMemory* g_shared = nullptr;
std::uint64_t g_memory_limit = 0;

struct Failure {
  Call call = Call::None;
  int frame = 0;
  std::string message;
};
std::unique_ptr<Failure> g_failure;  // the first failure of the current request

std::string TypeName(const std::type_info* type) { return type ? og::TypeName(*type) : "unknown"; }

std::string Mebibytes(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MB"; }

// What was thrown, in one line.
std::string Describe(std::exception_ptr thrown) {
  try {
    std::rethrow_exception(thrown);
  } catch (const std::bad_alloc&) {
    if (g_memory_limit) return "ran out of memory (the limit is " + Mebibytes(g_memory_limit) + ": --memory)";
    return "ran out of memory";
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "threw a value of type " + TypeName(abi::__cxa_current_exception_type()) + " (scenes throw og::Error)";
  }
}

void Note(Call call) {
  worker::Status& status = g_shared->GetStatus();
  status.frame = CurrentSceneState().frame_num;
  status.call = static_cast<std::uint32_t>(call);
  ++status.progress;
}

template <void (*SceneInfo::*Function)(), Call kCall>
void Trampoline() {
  Note(kCall);
  try {
    if (g_scene.*Function) (g_scene.*Function)();
  } catch (...) {
    if (!g_failure) g_failure.reset(new Failure{kCall, CurrentSceneState().frame_num, Describe(std::current_exception())});
    Note(Call::None);
    throw;
  }
  Note(Call::None);
}

// An exception out of a global object's constructor ends the process in std::terminate: its
// message goes to the status block for og to report, instead of the runtime's lines on stderr.
[[noreturn]] void Terminate() {
  std::string words = "called std::terminate";
  if (std::exception_ptr thrown = std::current_exception()) words = Describe(thrown);
  if (g_shared) {
    worker::Status& status = g_shared->GetStatus();
    std::strncpy(status.last_words, words.c_str(), sizeof status.last_words - 1);
  }
  _exit(70);
}

class Worker {
 public:
  explicit Worker(worker::SharedMemory& shared) : shared_(shared) {}
  // Handles one request; false after Quit.
  bool Handle(const std::vector<std::uint8_t>& request, std::vector<std::uint8_t>& reply);

 private:
  void Load(ByteReader& in);
  SceneRunner& Runner();
  std::size_t PutFrame(const Frame& frame);

  worker::SharedMemory& shared_;
  std::unique_ptr<SceneRunner> runner_;
};

void Worker::Load(ByteReader& in) {
  const std::string library = in.GetString(in.Left());
  const std::string name = in.GetString(in.Left());
  const auto seed = in.Get<std::uint64_t>();
  g_memory_limit = in.Get<std::uint64_t>();
  if (g_memory_limit && SceneLimits::MemoryLimitEnforced()) {
    const rlimit limit{g_memory_limit, g_memory_limit};
    setrlimit(RLIMIT_AS, &limit);
  } else {
    g_memory_limit = 0;
  }
  SetRandomSeed(seed);
  if (!library.empty()) {
    Note(Call::Globals);  // the scene's global objects are made while it loads
    if (!dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL)) throw Error(std::string("cannot load the scene: ") + dlerror());
    Note(Call::None);
  }
  const SceneInfo* info = SceneRegistry::Instance().Find(name);
  if (!info) throw Error("it registered no scene");
  g_scene = *info;
  SceneInfo wrapped = g_scene;
  wrapped.init = &Trampoline<&SceneInfo::init, Call::Init>;
  wrapped.draw = &Trampoline<&SceneInfo::draw, Call::Draw>;
  wrapped.animate = &Trampoline<&SceneInfo::animate, Call::Animate>;
  wrapped.cleanup = &Trampoline<&SceneInfo::cleanup, Call::CleanUp>;
  wrapped.projection = &Trampoline<&SceneInfo::projection, Call::Projection>;
  runner_ = std::make_unique<SceneRunner>(wrapped);
}

SceneRunner& Worker::Runner() {
  if (!runner_) throw Error("no scene is loaded");
  return *runner_;
}

// The frame into the shared memory, after the status block; returns its bytes.
std::size_t Worker::PutFrame(const Frame& frame) {
  const std::size_t size = EncodedSize(frame);
  shared_.Grow(worker::kFrameOffset + size);
  ByteWriter out(shared_.Data() + worker::kFrameOffset);
  EncodeFrame(frame, out);
  return size;
}

bool Worker::Handle(const std::vector<std::uint8_t>& request, std::vector<std::uint8_t>& reply) {
  ByteReader in(request.data(), request.size());
  reply.clear();
  ByteWriter out(reply);
  g_failure.reset();
  SceneState& state = CurrentSceneState();
  bool more = true;
  try {
    std::size_t frame_bytes = 0;
    const auto kind = in.Get<worker::Request>();
    if (kind != worker::Request::Load && kind != worker::Request::Quit && kind != worker::Request::SetKeys &&
        kind != worker::Request::SetImageSize)
      state.key_pressed = in.Get<std::int32_t>();
    switch (kind) {
      case worker::Request::Load: Load(in); break;
      case worker::Request::SetKeys: {
        const auto n = in.Get<std::uint64_t>();
        if (n > in.Left() / sizeof(std::int32_t)) throw Error("a key script longer than its message");
        std::vector<int> keys(static_cast<std::size_t>(n));
        for (int& key : keys) key = in.Get<std::int32_t>();
        Runner().SetKeys(std::move(keys));
        break;
      }
      case worker::Request::SetImageSize: {
        const int width = in.Get<std::int32_t>();
        Runner().SetImageSize(width, in.Get<std::int32_t>());
        break;
      }
      case worker::Request::Start: Runner().Start(); break;
      case worker::Request::Draw:
        if (in.GetBool()) state.view = ReadView(in);
        frame_bytes = PutFrame(Runner().Draw());
        break;
      case worker::Request::Advance: Runner().Advance(); break;
      case worker::Request::DrawFrame: {
        const int k = in.Get<std::int32_t>();
        frame_bytes = PutFrame(Runner().DrawFrame(k));
        break;
      }
      case worker::Request::Quit:
        runner_.reset();  // CleanUp
        more = false;
        break;
      default: throw Error("an unknown request");
    }
    state.key_pressed = 0;
    out.Put(worker::Reply::Done);
    out.Put<std::int32_t>(state.frame_num);
    out.Put<std::uint8_t>(state.allow_restart);
    WriteView(out, state.view);
    out.Put<std::uint64_t>(frame_bytes);
  } catch (...) {
    state.key_pressed = 0;
    // Thrown past the trampolines (out of a global object's constructor through dlopen): the
    // status still names the call that was running.
    const worker::Status& status = shared_.GetStatus();
    const Failure f = g_failure ? *g_failure
                                : Failure{static_cast<Call>(status.call.load()), status.frame, Describe(std::current_exception())};
    reply.clear();
    ByteWriter failed(reply);
    failed.Put(worker::Reply::Failed);
    failed.Put(static_cast<std::uint32_t>(f.call));
    failed.Put<std::int32_t>(f.frame);
    failed.PutString(f.message);
  }
  return more;
}

}  // namespace

int SceneWorkerMain() {
  // The worker ends with og, whatever becomes of og.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() == 1) return 1;
  signal(SIGPIPE, SIG_IGN);
  std::set_terminate(Terminate);
  try {
    worker::SharedMemory shared(worker::kSharedFd);
    g_shared = &shared;
    Worker worker(shared);
    std::vector<std::uint8_t> request, reply;
    while (worker::ReceiveMessage(worker::kChannelFd, request)) {
      const bool more = worker.Handle(request, reply);
      if (!worker::SendMessage(worker::kChannelFd, reply) || !more) break;
    }
    g_shared = nullptr;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "og: error: the scene worker: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace og
