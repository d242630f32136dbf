/// SceneWorker: a scene run in a worker process (`og scene-worker`, src/app/worker_protocol.h) —
/// og's side. Frames come over shared memory; a crash, a hang past the timeout, memory run out or
/// anything thrown becomes one og::Error naming the scene file, the function and the frame, and
/// the next Start begins a fresh worker. The window keeps its context and camera meanwhile.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "og/app/scene_host.h"

namespace og {

class SceneWorker : public SceneHost {
 public:
  // Starts a worker and loads the scene there: the shared object info.library, or without one
  // the gallery scene info.name (the worker is og itself). og::Error when the worker cannot
  // start or the scene's global objects fail.
  SceneWorker(const SceneInfo& info, const SceneLimits& limits);
  ~SceneWorker() override;  // CleanUp in the worker, which is ended if it does not finish in time
  SceneWorker(const SceneWorker&) = delete;
  SceneWorker& operator=(const SceneWorker&) = delete;

  void Start() override;
  const Frame& Draw() override;
  void Advance() override;
  const Frame& DrawFrame(int k) override;
  int FrameNum() const override { return frame_num_; }
  void SetKeys(std::vector<int> keys) override;
  void SetImageSize(int width, int height) override;
  const SceneInfo& Info() const override { return info_; }
  const Frame& LastFrame() const override { return frame_; }
  void SwapFrame(Frame& other) override { std::swap(frame_, other); }

  void PressKey(int key) override { key_ = key; }
  void UseView(const View& view) override;
  const View& SceneView() const override { return view_; }
  bool AllowsRestart() const override { return allow_restart_; }

  // The worker's process id while it runs, else -1 (for tests).
  int Pid() const;

 private:
  struct Process;
  void Spawn();
  void Call(const std::vector<std::uint8_t>& request);
  std::vector<std::uint8_t> Request(int kind) const;
  [[noreturn]] void Fail(const std::string& what, int call, int frame);
  std::string Where(int call, int frame) const;

  SceneInfo info_;
  SceneLimits limits_;
  std::unique_ptr<Process> process_;
  std::string error_;  // why the last worker ended, until the next Start
  Frame frame_;
  View view_, next_view_;
  bool use_view_ = false;
  int frame_num_ = 1;
  bool allow_restart_ = false;
  int key_ = 0;
  std::vector<int> keys_;
  int width_ = 0, height_ = 0;  // 0: the runner's default
};

// The program started as the worker: the running og itself once the command line has said so
// (RunCommandLine), else this build's og.
void SetSceneWorkerProgram(const std::string& path);

}  // namespace og
