// The interactive window: its camera moves, its scene driver, its status line, and the real
// `og run` window under Xvfb driven by xdotool (skipped when Xvfb or xdotool are missing).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "og/app/handbook_functions.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_state.h"
#include "og/app/viewer_camera.h"
#include "og/app/viewer_fps_counter.h"
#include "og/app/viewer_scene.h"
#include "og/app/viewer_status.h"
#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/render/image.h"

namespace og {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

View TwoD(Real x1, Real x2, Real y1, Real y2) {
  View v;
  v.kind = View::TwoD;
  v.window = {x1, x2, y1, y2};
  return v;
}

View ThreeD(const P3d& eye, const P3d& target = P3d(0, 0, 0)) {
  View v;
  v.kind = View::ThreeD;
  v.camera.eye = eye;
  v.camera.target = target;
  return v;
}

// ---------------------------------------------------------------- camera moves

TEST(ViewerCamera, ZoomShrinksTheWindowAboutItsCentre) {
  View v = TwoD(-12, 12, -8, 8);
  ZoomView(v, 2);
  EXPECT_EQ(v.window, (Window2d{-6, 6, -4, 4}));
  View p = ThreeD({30, 0, 0}, {0, 0, 10});
  ZoomView(p, 1.5);
  EXPECT_NEAR(p.camera.eye.Distance(p.camera.target), std::hypot(30.0, 10.0) / 1.5, 1e-12);
  EXPECT_EQ(p.camera.target, P3d(0, 0, 10));
}

TEST(ViewerCamera, PanAndDragMoveTheImage) {
  View v = TwoD(-12, 12, -8, 8);
  PanView(v, -0.05, 0);  // the image moves left: the window moves right by 5% of its width
  EXPECT_NEAR(v.window.x1, -10.8, 1e-12);
  EXPECT_NEAR(v.window.x2, 13.2, 1e-12);
  View d = TwoD(-12, 12, -8, 8);
  const Real s = d.PixelsPerUnit(1200, 677);
  DragView(d, 2 * s, s, 1200, 677);  // two units right, one unit down (pixel y points down)
  EXPECT_NEAR(d.window.x1, -14, 1e-9);
  EXPECT_NEAR(d.window.y1, -7, 1e-9);
}

TEST(ViewerCamera, OrbitKeepsTargetAndDistance) {
  View v = ThreeD({28, 18, 12}, {1, 2, 3});
  const Real distance = v.camera.eye.Distance(v.camera.target);
  OrbitView(v, 37, -20);
  EXPECT_NEAR(v.camera.eye.Distance(v.camera.target), distance, 1e-9);
  EXPECT_EQ(v.camera.target, P3d(1, 2, 3));
  View z = ThreeD({10, 0, 0});
  OrbitView(z, 90, 0);  // about the vertical line through the target
  EXPECT_NEAR(z.camera.eye.x, 0, 1e-9);
  EXPECT_NEAR(z.camera.eye.y, 10, 1e-9);
  OrbitView(z, 0, 200);  // tilting stops short of the pole
  EXPECT_LT(z.camera.eye.z, 10);
  EXPECT_GT(z.camera.eye.z, 9.9);
}

TEST(ViewerCamera, SpecialViewsKeepTargetAndDistance) {
  View v = ThreeD({28, 18, 12}, {1, 2, 3});
  const Real d = v.camera.eye.Distance(v.camera.target);
  SetSpecialView(v, SpecialView::Front);
  EXPECT_NEAR(v.camera.eye.y, 2 - d, 1e-9);
  SetSpecialView(v, SpecialView::RightSide);
  EXPECT_NEAR(v.camera.eye.x, 1 + d, 1e-9);
  SetSpecialView(v, SpecialView::Top);
  EXPECT_NEAR(v.camera.eye.z, 3 + d, 1e-6);
  EXPECT_NEAR(v.camera.eye.x, 1, 1e-3);
  EXPECT_NEAR(v.camera.eye.y, 2, 1e-3);
  // The top view shows x to the right and y up, and turning about z turns the picture.
  const P3d o = v.ToPixel({1, 2, 3}, 800, 600), x = v.ToPixel({2, 2, 3}, 800, 600), y = v.ToPixel({1, 3, 3}, 800, 600);
  EXPECT_GT(x.x, o.x + 1);
  EXPECT_LT(y.y, o.y - 1);
  OrbitView(v, 90, 0);
  const P3d x_turned = v.ToPixel({2, 2, 3}, 800, 600);
  EXPECT_NEAR(x_turned.x, o.x, 0.01);
  View flat = TwoD(-1, 1, -1, 1);
  SetSpecialView(flat, SpecialView::Top);  // nothing in 2D
  EXPECT_EQ(flat.window, (Window2d{-1, 1, -1, 1}));
}

TEST(ViewerCamera, ProjectionCodeForTheHandbook) {
  EXPECT_EQ(ProjectionCode(TwoD(-12, 12, -8, 8)), "xyCoordinates( -12.000, 12.000, -8.000, 8.000 );\n");
  EXPECT_EQ(ProjectionCode(ThreeD({28, 18, 12})), "DefaultCamera( 28.000, 18.000, 12.000 );\n");
  EXPECT_EQ(ProjectionCode(ThreeD({28, 18, 12}, {0, 0, 2.5})),
            "DefaultCamera( 28.000, 18.000, 12.000 );\nChangeTarget( 0.000, 0.000, 2.500 );\n");
  View ortho = ThreeD({1, 2, 3});
  ortho.camera.ortho = true;
  EXPECT_EQ(ProjectionCode(ortho), "DefaultOrthoProj( 1.000, 2.000, 3.000 );\n");
}

TEST(ViewerCamera, LightTurnsLikeTheEye) {
  const V3d l = TurnDirection(V3d(1, 0, 0), 90, 0);
  EXPECT_NEAR(l.x, 0, 1e-12);
  EXPECT_NEAR(l.y, 1, 1e-12);
  const V3d up = TurnDirection(V3d(1, 0, 0), 0, 45);
  EXPECT_NEAR(up.z, std::sqrt(0.5), 1e-12);
}

// ---------------------------------------------------------------- the scene as the window runs it

// A scene of the test's own: records what it sees, and fails at a chosen frame.
struct Probe {
  static inline int fail_at = 0;
  static inline int key_in_draw = -1, key_in_animate = -1;
  static inline int inits = 0;
  static void Init() { ++inits; AllowRestart(); }
  static void Draw() {
    key_in_draw = TheKeyPressed();
    CurrentFrame().AddSegment({0, 0, 0}, {1, 1, 0}, Style());
    if (FrameNum() == fail_at) throw Error("frame " + std::to_string(fail_at) + " went wrong");
  }
  static void Animate() { key_in_animate = TheKeyPressed(); }
  static void Projection() {
    if (VeryFirstTime()) xyCoordinates(-12, 12, -8, 8);
  }
  static SceneInfo Info() {
    fail_at = 0;
    inits = 0;
    SceneInfo s;
    s.name = "probe";
    s.init = Init;
    s.draw = Draw;
    s.animate = Animate;
    s.projection = Projection;
    return s;
  }
};

TEST(ViewerScene, KeepsTheUsersViewAcrossFramesUntilRestart) {
  ViewerScene scene(Probe::Info());
  ASSERT_TRUE(scene.Restart());
  EXPECT_EQ(scene.GetView().window, (Window2d{-12, 12, -8, 8}));
  View zoomed = scene.GetView();
  ZoomView(zoomed, 2);
  scene.SetView(zoomed);
  ASSERT_TRUE(scene.Step());
  ASSERT_TRUE(scene.Step());
  EXPECT_EQ(scene.FrameNum(), 3);
  EXPECT_EQ(scene.GetView().window, (Window2d{-6, 6, -4, 4}));
  EXPECT_EQ(scene.LastFrame().view.window, (Window2d{-6, 6, -4, 4}));
  ASSERT_TRUE(scene.Restart());  // the scene's own view again
  EXPECT_EQ(scene.FrameNum(), 1);
  EXPECT_EQ(scene.GetView().window, (Window2d{-12, 12, -8, 8}));
}

TEST(ViewerScene, HandsAKeyToTheSceneForOneStep) {
  ViewerScene scene(Probe::Info());
  ASSERT_TRUE(scene.Restart());
  scene.HandKey('a');
  ASSERT_TRUE(scene.Step());
  EXPECT_EQ(Probe::key_in_animate, 'a');
  EXPECT_EQ(Probe::key_in_draw, 'a');
  ASSERT_TRUE(scene.Step());
  EXPECT_EQ(Probe::key_in_animate, 0);
  EXPECT_EQ(Probe::key_in_draw, 0);
  EXPECT_EQ(CurrentSceneState().key_pressed, 0);
}

TEST(ViewerScene, AnErrorPausesTheSceneAndKeepsTheLastGoodFrame) {
  ViewerScene scene(Probe::Info());
  Probe::fail_at = 3;
  ASSERT_TRUE(scene.Restart());
  ASSERT_TRUE(scene.Step());
  const long revision = scene.Revision();
  EXPECT_FALSE(scene.Step());
  EXPECT_TRUE(scene.Failed());
  EXPECT_EQ(scene.ErrorMessage(), "probe: frame 3 went wrong");
  EXPECT_EQ(scene.LastFrame().number, 2);
  EXPECT_EQ(scene.Revision(), revision);
  EXPECT_FALSE(scene.Step());  // paused: nothing runs
  EXPECT_EQ(scene.FrameNum(), 3);
  Probe::fail_at = 0;
  EXPECT_TRUE(scene.Restart());
  EXPECT_FALSE(scene.Failed());
  EXPECT_EQ(Probe::inits, 2);
}

TEST(ViewerScene, TheUsersLightStaysOnEveryFrame) {
  ViewerScene scene(Probe::Info());
  ASSERT_TRUE(scene.Restart());
  const V3d scene_light = scene.LastFrame().light;
  scene.SetLight(V3d(0, 0, 1));
  EXPECT_EQ(scene.LastFrame().light, V3d(0, 0, 1));
  ASSERT_TRUE(scene.Step());
  EXPECT_EQ(scene.LastFrame().light, V3d(0, 0, 1));
  scene.ResetLight();
  EXPECT_EQ(scene.LastFrame().light, scene_light);
}

// A scene under a lamp at (3, 0, 4): the user's lamp replaces it on every frame, marked by three
// orange lines through it after the scene's items, until ResetLight.
struct LampProbe {
  static void Init() { PointLight(3, 0, 4); CastShadows(); }
  static void Draw() { CurrentFrame().AddSegment({0, 0, 0}, {1, 1, 0}, Style()); }
  static void Projection() {
    if (VeryFirstTime()) DefaultCamera(10, -8, 6);
  }
  static SceneInfo Info() {
    SceneInfo s;
    s.name = "lamp_probe";
    s.init = Init;
    s.draw = Draw;
    s.projection = Projection;
    return s;
  }
};

TEST(ViewerScene, TheUsersLampStaysOnEveryFrameAndIsMarked) {
  ViewerScene scene(LampProbe::Info());
  ASSERT_TRUE(scene.Restart());
  ASSERT_TRUE(scene.LastFrame().central_light);
  EXPECT_EQ(scene.LastFrame().light_point, P3d(3, 0, 4));
  EXPECT_EQ(scene.LastFrame().items.size(), 1u);
  const auto expect_mark = [&](const P3d& lamp) {
    const Frame& f = scene.LastFrame();
    ASSERT_EQ(f.items.size(), 4u);  // the scene's segment, then the mark
    for (std::size_t k = 1; k < 4; ++k) {
      const Polyline& arm = std::get<Polyline>(f.items[k]);
      EXPECT_EQ(arm.style.color, Orange);
      ASSERT_EQ(arm.points.size(), 2u);
      EXPECT_LT((0.5 * (arm.points[0] + arm.points[1]) - lamp).Length(), 1e-12);  // centred on the lamp
    }
  };
  scene.SetLamp(P3d(-2, 1, 5));
  EXPECT_EQ(scene.LastFrame().light_point, P3d(-2, 1, 5));
  EXPECT_EQ(scene.LastFrame().light, P3d(-2, 1, 5) - scene.LastFrame().view.camera.target);
  expect_mark(P3d(-2, 1, 5));
  scene.SetLamp(P3d(0, -3, 6));  // moved again: one mark, at the new place
  expect_mark(P3d(0, -3, 6));
  ASSERT_TRUE(scene.Step());
  EXPECT_EQ(scene.LastFrame().light_point, P3d(0, -3, 6));
  expect_mark(P3d(0, -3, 6));
  scene.ResetLight();
  EXPECT_EQ(scene.LastFrame().light_point, P3d(3, 0, 4));
  EXPECT_EQ(scene.LastFrame().items.size(), 1u);
}

TEST(ViewerScene, RunsAGalleryScene) {
  const SceneInfo* info = SceneRegistry::Instance().Find("circumference");
  ASSERT_NE(info, nullptr);
  ViewerScene scene(*info);
  ASSERT_TRUE(scene.Restart());
  EXPECT_STREQ(scene.GetView().Name(), "2D");
  EXPECT_GT(scene.LastFrame().Size(), 5u);
}

// ---------------------------------------------------------------- status line

TEST(ViewerStatus, LineAndItsFile) {
  ViewerStatusFields f;
  f.scene = "circumference";
  f.view = "2D";
  f.frame = 12;
  f.fps = 58.34;
  EXPECT_EQ(StatusLine(f), "circumference | 2D | frame 12 | 58.3 fps");
  f.message = "wrote circumference_12.png";
  EXPECT_EQ(StatusLine(f), "circumference | 2D | frame 12 | 58.3 fps | wrote circumference_12.png");

  const fs::path file = fs::temp_directory_path() / ("og_viewer_status_" + std::to_string(getpid()) + ".txt");
  ViewerStatus status(file.string());
  status.Publish(f);
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, status.Line());
  fs::remove(file);
}

