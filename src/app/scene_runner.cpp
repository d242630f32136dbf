#include "og/app/scene_runner.h"

#include <algorithm>
#include <exception>
#include <string>

#include "og/app/scene_state.h"
#include "og/core/error.h"
#include "og/core/rand_num.h"
#include "og/render/image.h"

namespace og {

SceneRunner::SceneRunner(const SceneInfo& info) : info_(info) {}

SceneRunner::~SceneRunner() {
  if (!started_ || !info_.cleanup) return;
  try {
    ScopedFrame scope(frame_);
    info_.cleanup();
  } catch (...) {
    // CleanUp failing must not turn into a crash at exit.
  }
}

// Runs one phase of the scene, giving any error the scene's name and the phase.
template <class F>
void SceneRunner::Call(const char* phase, F&& f) {
  try {
    f();
  } catch (const Error& e) {
    throw Error(info_.name + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(info_.name + ": " + phase + " failed: " + e.what());
  }
}

void SceneRunner::Start() {
  if (started_ && info_.cleanup) Call("CleanUp", [&] { info_.cleanup(); });
  SceneState& state = CurrentSceneState();
  state = SceneState();
  frame_ = Frame();
  projected_frame_ = 0;
  drawn_frame_ = 0;
  SetRandomSeed(RandomSeed());  // a restarted scene draws the same random numbers again,
  ResetRandomStreams();         // also from the generators it makes in Init
  started_ = true;
  ScopedFrame scope(frame_);
  Call("Init", [&] { if (info_.init) info_.init(); });
}

void SceneRunner::Project() {
  SceneState& state = CurrentSceneState();
  Call("Projection::Def", [&] { if (info_.projection) info_.projection(); });
  state.very_first_time = false;
  projected_frame_ = state.frame_num;
}

const Frame& SceneRunner::Draw() {
  SceneState& state = CurrentSceneState();
  frame_.Clear();
  frame_.width = width_;
  frame_.height = height_;
  ScopedFrame scope(frame_);
  Project();
  frame_.light = state.light;
  frame_.shadows = state.shadows;
  frame_.central_light = state.central_light;
  frame_.light_point = state.light_point;
  frame_.view = state.view;  // known before Draw, so curves can sample to the screen's resolution
  PressScriptedKey();
  Call("Draw", [&] { if (info_.draw) info_.draw(); });
  frame_.EndRecording();
  frame_.number = state.frame_num;
  drawn_frame_ = state.frame_num;
  return frame_;
}

void SceneRunner::Advance() {
  SceneState& state = CurrentSceneState();
  ScopedFrame scope(frame_);
  if (projected_frame_ != state.frame_num) Project();
  PressScriptedKey();
  Call("Animate", [&] { if (info_.animate) info_.animate(); });
  ++state.frame_num;
}

void SceneRunner::PressScriptedKey() const {
  if (keys_.empty()) return;
  const int k = CurrentSceneState().frame_num;
  CurrentSceneState().key_pressed = k >= 1 && k <= static_cast<int>(keys_.size()) ? keys_[static_cast<std::size_t>(k - 1)] : 0;
}

std::vector<int> ParseKeys(const std::string& text) {
  std::vector<int> keys;
  std::size_t i = 0;
  while (i < text.size()) {
    if (text[i] == ' ') {
      ++i;
      continue;
    }
    const std::size_t end = std::min(text.find(' ', i), text.size());
    const std::string token = text.substr(i, end - i);
    const unsigned char c = static_cast<unsigned char>(token[0]);
    if (token.size() != 1 || c < 33 || c > 126)
      throw Error("invalid --keys '" + text + "': '" + token +
                  "' is not one key (write printable one-character keys separated by spaces, '.' for none)");
    keys.push_back(token == "." ? 0 : c);
    i = end;
  }
  if (keys.empty()) throw Error("invalid --keys '" + text + "': no keys given");
  return keys;
}

void SceneRunner::SetImageSize(int width, int height) {
  RequireImageSize(info_.name + ": ", width, height);
  width_ = width;
  height_ = height;
}

int SceneRunner::FrameNum() const { return CurrentSceneState().frame_num; }

const Frame& SceneRunner::DrawFrame(int k) {
  if (k < 1) throw Error(info_.name + ": frame " + std::to_string(k) + " does not exist (frames count from 1)");
  if (!started_ || k < FrameNum()) Start();
  if (drawn_frame_ == k && k == FrameNum()) {
    if (!frame_.uses_size || (frame_.width == width_ && frame_.height == height_)) {
      frame_.width = width_;
      frame_.height = height_;
      return frame_;
    }
    Start();  // drawn for another size, and drawing it again might change the scene's state
  }
  // Every frame on the way is drawn as the window draws it: scenes change their state in Draw
  // too (the handbook's listings advance PulsingReals there), so frame k is what the window
  // shows after k − 1 steps only when Draw ran k times.
  while (FrameNum() < k) {
    if (drawn_frame_ != FrameNum()) Draw();
    Advance();
  }
  return Draw();
}

}  // namespace og
