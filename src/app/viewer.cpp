#include "og/app/viewer.h"

#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include "og/app/output_format.h"
#include "og/app/render_job.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_reloader.h"
#include "og/app/settings.h"
#include "og/app/viewer_camera.h"
#include "og/app/viewer_fps_counter.h"
#include "og/app/viewer_scene.h"
#include "og/app/viewer_status.h"
#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "og/core/installation.h"
#include "og/render/image.h"
#include "viewer_bars.h"
#include "viewer_canvas.h"
#include "viewer_dialogs.h"
#include "viewer_input.h"
#include "viewer_window.h"

namespace og {

namespace {

constexpr Real kZoomStep = 1.25;
constexpr Real kMoveFraction = 0.05;  // arrow keys in 2D
constexpr Real kTurnDegrees = 5;      // arrow keys and Camera menu in 3D
constexpr Real kLightDegrees = 15;
constexpr Real kLampStep = 1.25;  // Lamp nearer / farther: the distance from the target
constexpr Real kRotationPerFrame = 1;  // <Ctrl+R>
constexpr const char* kCameraFile = "og_camera.txt";

// A file the window writes: in og.ini's output folder.
std::string OutputPath(const std::string& name) {
  const std::string& folder = Settings::Current().output_folder;
  if (folder == ".") return name;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  return (std::filesystem::path(folder) / name).string();
}

ImageSize WindowSize() { return ParseImageSize(Settings::Current().window_size); }

std::string Title(const SceneInfo& scene) { return "opengeom \xE2\x80\x94 " + scene.name; }  // an em dash

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "cannot read " + path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool SameView(const View& a, const View& b) {
  return a.kind == b.kind && a.window == b.window && a.camera == b.camera;
}

int IndexOf(const std::vector<SceneInfo>& scenes, const std::string& name) {
  for (std::size_t i = 0; i < scenes.size(); ++i)
    if (scenes[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

bool DisplayAvailable() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* value = std::getenv(name);
    if (value && *value) return true;
  }
  return false;
}

struct Viewer::Impl {
  Impl(const SceneInfo& scene, const SceneLimits& limits, const LoadedSceneFile* file = nullptr);
  void Run();

 private:
  void Loop();
  void Wait();
  void DrawUi(ViewerRequests& requests);
  void Apply(const ViewerRequests& requests);
  void Execute(ViewerCommand command);
  void ApplyMouse(const ViewerRequests& requests);
  void UpdateScene();
  void FollowCanvasSize();
  bool CanvasPixels(int& width, int& height) const;
  void ShowCanvas();
  void PresentCanvas() const;
  void PublishStatus();
  void TakeReloads();
  void Reload(const SceneInfo& scene, SceneReloader::Clock::time_point saved);

  void Open(const SceneInfo& scene);
  void OpenNeighbour(int step);
  void Restart();
  void Cancel();
  void Check(bool ok);
  void ToggleAnimation(bool rotating);
  void NextFrame();
  template <class F>
  void ChangeView(F&& change);
  void Move(Real dx, Real dy);
  void TurnLight(Real horizontal, Real vertical);
  void MoveLamp(const P3d& lamp);
  void ScaleLampDistance(Real factor);
  void Export(OutputFormat format);
  void WriteCamera();
  void ShowSource();
  ViewerUiState UiState() const;

  SceneLimits limits_;
  ViewerWindow window_;
  ViewerCanvas canvas_;  // after the window: its GL objects need the context
  ViewerBars bars_;
  ViewerDialogs dialogs_;
  std::vector<SceneInfo> gallery_;
  int index_ = -1;  // of the scene in gallery_, -1 when it is not there
  std::unique_ptr<ViewerScene> scene_;
  std::unique_ptr<SceneReloader> reloader_;  // a user's file: reloaded on save
  bool animating_ = false, rotating_ = false;
  bool redraw_ = false;      // the scene must draw its frame again (view or key changed)
  int settle_frames_ = 3;    // frames ImGui still needs after an event before waiting again
  long shown_revision_ = -1;  // of the frame in the canvas
  int image_width_ = WindowSize().width, image_height_ = WindowSize().height;  // the canvas's pixels, for the scene's frames
  ViewerArea area_;
  ViewerFpsCounter fps_;
  ViewerStatus status_ = ViewerStatus::FromEnvironment();
  std::string message_;
};

Viewer::Impl::Impl(const SceneInfo& scene, const SceneLimits& limits, const LoadedSceneFile* file)
    : limits_(limits), window_(WindowSize().width, WindowSize().height, Title(scene)),
      gallery_(SceneRegistry::Instance().Sorted()) {
  int x = 0, y = 0;
  if (std::sscanf(Settings::Current().window_position.c_str(), "%d , %d", &x, &y) == 2) window_.SetPosition(x, y);
  Open(scene);
  if (file) reloader_ = std::make_unique<SceneReloader>(*file, [] { ViewerWindow::Wake(); });
}

void Viewer::Impl::Run() {
  while (!window_.ShouldClose()) Loop();
}

void Viewer::Impl::Loop() {
  Wait();
  window_.BeginFrame();
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  area_ = ViewerBars::Area(size.x, size.y);
  ViewerRequests requests;
  ReadViewerInput(window_.TakeKeyPresses(), requests);
  DrawUi(requests);
  Apply(requests);
  TakeReloads();
  FollowCanvasSize();
  UpdateScene();
  ShowCanvas();
  fps_.Update(window_.Time());
  PublishStatus();
  bars_.DrawStatusBar(status_.Line());
  window_.EndFrame([this] { PresentCanvas(); });
}

// Blocks while nothing happens: a still scene costs no CPU. ImGui needs a few frames after an
// event (hover, popups) to settle, and the status refreshes twice a second.
void Viewer::Impl::Wait() {
  if (animating_ || settle_frames_ > 0) {
    window_.PollEvents();
    if (settle_frames_ > 0) --settle_frames_;
    return;
  }
  window_.WaitEvents(0.5);
  settle_frames_ = 2;
}

void Viewer::Impl::DrawUi(ViewerRequests& requests) {
  const ViewerUiState state = UiState();
  bars_.DrawMenuBar(state, requests);
  bars_.DrawButtonBar(state, requests);
  dialogs_.Draw(requests);
}

ViewerUiState Viewer::Impl::UiState() const {
  ViewerUiState s;
  s.is3d = !scene_->GetView().Is2d();
  s.can_restart = scene_->AllowsRestart() || scene_->Failed();
  s.animating = animating_;
  s.rotating = rotating_;
  s.lamp = scene_->LastFrame().central_light;
  return s;
}

void Viewer::Impl::Apply(const ViewerRequests& requests) {
  if (!requests.commands.empty()) settle_frames_ = 3;
  for (const ViewerCommand c : requests.commands) Execute(c);
  if (requests.scene_key) {
    scene_->HandKey(requests.scene_key);
    redraw_ = true;
  }
  if (requests.width > 0 && requests.height > 0) window_.SetSize(requests.width, requests.height);
  ApplyMouse(requests);
}

void Viewer::Impl::Execute(ViewerCommand command) {
  using C = ViewerCommand;
  switch (command) {
    case C::Restart: Restart(); break;
    case C::ShowSource: ShowSource(); break;
    case C::NextScene: OpenNeighbour(+1); break;
    case C::PreviousScene: OpenNeighbour(-1); break;
    case C::Quit: window_.Close(); break;
    case C::Cancel: Cancel(); break;
    case C::ExportPng: Export(OutputFormat::Png); break;
    case C::ExportSvg: Export(OutputFormat::Svg); break;
    case C::ExportPdf: Export(OutputFormat::Pdf); break;
    case C::ExportEps: Export(OutputFormat::Eps); break;
    case C::ExportPov: Export(OutputFormat{"pov"}); break;
    case C::ExportPovPng: Export(OutputFormat{"pov-png"}); break;
    case C::WindowDimensions: {
      int w = 0, h = 0;
      window_.Size(w, h);
      dialogs_.AskWindowSize(w, h);
      break;
    }
    case C::TopView: ChangeView([](View& v) { SetSpecialView(v, SpecialView::Top); }); break;
    case C::FrontView: ChangeView([](View& v) { SetSpecialView(v, SpecialView::Front); }); break;
    case C::RightSideView: ChangeView([](View& v) { SetSpecialView(v, SpecialView::RightSide); }); break;
    case C::ZoomIn: ChangeView([](View& v) { ZoomView(v, kZoomStep); }); break;
    case C::ZoomOut: ChangeView([](View& v) { ZoomView(v, 1 / kZoomStep); }); break;
    case C::MoveLeft: Move(-1, 0); break;
    case C::MoveRight: Move(+1, 0); break;
    case C::MoveUp: Move(0, +1); break;
    case C::MoveDown: Move(0, -1); break;
    case C::LightLeft: TurnLight(-kLightDegrees, 0); break;
    case C::LightRight: TurnLight(+kLightDegrees, 0); break;
    case C::LightUp: TurnLight(0, +kLightDegrees); break;
    case C::LightDown: TurnLight(0, -kLightDegrees); break;
    case C::LampNearer: ScaleLampDistance(1 / kLampStep); break;
    case C::LampFarther: ScaleLampDistance(kLampStep); break;
    case C::LightReset:
      scene_->ResetLight();
      message_ = "the scene's light";
      break;
    case C::ToggleAnimation: ToggleAnimation(false); break;
    case C::ToggleRotation: ToggleAnimation(true); break;
    case C::NextFrame: NextFrame(); break;
    case C::WriteCamera: WriteCamera(); break;
    case C::Help: dialogs_.ShowHelp(); break;
  }
}

void Viewer::Impl::ApplyMouse(const ViewerRequests& r) {
  if (r.zoom != 1) ChangeView([&](View& v) { ZoomView(v, r.zoom); });
  if (r.drag_x == 0 && r.drag_y == 0) return;
  const int w = canvas_.Width(), h = canvas_.Height();
  ChangeView([&](View& v) {
    if (v.Is2d()) {
      DragView(v, r.drag_x, r.drag_y, w, h);
    } else {
      OrbitView(v, r.orbit_x, r.orbit_y);
    }
  });
}

// One scene update a loop at most: the animation's Animate + Draw, or a Draw for a changed view.
void Viewer::Impl::UpdateScene() {
  if (scene_->Failed()) return;
  if (animating_) {
    if (rotating_) ChangeView([](View& v) { OrbitView(v, kRotationPerFrame, 0); });
    Check(scene_->Step());
    fps_.Tick();
  } else if (redraw_) {
    Check(scene_->Redraw());
  }
  redraw_ = false;
}

// The drawing area in framebuffer pixels; false while it has none.
bool Viewer::Impl::CanvasPixels(int& width, int& height) const {
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  width = static_cast<int>(std::lround(area_.width * scale.x));
  height = static_cast<int>(std::lround(area_.height * scale.y));
  return width >= 1 && height >= 1;
}

// The scene draws for the canvas's size; a frame that was computed for another size (a pixel
// fractal) is drawn again, at most once a loop.
void Viewer::Impl::FollowCanvasSize() {
  int w, h;
  if (!CanvasPixels(w, h)) return;
  image_width_ = w;
  image_height_ = h;
  if (scene_->SetImageSize(w, h)) redraw_ = true;
}

// The canvas is drawn again only for a new frame or a new size, or multisampled once the
// animation stops on a draft; PresentCanvas copies it into the window every loop.
void Viewer::Impl::ShowCanvas() {
  int w, h;
  if (!CanvasPixels(w, h)) return;
  const bool changed = scene_->Revision() != shown_revision_ || w != canvas_.Width() || h != canvas_.Height();
  if (changed || (!animating_ && canvas_.IsDraft())) {
    canvas_.Render(scene_->LastFrame(), w, h, animating_ ? ViewerCanvas::Quality::Draft : ViewerCanvas::Quality::Full);
    shown_revision_ = scene_->Revision();
  }
}

// Under ImGui's windows, at the drawing area's place (GL counts the window's rows from the bottom).
void Viewer::Impl::PresentCanvas() const {
  const ImGuiIO& io = ImGui::GetIO();
  const int x = static_cast<int>(std::lround(area_.x * io.DisplayFramebufferScale.x));
  const int top = static_cast<int>(std::lround(area_.y * io.DisplayFramebufferScale.y));
  const int window_height = static_cast<int>(std::lround(io.DisplaySize.y * io.DisplayFramebufferScale.y));
  canvas_.Present(x, window_height - top - canvas_.Height());
}

void Viewer::Impl::PublishStatus() {
  ViewerStatusFields f;
  f.scene = scene_->Info().name;
  f.view = scene_->GetView().Name();
  f.frame = scene_->FrameNum();
  f.fps = fps_.Fps();
  f.message = message_;
  status_.Publish(f);
}

// What the reloader saw: the status bar says it; a new scene comes in where the old one was.
void Viewer::Impl::TakeReloads() {
  if (!reloader_) return;
  using Kind = SceneReloader::Event::Kind;
  while (const std::optional<SceneReloader::Event> e = reloader_->Take()) {
    settle_frames_ = 3;
    const std::string file = std::filesystem::path(scene_->Info().source).filename().string();
    if (e->kind == Kind::Compiling) message_ = "compiling " + file + "\xE2\x80\xA6";  // an ellipsis
    if (e->kind == Kind::Missing) message_ = file + " is gone: waiting for it to come back";
    if (e->kind == Kind::Compiled) Reload(e->scene, e->saved);
    if (e->kind == Kind::Failed) {
      message_ = "error: " + e->brief + " (the last good scene runs on)";  // the file named once
      std::fprintf(stderr, "og: error: %s\n", e->message.c_str());
    }
  }
}

// The new scene starts where the old one is (frame, camera, light), then takes its place; one
// that fails at once leaves the old one running.
void Viewer::Impl::Reload(const SceneInfo& scene, SceneReloader::Clock::time_point saved) {
  auto next = std::make_unique<ViewerScene>(scene, limits_);
  next->SetImageSize(image_width_, image_height_);
  if (!next->Resume(*scene_)) {
    message_ = "error: " + next->ErrorMessage() + " (the last good scene runs on)";
    std::fprintf(stderr, "og: error: %s\n", next->ErrorMessage().c_str());
    return;
  }
  scene_ = std::move(next);
  shown_revision_ = -1;
  dialogs_.DismissError();
  char text[80];
  std::snprintf(text, sizeof text, "reloaded: %.2f s from save to picture",
                std::chrono::duration<double>(SceneReloader::Clock::now() - saved).count());
  message_ = text;
}

void Viewer::Impl::Open(const SceneInfo& scene) {
  scene_.reset();  // the old scene's CleanUp runs before the new one's Init
  scene_ = std::make_unique<ViewerScene>(scene, limits_);
  scene_->SetImageSize(image_width_, image_height_);
  index_ = IndexOf(gallery_, scene.name);
  animating_ = rotating_ = false;
  dialogs_.DismissError();
  window_.SetTitle(Title(scene));
  message_.clear();
  Check(scene_->Restart());
}

void Viewer::Impl::OpenNeighbour(int step) {
  if (gallery_.empty()) return;
  const int n = static_cast<int>(gallery_.size());
  const int next = index_ < 0 ? (step > 0 ? 0 : n - 1) : ((index_ + step) % n + n) % n;
  reloader_.reset();  // the user's file is left
  Open(gallery_[next]);
}

void Viewer::Impl::Restart() {
  if (!scene_->AllowsRestart() && !scene_->Failed()) {
    message_ = "restart: the scene does not call AllowRestart( )";
    return;
  }
  dialogs_.DismissError();
  message_ = "restarted";
  Check(scene_->Restart());
}

// Escape closes the dialogs first, the window only when none is open.
void Viewer::Impl::Cancel() {
  if (dialogs_.AnyOpen()) {
    dialogs_.CloseAll();
  } else {
    window_.Close();
  }
}

// A scene's error stops the animation and shows the message; the window stays usable.
void Viewer::Impl::Check(bool ok) {
  if (ok) return;
  animating_ = false;
  message_ = "error: " + scene_->ErrorMessage();
  std::fprintf(stderr, "og: error: %s\n", scene_->ErrorMessage().c_str());
  dialogs_.ShowError(scene_->ErrorMessage());
}

void Viewer::Impl::ToggleAnimation(bool rotating) {
  if (animating_ && rotating_ == rotating) {
    animating_ = false;
    return;
  }
  if (scene_->Failed()) {
    message_ = "the scene is stopped by its error: restart it (Ctrl+Shift+R)";
    return;
  }
  animating_ = true;
  rotating_ = rotating;
}

void Viewer::Impl::NextFrame() {
  if (!scene_->Failed()) Check(scene_->Step());
}

template <class F>
void Viewer::Impl::ChangeView(F&& change) {
  View view = scene_->GetView();
  change(view);
  if (SameView(view, scene_->GetView())) return;
  scene_->SetView(view);
  redraw_ = true;
}

void Viewer::Impl::Move(Real dx, Real dy) {
  ChangeView([&](View& v) {
    if (v.Is2d()) {
      PanView(v, dx * kMoveFraction, dy * kMoveFraction);
    } else {
      OrbitView(v, -dx * kTurnDegrees, -dy * kTurnDegrees);  // the image turns the way the arrow points
    }
  });
}

void Viewer::Impl::TurnLight(Real horizontal, Real vertical) {
  const Frame& frame = scene_->LastFrame();
  if (!frame.central_light) {
    scene_->SetLight(TurnDirection(frame.light, horizontal, vertical));
    return;
  }
  const P3d& target = frame.view.camera.target;
  MoveLamp(target + TurnDirection(frame.light_point - target, horizontal, vertical));
}

void Viewer::Impl::ScaleLampDistance(Real factor) {
  const Frame& frame = scene_->LastFrame();
  if (!frame.central_light) return;
  const P3d& target = frame.view.camera.target;
  MoveLamp(target + factor * (frame.light_point - target));
}

void Viewer::Impl::MoveLamp(const P3d& lamp) {
  scene_->SetLamp(lamp);
  char where[96];
  std::snprintf(where, sizeof where, "lamp at (%.2f, %.2f, %.2f)", lamp.x, lamp.y, lamp.z);
  message_ = where;
}

void Viewer::Impl::Export(OutputFormat format) {
  // POV-Ray's picture is a PNG file beside the window's own.
  const std::string suffix = format.name == "pov-png" ? "_povray" : "";
  const std::string path = OutputPath(
      scene_->Info().name + "_" + std::to_string(scene_->LastFrame().number) + suffix + "." + Extension(format));
  try {
    if (format == OutputFormat::Png) {
      if (canvas_.IsDraft()) canvas_.Render(scene_->LastFrame(), canvas_.Width(), canvas_.Height());
      WritePng(canvas_.Read(), path);  // the pixels in the window (multisampled, as when it stands still)
    } else {
      WriteFrame(scene_->LastFrame(), format, canvas_.Width(), canvas_.Height(), path);
    }
    message_ = "wrote " + path;
  } catch (const std::exception& e) {
    message_ = std::string("export failed: ") + e.what();
  }
}

void Viewer::Impl::WriteCamera() {
  const std::string code = ProjectionCode(scene_->GetView());
  const std::string path = OutputPath(kCameraFile);
  dialogs_.ShowCode(code, path);
  try {
    AtomicFile::WriteText(path, code);  // whoever reads it sees the whole code or none
    message_ = "wrote " + path;
  } catch (const Error& e) {
    message_ = e.what();
  }
}

void Viewer::Impl::ShowSource() {
  const SceneInfo& info = scene_->Info();
  if (info.source.empty()) {
    message_ = info.name + ": no source file known";
    return;
  }
  const std::string file = Installation::Current().SceneFile(info.source);
  dialogs_.ShowSource(file, ReadText(file));
}

Viewer::Viewer(const SceneInfo& scene, const SceneLimits& limits) : impl_(std::make_unique<Impl>(scene, limits)) {}
Viewer::Viewer(const LoadedSceneFile& file, const SceneLimits& limits)
    : impl_(std::make_unique<Impl>(file.info, limits, &file)) {}
Viewer::~Viewer() = default;
void Viewer::Run() { impl_->Run(); }

}  // namespace og