TEST(ViewerFpsCounter, CountsFramesOverHalfASecond) {
  ViewerFpsCounter fps;
  fps.Update(10.0);
  for (int i = 0; i < 30; ++i) fps.Tick();
  fps.Update(10.25);
  EXPECT_EQ(fps.Fps(), 0);  // not half a second yet
  fps.Update(10.5);
  EXPECT_NEAR(fps.Fps(), 60, 1e-9);
  fps.Update(11.0);
  EXPECT_EQ(fps.Fps(), 0);  // no frames came
}

// ---------------------------------------------------------------- the og program

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command, returns its standard output.
std::string Shell(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int raw = pclose(pipe);
  if (status) *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

TEST(ViewerCommandLine, RunWithoutADisplayIsAOneLineError) {
  const fs::path err = fs::temp_directory_path() / ("og_viewer_err_" + std::to_string(getpid()));
  int status = 0;
  Shell("env -u DISPLAY -u WAYLAND_DISPLAY '" OG_EXE "' run circumference 2> '" + err.string() + "'", &status);
  const std::string text = Slurp(err);
  EXPECT_EQ(status, 1);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("og run: no display (DISPLAY is not set): add --render to render circumference headless"),
            std::string::npos)
      << text;
  Shell("env -u DISPLAY -u WAYLAND_DISPLAY '" OG_EXE "' gallery --window 2> '" + err.string() + "'", &status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(Slurp(err).find("og gallery: no display"), std::string::npos);
  fs::remove(err);
}

// ---------------------------------------------------------------- the window under Xvfb

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "/usr/bin:/bin");
  std::string folder;
  while (std::getline(folders, folder, ':'))
    if (!folder.empty() && access((fs::path(folder) / program).c_str(), X_OK) == 0) return true;
  return false;
}

