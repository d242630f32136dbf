#include "og/app/command_line.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "og/app/frame_json.h"
#include "og/app/gallery.h"
#include "og/app/render_job.h"
#include "og/app/scene_loader.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/app/scene_template.h"
#include "og/app/settings.h"
#include "og/app/viewer.h"
#include "og/core/error.h"
#include "og/core/rand_num.h"

namespace og {

namespace {

struct RenderOptions {
  int frames = 0;  // 0: one frame
  int frame = 1;
  std::string size = Settings::Current().picture_size;
  std::string format = "png";
  std::string out;
  std::uint64_t seed = 0;
  bool seeded = false;
  std::string keys;
  int fps = 30;
  std::string renderer = Settings::Current().renderer;
};

void AddRenderOptions(CLI::App* command, RenderOptions& o) {
  auto* frames = command->add_option("--frames", o.frames, "render frames 1..N into a folder (mp4, gif: into one video)")->check(CLI::PositiveNumber);
  command->add_option("--frame", o.frame, "render frame K only")->check(CLI::PositiveNumber)->excludes(frames);
  command->add_option("--size", o.size, "image size WIDTHxHEIGHT (default " + o.size + ", og.ini picture_size)");
  command->add_option("--format", o.format, OutputFormatList() + " (default png; mp4, gif: a video)");
  command->add_option("--out", o.out, "output file (one frame, a video) or folder (several frames)");
  command->add_option("--seed", o.seed, "seed of the random numbers (RandNum)");
  command->add_option("--keys", o.keys, "keys pressed, one a frame from frame 1, e.g. \"k k j . d\" ('.': none)");
  command->add_option("--fps", o.fps, "frames a second of a video (default 30)")->check(CLI::Range(1, 240));
  command->add_option("--renderer", o.renderer,
                      "pixels from: auto (the CPU for pictures, OpenGL for huge frames and videos), gl or cpu");
}

// Without --out: files named after the scene in og.ini's output folder (frames in a folder there).
std::string DefaultOut(const RenderJob& job) {
  const std::string& folder = Settings::Current().output_folder;
  if (folder == ".") return "";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder, ec)) throw Error("cannot create the output folder " + folder + " (og.ini)");
  if (job.frame_count > 1 && !IsVideo(job.format)) return (std::filesystem::path(folder) / (job.scene.name + "_frames")).string();
  return folder;
}

int Render(const std::string& scene_name, const RenderOptions& o) {
  if (o.seeded) SetRandomSeed(o.seed);
  RenderJob job;
  job.size = ParseImageSize(o.size);
  job.format = ParseOutputFormat(o.format);
  if (!o.keys.empty()) job.keys = ParseKeys(o.keys);
  job.scene = LoadScene(scene_name);
  job.out = o.out.empty() ? DefaultOut(job) : o.out;
  job.fps = o.fps;
  job.renderer = ParsePixelRenderer(o.renderer);
  job.first_frame = o.frames > 0 ? 1 : o.frame;
  job.frame_count = o.frames > 0 ? o.frames : 1;
  // a video without --frames shows the frames the scene is registered with
  if (IsVideo(job.format) && o.frames == 0) {
    job.first_frame = 1;
    job.frame_count = std::max(job.scene.frames, 1);
  }
  for (const auto& path : job.Run()) std::printf("%s\n", path.c_str());
  return 0;
}

int PrintSettings() {
  std::printf("# og.ini files, the first setting a key wins:");
  for (const std::string& file : Settings::Files()) std::printf(" %s", file.c_str());
  std::printf("\n");
  for (const Settings::Entry& e : Settings::Current().entries)
    std::printf("%-16s = %-20s # %s\n", e.key.c_str(), e.value.c_str(), e.source.c_str());
  return 0;
}

int List(bool details) {
  for (const SceneInfo& s : SceneRegistry::Instance().Sorted()) {
    if (details) {
      std::printf("%-28s %-10s %s %-6s %-5d %s\n", s.name.c_str(), s.module.c_str(), s.is3d ? "3d" : "2d",
                  s.section.c_str(), s.frames, s.description.c_str());
    } else {
      std::printf("%s\n", s.name.c_str());
    }
  }
  return 0;
}

int PrintFrame(const std::string& scene_name, int k, const std::string& keys, const std::string& size) {
  std::vector<int> script;
  if (!keys.empty()) script = ParseKeys(keys);
  const ImageSize image = ParseImageSize(size);
  SceneRunner runner(LoadScene(scene_name));
  runner.SetKeys(script);
  runner.SetImageSize(image.width, image.height);
  runner.Start();
  std::printf("%s\n", FrameToJson(runner.DrawFrame(k)).c_str());
  return 0;
}

int NewScene(const std::string& name, SceneKind kind, const std::string& folder) {
  if (!std::regex_match(name, std::regex("[A-Za-z_][A-Za-z0-9_-]*")))
    throw Error("invalid scene name '" + name + "': use letters, digits, '_' and '-'");
  const std::filesystem::path path = std::filesystem::path(folder) / (name + ".cpp");
  if (std::filesystem::exists(path)) throw Error(path.string() + " exists already");
  std::ofstream out(path);
  out << SceneTemplate(name, kind);
  out.close();
  if (!out) throw Error("cannot write " + path.string());
  std::printf("%s\n", path.string().c_str());
  return 0;
}

