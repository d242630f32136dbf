// Live reload of a user's scene file: the compiler's first error, the file watcher (writes in
// place, saves by rename, deletion), the compiled-scene cache over the included files, and
// `og render --watch` rewriting its picture on every save (its pixels), keeping it on a compile
// error, ending on SIGTERM.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <string>
#include <thread>

#include "og/app/file_watcher.h"
#include "og/app/scene_compiler.h"
#include "og/app/scene_loader.h"
#include "og/core/error.h"
#include "og/core/installation.h"
#include "og/core/read_file.h"
#include "og/core/color.h"
#include "og/render/image.h"
#include "og_command.h"

namespace og {
namespace {

namespace fs = std::filesystem;
using og_command::Slurp;
using og_command::TempFolder;
using Clock = std::chrono::steady_clock;

bool WaitFor(const std::function<bool()>& condition, double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

// As an editor that saves by rename does (vim, VS Code): a new file moved over the old one.
void SaveByRename(const fs::path& file, const std::string& text) {
  const fs::path temp = file.string() + ".swp";
  std::ofstream(temp) << text;
  fs::rename(temp, file);
}

void SaveInPlace(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// A disc of radius 2 at (x, 0), filled black, in the window -8..8 × -4.5..4.5.
std::string DiscScene(double x, const std::string& include = "") {
  return "#include \"opengeom.h\"\n" + include +
         "Circ2d K;\n"
         "void Scene::Init( ) { K.Def( Black, P2d( " + std::to_string(x) + ", 0 ), 2, FILLED ); }\n"
         "void Scene::Draw( ) { K.Draw( THICK ); }\n"
         "void Scene::Animate( ) { }\nvoid Scene::CleanUp( ) { }\n"
         "void Projection::Def( ) { if ( VeryFirstTime( ) ) xyCoordinates( -8.0, 8.0, -4.5, 4.5 ); }\n";
}

// ---------------------------------------------------------------- the compiler's first error

TEST(CompilerError, FirstErrorLineGivesFileLineAndColumn) {
  const std::string gcc =
      "In file included from /tmp/x/scene123.cpp:7:\n"
      "/tmp/x/my.cpp: In function 'void og_scene_user_my::Scene::Init()':\n"
      "/tmp/x/my.cpp:3:23: error: 'Q' was not declared in this scope\n"
      "    3 | void Scene::Init( ) { Q.Def( ); }\n"
      "/tmp/x/my.cpp:5:1: error: expected ';' before '}' token\n";
  const CompilerError e = FirstCompilerError(gcc);
  EXPECT_EQ(e.file, "/tmp/x/my.cpp");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.column, 23);
  EXPECT_EQ(e.text, "'Q' was not declared in this scope");
  EXPECT_EQ(e.Message(), "/tmp/x/my.cpp:3:23: 'Q' was not declared in this scope");
  const CompilerError fatal = FirstCompilerError("/a/b.cpp:2:10: fatal error: foo.h: No such file or directory\n");
  EXPECT_EQ(fatal.line, 2);
  EXPECT_EQ(fatal.text, "foo.h: No such file or directory");
  const CompilerError none = FirstCompilerError("c++: internal compiler error: Killed (program cc1plus)\nmore\n");
  EXPECT_EQ(none.line, 0);
  EXPECT_EQ(none.Message(), "c++: internal compiler error: Killed (program cc1plus)");
}

TEST(CompilerError, BriefNamesTheFileOnceWithItsLine) {
  const CompilerError e = FirstCompilerError("my.cpp:3:23: error: 'Q' was not declared in this scope\n");
  EXPECT_EQ(e.Brief(), "my.cpp:3: 'Q' was not declared in this scope");
  EXPECT_EQ(FirstCompilerError("c++: fatal error: Killed\n").Brief(), "c++: fatal error: Killed");
}

// ---------------------------------------------------------------- the file watcher

class Watcher : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = TempFolder("watcher");
    file_ = folder_ / "scene.cpp";
    other_ = folder_ / "other.cpp";
    SaveInPlace(file_, "1");
    SaveInPlace(other_, "1");
    watcher_.Watch({file_.string()});
  }
  std::set<std::string> Next(double seconds = 2) {
    std::set<std::string> changes;
    WaitFor([&] { return !(changes = watcher_.Changes()).empty(); }, seconds);
    return changes;
  }
  fs::path folder_, file_, other_;
  FileWatcher watcher_;
};

TEST_F(Watcher, SeesAWriteInPlaceOnlyOfTheWatchedFile) {
  SaveInPlace(other_, "2");
  EXPECT_TRUE(Next(0.2).empty()) << "a file that is not watched";
  SaveInPlace(file_, "2");
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()});
  EXPECT_TRUE(watcher_.Changes().empty()) << "one save, one change";
}