bool WaitFor(const std::function<bool()>& condition, double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return condition();
}

// A child process that is stopped (TERM, then KILL) when the guard goes, even after a failure.
class Child {
 public:
  Child(const std::vector<std::string>& argv, const std::vector<std::pair<std::string, std::string>>& env,
        const fs::path& folder, const fs::path& log) {
    pid_ = fork();
    if (pid_ != 0) return;
    if (chdir(folder.c_str()) != 0) _exit(126);
    for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
    unsetenv("WAYLAND_DISPLAY");
    FILE* out = std::fopen(log.c_str(), "w");
    if (out) {
      dup2(fileno(out), 1);
      dup2(fileno(out), 2);
    }
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execvp(args[0], args.data());
    _exit(127);
  }
  ~Child() { Stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  bool Running() { return pid_ > 0 && !Reap(WNOHANG); }
  // The exit status once the process ends within `seconds`, -1 otherwise.
  int WaitExit(double seconds) {
    WaitFor([&] { return !Running(); }, seconds);
    return pid_ > 0 ? -1 : status_;
  }
  void Stop() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    if (WaitFor([&] { return !Running(); }, 3)) return;
    kill(pid_, SIGKILL);
    Reap(0);
  }

 private:
  bool Reap(int options) {
    int raw = 0;
    if (waitpid(pid_, &raw, options) != pid_) return false;
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    pid_ = -1;
    return true;
  }
  pid_t pid_ = -1;
  int status_ = -1;
};

// An Xvfb server on the first free display from :97 on.
struct VirtualScreen {
  int display = -1;
  std::unique_ptr<Child> server;

  bool Start(const fs::path& folder) {
    for (int n = 97; n < 120; ++n) {
      const std::string socket = "/tmp/.X11-unix/X" + std::to_string(n);
      if (fs::exists(socket) || fs::exists("/tmp/.X" + std::to_string(n) + "-lock")) continue;
      server = std::make_unique<Child>(
          std::vector<std::string>{"Xvfb", ":" + std::to_string(n), "-screen", "0", "1280x800x24", "-nolisten", "tcp"},
          std::vector<std::pair<std::string, std::string>>{}, folder, folder / "xvfb.log");
      if (WaitFor([&] { return fs::exists(socket) || !server->Running(); }, 10) && server->Running()) {
        display = n;
        return true;
      }
      server.reset();  // taken meanwhile: try the next number
    }
    return false;
  }
  std::string Env() const { return "DISPLAY=:" + std::to_string(display); }
};

