// User scenes run in a worker process: whatever the scene does — crash, throw anything, loop,
// eat memory, end the program — og prints one line naming the file, the function and the frame,
// writes no file, and goes on; and a frame through the worker is the frame drawn in process.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "og/app/frame_json.h"
#include "og/app/scene_host.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_worker.h"
#include "og/core/error.h"
#include "og_command.h"

namespace og {
namespace {

using namespace og_command;
using Clock = std::chrono::steady_clock;

fs::path Folder() {
  static const fs::path folder = TempFolder("worker");
  return folder;
}

// One scene for every way of failing, chosen by $OG_TEST_MODE when it runs, so that it is compiled
// once. (The handbook header brings std::getenv, std::abort, std::exit, std::vector and
// std::runtime_error; a scene cannot include system headers itself: its text is wrapped into a
// namespace.)
constexpr const char* kMisbehave = R"(#include "opengeom.h"
extern "C" int raise( int );
bool Mode( const char* m ) { const char* e = std::getenv( "OG_TEST_MODE" ); return e && std::string( e ) == m; }
void Null( ) { volatile int* p = nullptr; *p = 1; }
struct Globals {
  Globals( ) {
    if ( Mode( "global_throw" ) ) throw og::Error( "Bad: not today" );
    if ( Mode( "global_segv" ) ) Null( );
  }
} globals;
volatile int seven = 7, zero = 0;
std::vector<std::vector<char>> heap;
Circ2d K;
void Scene::Init( ) {
  K.Def( Black, P2d( 0, 0 ), 3 );
  if ( Mode( "segv_init" ) ) Null( );
  if ( Mode( "throw_int_init" ) ) throw 42;
}
void Scene::Draw( ) {
  K.Draw( THIN );
  if ( Mode( "fpe_draw" ) ) { volatile int x = seven / zero; (void)x; }
  if ( Mode( "bus_draw" ) ) raise( 7 );  // SIGBUS on Linux
  if ( Mode( "abort_draw" ) ) std::abort( );
  if ( Mode( "exit_draw" ) ) std::exit( 3 );
  if ( Mode( "segv_draw" ) ) Null( );
  if ( Mode( "throw_text_draw" ) ) throw "no";
  if ( Mode( "throw_runtime_draw" ) ) throw std::runtime_error( "my own words" );
  if ( Mode( "hang_draw2" ) && FrameNum( ) == 2 ) for ( volatile int i = 0; ; ) i = i + 1;
  if ( Mode( "forever_draw" ) ) for ( volatile int i = 0; ; ) i = i + 1;
  if ( Mode( "hungry_draw" ) ) for ( ;; ) heap.emplace_back( 1 << 24, 'x' );
}
void Scene::Animate( ) { if ( Mode( "segv_animate3" ) && FrameNum( ) == 3 ) Null( ); }
void Scene::CleanUp( ) { }
void Projection::Def( ) { if ( VeryFirstTime( ) ) xyCoordinates( -12, 12, -8, 8 ); }
)";

// At a path that stays the same from one test process to the next (ctest runs each test alone),
// so that the compiled scene is found in the cache after the first; written by renaming, as
// tests run in parallel.
fs::path SceneFile() {
  static const fs::path file = [] {
    const fs::path folder = fs::temp_directory_path() / "og_test_scene_worker";
    fs::create_directories(folder);
    const fs::path f = folder / "misbehave.cpp";
    if (Slurp(f) != kMisbehave) {
      const fs::path temp = folder / ("misbehave.cpp." + std::to_string(getpid()));
      std::ofstream(temp) << kMisbehave;
      fs::rename(temp, f);
    }
    return f;
  }();
  return file;
}

// og COMMAND on the scene with $OG_TEST_MODE set to `mode`.
Result OgMode(const std::string& mode, const std::string& command, const std::string& options) {
  return Shell("OG_TEST_MODE=" + mode + " '" + std::string(OG_EXE) + "' " + command + " '" + SceneFile().string() + "' " + options);
}

// og run FILE --render, expecting the one-line error `needle` and no picture.
void ExpectSceneFails(const std::string& mode, const std::string& needle, const std::string& options = "") {
  SCOPED_TRACE(mode);
  const fs::path png = Folder() / (mode + ".png");
  const Result r = OgMode(mode, "run", "--render --out '" + png.string() + "' " + options);
  ExpectOneLineError(r, "misbehave.cpp: " + needle);
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(fs::exists(png));
}

TEST(SceneWorker, TheSceneRunsWhenItBehaves) {
  const fs::path png = Folder() / "fine.png";
  const Result r = OgMode("fine", "run", "--render --size 160x100 --out '" + png.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(png), 100u);
}

TEST(SceneWorker, ACrashInInitIsOneLineNamingTheFunction) {
  ExpectSceneFails("segv_init", "Scene::Init in frame 1: crashed (segmentation fault, SIGSEGV)");
}

TEST(SceneWorker, EachCrashSignalIsNamed) {
  ExpectSceneFails("fpe_draw", "Scene::Draw in frame 1: crashed (arithmetic error, SIGFPE)");
  ExpectSceneFails("bus_draw", "Scene::Draw in frame 1: crashed (bus error, SIGBUS)");
  ExpectSceneFails("abort_draw", "Scene::Draw in frame 1: aborted (SIGABRT)");
  ExpectSceneFails("exit_draw", "Scene::Draw in frame 1: ended the program (exit status 3)");
}

TEST(SceneWorker, TheFrameOfACrashInAnimateIsNamed) {
  ExpectSceneFails("segv_animate3", "Scene::Animate in frame 3: crashed (segmentation fault, SIGSEGV)", "--frame 5");
}

TEST(SceneWorker, AnythingThrownIsNamed) {
  ExpectSceneFails("throw_int_init", "Scene::Init in frame 1: threw a value of type int (scenes throw og::Error)");
  ExpectSceneFails("throw_text_draw", "Scene::Draw in frame 1: threw a value of type char const*");
  ExpectSceneFails("throw_runtime_draw", "Scene::Draw in frame 1: my own words");
}

TEST(SceneWorker, GlobalObjectsThatFailAreNamed) {
  ExpectSceneFails("global_throw", "the scene's global objects: Bad: not today");
  ExpectSceneFails("global_segv", "the scene's global objects: crashed (segmentation fault, SIGSEGV)");
}

TEST(SceneWorker, AHangingDrawMeetsTheTimeout) {
  const auto start = Clock::now();
  ExpectSceneFails("hang_draw2", "Scene::Draw in frame 2: did not return within 1 s (--timeout)", "--timeout 1 --frame 2");
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 20);
}