TEST_F(Watcher, SeesASaveByRenameAgainAndAgain) {
  for (int i = 0; i < 3; ++i) {
    SaveByRename(file_, std::to_string(i));
    EXPECT_EQ(Next(), std::set<std::string>{file_.string()}) << "save " << i;
  }
}

TEST_F(Watcher, SeesADeletedFileAndItsReturn) {
  fs::remove(file_);
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()});
  EXPECT_EQ(watcher_.Missing(), std::vector<std::string>{file_.string()});
  SaveInPlace(file_, "back");
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()});
  EXPECT_TRUE(watcher_.Missing().empty());
}

// The reloader watches the files again after every compile: a save made during the compile must
// still come out of the next Changes().
TEST_F(Watcher, KeepsASaveMadeBeforeTheFilesAreWatchedAgain) {
  SaveInPlace(file_, "2");
  watcher_.Watch({file_.string()});
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()}) << "the same files";
  fs::remove(file_);
  watcher_.Watch({file_.string(), other_.string()});
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()}) << "a file more in the same folder";
  SaveInPlace(other_, "3");
  watcher_.Watch({file_.string()});
  EXPECT_TRUE(Next(0.2).empty()) << "a file no longer watched";
}

// More events than the kernel queues for a watcher (fs.inotify.max_queued_events) come before the
// save, which is then dropped with them: the overflow must count as a change of every file.
TEST_F(Watcher, ASaveDroppedByAFullQueueIsNotLost) {
  const long queued = std::stol(Slurp("/proc/sys/fs/inotify/max_queued_events"));
  if (queued > 200000) GTEST_SKIP() << "fs.inotify.max_queued_events is " << queued << ": too many files to make";
  for (long i = 0; i < queued / 3 + 100; ++i) {  // made, closed, deleted: three events a file
    fs::path f = folder_ / "f";
    f += std::to_string(i);
    std::ofstream{f};
    fs::remove(f);
  }
  SaveInPlace(file_, "2");
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()});
}

// A folder deleted with the watched file and made again without it: the file counts as changed,
// so the reader finds it missing.
TEST_F(Watcher, TellsOfAFileGoneWithItsFolder) {
  fs::remove_all(folder_);
  watcher_.Changes();  // the folder's end is read
  fs::create_directories(folder_);
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()});
  EXPECT_EQ(watcher_.Missing(), std::vector<std::string>{file_.string()});
}

TEST_F(Watcher, FindsTheFolderAgainWhenItIsMadeAnew) {
  fs::remove_all(folder_);
  watcher_.Changes();  // the folder's end is read
  fs::create_directories(folder_);
  SaveInPlace(file_, "again");
  EXPECT_EQ(Next(), std::set<std::string>{file_.string()});
}

// ---------------------------------------------------------------- the cache of compiled scenes

TEST(SceneCompilerCache, KeysOnTheSceneAndTheFilesItIncludes) {
  const fs::path folder = TempFolder("compiler_cache");
  const fs::path scene = folder / "with_header.cpp", header = folder / "radius.h";
  SaveInPlace(header, "const double kRadius = 2;\n");
  SaveInPlace(scene, DiscScene(0, "#include \"radius.h\"\n"));
  SceneCompiler compiler;
  const LoadedSceneFile first = LoadSceneFile(scene.string(), compiler);
  EXPECT_EQ(first.includes, (std::vector<std::string>{scene.string(), header.string()}))
      << "the scene and its own header, not opengeom's or the system's";
  EXPECT_TRUE(fs::exists(first.info.library));
  const auto start = Clock::now();
  const LoadedSceneFile again = LoadSceneFile(scene.string(), compiler);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_TRUE(again.cached);
  EXPECT_EQ(again.info.library, first.info.library);
  std::printf("an unchanged scene loads in %.1f ms\n", seconds * 1000);
  SaveInPlace(header, "const double kRadius = 3;\n");
  EXPECT_FALSE(LoadSceneFile(scene.string(), compiler).cached) << "the header changed";
  EXPECT_TRUE(LoadSceneFile(scene.string(), compiler).cached);
}