struct Pixels {
  Image image;
  bool White(int x, int y) const {
    const auto p = image.Pixel(x, y);
    return p[0] == 255 && p[1] == 255 && p[2] == 255;
  }
  int Brightness(int x, int y) const {
    const auto p = image.Pixel(x, y);
    return (p[0] + p[1] + p[2]) / 3;
  }
  // The darkest pixel within `r` pixels (the circle is a thin antialiased line).
  int DarkestNear(double x, double y, int r = 2) const {
    int darkest = 255;
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const int px = static_cast<int>(std::lround(x)) + dx, py = static_cast<int>(std::lround(y)) + dy;
        if (px >= 0 && py >= 0 && px < image.width && py < image.height) darkest = std::min(darkest, Brightness(px, py));
      }
    return darkest;
  }
};

// The scene's drawing area in a screenshot: the pure white rectangle between the bars.
struct Area {
  int top = 0, bottom = 0, width = 0;
};

Area FindArea(const Pixels& shot) {
  Area best;
  for (int y = 0; y < shot.image.height;) {
    if (!shot.White(4, y)) {
      ++y;
      continue;
    }
    int end = y;
    while (end < shot.image.height && shot.White(4, end)) ++end;
    if (end - y > best.bottom - best.top) best = {y, end, 0};
    y = end;
  }
  while (best.width < shot.image.width && shot.White(best.width, best.top + 3)) ++best.width;
  return best;
}

class ViewerXvfb : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!OnPath("Xvfb") || !OnPath("xdotool"))
      GTEST_SKIP() << "needs Xvfb and xdotool (apt-get install xvfb xdotool)";
    folder_ = fs::temp_directory_path() / ("og_viewer_test_" + std::to_string(getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    ASSERT_TRUE(screen_.Start(folder_)) << "Xvfb does not start: " << Slurp(folder_ / "xvfb.log");
  }
  void TearDown() override {
    og_.reset();
    screen_.server.reset();
    // Kept after a failure, or with OG_VIEWER_TEST_KEEP set, to look at the screenshots.
    if (!folder_.empty() && !HasFailure() && !std::getenv("OG_VIEWER_TEST_KEEP")) fs::remove_all(folder_);
  }

  void StartOg(const std::string& scene) {
    og_ = std::make_unique<Child>(std::vector<std::string>{OG_EXE, "run", scene},
                                  std::vector<std::pair<std::string, std::string>>{
                                      {"DISPLAY", ":" + std::to_string(screen_.display)},
                                      {"OG_VIEWER_STATUS_FILE", (folder_ / "status.txt").string()}},
                                  folder_, folder_ / "og.log");
  }
  std::string X(const std::string& command, int seconds = 15) {
    return Shell("timeout " + std::to_string(seconds) + " env " + screen_.Env() + " " + command + " 2>&1");
  }
  // The window's id once it shows: a user's scene is compiled first, which takes a while on a
  // busy machine.
  std::string FindWindow() {
    const std::string found = X("xdotool search --sync --name 'opengeom'", 90);
    return found.substr(0, found.find('\n'));
  }
  void Key(const std::string& keys) { X("xdotool key --window " + window_ + " " + keys); }
  std::string Status() { return Slurp(folder_ / "status.txt"); }
  int FrameInStatus() {
    std::smatch m;
    const std::string s = Status();
    return std::regex_search(s, m, std::regex("\\| frame (\\d+) \\|")) ? std::stoi(m[1]) : -1;
  }
  double FpsInStatus() {
    std::smatch m;
    const std::string s = Status();
    return std::regex_search(s, m, std::regex("\\| ([0-9.]+) fps")) ? std::stod(m[1]) : -1;
  }
  bool StatusHas(const std::string& text, double seconds = 5) {
    return WaitFor([&] { return Status().find(text) != std::string::npos; }, seconds);
  }
  Pixels Screenshot(const std::string& name) {
    const fs::path path = folder_ / (name + ".png");
    X("import -window root 'PNG32:" + path.string() + "'");
    Pixels p;
    if (fs::exists(path)) p.image = ReadPng(path.string());
    return p;
  }
  std::string Log() {
    return "files in " + folder_.string() + "\nog log:\n" + Slurp(folder_ / "og.log") + "status: " + Status();
  }

  fs::path folder_;
  VirtualScreen screen_;
  std::unique_ptr<Child> og_;
  std::string window_;
};

// circumference (window -12..12 × -8..8): the circumcircle has its centre at (0, 1.8) and the
// radius √(16 + 1.8²); the 2D view fits the window into the area with a 5% margin.
void ExpectTheCircumcircle(const Pixels& shot, const Area& a) {
  const double w = a.width, h = a.bottom - a.top;
  const double s = std::min(w / 24, h / 16) / 1.1;
  const double cx = w / 2, cy = a.top + h / 2 - 1.8 * s, r = std::sqrt(16 + 1.8 * 1.8) * s;
  int on = 0, off = 0;
  const int n = 72;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * PI * i / n;
    on += shot.DarkestNear(cx + r * std::cos(t), cy - r * std::sin(t)) < 128;
    off += shot.DarkestNear(cx + 1.2 * r * std::cos(t), cy - 1.2 * r * std::sin(t)) > 200;
  }
  EXPECT_GE(on, n * 9 / 10) << "the circle is not where circumference draws it";
  EXPECT_GE(off, n * 9 / 10) << "there is drawing outside the circle where there should be none";
}

// Text in the bars: dark pixels above and below the drawing area.
void ExpectBarsWithText(const Pixels& shot, const Area& a) {
  int menu = 0, status = 0;
  for (int y = 0; y < a.top; ++y)
    for (int x = 0; x < a.width; ++x) menu += shot.Brightness(x, y) < 100;
  for (int y = a.bottom; y < shot.image.height; ++y)
    for (int x = 0; x < a.width; ++x) status += shot.Brightness(x, y) < 100;
  EXPECT_GT(menu, 200) << "no menu and button bar text";
  EXPECT_GT(status, 100) << "no status bar text";
}

int ChangedPixels(const Pixels& a, const Pixels& b, const Area& area) {
  int changed = 0;
  for (int y = area.top; y < area.bottom; ++y)
    for (int x = 0; x < area.width; ++x) changed += std::abs(a.Brightness(x, y) - b.Brightness(x, y)) > 64;
  return changed;
}

