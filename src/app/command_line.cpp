#include "og/app/command_line.h"

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <regex>

#include "og/app/frame_json.h"
#include "og/app/gallery.h"
#include "og/app/output_format.h"
#include "og/app/render_job.h"
#include "og/app/render_watch.h"
#include "og/app/scene_compiler.h"
#include "og/app/scene_loader.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_host.h"
#include "og/app/scene_runner.h"
#include "og/app/scene_template.h"
#include "og/app/scene_worker.h"
#include "og/app/scene_worker_main.h"
#include "og/app/settings.h"
#include "og/app/viewer.h"
#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "og/core/rand_num.h"
#include "worker_protocol.h"

namespace og {

namespace {

// A mistake in the arguments themselves: one line, exit status 2 (the other errors give 1).
class UsageError : public Error {
 public:
  using Error::Error;
};

constexpr int kUsageStatus = 2;
constexpr int kMaxInt = std::numeric_limits<int>::max();

// A check CLI11 runs on an option's text before converting it, in our words: `parse` throws
// og::Error for a bad value, which becomes a UsageError (CLI11 lets other exceptions through).
CLI::Validator Checked(std::function<void(const std::string&)> parse) {
  return CLI::Validator(
      [parse = std::move(parse)](std::string& text) {
        try {
          parse(text);
        } catch (const UsageError&) {
          throw;
        } catch (const Error& e) {
          throw UsageError(e.what());
        }
        return std::string();
      },
      "");
}

// "--frame must be a whole number from 1 to 2147483647, not '0'"
CLI::Validator WholeNumber(const std::string& option, unsigned long long min, unsigned long long max) {
  return Checked([=](const std::string& text) {
    const std::string rule = option + " must be a whole number from " + std::to_string(min) + " to " +
                             std::to_string(max) + ", not '" + text + "'";
    if (text.empty() || text.size() > 20 || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw UsageError(rule);
    unsigned long long value = 0;
    for (char c : text) {
      const unsigned digit = static_cast<unsigned>(c - '0');
      if (value > (std::numeric_limits<unsigned long long>::max() - digit) / 10) throw UsageError(rule);
      value = value * 10 + digit;
    }
    if (value < min || value > max) throw UsageError(rule);
  });
}

// "10", "2.5": seconds from 0 (no limit) to a day.
double ParseSeconds(const std::string& text) {
  std::size_t used = 0;
  double seconds = -1;
  try {
    seconds = std::stod(text, &used);
  } catch (const std::exception&) {
  }
  if (used != text.size() || !(seconds >= 0 && seconds <= 86400))
    throw UsageError("--timeout must be a number of seconds from 0 (no limit) to 86400, not '" + text + "'");
  return seconds;
}

// "512M", "4G", "0": bytes with an optional K, M, G or T (powers of 1024); 0 for no limit.
std::uint64_t ParseMemory(const std::string& text) {
  static const std::regex form(R"((\d{1,7})([KkMmGgTt]?))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw UsageError("--memory must be a size such as 512M or 4G (0: no limit), not '" + text + "'");
  const std::string unit = m[2].str();
  const int shift = unit.empty() ? 0 : 10 * static_cast<int>(std::string("kmgt").find(static_cast<char>(std::tolower(unit[0]))) + 1);
  const std::uint64_t bytes = std::stoull(m[1].str()) << shift;
  if (bytes != 0 && bytes < (std::uint64_t(64) << 20))
    throw UsageError("--memory must be at least 64M (or 0: no limit), not '" + text + "'");
  return bytes;
}

std::string MemoryText(std::uint64_t bytes) {
  return bytes % (std::uint64_t(1) << 30) == 0 ? std::to_string(bytes >> 30) + "G" : std::to_string(bytes >> 20) + "M";
}

// How long and how large a scene of a user's file may run (SceneLimits).
struct LimitOptions {
  std::string timeout = "10";
  std::string memory = MemoryText(SceneLimits::DefaultMemory());
  SceneLimits Limits() const {
    SceneLimits limits;
    limits.timeout_seconds = ParseSeconds(timeout);
    limits.memory_bytes = ParseMemory(memory);
    return limits;
  }
};

void AddLimitOptions(CLI::App* command, LimitOptions& o) {
  command->add_option("--timeout", o.timeout,
                      "a scene of a .cpp file: the seconds one call of its functions may take before it is "
                      "stopped (0: no limit)")
      ->type_name("SECONDS")
      ->default_str(o.timeout)
      ->check(Checked([](const std::string& text) { ParseSeconds(text); }));
  command->add_option("--memory", o.memory, "a scene of a .cpp file: the memory its process may take (0: no limit)")
      ->type_name("SIZE")
      ->default_str(o.memory + ", half the machine's")
      ->check(Checked([](const std::string& text) { ParseMemory(text); }));
}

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
  bool watch = false;
  LimitOptions limits;
};

void AddRenderOptions(CLI::App* command, RenderOptions& o) {
  auto* frames = command->add_option("--frames", o.frames, "render frames 1..N into a folder (mp4, gif: into one video)")
                     ->type_name("N")
                     ->default_str("one frame; a video: the scene's frames")
                     ->check(WholeNumber("--frames", 1, kMaxInt));
  command->add_option("--frame", o.frame, "render frame K only")
      ->type_name("K")
      ->default_str("1")
      ->check(WholeNumber("--frame", 1, kMaxInt))
      ->excludes(frames);
  command->add_option("--size", o.size, "image size (og.ini: picture_size)")
      ->type_name("WxH")
      ->default_str(o.size)
      ->check(Checked([](const std::string& text) { ParseImageSize(text); }));
  command->add_option("--format", o.format, OutputFormatList() + "; mp4, gif: a video")
      ->type_name("FORMAT")
      ->default_str(o.format)
      ->check(Checked([](const std::string& text) { ParseOutputFormat(text); }));
  command->add_option("--out", o.out, "output file (one frame, a video) or folder (several frames)")
      ->type_name("PATH")
      ->default_str("SCENE.FORMAT; several frames: the folder SCENE_frames");
  command->add_option("--seed", o.seed, "seed of the random numbers (RandNum)")
      ->type_name("N")
      ->default_str(std::to_string(RandomSeed()))
      ->check(WholeNumber("--seed", 0, std::numeric_limits<std::uint64_t>::max()));
  command->add_option("--keys", o.keys, "keys pressed, one a frame from frame 1, e.g. \"k k j . d\" ('.': none)")
      ->type_name("KEYS")
      ->default_str("none")
      ->check(Checked([](const std::string& text) { ParseKeys(text); }));
  command->add_option("--fps", o.fps, "frames a second of a video")
      ->type_name("F")
      ->default_str(std::to_string(o.fps))
      ->check(WholeNumber("--fps", 1, 240));
  command->add_option("--renderer", o.renderer,
                      "pixels from: auto (the CPU for pictures, OpenGL for huge frames and videos), gl or cpu")
      ->type_name("NAME")
      ->default_str(o.renderer)
      ->check(Checked([](const std::string& text) { ParsePixelRenderer(text); }));
  command->add_flag("--watch", o.watch,
                   "a scene of a .cpp file: render again on every save of it or of the files it includes, until Ctrl+C");
  AddLimitOptions(command, o.limits);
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
  const bool file = scene_name.size() > 4 && scene_name.ends_with(".cpp");
  if (o.watch && !file) throw UsageError("--watch needs a scene file (.cpp) to watch, not the gallery scene '" + scene_name + "'");
  if (o.watch) {
    job.scene.name = std::filesystem::path(scene_name).stem().string();
  } else {
    job.scene = LoadScene(scene_name);
  }
  job.fps = o.fps;
  job.renderer = ParsePixelRenderer(o.renderer);
  job.limits = o.limits.Limits();
  job.progress = isatty(STDERR_FILENO) == 1;  // a bar for a person watching, not for a log file
  job.first_frame = o.frames > 0 ? 1 : o.frame;
  job.frame_count = o.frames > 0 ? o.frames : 1;
  // a video without --frames shows the frames the scene is registered with
  if (IsVideo(job.format) && o.frames == 0) {
    job.first_frame = 1;
    job.frame_count = std::max(job.scene.frames, 1);
  }
  job.out = o.out.empty() ? DefaultOut(job) : o.out;
  if (o.watch) return RenderOnSave(job, scene_name);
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

int PrintFrame(const std::string& scene_name, int k, const std::string& keys, const std::string& size,
               const SceneLimits& limits) {
  std::vector<int> script;
  if (!keys.empty()) script = ParseKeys(keys);
  const ImageSize image = ParseImageSize(size);
  const std::unique_ptr<SceneHost> runner = OpenScene(LoadScene(scene_name), limits);
  runner->SetKeys(script);
  runner->SetImageSize(image.width, image.height);
  runner->Start();
  std::printf("%s\n", FrameToJson(runner->DrawFrame(k)).c_str());
  return 0;
}

// A name that makes a file NAME.cpp and a C++ identifier in the scene's wrapper.
void CheckSceneName(const std::string& name) {
  static const std::regex kSceneName("[A-Za-z_][A-Za-z0-9_-]*");
  if (name.size() > 100 || !std::regex_match(name, kSceneName))
    throw UsageError("invalid scene name '" + name + "': use up to 100 letters, digits, '_' and '-', starting with a letter or '_'");
}

int NewScene(const std::string& name, SceneKind kind, const std::string& folder) {
  const std::filesystem::path path = std::filesystem::path(folder) / (name + ".cpp");
  if (std::filesystem::exists(path)) throw Error(path.string() + " exists already");
  AtomicFile::WriteText(path.string(), SceneTemplate(name, kind));
  std::printf("%s\n", path.string().c_str());
  return 0;
}

// Opens the interactive window; `what` and `instead` name the command and its headless form.
int OpenWindow(const std::string& scene_name, const std::string& what, const std::string& instead,
               const SceneLimits& limits = {}) {
  if (!DisplayAvailable()) throw Error(what + ": no display (DISPLAY is not set): " + instead);
  const std::vector<SceneInfo> gallery = SceneRegistry::Instance().Sorted();
  if (scene_name.empty() && gallery.empty()) throw Error(what + ": the gallery has no scenes");
  if (scene_name.size() > 4 && scene_name.ends_with(".cpp")) {
    SceneCompiler compiler;
    Viewer viewer(LoadSceneFile(scene_name, compiler), limits);  // reloads the file on every save
    viewer.Run();
    return 0;
  }
  Viewer viewer(scene_name.empty() ? gallery.front() : LoadScene(scene_name), limits);
  viewer.Run();
  return 0;
}

// Help that states each option's default after its description: "(default: 1280x720)".
class HelpFormatter : public CLI::Formatter {
 public:
  std::string make_option_opts(const CLI::Option* option) const override {
    if (option->get_type_size() == 0 || option->get_type_name().empty()) return "";
    return " " + option->get_type_name();
  }
  std::string make_option_desc(const CLI::Option* option) const override {
    std::string text = option->get_description();
    if (option->get_type_size() != 0 && !option->get_default_str().empty())
      text += " (default: " + option->get_default_str() + ")";
    return text;
  }
};

// The words after CLI11's "…: " in messages such as "render: The following argument was not expected: --x".
std::string AfterColon(const std::string& message) {
  const std::size_t colon = message.rfind(": ");
  return colon == std::string::npos ? message : message.substr(colon + 2);
}

// The commands and their options, parsed; Run() does what they ask.
class CommandLine {
 public:
  CommandLine();
  // Throws UsageError with a message in plain words; returns false when help was asked for
  // (printed on stdout when `print_help`).
  bool Parse(int argc, char** argv, bool print_help = true);
  int Run();

 private:
  std::string UsageMessage(const CLI::ParseError& e, int argc, char** argv) const;
  const CLI::App* Command() const;

  CLI::App app_{"opengeom: geometric programming with handbook-style scenes", "og"};
  CLI::App* list_ = nullptr;
  CLI::App* render_ = nullptr;
  CLI::App* frame_ = nullptr;
  CLI::App* create_ = nullptr;
  CLI::App* run_ = nullptr;
  CLI::App* gallery_ = nullptr;
  CLI::App* config_ = nullptr;

  bool details_ = false;
  std::string scene_;
  RenderOptions render_options_, run_options_;
  int frame_k_ = 1;
  bool json_ = false;
  std::string frame_keys_;
  std::string frame_size_ = Settings::Current().picture_size;
  LimitOptions frame_limits_;
  std::string name_, folder_ = ".";
  bool two_d_ = false, three_d_ = false, koch_ = false, lsystem_ = false;
  bool headless_ = false;
  std::string gallery_folder_ = Settings::Current().output_folder == "." ? "out/gallery"
                                  : Settings::Current().output_folder + "/gallery";
  std::string gallery_size_ = Settings::Current().picture_size;
  bool gallery_window_ = false;
  GalleryOptions gallery_options_;
};

CommandLine::CommandLine() {
  app_.formatter(std::make_shared<HelpFormatter>());
  app_.require_subcommand(1);
  app_.footer("og COMMAND --help lists the options of a command and their defaults.\n");

  list_ = app_.add_subcommand("list", "the scenes of the gallery, one a line");
  list_->add_flag("--long", details_, "with module, 2d/3d, section, frames and description");

  const auto scene_argument = [this](CLI::App* command) {
    command->add_option("scene", scene_, "a gallery name (og list) or a .cpp file")->type_name("SCENE")->required();
  };

  render_ = app_.add_subcommand("render", "render a scene headless into image or vector files");
  scene_argument(render_);
  AddRenderOptions(render_, render_options_);

  frame_ = app_.add_subcommand("frame", "the primitives of one frame");
  scene_argument(frame_);
  frame_->add_option("--frame", frame_k_, "frame number")
      ->type_name("K")
      ->default_str("1")
      ->check(WholeNumber("--frame", 1, kMaxInt));
  frame_->add_flag("--json", json_, "as JSON (the only format)");
  frame_->add_option("--keys", frame_keys_, "keys pressed, one a frame from frame 1 ('.': none)")
      ->type_name("KEYS")
      ->default_str("none")
      ->check(Checked([](const std::string& text) { ParseKeys(text); }));
  frame_->add_option("--size", frame_size_, "the size of the picture the frame is drawn for")
      ->type_name("WxH")
      ->default_str(frame_size_)
      ->check(Checked([](const std::string& text) { ParseImageSize(text); }));
  AddLimitOptions(frame_, frame_limits_);

  create_ = app_.add_subcommand("new", "write a scene template NAME.cpp");
  create_->add_option("name", name_, "scene name: letters, digits, '_' and '-'")
      ->type_name("NAME")
      ->required()
      ->check(Checked(CheckSceneName));
  auto* flag2d = create_->add_flag("--2d", two_d_, "a 2D scene (the default)");
  auto* flag3d = create_->add_flag("--3d", three_d_, "a 3D scene")->excludes(flag2d);
  auto* flag_koch = create_->add_flag("--koch", koch_, "a Koch-type fractal with its generator")->excludes(flag2d, flag3d);
  create_->add_flag("--lsystem", lsystem_, "a plant grown by an L-system")->excludes(flag2d, flag3d, flag_koch);
  create_->add_option("--out", folder_, "folder to write into")->type_name("DIR")->default_str(folder_);

  run_ = app_.add_subcommand("run", "run a scene in a window; --render renders it headless");
  scene_argument(run_);
  run_->add_flag("--render", headless_, "render into files instead of opening a window");
  AddRenderOptions(run_, run_options_);

  gallery_ = app_.add_subcommand("gallery", "every scene as PNG, SVG, video loop and 3D model on an interactive index.html");
  gallery_->add_option("--out", gallery_folder_, "folder")->type_name("DIR")->default_str(gallery_folder_);
  gallery_->add_option("--size", gallery_size_, "image size")
      ->type_name("WxH")
      ->default_str(gallery_size_)
      ->check(Checked([](const std::string& text) { ParseImageSize(text); }));
  gallery_->add_flag("--window", gallery_window_, "open the window at the first scene instead of writing files");
  gallery_->add_option("--scenes", gallery_options_.scenes, "only these scenes (names or .cpp files, comma-separated)")
      ->type_name("NAMES")
      ->default_str("every scene")
      ->delimiter(',');
  gallery_->add_option("--loop-frames", gallery_options_.loop_frames, "frames of an animated scene's video loop (0: none)")
      ->type_name("N")
      ->default_str(std::to_string(gallery_options_.loop_frames))
      ->check(WholeNumber("--loop-frames", 0, kMaxInt));

  config_ = app_.add_subcommand("config", "the settings in effect (og.ini) and where each came from");
}

bool CommandLine::Parse(int argc, char** argv, bool print_help) {
  try {
    app_.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    // og --help shows every command with its options; og COMMAND --help that command's.
    const CLI::App* command = Command();
    if (print_help) std::printf("%s", command ? command->help().c_str() : app_.help("", CLI::AppFormatMode::All).c_str());
    return false;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      if (print_help) std::printf("%s", app_.help().c_str());
      return false;
    }
    throw UsageError(UsageMessage(e, argc, argv));
  }
  render_options_.seeded = render_->count("--seed") > 0;
  run_options_.seeded = run_->count("--seed") > 0;
  return true;
}

const CLI::App* CommandLine::Command() const {
  for (const CLI::App* command : {list_, render_, frame_, create_, run_, gallery_, config_})
    if (command->parsed()) return command;
  return nullptr;
}

// CLI11's messages in the words of the rest of og.
std::string CommandLine::UsageMessage(const CLI::ParseError& e, int argc, char** argv) const {
  const std::string what = e.what();
  const CLI::App* command = Command();
  const std::string og = command ? "og " + command->get_name() : "og";
  const std::string see = " (" + og + " --help lists the options)";
  if (!command) {
    if (argc > 1 && argv[1][0] != '-')
      return std::string("unknown command '") + argv[1] + "' (the commands: list, render, frame, new, run, gallery, config)";
    if (argc > 1) return std::string("unknown option ") + argv[1] + " (og --help lists the commands and their options)";
    return "no command given: og list, render, frame, new, run, gallery or config (og --help shows them)";
  }
  // Compiled once: a regex costs more to build than to match.
  static const std::regex kLeadingOption("^(-[-A-Za-z0-9]+)"), kExcludes("(\\S+) excludes (\\S+)"),
      kRequired("(\\w+) is required"), kOption("(--[-a-z0-9]+)");
  std::smatch m;
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::string extra = AfterColon(what);
    const std::string first = extra.substr(0, extra.find(' '));
    if (!first.empty() && first[0] == '-') return "unknown option " + first + " for " + og + see;
    return "unexpected argument '" + first + "' for " + og + see;
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && std::regex_search(what, m, kLeadingOption))
    return m[1].str() + " needs a value" + see;
  if (dynamic_cast<const CLI::ExcludesError*>(&e) &&
      std::regex_match(what, m, kExcludes))
    return m[1].str() + " and " + m[2].str() + " cannot be given together";
  if (dynamic_cast<const CLI::RequiredError*>(&e) && std::regex_match(what, m, kRequired)) {
    if (m[1] == "scene") return og + " needs a SCENE: a gallery name (og list) or a .cpp file";
    if (m[1] == "name") return og + " needs a NAME for the scene file";
    return og + " needs its " + m[1].str() + see;
  }
  if (dynamic_cast<const CLI::ConversionError*>(&e) && std::regex_search(what, m, kOption))
    return m[1].str() + ": not a valid value" + see;
  return what + see;
}

int CommandLine::Run() {
  if (*list_) return List(details_);
  if (*config_) return PrintSettings();
  if (*render_) return Render(scene_, render_options_);
  if (*frame_) return PrintFrame(scene_, frame_k_, frame_keys_, frame_size_, frame_limits_.Limits());
  if (*create_) {
    const SceneKind kind = three_d_ ? SceneKind::k3d : koch_ ? SceneKind::kKoch : lsystem_ ? SceneKind::kLSystem : SceneKind::k2d;
    return NewScene(name_, kind, folder_);
  }
  if (*run_) {
    if (!headless_)
      return OpenWindow(scene_, "og run", "add --render to render " + scene_ + " headless", run_options_.limits.Limits());
    return Render(scene_, run_options_);
  }
  if (*gallery_) {
    if (gallery_window_) return OpenWindow("", "og gallery", "leave out --window to render the gallery into files");
    int failures = 0;
    gallery_options_.size = ParseImageSize(gallery_size_);
    const int written = WriteGallery(gallery_folder_, gallery_options_, &failures);
    std::fprintf(stderr, "gallery: %d scenes written to %s\n", written, gallery_folder_.c_str());
    return failures ? 1 : 0;
  }
  return 0;
}

int PrintError(const char* message, int status) {
  std::fprintf(stderr, "og: error: %s\n", message);
  return status;
}

}  // namespace

int RunCommandLine(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == worker::kCommand) return SceneWorkerMain();
  SetSceneWorkerProgram("/proc/self/exe");  // a user's scene runs in a process of this program
  // A file over the size limit (ulimit -f) is a write error that the writers report and clean
  // up after, not the end of og with a half-written file.
  signal(SIGXFSZ, SIG_IGN);
  try {
    Settings::Current();  // a malformed og.ini: one line, before the options take its defaults
  } catch (const Error& e) {
    return PrintError(e.what(), 1);
  }
  CommandLine command_line;
  try {
    if (!command_line.Parse(argc, argv)) return 0;
  } catch (const UsageError& e) {
    return PrintError(e.what(), kUsageStatus);
  }
  try {
    return command_line.Run();
  } catch (const UsageError& e) {
    return PrintError(e.what(), kUsageStatus);
  } catch (const std::exception& e) {
    return PrintError(e.what(), 1);
  }
}

std::string CheckCommandLine(const std::vector<std::string>& args) {
  std::vector<std::string> words{"og"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  CommandLine command_line;
  try {
    command_line.Parse(static_cast<int>(argv.size()), argv.data(), false);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace og