TEST(SceneCompilerCache, ACompileErrorNamesFileAndLine) {
  const fs::path folder = TempFolder("compiler_error");
  const fs::path scene = folder / "broken.cpp";
  SaveInPlace(scene, "#include \"opengeom.h\"\nvoid Scene::Init( ) { Q.Def( ); }\n");
  SceneCompiler compiler;
  try {
    LoadSceneFile(scene.string(), compiler);
    FAIL() << "a scene that does not compile";
  } catch (const CompileFailure& e) {
    EXPECT_NE(std::string(e.what()).find("cannot compile " + scene.string() + ": broken.cpp:2:"), std::string::npos)
        << e.what();
    // gcc quotes the name with ' or with ‘ ’, after the locale; clang says it its own way
    const std::string said = "(\\S+Q\\S+ was not declared in this scope|use of undeclared identifier 'Q')";
    EXPECT_TRUE(std::regex_search(e.what(), std::regex("broken\\.cpp:2:23: " + said + "$"))) << e.what();
    EXPECT_TRUE(std::regex_match(e.First().Brief(), std::regex("broken\\.cpp:2: " + said)))
        << "the window's message: " << e.First().Brief();
  }
}

// A compiler that reads the scene's header and, when a flag file says so, has the header saved
// anew before its compile ends (as an editor would while gcc runs): "change" with a new time, "keep-time"
// with the time it had. It makes no precompiled header and no real library (none is loaded).
void WriteHeaderEditingCompiler(const fs::path& script, const fs::path& scene, const fs::path& header) {
  const std::string folder = script.parent_path().string(), h = header.string();
  std::ofstream(script) << "#!/bin/sh\n"
                           "case \" $* \" in *' c++-header '*) exit 1;; esac\n"
                           "prev=; for a; do case $prev in -MF) deps=$a;; -o) out=$a;; esac; prev=$a; done\n"
                           "if [ -z \"$deps\" ]; then echo library > \"$out\"; exit 0; fi\n"  // the link
                           "cat '" + h + "' > /dev/null\n"
                           "printf 'scene.o: %s %s\\n' '" + scene.string() + "' '" + h + "' > \"$deps\"\n"
                           "echo library > \"$out\"\n"
                           "cd '" + folder + "'\n"
                           "if [ -e change ]; then rm change; echo 'const double kRadius = 5;' > '" + h + "'; fi\n"
                           "if [ -e keep-time ]; then rm keep-time; touch -r '" + h + "' time;\n"
                           "  echo 'const double kRadius = 6;' > '" + h + "'; touch -r time '" + h + "'; fi\n";
  fs::permissions(script, fs::perms::owner_all);
}

void Touch(const fs::path& file) { std::ofstream{file}; }