// og.ini in the working folder: the window's size and position, the folder the window writes
// into, and restart for a scene that does not call AllowRestart( ).
TEST_F(ViewerXvfb, OgIniSetsTheWindowTheOutputFolderAndRestart) {
  std::ofstream(folder_ / "og.ini") << "window_size = 800x600\nwindow_position = 40, 30\n"
                                       "output_folder = shots\nallow_restart = yes\n";
  StartOg("circumcircle");
  window_ = X("xdotool search --sync --name 'opengeom'");
  window_ = window_.substr(0, window_.find('\n'));
  ASSERT_FALSE(window_.empty()) << Log();
  ASSERT_TRUE(StatusHas("circumcircle | 2D | frame 1 |")) << Log();
  const std::string geometry = X("xdotool getwindowgeometry " + window_);
  EXPECT_NE(geometry.find("Position: 40,30"), std::string::npos) << geometry;
  EXPECT_NE(geometry.find("Geometry: 800x600"), std::string::npos) << geometry;
  X("xdotool windowfocus --sync " + window_);
  Key("ctrl+1");
  ASSERT_TRUE(StatusHas("wrote shots/og_camera.txt")) << Log();
  EXPECT_EQ(Slurp(folder_ / "shots" / "og_camera.txt").rfind("xyCoordinates( ", 0), 0u);
  Key("ctrl+n");
  ASSERT_TRUE(StatusHas("| frame 2 |")) << Log();
  Key("ctrl+shift+r");
  EXPECT_TRUE(StatusHas("| frame 1 |")) << Log();
  EXPECT_EQ(Status().find("does not call AllowRestart"), std::string::npos) << Log();
}

TEST_F(ViewerXvfb, RunsCircumference) {
  const auto start = Clock::now();
  StartOg("circumference");
  window_ = FindWindow();
  ASSERT_FALSE(window_.empty()) << Log();
  ASSERT_TRUE(std::all_of(window_.begin(), window_.end(), ::isdigit)) << window_ << Log();
  EXPECT_NE(X("xdotool getwindowname " + window_).find("opengeom \xE2\x80\x94 circumference"), std::string::npos);
  X("xdotool windowfocus --sync " + window_);
  ASSERT_TRUE(StatusHas("circumference | 2D | frame 1 |")) << Log();

  const bool screenshots = OnPath("import");
  Pixels first, second;
  Area area;
  if (screenshots) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // ImGui settles in a few frames
    first = Screenshot("frame1");
    ASSERT_GT(first.image.width, 0) << "import wrote no screenshot";
    area = FindArea(first);
    EXPECT_GT(area.bottom - area.top, 500) << "no drawing area found";
    EXPECT_GT(area.width, 1000);
    ExpectTheCircumcircle(first, area);
    ExpectBarsWithText(first, area);
  }

  Key("ctrl+n");
  ASSERT_TRUE(StatusHas("| frame 2 |")) << Log();
  if (screenshots) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    second = Screenshot("frame2");
    EXPECT_GT(ChangedPixels(first, second, area), 10) << "C did not move between frames 1 and 2";
  }

  Key("ctrl+f");
  ASSERT_TRUE(WaitFor([&] { return FrameInStatus() > 5; }, 15)) << Log();
  WaitFor([&] { return FpsInStatus() > 0; }, 3);
  const double fps = FpsInStatus();
  RecordProperty("fps", std::to_string(fps));
  std::printf("circumference in the window under Xvfb: %.1f frames per second\n", fps);
  Key("ctrl+f");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const int stopped = FrameInStatus();
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_EQ(FrameInStatus(), stopped) << "the animation did not stop";

  Key("ctrl+1");
  ASSERT_TRUE(StatusHas("wrote og_camera.txt")) << Log();
  EXPECT_EQ(Slurp(folder_ / "og_camera.txt"), "xyCoordinates( -12.000, 12.000, -8.000, 8.000 );\n");

  // An arrow key moves the image by 5%, and the moved view stays for the next frames.
  Key("Left");
  Key("ctrl+n");
  ASSERT_TRUE(WaitFor([&] { return FrameInStatus() == stopped + 1; }, 5)) << Log();
  fs::remove(folder_ / "og_camera.txt");
  Key("ctrl+1");
  ASSERT_TRUE(WaitFor([&] { return fs::exists(folder_ / "og_camera.txt"); }, 5)) << Log();
  EXPECT_EQ(Slurp(folder_ / "og_camera.txt"), "xyCoordinates( -10.800, 13.200, -8.000, 8.000 );\n");

  const std::vector<SceneInfo> gallery = SceneRegistry::Instance().Sorted();
  std::size_t i = 0;
  while (i < gallery.size() && gallery[i].name != "circumference") ++i;
  ASSERT_LT(i + 1, gallery.size());
  Key("Next");
  EXPECT_TRUE(StatusHas(gallery[i + 1].name + " | ")) << Log();
  EXPECT_TRUE(StatusHas("| frame 1 |")) << Log();

  Key("ctrl+q");
  EXPECT_EQ(og_->WaitExit(5), 0) << Log();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_LT(seconds, 60);
}

// The mean brightness of the cells (`cell` pixels square) of a picture's region from (x0, y0).
std::vector<int> CellBrightness(const Image& image, int x0, int y0, int width, int height, int cell) {
  std::vector<int> cells;
  for (int cy = 0; cy + cell <= height; cy += cell)
    for (int cx = 0; cx + cell <= width; cx += cell) {
      long sum = 0;
      for (int y = cy; y < cy + cell; ++y)
        for (int x = cx; x < cx + cell; ++x) {
          const auto p = image.Pixel(x0 + x, y0 + y);
          sum += (p[0] + p[1] + p[2]) / 3;
        }
      cells.push_back(static_cast<int>(sum / (cell * cell)));
    }
  return cells;
}