// Opens the interactive window; `what` and `instead` name the command and its headless form.
int OpenWindow(const std::string& scene_name, const std::string& what, const std::string& instead) {
  if (!DisplayAvailable()) throw Error(what + ": no display (DISPLAY is not set): " + instead);
  const std::vector<SceneInfo> gallery = SceneRegistry::Instance().Sorted();
  if (scene_name.empty() && gallery.empty()) throw Error(what + ": the gallery has no scenes");
  Viewer viewer(scene_name.empty() ? gallery.front() : LoadScene(scene_name));
  viewer.Run();
  return 0;
}

}  // namespace

int RunCommandLine(int argc, char** argv) {
  try {
    Settings::Current();  // a malformed og.ini: one line, before the options take its defaults
  } catch (const Error& e) {
    std::fprintf(stderr, "og: error: %s\n", e.what());
    return 1;
  }
  CLI::App app{"opengeom: geometric programming with handbook-style scenes"};
  app.require_subcommand(1);

  bool details = false;
  auto* list = app.add_subcommand("list", "the scenes of the gallery, one a line");
  list->add_flag("--long", details, "with module, 2d/3d, section, frames and description");

  std::string scene;
  RenderOptions render_options;
  auto* render = app.add_subcommand("render", "render a scene headless into image or vector files");
  render->add_option("scene", scene, "gallery name or .cpp file")->required();
  AddRenderOptions(render, render_options);

  int frame_k = 1;
  bool json = false;
  auto* frame = app.add_subcommand("frame", "the primitives of one frame");
  frame->add_option("scene", scene, "gallery name or .cpp file")->required();
  frame->add_option("--frame", frame_k, "frame number (default 1)")->check(CLI::PositiveNumber);
  frame->add_flag("--json", json, "as JSON (the only format)");
  std::string frame_keys;
  frame->add_option("--keys", frame_keys, "keys pressed, one a frame from frame 1 ('.': none)");
  std::string frame_size = Settings::Current().picture_size;
  frame->add_option("--size", frame_size, "the picture's size WIDTHxHEIGHT the frame is drawn for (default " + frame_size + ")");

  std::string name, folder = ".";
  bool two_d = false, three_d = false, koch = false, lsystem = false;
  auto* create = app.add_subcommand("new", "write a scene template NAME.cpp");
  create->add_option("name", name, "scene name")->required();
  auto* flag2d = create->add_flag("--2d", two_d, "a 2D scene (default)");
  auto* flag3d = create->add_flag("--3d", three_d, "a 3D scene")->excludes(flag2d);
  auto* flag_koch = create->add_flag("--koch", koch, "a Koch-type fractal with its generator")->excludes(flag2d, flag3d);
  create->add_flag("--lsystem", lsystem, "a plant grown by an L-system")->excludes(flag2d, flag3d, flag_koch);
  create->add_option("--out", folder, "folder to write into (default .)");

  bool headless = false;
  RenderOptions run_options;
  auto* run = app.add_subcommand("run", "run a scene in a window; --render renders it headless");
  run->add_option("scene", scene, "gallery name or .cpp file")->required();
  run->add_flag("--render", headless, "render into files instead of opening a window");
  AddRenderOptions(run, run_options);

  std::string gallery_folder = "out/gallery", gallery_size = Settings::Current().picture_size;
  if (Settings::Current().output_folder != ".") gallery_folder = Settings::Current().output_folder + "/gallery";
  auto* gallery = app.add_subcommand("gallery", "every scene as PNG, SVG, video loop and 3D model on an interactive index.html");
  gallery->add_option("--out", gallery_folder, "folder (default " + gallery_folder + ")");
  gallery->add_option("--size", gallery_size, "image size (default " + gallery_size + ")");
  bool gallery_window = false;
  gallery->add_flag("--window", gallery_window, "open the window at the first scene instead of writing files");
  GalleryOptions gallery_options;
  gallery->add_option("--scenes", gallery_options.scenes, "only these scenes (names or .cpp files, comma-separated)")
      ->delimiter(',');
  gallery->add_option("--loop-frames", gallery_options.loop_frames,
                      "frames of an animated scene's video loop (default 90; 0: none)")
      ->check(CLI::NonNegativeNumber);

  app.add_subcommand("config", "the settings in effect (og.ini) and where each came from");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  render_options.seeded = render->count("--seed") > 0;
  run_options.seeded = run->count("--seed") > 0;

  try {
    if (*list) return List(details);
    if (app.got_subcommand("config")) return PrintSettings();
    if (*render) return Render(scene, render_options);
    if (*frame) return PrintFrame(scene, frame_k, frame_keys, frame_size);
    if (*create) {
      const SceneKind kind = three_d ? SceneKind::k3d
                             : koch  ? SceneKind::kKoch
                             : lsystem ? SceneKind::kLSystem
                                       : SceneKind::k2d;
      return NewScene(name, kind, folder);
    }
    if (*run) {
      if (!headless) return OpenWindow(scene, "og run", "add --render to render " + scene + " headless");
      return Render(scene, run_options);
    }
    if (*gallery) {
      if (gallery_window) return OpenWindow("", "og gallery", "leave out --window to render the gallery into files");
      int failures = 0;
      gallery_options.size = ParseImageSize(gallery_size);
      const int written = WriteGallery(gallery_folder, gallery_options, &failures);
      std::fprintf(stderr, "gallery: %d scenes written to %s\n", written, gallery_folder.c_str());
      return failures ? 1 : 0;
    }
  } catch (const Error& e) {
    std::fprintf(stderr, "og: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "og: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace og