TEST(SceneWorker, MemoryRunOutIsNamed) {
  if (!SceneLimits::MemoryLimitEnforced()) GTEST_SKIP() << "no memory limit under AddressSanitizer";
  ExpectSceneFails("hungry_draw", "Scene::Draw in frame 1: ran out of memory (the limit is 256 MB: --memory)", "--memory 256M");
}

TEST(SceneWorker, OgFramePrintsNothingButTheError) {
  const Result r = OgMode("segv_draw", "frame", "--json");
  ExpectOneLineError(r, "misbehave.cpp: Scene::Draw in frame 1: crashed");
  EXPECT_EQ(r.out, "");
}

// The worker goes with og: og killed while the scene hangs leaves no process behind.
TEST(SceneWorker, EndsWithOg) {
  const fs::path file = SceneFile();
  const pid_t og = fork();
  ASSERT_GE(og, 0);
  if (og == 0) {
    setenv("OG_TEST_MODE", "forever_draw", 1);
    const std::string out = (Folder() / "forever.png").string();
    execl(OG_EXE, OG_EXE, "render", file.c_str(), "--timeout", "0", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // The worker is og's child; wait until it runs (the scene is compiled and loaded).
  std::string children;
  for (int i = 0; i < 600 && children.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    children = Shell("pgrep -f scene-worker -P " + std::to_string(og)).out;
  }
  ASSERT_FALSE(children.empty());
  const std::string worker = children.substr(0, children.find('\n'));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(og, SIGKILL);
  waitpid(og, nullptr, 0);
  bool gone = false;
  for (int i = 0; i < 100 && !gone; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    gone = Shell("kill -0 " + worker + " 2>/dev/null").status != 0;
  }
  EXPECT_TRUE(gone) << "worker " << worker;
}

// The same gallery scene drawn in this process and in a worker gives the same frame, to the bit.
TEST(SceneWorker, FramesThroughTheWorkerAreTheFramesDrawnInProcess) {
  SetSceneWorkerProgram(OG_EXE);
  for (const char* name : {"circumference", "torus_as_locus2", "rocking_horse", "cats_and_dog1", "mandelbrot_set1"}) {
    SCOPED_TRACE(name);
    const SceneInfo* info = SceneRegistry::Instance().Find(name);
    ASSERT_NE(info, nullptr);
    const std::unique_ptr<SceneHost> local = OpenScene(*info);
    SceneWorker worker(*info, SceneLimits());
    local->Start();
    worker.Start();
    for (int k : {1, 4}) {
      const std::string here = FrameToJson(local->DrawFrame(k));
      const std::string there = FrameToJson(worker.DrawFrame(k));
      EXPECT_EQ(here, there) << "frame " << k;
      EXPECT_EQ(worker.FrameNum(), k);
    }
    EXPECT_EQ(worker.SceneView().camera, local->SceneView().camera);
  }
}

// After a crash the worker is gone and its error stays; Start begins a fresh worker.
TEST(SceneWorker, StartAfterACrashBeginsAnew) {
  SetSceneWorkerProgram(OG_EXE);
  SceneInfo info;
  info.name = "circumference";
  info.source = "circumference.cpp";
  SceneLimits limits;
  limits.timeout_seconds = 0.5;
  SceneWorker worker(info, limits);
  worker.Start();
  const int first = worker.Pid();
  EXPECT_GT(first, 0);
  kill(first, SIGSEGV);
  try {
    worker.DrawFrame(2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("circumference.cpp: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("crashed (segmentation fault, SIGSEGV)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(worker.Pid(), -1);
  EXPECT_THROW(worker.Draw(), Error);
  worker.Start();
  EXPECT_GT(worker.Pid(), 0);
  EXPECT_NE(worker.Pid(), first);
  EXPECT_EQ(worker.DrawFrame(3).number, 3);
}

}  // namespace
}  // namespace og