// The solids' scenes in the window: each shows its first frame, and the drawing area holds the
// picture `og render` makes at the area's size — compared cell by cell (16 px), as OpenGL in the
// window and the CPU renderer differ only in antialiasing and shading within a cell.
TEST_F(ViewerXvfb, RunsTheSolidsScenes) {
  if (!OnPath("import")) GTEST_SKIP() << "needs ImageMagick's import for the screenshots";
  for (const std::string scene : {"boolean_operations", "steinmetz_solid", "drilled_block", "moving_boolean", "section_of_solid",
                                  "menger_sponge", "kardan_cut_open"}) {
    SCOPED_TRACE(scene);
    fs::remove(folder_ / "status.txt");
    StartOg(scene);
    window_ = FindWindow();
    ASSERT_FALSE(window_.empty()) << Log();
    X("xdotool windowfocus --sync " + window_);
    ASSERT_TRUE(StatusHas(scene + " | ", 60) && StatusHas("| frame 1 |", 60)) << Log();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // ImGui settles in a few frames
    const Pixels shot = Screenshot(scene);
    ASSERT_GT(shot.image.width, 0) << "import wrote no screenshot";
    Area area = FindArea(shot);
    // The area's width from the right: the window ends where the screen's black begins (axes
    // drawn across the area's top rows would end a search for white from the left).
    area.width = shot.image.width;
    while (area.width > 0 && shot.Brightness(area.width - 1, area.top + 3) == 0) --area.width;
    const int height = area.bottom - area.top;
    ASSERT_GT(height, 400) << "no drawing area found";
    ASSERT_GT(area.width, 1000);
    const fs::path reference = folder_ / (scene + "_render.png");
    int status = 0;
    Shell("'" OG_EXE "' render " + scene + " --size " + std::to_string(area.width) + "x" + std::to_string(height) + " --out '" +
              reference.string() + "' 2>&1",
          &status);
    ASSERT_EQ(status, 0) << "og render " << scene << " failed";
    const Image rendered = ReadPng(reference.string());
    const int cell = 16;
    const std::vector<int> in_window = CellBrightness(shot.image, 0, area.top, area.width, height, cell);
    const std::vector<int> in_file = CellBrightness(rendered, 0, 0, area.width, height, cell);
    int drawn = 0, differ = 0;
    for (std::size_t i = 0; i < in_window.size(); ++i) {
      drawn += in_file[i] < 240;
      differ += std::abs(in_window[i] - in_file[i]) > 24;
    }
    std::printf("%s in the window: %d of %zu cells drawn, %d differ from og render\n", scene.c_str(), drawn, in_window.size(), differ);
    EXPECT_GT(drawn, static_cast<int>(in_window.size()) / 20) << "the scene draws almost nothing";
    EXPECT_LE(differ, static_cast<int>(in_window.size()) / 50) << "the window does not show what og render draws";
    Key("ctrl+q");
    EXPECT_EQ(og_->WaitExit(10), 0) << Log();
  }
}

// Pixels of a face's antialiased border with the white background: neutral greys lighter than
// cast_shadows' floor (111) and darker than white. With one sample a pixel there are none; the
// line antialiasing, which stays, makes few of them (the floor lies behind every line).
int FloorRimPixels(const Pixels& shot, const Area& a) {
  int rim = 0;
  for (int y = a.top; y < a.bottom; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto p = shot.image.Pixel(x, y);
      const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
      rim += hi - lo <= 3 && lo >= 125 && hi <= 245;
    }
  return rim;
}

// The animation runs on drafts (one sample a pixel) and the frame it stops on is drawn again
// multisampled: the floor's edge is stepped while it runs and smooth before and after.
TEST_F(ViewerXvfb, AnimatesDraftsAndStandsStillMultisampled) {
  if (!OnPath("import")) GTEST_SKIP() << "needs ImageMagick's import for the screenshots";
  StartOg("cast_shadows");
  window_ = FindWindow();
  ASSERT_FALSE(window_.empty()) << Log();
  X("xdotool windowfocus --sync " + window_);
  ASSERT_TRUE(StatusHas("cast_shadows | Perspective | frame 1 |", 60)) << Log();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // ImGui settles in a few frames
  const Pixels first = Screenshot("still1");
  ASSERT_GT(first.image.width, 0) << "import wrote no screenshot";
  const Area area = FindArea(first);
  ASSERT_GT(area.bottom - area.top, 400) << "no drawing area found";
  Key("ctrl+f");
  ASSERT_TRUE(WaitFor([&] { return FrameInStatus() > 3; }, 30)) << Log();
  const Pixels running = Screenshot("running");
  Key("ctrl+f");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const int stopped = FrameInStatus();
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  ASSERT_EQ(FrameInStatus(), stopped) << "the animation did not stop";
  const Pixels still = Screenshot("still2");
  const int rim_first = FloorRimPixels(first, area), rim_running = FloorRimPixels(running, area),
            rim_still = FloorRimPixels(still, area);
  std::printf("floor rim pixels: %d at frame 1, %d while running, %d stopped at frame %d\n", rim_first, rim_running,
              rim_still, stopped);
  EXPECT_GT(rim_first, 500) << "the first frame is not multisampled";
  EXPECT_GT(rim_still, 500) << "the frame the animation stopped on is not drawn again multisampled";
  EXPECT_LT(rim_running, rim_still / 10) << "the running animation is multisampled";
  Key("ctrl+q");
  EXPECT_EQ(og_->WaitExit(10), 0) << Log();
}

// The Image menu hands the 3D frame to POV-Ray: its scene file, and its picture rendered by
// povray at the size of the drawing area. The menu's places are ImGui's layout of the bar's
// font: "Image" is the second menu, its POV-Ray items the fifth and sixth lines.
TEST_F(ViewerXvfb, ImageMenuExportsToPovray) {
  if (!OnPath("povray")) GTEST_SKIP() << "povray is not installed (Debian package povray)";
  StartOg("some_objects");
  window_ = X("xdotool search --sync --name 'opengeom'");
  window_ = window_.substr(0, window_.find('\n'));
  ASSERT_FALSE(window_.empty()) << Log();
  X("xdotool windowfocus --sync " + window_);
  ASSERT_TRUE(StatusHas("some_objects | Perspective | frame 1 |", 30)) << Log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto choose = [&](int y) {
    X("xdotool mousemove --window " + window_ + " 80 9 click 1");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    X("xdotool mousemove --window " + window_ + " 150 " + std::to_string(y) + " click 1");
  };
  choose(116);  // Export POV-Ray scene
  ASSERT_TRUE(StatusHas("wrote some_objects_1.pov")) << Log();
  EXPECT_EQ(Slurp(folder_ / "some_objects_1.pov").substr(0, 22), "// A frame of opengeom");
  choose(135);  // Render with POV-Ray (PNG)
  ASSERT_TRUE(StatusHas("wrote some_objects_1_povray.png", 60)) << Log();
  const Image picture = ReadPng((folder_ / "some_objects_1_povray.png").string());
  EXPECT_GT(picture.width, 1000);
  EXPECT_GT(picture.height, 500);
  Key("ctrl+q");
  EXPECT_EQ(og_->WaitExit(5), 0) << Log();
}

