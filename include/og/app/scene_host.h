// SceneHost: a running scene as the tool sees it — in this process (the gallery's own scenes)
// or in a worker process (a user's .cpp file), so that whatever a user's scene does (crash,
// throw anything, loop forever, exhaust memory) ends in an og::Error, never in the tool's end.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "og/app/scene_info.h"
#include "og/draw/frame.h"

namespace og {

/// What a scene of a user's file may spend. The timeout is for one call of the scene's functions
/// (its global objects, Init, Projection::Def + Draw of a frame, Animate); 0 means no limit.
struct SceneLimits {
  static constexpr double kDefaultTimeout = 10;  // seconds
  double timeout_seconds = kDefaultTimeout;
  std::uint64_t memory_bytes = DefaultMemory();  // the worker's address space
  // Half the machine's memory in whole GiB, at least 2 GiB.
  static std::uint64_t DefaultMemory();
  // Whether memory_bytes is enforced: not under AddressSanitizer, whose shadow memory takes
  // terabytes of address space.
  static bool MemoryLimitEnforced();
};

/// The operations of SceneRunner, plus what the window hands to a scene between them.
class SceneHost {
 public:
  virtual ~SceneHost() = default;  // CleanUp once if the scene was started

  // Init (again, for a restart) and frame 1. Errors come as og::Error naming the scene.
  virtual void Start() = 0;
  // The frame as drawn now (Projection::Def, then Draw).
  virtual const Frame& Draw() = 0;
  // Animate, then the next frame number.
  virtual void Advance() = 0;
  // Frame k (1-based), restarting when k lies behind the current frame.
  virtual const Frame& DrawFrame(int k) = 0;
  virtual int FrameNum() const = 0;
  // A scripted keyboard (SceneRunner::SetKeys).
  virtual void SetKeys(std::vector<int> keys) = 0;
  // The size of the picture the frames are drawn for (SceneRunner::SetImageSize); og::Error for
  // a size no renderer makes.
  virtual void SetImageSize(int width, int height) = 0;
  virtual const SceneInfo& Info() const = 0;
  virtual const Frame& LastFrame() const = 0;
  // Exchanges the frame drawn last with `other` (SceneRunner::SwapFrame).
  virtual void SwapFrame(Frame& other) = 0;

  // The window's hand: the key TheKeyPressed() returns during the calls that follow (0: none;
  // a key script wins), the view the next Draw starts from instead of the scene's own, and what
  // the scene asked for.
  virtual void PressKey(int key) = 0;
  virtual void UseView(const View& view) = 0;
  virtual const View& SceneView() const = 0;  // the view after the last call
  virtual bool AllowsRestart() const = 0;
};

// A host for the scene: a worker process when the scene comes from a user's file
// (info.library set), this process for the gallery's scenes.
std::unique_ptr<SceneHost> OpenScene(const SceneInfo& info, const SceneLimits& limits = {});

}  // namespace og