TEST(SceneCompilerCache, LeavesOutASceneWhoseHeaderChangedWhileItCompiled) {
  const fs::path folder = TempFolder("compiler_mid_edit");
  const fs::path scene = folder / "mid_edit.cpp", header = folder / "radius.h", script = folder / "slow-c++";
  const auto an_hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
  SaveInPlace(header, "const double kRadius = 2;\n");
  fs::last_write_time(header, an_hour_ago);  // saved well before any compile
  SaveInPlace(scene, DiscScene(0, "#include \"radius.h\"\n"));
  WriteHeaderEditingCompiler(script, scene, header);
  Installation installation = Installation::Current();
  installation.compiler = script.string();
  const std::string cache = (folder / "cache").string();
  {
    SceneCompiler compiler(installation, cache);
    const LoadedSceneFile first = LoadSceneFile(scene.string(), compiler);
    EXPECT_FALSE(first.cached);
    EXPECT_EQ(first.includes, (std::vector<std::string>{scene.string(), header.string()}));
    EXPECT_FALSE(SourcesChanged(first.manifest)) << first.manifest;
    EXPECT_TRUE(LoadSceneFile(scene.string(), compiler).cached) << "nothing changed";
  }
  // A header the compiler has not seen before: it must be older than the compile.
  SaveInPlace(scene, DiscScene(1, "#include \"radius.h\"\n"));
  Touch(folder / "change");
  {
    SceneCompiler compiler(installation, cache);
    const LoadedSceneFile edited = LoadSceneFile(scene.string(), compiler);
    EXPECT_FALSE(fs::exists(folder / "change")) << "the compiler ran";
    EXPECT_NE(ReadFile(header.string()).find("= 5"), std::string::npos);
    EXPECT_TRUE(SourcesChanged(edited.manifest)) << edited.manifest;
    EXPECT_FALSE(LoadSceneFile(scene.string(), compiler).cached) << "the library may be of the older header";
    EXPECT_TRUE(LoadSceneFile(scene.string(), compiler).cached) << "compiled again from the header as it is";
  }
  // A header seen in the last compile, saved anew with its old time: its hash tells.
  fs::last_write_time(header, an_hour_ago);
  SceneCompiler compiler(installation, cache);
  LoadSceneFile(scene.string(), compiler);
  SaveInPlace(scene, DiscScene(2, "#include \"radius.h\"\n"));
  Touch(folder / "keep-time");
  const LoadedSceneFile edited = LoadSceneFile(scene.string(), compiler);
  EXPECT_FALSE(fs::exists(folder / "keep-time")) << "the compiler ran";
  EXPECT_EQ(fs::last_write_time(header), an_hour_ago);
  EXPECT_TRUE(SourcesChanged(edited.manifest)) << edited.manifest;
  EXPECT_FALSE(LoadSceneFile(scene.string(), compiler).cached);
  EXPECT_TRUE(LoadSceneFile(scene.string(), compiler).cached);
}