// A missing model file: the error shows (status line and message box), the window keeps
// answering — the animation refuses to start with a hint, Escape closes the box, Ctrl+Q quits.
TEST_F(ViewerXvfb, MissingModelIsShownAndTheWindowStaysUsable) {
  const fs::path scene = folder_ / "missing_model.cpp";
  std::ofstream(scene) << "#include \"opengeom.h\"\n#include \"defaults3d.h\"\nCad3Data D;\n"
                          "void Scene::Init( ) { D.ReadNewMember( \"no_such_model.obj\" ); }\n"
                          "void Scene::Draw( ) { D.Shade( ); }\n";
  StartOg(scene.string());
  window_ = FindWindow();
  ASSERT_FALSE(window_.empty()) << Log();
  X("xdotool windowfocus --sync " + window_);
  ASSERT_TRUE(StatusHas("error: missing_model.cpp: Scene::Init in frame 1: Cad3Data::ReadNewMember: cannot find the model file 'no_such_model.obj'", 30))
      << Log();
  if (OnPath("import")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_GT(Screenshot("error").image.width, 0);
  }
  Key("Escape");  // closes the message box, not the window
  Key("ctrl+f");
  EXPECT_TRUE(StatusHas("the scene is stopped by its error")) << Log();
  Key("ctrl+q");
  EXPECT_EQ(og_->WaitExit(5), 0) << Log();
}

// A user's scene that crashes in frame 3: the worker it ran in is gone, the window stays with the
// last good picture (frame 2's circle) and says what happened; a restart begins a new worker.
TEST_F(ViewerXvfb, ACrashingSceneLeavesTheWindowAndItsLastPicture) {
  const fs::path scene = folder_ / "late_crash.cpp";
  std::ofstream(scene) << "#include \"opengeom.h\"\nCirc2d K;\n"
                          "void Scene::Init( ) { K.Def( Black, P2d( 0, 1.8 ), std::sqrt( 16 + 1.8 * 1.8 ) ); }\n"
                          "void Scene::Draw( ) { K.Draw( THICK ); if ( FrameNum( ) == 3 ) { volatile int* p = nullptr; *p = 1; } }\n"
                          "void Scene::Animate( ) { }\nvoid Scene::CleanUp( ) { }\n"
                          "void Projection::Def( ) { if ( VeryFirstTime( ) ) xyCoordinates( -12.0, 12.0, -8.0, 8.0 ); }\n";
  StartOg(scene.string());
  window_ = FindWindow();
  ASSERT_FALSE(window_.empty()) << Log();
  X("xdotool windowfocus --sync " + window_);
  ASSERT_TRUE(StatusHas("late_crash | 2D | frame 1 |", 30)) << Log();
  Key("ctrl+n");
  ASSERT_TRUE(StatusHas("| frame 2 |")) << Log();
  Key("ctrl+n");
  ASSERT_TRUE(StatusHas("error: late_crash.cpp: Scene::Draw in frame 3: crashed (segmentation fault, SIGSEGV)")) << Log();
  EXPECT_NE(Slurp(folder_ / "og.log").find("og: error: late_crash.cpp: Scene::Draw in frame 3: crashed"), std::string::npos)
      << Log();
  if (OnPath("import")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    Key("Escape");  // the message box
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const Pixels shot = Screenshot("after_crash");
    ASSERT_GT(shot.image.width, 0);
    ExpectTheCircumcircle(shot, FindArea(shot));  // the circle of frame 2 is still there
  }
  Key("ctrl+shift+r");
  ASSERT_TRUE(StatusHas("late_crash | 2D | frame 1 |")) << Log();
  Key("ctrl+n");
  EXPECT_TRUE(StatusHas("| frame 2 |")) << Log();
  Key("ctrl+q");
  EXPECT_EQ(og_->WaitExit(5), 0) << Log();
}

// A disc of radius 2 at (x, 0) in the window -8..8 × -4.5..4.5; `error` breaks line 2.
std::string DiscScene(double x, bool error = false) {
  return "#include \"opengeom.h\"\n" + std::string(error ? "Circ2d K = nonsense;\n" : "Circ2d K;\n") +
         "void Scene::Init( ) { K.Def( Black, P2d( " + std::to_string(x) + ", 0 ), 2, FILLED ); AllowRestart( ); }\n"
         "void Scene::Draw( ) { K.Draw( THICK ); }\nvoid Scene::Animate( ) { }\nvoid Scene::CleanUp( ) { }\n"
         "void Projection::Def( ) { if ( VeryFirstTime( ) ) xyCoordinates( -8.0, 8.0, -4.5, 4.5 ); }\n";
}

// Whether the disc at world x is drawn in the area (the 2D view fits -8..8 × -4.5..4.5 with 5%).
bool DiscAt(const Pixels& shot, const Area& a, double x) {
  const double w = a.width, h = a.bottom - a.top, s = std::min(w / 16, h / 9) / 1.1;
  return shot.DarkestNear(w / 2 + x * s, a.top + h / 2, 0) < 64;
}

