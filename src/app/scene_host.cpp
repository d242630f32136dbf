#include "og/app/scene_host.h"

#include <unistd.h>

#include <algorithm>

#include "og/app/scene_runner.h"
#include "og/app/scene_state.h"
#include "og/app/scene_worker.h"

namespace og {

std::uint64_t SceneLimits::DefaultMemory() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  const std::uint64_t gib = std::uint64_t(1) << 30;
  const std::uint64_t half = pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2 : 0;
  return std::max(half / gib, std::uint64_t(2)) * gib;  // whole GiB, for a plain default in og --help
}

bool SceneLimits::MemoryLimitEnforced() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return false;
#else
  return true;
#endif
#else
  return true;
#endif
}

namespace {

// The gallery's scenes: the SceneRunner in this process, with the window's key and view put into
// the scene state around its calls.
class LocalScene : public SceneHost {
 public:
  explicit LocalScene(const SceneInfo& info) : runner_(info) {}

  void Start() override {
    WithKey([&] { runner_.Start(); });
  }
  const Frame& Draw() override {
    if (use_view_) CurrentSceneState().view = view_;
    use_view_ = false;
    WithKey([&] { runner_.Draw(); });
    return runner_.LastFrame();
  }
  void Advance() override {
    WithKey([&] { runner_.Advance(); });
  }
  const Frame& DrawFrame(int k) override {
    WithKey([&] { runner_.DrawFrame(k); });
    return runner_.LastFrame();
  }
  int FrameNum() const override { return runner_.FrameNum(); }
  void SetKeys(std::vector<int> keys) override { runner_.SetKeys(std::move(keys)); }
  void SetImageSize(int width, int height) override { runner_.SetImageSize(width, height); }
  const SceneInfo& Info() const override { return runner_.Info(); }
  const Frame& LastFrame() const override { return runner_.LastFrame(); }
  void SwapFrame(Frame& other) override { runner_.SwapFrame(other); }

  void PressKey(int key) override { key_ = key; }
  void UseView(const View& view) override {
    view_ = view;
    use_view_ = true;
  }
  const View& SceneView() const override { return CurrentSceneState().view; }
  bool AllowsRestart() const override { return CurrentSceneState().allow_restart; }

 private:
  // The pressed key is there during the calls (a key script of the runner takes its place),
  // not between them.
  template <class F>
  void WithKey(F&& f) {
    SceneState& state = CurrentSceneState();
    state.key_pressed = key_;
    try {
      f();
    } catch (...) {
      state.key_pressed = 0;
      throw;
    }
    state.key_pressed = 0;
  }

  SceneRunner runner_;
  int key_ = 0;
  View view_;
  bool use_view_ = false;
};

}  // namespace

std::unique_ptr<SceneHost> OpenScene(const SceneInfo& info, const SceneLimits& limits) {
  if (!info.library.empty()) return std::make_unique<SceneWorker>(info, limits);
  return std::make_unique<LocalScene>(info);
}

}  // namespace og