// `og render --watch` blocks SIGINT and SIGTERM in all its threads (they come through a
// signalfd); the compiler must not inherit that, or Cancel()'s SIGTERM leaves it running to its
// end (and Ctrl+C waits for the compile). The fake compiler is perl, which keeps the mask it is
// given (a shell would clear it): it sleeps 20 s, then leaves a file saying it was not ended.
TEST(SceneCompilerCancel, EndsACompilerStartedWhileSignalsAreBlocked) {
  if (!fs::exists("/usr/bin/perl")) GTEST_SKIP() << "no perl for the fake compiler";
  const fs::path folder = TempFolder("compiler_cancel");
  const fs::path scene = folder / "slow.cpp", script = folder / "sleeping-c++", finished = folder / "finished";
  SaveInPlace(scene, DiscScene(0));
  std::ofstream(script) << "#!/usr/bin/perl\n"
                           "exit 1 if grep { $_ eq 'c++-header' } @ARGV;\n"
                           "sleep 20;\n"
                           "open( my $f, '>', '" + finished.string() + "' );\n";
  fs::permissions(script, fs::perms::owner_all);
  Installation installation = Installation::Current();
  installation.compiler = script.string();
  sigset_t blocked, before;
  sigemptyset(&blocked);
  sigaddset(&blocked, SIGINT);
  sigaddset(&blocked, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &blocked, &before);
  SceneCompiler compiler(installation, (folder / "cache").string());
  std::string error;
  std::thread compile([&] {  // inherits the blocked signals, as the reloader's thread does
    try {
      LoadSceneFile(scene.string(), compiler);
    } catch (const Error& e) {
      error = e.what();
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  compiler.Cancel();
  compile.join();
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  EXPECT_FALSE(fs::exists(finished)) << "the compiler ran to its end";
  EXPECT_EQ(error, "compiling " + scene.string() + " was cancelled");
}

// ---------------------------------------------------------------- the scene's compiler and the library's

// A scene compiled by clang (the default when it is there) or by gcc runs against the library,
// which gcc built: the two must share one ABI. The scene below says which compiler built it, and
// what came across: an og::Error thrown in the library and caught in the scene, a std::string
// returned and a std::vector handed over, the library's code calling the scene's own
// SurfacePoint through the vtable (the unit normal of z = 4 - u² - v² at (0.5, 0) is
// (1, 0, 1) / √2), dynamic_cast and typeid of the scene's class; frame 2 throws an og::Error
// from the scene, which the worker (library code) must catch and name.
const char kAbiScene[] = R"(#include "opengeom.h"
#include <typeinfo>
class Dome : public ParamSurface {
 public:
  P3d SurfacePoint( Real u, Real v ) override { return P3d( u, v, 4 - u * u - v * v ); }
};
Dome D;
L2d Path;
std::string Caught;
void Scene::Init( ) {
  D.Def( Yellow, 10, 10, -1, 1, -1, 1 );
  try {
    Circ2d K;
    K.Def( Black, P2d( -4, 0 ), P2d( 0, 0 ), P2d( 4, 0 ) );
  } catch ( const og::Error& e ) { Caught = e.what( ); }
  Path.Def( Black, std::vector<P2d>{ P2d( 0, 0 ), P2d( 1, 0 ), P2d( 1, 1 ) } );
}
void Scene::Draw( ) {
  if ( FrameNum( ) == 2 ) throw og::Error( "thrown in the scene" );
#ifdef __clang__
  PrintString( Black, 0, 0, "compiler clang" );
#else
  PrintString( Black, 0, 0, "compiler gcc" );
#endif
  PrintString( Black, 0, 1, "caught %s", Caught.c_str( ) );
  ParamSurface* s = &D;
  PrintString( Black, 0, 2, "cast %d typeid %d", dynamic_cast<Dome*>( s ) == &D, typeid( *s ) == typeid( Dome ) );
  const V3d n = D.NormalVector( 0.5, 0 );
  PrintString( Black, 0, 3, "normal %.3f %.3f %.3f", n.x, std::round( n.y * 1000 ) / 1000 + 0.0, n.z );
  PrintString( Black, 0, 4, "points %d hex %s", (int) Path.Points( ).size( ), Red.Hex( ).c_str( ) );
}
void Scene::Animate( ) { }
void Scene::CleanUp( ) { }
void Projection::Def( ) { if ( VeryFirstTime( ) ) xyCoordinates( -8.0, 8.0, -4.5, 4.5 ); }
)";

void ExpectTheSceneSharesTheLibrarysAbi(const std::string& compiler, const std::string& kind) {
  const fs::path folder = TempFolder("abi_" + kind);
  const fs::path scene = folder / ("abi_" + kind + ".cpp");
  SaveInPlace(scene, kAbiScene);
  const std::string env = "OG_SCENE_CXX='" + compiler + "' ";
  const og_command::Result r = og_command::Shell(env + "'" + OG_EXE + "' frame '" + scene.string() + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const std::string& text : {"compiler " + kind, std::string("caught Circ2d::Def: the three points are collinear (or coincide), no circle passes through them"),
                                  std::string("cast 1 typeid 1"), std::string("normal 0.707 0.000 0.707"),
                                  "points 3 hex " + Red.Hex()})
    EXPECT_NE(r.out.find("\"text\": \"" + text + "\""), std::string::npos) << text << "\n" << r.out.substr(0, 2000);
  og_command::ExpectOneLineError(og_command::Shell(env + "'" + OG_EXE + "' frame '" + scene.string() + "' --frame 2"),
                                 "abi_" + kind + ".cpp: Scene::Draw in frame 2: thrown in the scene");
}

TEST(SceneAbi, AClangCompiledSceneRunsAgainstTheLibrary) {
  if (!fs::exists("/usr/bin/clang++")) GTEST_SKIP() << "no clang++: scenes are compiled by gcc";
  ExpectTheSceneSharesTheLibrarysAbi("/usr/bin/clang++", "clang");
}

TEST(SceneAbi, AGccCompiledSceneRunsAgainstTheLibrary) { ExpectTheSceneSharesTheLibrarysAbi("g++", "gcc"); }

// ---------------------------------------------------------------- og render --watch

// `og ARGS` in the background, its output into files; ended by SIGTERM when the guard goes.
class Og {
 public:
  Og(const std::string& args, const fs::path& folder) : out_(folder / "out.txt"), err_(folder / "err.txt") {
    pid_ = fork();
    if (pid_ != 0) return;
    if (chdir(folder.c_str()) != 0) _exit(126);
    const std::string command = std::string("exec '") + OG_EXE + "' " + args + " > '" + out_.string() + "' 2> '" + err_.string() + "'";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ~Og() {
    if (pid_ <= 0) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  std::string Out() const { return Slurp(out_); }
  std::string Err() const { return Slurp(err_); }
  int Lines() const {
    const std::string out = Out();
    return static_cast<int>(std::count(out.begin(), out.end(), '\n'));
  }
  // The exit status after SIGTERM, -1 when it does not end within `seconds`.
  int Terminate(double seconds) {
    kill(pid_, SIGTERM);
    int raw = 0;
    if (!WaitFor([&] { return waitpid(pid_, &raw, WNOHANG) == pid_; }, seconds)) return -1;
    pid_ = -1;
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  }

 private:
  pid_t pid_ = -1;
  fs::path out_, err_;
};

// The picture is 160x90 for the window -8..8 × -4.5..4.5 (10 pixels a unit): the disc at x
// covers the pixel column 80 + 10 x.
bool DarkAt(const Image& image, int x) {
  const auto p = image.Pixel(x, 45);
  return p[0] < 64 && p[1] < 64 && p[2] < 64;
}

TEST(RenderWatch, RendersAgainOnEverySaveAndKeepsThePictureOnACompileError) {
  const fs::path folder = TempFolder("render_watch");
  const fs::path scene = folder / "watched.cpp", png = folder / "watched.png";
  SaveInPlace(scene, DiscScene(-5));
  Og og("render watched.cpp --watch --size 160x90 --out watched.png", folder);
  const double kTimeout = 90;  // the first compile may build opengeom.h's precompiled header
  ASSERT_TRUE(WaitFor([&] { return og.Lines() >= 1; }, kTimeout)) << og.Err();
  EXPECT_TRUE(std::regex_search(og.Out(), std::regex("^watched\\.png \\([0-9.]+ s from start to picture\\)\n")))
      << og.Out();
  Image first = ReadPng(png.string());
  EXPECT_TRUE(DarkAt(first, 30));
  EXPECT_FALSE(DarkAt(first, 130));

  SaveByRename(scene, DiscScene(5));  // the disc moves to the right
  ASSERT_TRUE(WaitFor([&] { return og.Lines() >= 2; }, 30)) << og.Out() << og.Err();
  EXPECT_TRUE(std::regex_search(
      og.Out(), std::regex("\nwatched\\.png \\([0-9.]+ s from save to picture: compile [0-9.]+ s, link [0-9.]+ s \\([0-9.]+ s of CPU\\), render [0-9.]+ s\\)\n")))
      << og.Out();
  Image second = ReadPng(png.string());
  EXPECT_FALSE(DarkAt(second, 30));
  EXPECT_TRUE(DarkAt(second, 130));

  SaveInPlace(scene, "#include \"opengeom.h\"\nvoid Scene::Init( ) { nonsense( ); }\n");
  ASSERT_TRUE(WaitFor([&] { return og.Err().find("og: error: ") != std::string::npos; }, 30)) << og.Err();
  EXPECT_NE(og.Err().find("og: error: cannot compile " + scene.string() + ": watched.cpp:2:"), std::string::npos)
      << og.Err();
  EXPECT_EQ(og.Lines(), 2) << "no new picture";
  EXPECT_TRUE(DarkAt(ReadPng(png.string()), 130)) << "the last picture stays";

  fs::remove(scene);
  ASSERT_TRUE(WaitFor([&] { return og.Err().find("watched.cpp is gone: waiting for it to come back") != std::string::npos; }, 10))
      << og.Err();
  SaveByRename(scene, DiscScene(0));
  ASSERT_TRUE(WaitFor([&] { return og.Lines() >= 3; }, 30)) << og.Out() << og.Err();
  Image third = ReadPng(png.string());
  EXPECT_TRUE(DarkAt(third, 80));
  EXPECT_FALSE(DarkAt(third, 130));

  EXPECT_EQ(og.Terminate(10), 0) << og.Err();
}

TEST(RenderWatch, NeedsASceneFile) {
  og_command::ExpectOneLineError(og_command::Og("render circumference --watch"), "--watch needs a scene file (.cpp)");
}

}  // namespace
}  // namespace og