// Saving the scene file swaps the new scene in at the same frame; a compile error shows with its
// file and line while the old picture stays; a deleted file is waited for.
TEST_F(ViewerXvfb, ReloadsTheSceneFileOnSave) {
  const fs::path scene = folder_ / "reload_me.cpp";
  std::ofstream(scene) << DiscScene(-5);
  StartOg(scene.string());
  window_ = FindWindow();
  ASSERT_FALSE(window_.empty()) << Log();
  X("xdotool windowfocus --sync " + window_);
  ASSERT_TRUE(StatusHas("reload_me | 2D | frame 1 |", 60)) << Log();
  Key("ctrl+n");
  ASSERT_TRUE(StatusHas("| frame 2 |")) << Log();
  const bool screenshots = OnPath("import");
  if (screenshots) {
    const Pixels before = Screenshot("reload_before");
    const Area a = FindArea(before);
    EXPECT_TRUE(DiscAt(before, a, -5));
    EXPECT_FALSE(DiscAt(before, a, 5));
  }
  {  // saved as vim does: a new file renamed over the old one
    std::ofstream(folder_ / ".reload_me.cpp.swp") << DiscScene(5);
    fs::rename(folder_ / ".reload_me.cpp.swp", scene);
  }
  ASSERT_TRUE(StatusHas("reloaded: ", 60)) << Log();
  EXPECT_EQ(FrameInStatus(), 2) << "the frame is kept";
  if (screenshots) {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const Pixels after = Screenshot("reload_after");
    const Area a = FindArea(after);
    EXPECT_FALSE(DiscAt(after, a, -5));
    EXPECT_TRUE(DiscAt(after, a, 5));
  }
  std::ofstream(scene) << DiscScene(0, true);
  ASSERT_TRUE(StatusHas("reload_me.cpp:2:", 60)) << Log();
  // gcc's words or clang's
  EXPECT_TRUE(std::regex_search(Status(), std::regex("error: reload_me\\.cpp:2: (\\S+nonsense\\S+ was not declared in this "
                                                    "scope|use of undeclared identifier 'nonsense') \\(the last good scene runs on\\)")))
      << Log();
  EXPECT_EQ(Status().find(scene.string()), std::string::npos) << "the file is named once, as file:line: " << Log();
  if (screenshots) {
    const Pixels broken = Screenshot("reload_error");
    EXPECT_TRUE(DiscAt(broken, FindArea(broken), 5)) << "the old picture stays";
  }
  fs::remove(scene);
  EXPECT_TRUE(StatusHas("reload_me.cpp is gone: waiting for it to come back")) << Log();
  std::ofstream(scene) << DiscScene(0);
  EXPECT_TRUE(StatusHas("reloaded: ", 60)) << Log();
  Key("ctrl+q");
  EXPECT_EQ(og_->WaitExit(10), 0) << Log();
}


// A box on a floor under a lamp at (6, 0, 8), casting its shadow; nothing marks the lamp.
const char* kLampScene =
    "#include \"opengeom.h\"\n"
    "Poly3d Floor;\nBox Block;\n"
    "void Scene::Init( ) { Floor.Def( Gray, { P3d( -10, -10, 0 ), P3d( 10, -10, 0 ), P3d( 10, 10, 0 ), P3d( -10, 10, 0 ) } );\n"
    "  Block.Def( Red, P3d( -1.5, -1.5, 0 ), P3d( 1.5, 1.5, 3 ) ); CastShadows( ); PointLight( 6, 0, 8 ); }\n"
    "void Scene::Draw( ) { Floor.Shade( ); Block.Shade( ); }\nvoid Scene::Animate( ) { }\nvoid Scene::CleanUp( ) { }\n"
    "void Projection::Def( ) { if ( VeryFirstTime( ) ) DefaultCamera( 25, -20, 18 ); }\n";

// The pixels of the lamp's orange mark (0.95, 0.5, 0.1) in the drawing area.
int OrangePixels(const Pixels& shot, const Area& a) {
  int n = 0;
  for (int y = a.top; y < a.bottom; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto p = shot.image.Pixel(x, y);
      n += std::abs(p[0] - 242) < 24 && std::abs(p[1] - 128) < 24 && std::abs(p[2] - 26) < 24;
    }
  return n;
}

// Under a point light the Light menu moves the lamp: turned about the camera's target and brought
// nearer, marked where it is, the shadow following it; "Scene's light" puts it back.
TEST_F(ViewerXvfb, TheLightMenuMovesALampAndMarksIt) {
  if (!OnPath("import")) GTEST_SKIP() << "needs ImageMagick's import for the screenshots";
  const fs::path scene = folder_ / "lamp_scene.cpp";
  std::ofstream(scene) << kLampScene;
  StartOg(scene.string());
  window_ = FindWindow();
  ASSERT_FALSE(window_.empty()) << Log();
  X("xdotool windowfocus --sync " + window_);
  ASSERT_TRUE(StatusHas("lamp_scene | Perspective | frame 1 |", 90)) << Log();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Pixels before = Screenshot("lamp_before");
  const Area area = FindArea(before);
  EXPECT_EQ(OrangePixels(before, area), 0);
  // The Light menu (ImGui's layout of the bar: the fifth menu) and the row of an item in it.
  const auto choose = [&](int y) {
    X("xdotool mousemove --window " + window_ + " 326 9 click 1");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    X("xdotool mousemove --window " + window_ + " 360 " + std::to_string(y) + " click 1");
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
  };
  choose(36);  // Turn lamp left 15 deg: (6, 0, 8) about the target (the origin), 15° clockwise seen from above
  ASSERT_TRUE(StatusHas("lamp at (5.80, -1.55, 8.00)")) << Log();
  const Pixels turned = Screenshot("lamp_turned");
  EXPECT_GT(OrangePixels(turned, area), 20) << "the lamp is not marked";
  EXPECT_GT(ChangedPixels(before, turned, area), 500) << "the shadow did not follow the lamp";
  choose(112);  // Lamp nearer: four fifths of the distance
  ASSERT_TRUE(StatusHas("lamp at (4.64, -1.24, 6.40)")) << Log();
  const Pixels nearer = Screenshot("lamp_nearer");
  EXPECT_GT(ChangedPixels(turned, nearer, area), 200) << "the shadow did not grow";
  choose(155);  // Scene's light
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Pixels back = Screenshot("lamp_back");
  EXPECT_EQ(OrangePixels(back, area), 0);
  EXPECT_LT(ChangedPixels(before, back, area), 20) << "not the scene's own lamp again";
  Key("ctrl+q");
  EXPECT_EQ(og_->WaitExit(10), 0) << Log();
}

}  // namespace
}  // namespace og
