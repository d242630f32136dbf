// Every gallery picture shows what its scene is about, checked on sampled frames of every scene:
//  - frame K: DrawFrame( K ) — what `og render --frame K` and `og frame --frame K` draw — is frame
//    K of a run that draws every frame in turn, as the window does (scenes change state in Draw);
//  - framing: at 4:3 and 16:9 the items the scene marks with Essential( true ) — or, when it
//    marks none, every bounded item — lie whole inside the picture and span a sensible part of it;
//  - text: every text item's glyphs, placed with the renderers' own font metrics, lie inside the
//    picture, and no two text items overlap;
//  - PNG and SVG: the CPU picture and the SVG (read back by librsvg) show the same items.
// A scene that fails a check must be on the known-failures list below, one line naming the scene,
// the check and what is wrong; a listed scene that passes its check fails the test too, so the
// list only shrinks. OG_PICTURE_REPORT=FILE appends every measurement to FILE; OG_PICTURE_DIR=DIR
// writes the PNG, the rasterised SVG and their differences (in red) there.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../render/vector_tools.h"
#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/draw/pixel_box.h"
#include "og/render/cpu_renderer.h"
#include "og/render/image.h"
#include "og/render/text_layout.h"
#include "og/render/vector_writer.h"

#include "scene_tools.h"

namespace og {
namespace {

// ---- what is checked, and the scenes that do not pass yet ----

enum class Check { Frame, Framing, Text, Svg };
const char* Name(Check c) {
  switch (c) {
    case Check::Frame: return "frame";
    case Check::Framing: return "framing";
    case Check::Text: return "text";
    case Check::Svg: return "svg";
  }
  return "";
}

struct KnownFailure {
  const char* scene;
  Check check;
  const char* what;
};

// Each line: a scene, a check it fails today, and what is wrong. Remove a line when the scene is
// fixed (the test says so); never add one for a scene that passes.
const std::vector<KnownFailure> kKnownFailures = {
};

bool IsKnownFailure(const std::string& scene, Check check) {
  for (const KnownFailure& k : kKnownFailures)
    if (scene == k.scene && check == k.check) return true;
  return false;
}

// The sizes the pictures are checked at: 4:3 and 16:9.
struct Size {
  int width, height;
  const char* name;
};
constexpr Size kSizes[] = {{480, 360, "4:3"}, {640, 360, "16:9"}};  // the frames are drawn for the first

// The drawing must span this fraction of the picture's width or height: about two fifths, which
// the handbook's own first figures (circumcircle, the Koch snowflake) just reach.
constexpr Real kMinFill = 0.38;
// Essential items and glyphs may reach this many pixels past the picture's edge (antialiasing).
constexpr Real kEdgeTolerance = 1.0;
// Two glyph boxes of different text items overlap when they share more than this many pixels in
// both directions.
constexpr Real kGlyphOverlap = 0.5;

// ---- measurements ----

std::ofstream* Report() {
  static std::ofstream* out = [] {
    const char* path = std::getenv("OG_PICTURE_REPORT");
    return path ? new std::ofstream(path, std::ios::app) : nullptr;
  }();
  return out;
}

const char* KindName(const Primitive& item) {
  static const char* names[] = {"polyline", "polygon", "arc", "text", "mesh", "image"};
  return names[item.index()];
}

std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Format(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

// How far the box reaches out of the picture, as "12 px below".
std::string Outside(const PixelBox& b, int width, int height) {
  std::string s;
  const auto side = [&](Real d, const char* where) {
    if (d > kEdgeTolerance) s += Format("%s%.0f px %s", s.empty() ? "" : ", ", d, where);
  };
  side(-b.x1, "left");
  side(b.x2 - width, "right");
  side(-b.y1, "above");
  side(b.y2 - height, "below");
  return s;
}

// The problems one check found on one scene, each naming the frame and size.
using Problems = std::vector<std::string>;

struct Findings {
  std::map<Check, Problems> problems;
  void Add(Check c, const std::string& what) {
    Problems& p = problems[c];
    if (p.size() < 6) p.push_back(what);
  }
};

// What a frame that marks nothing essential is taken to be about: every item but text, straight
// lines (two points) and what is larger than 1.5 times the picture (curves running off to
// infinity, backgrounds) — the figure, which a picture shows whole.
bool EssentialByDefault(const Primitive& item, const PixelBox& box, int width, int height) {
  if (std::holds_alternative<Text>(item)) return false;
  if (const auto* l = std::get_if<Polyline>(&item); l && l->points.size() <= 2) return false;
  return box.Width() <= 1.5 * width && box.Height() <= 1.5 * height;
}

// The framing of one frame at one size: the essential items inside the picture, and the drawing
// (the items marked essential, or all but text when none is marked) spanning a sensible part of it.
void CheckFraming(const Frame& frame, Size size, TextLayout& layout, Findings& findings) {
  const int w = size.width, h = size.height;
  const bool marked = frame.HasEssential();
  std::vector<PixelBox> boxes(frame.items.size());
  for (std::size_t i = 0; i < frame.items.size(); ++i) boxes[i] = PixelBoxOf(frame.items[i], frame.view, w, h);
  if (marked)
    for (const GlyphBox& g : layout.Glyphs(frame, w, h))
      if (frame.IsEssential(g.item)) boxes[g.item].Add(g.box);
  PixelBox content;
  for (std::size_t i = 0; i < frame.items.size(); ++i)
    if (!marked || frame.IsEssential(i)) content.Add(boxes[i]);
  const PixelBox seen = content.Clipped(w, h);
  const Real fill = std::max(seen.Width() / w, seen.Height() / h);
  if (Report()) *Report() << frame.number << " " << size.name << " fill " << fill << (marked ? " essential" : "") << "\n";
  if (!frame.items.empty() && fill < kMinFill)
    findings.Add(Check::Framing, Format("frame %d at %s: the %s spans only %.0f %% x %.0f %% of the picture",
                                        frame.number, size.name, marked ? "essential part" : "drawing",
                                        100 * seen.Width() / w, 100 * seen.Height() / h));
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const bool essential = marked ? frame.IsEssential(i) : EssentialByDefault(frame.items[i], boxes[i], w, h);
    if (!essential || boxes[i].InsidePicture(w, h, kEdgeTolerance)) continue;
    findings.Add(Check::Framing, Format("frame %d at %s: %s item %zu (%s) reaches %s", frame.number, size.name,
                                        marked ? "essential" : "bounded", i, KindName(frame.items[i]),
                                        Outside(boxes[i], w, h).c_str()));
  }
}

std::string TextOf(const Frame& frame, std::size_t item) {
  std::string t = std::get<Text>(frame.items[item]).text;
  if (t.size() > 24) t = t.substr(0, 21) + "...";
  return "\"" + t + "\"";
}

// The labels of one frame at one size: inside the picture, and apart.
void CheckText(const Frame& frame, Size size, TextLayout& layout, Findings& findings) {
  const int w = size.width, h = size.height;
  std::vector<GlyphBox> glyphs = layout.Glyphs(frame, w, h);
  std::map<std::size_t, PixelBox> items;
  for (const GlyphBox& g : glyphs) items[g.item].Add(g.box);
  for (const auto& [i, box] : items)
    if (!box.InsidePicture(w, h, kEdgeTolerance))
      findings.Add(Check::Text, Format("frame %d at %s: text %s reaches %s", frame.number, size.name,
                                       TextOf(frame, i).c_str(), Outside(box, w, h).c_str()));
  std::sort(glyphs.begin(), glyphs.end(), [](const GlyphBox& a, const GlyphBox& b) { return a.box.x1 < b.box.x1; });
  std::set<std::pair<std::size_t, std::size_t>> reported;
  for (std::size_t a = 0; a < glyphs.size(); ++a)
    for (std::size_t b = a + 1; b < glyphs.size() && glyphs[b].box.x1 < glyphs[a].box.x2 - kGlyphOverlap; ++b) {
      const GlyphBox &p = glyphs[a], &q = glyphs[b];
      if (p.item == q.item) continue;
      const Real dx = std::min(p.box.x2, q.box.x2) - std::max(p.box.x1, q.box.x1);
      const Real dy = std::min(p.box.y2, q.box.y2) - std::max(p.box.y1, q.box.y1);
      if (dx <= kGlyphOverlap || dy <= kGlyphOverlap) continue;
      const auto pair = std::minmax(p.item, q.item);
      if (!reported.insert(pair).second) continue;
      findings.Add(Check::Text, Format("frame %d at %s: text %s overlaps text %s", frame.number, size.name,
                                       TextOf(frame, pair.first).c_str(), TextOf(frame, pair.second).c_str()));
    }
}

// ---- PNG against SVG ----

// Whether `b` shows the colour of a's pixel (x, y) within two pixels of it: the colour itself or
// a mixture of two colours there (no channel more than 48 grey levels off), as an edge pixel is
// when two renderers cover it differently. A shift by a pixel and antialiasing do not matter.
bool ShowsColourNear(const Image& a, const Image& b, int x, int y) {
  constexpr int kTolerance = 48;
  const auto p = a.Pixel(x, y);
  std::array<std::array<int, 3>, 25> near;
  int n = 0;
  for (int v = std::max(0, y - 2); v <= std::min(b.height - 1, y + 2); ++v)
    for (int u = std::max(0, x - 2); u <= std::min(b.width - 1, x + 2); ++u) {
      const auto q = b.Pixel(u, v);
      if (std::abs(p[0] - q[0]) <= kTolerance && std::abs(p[1] - q[1]) <= kTolerance && std::abs(p[2] - q[2]) <= kTolerance)
        return true;
      near[n++] = {q[0], q[1], q[2]};
    }
  // p close to q + t (r − q) for some t in [0, 1]: t from the channel of largest difference.
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k) {
      const auto &q = near[i], &r = near[k];
      int c = 0;
      for (int m = 1; m < 3; ++m)
        if (std::abs(r[m] - q[m]) > std::abs(r[c] - q[c])) c = m;
      if (r[c] == q[c]) continue;
      const double t = std::clamp(static_cast<double>(p[c] - q[c]) / (r[c] - q[c]), 0.0, 1.0);
      bool close = true;
      for (int m = 0; m < 3 && close; ++m) close = std::abs(p[m] - (q[m] + t * (r[m] - q[m]))) <= kTolerance;
      if (close) return true;
    }
  return false;
}

// The pixels of `a` whose colour `b` does not show near them, counted only in connected patches
// of at least 12 pixels: a line or area that `b` leaves out or paints in another colour, not the
// scattered pixels where two edges are antialiased differently. Marks them red in `marks`.
long Absent(const Image& a, const Image& b, Image& marks) {
  const int w = a.width, h = a.height;
  std::vector<std::uint8_t> absent(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) absent[static_cast<std::size_t>(y) * w + x] = !ShowsColourNear(a, b, x, y);
  long total = 0;
  std::vector<int> patch, stack;
  for (int start = 0; start < w * h; ++start) {
    if (absent[static_cast<std::size_t>(start)] != 1) continue;
    patch.clear();
    stack.assign(1, start);
    absent[static_cast<std::size_t>(start)] = 2;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      patch.push_back(i);
      const int x = i % w, y = i / w;
      for (int v = std::max(0, y - 1); v <= std::min(h - 1, y + 1); ++v)
        for (int u = std::max(0, x - 1); u <= std::min(w - 1, x + 1); ++u)
          if (absent[static_cast<std::size_t>(v) * w + u] == 1) {
            absent[static_cast<std::size_t>(v) * w + u] = 2;
            stack.push_back(v * w + u);
          }
    }
    if (patch.size() < 12) continue;
    total += static_cast<long>(patch.size());
    for (const int i : patch) {
      std::uint8_t* m = &marks.rgba[static_cast<std::size_t>(i) * 4];
      m[0] = 255, m[1] = m[2] = 0;
    }
  }
  return total;
}

// The frame as PNG and as SVG at the size it was drawn for, without its text: librsvg sets text
// with its own hinting and positions, and the text check looks after the labels.
void CheckSvg(const Frame& drawn_frame, const std::string& scene, Findings& findings) {
  static CpuRenderer cpu;
  const int w = kSizes[0].width, h = kSizes[0].height;
  Frame frame = drawn_frame;
  std::erase_if(frame.items, [](const Primitive& item) { return std::holds_alternative<Text>(item); });
  const Image png = cpu.Render(frame, w, h);
  const std::filesystem::path svg = vector_tools::Folder() / (scene + ".svg");
  WriteVector(frame, w, h, VectorFormat::Svg, svg.string());
  const Image drawn = vector_tools::Rasterise(svg, VectorFormat::Svg);
  ASSERT_EQ(drawn.width, w);
  ASSERT_EQ(drawn.height, h);
  Image marks = png;  // where the pictures differ, in red on a grey copy of the PNG
  for (std::size_t i = 0; i < marks.rgba.size(); i += 4) marks.rgba[i] = marks.rgba[i + 1] = marks.rgba[i + 2] = marks.rgba[i + 1] / 2 + 100;
  const long only_png = Absent(png, drawn, marks), only_svg = Absent(drawn, png, marks);
  if (Report()) *Report() << frame.number << " svg only_png " << only_png << " only_svg " << only_svg << "\n";
  if (const char* dir = std::getenv("OG_PICTURE_DIR")) {  // to look at both pictures
    WritePng(png, std::string(dir) + "/" + scene + "_png.png");
    WritePng(drawn, std::string(dir) + "/" + scene + "_svg.png");
    WritePng(marks, std::string(dir) + "/" + scene + "_differ.png");
  }
  const long limit = 60;  // a thick line 40 pixels long
  if (only_png > limit)
    findings.Add(Check::Svg, Format("frame %d: %ld pixels of the PNG have colours the SVG does not show there",
                                    frame.number, only_png));
  if (only_svg > limit)
    findings.Add(Check::Svg, Format("frame %d: %ld pixels of the SVG have colours the PNG does not show there",
                                    frame.number, only_svg));
}

// ---- frame K ----

// Every bit of a frame that a renderer reads, hashed item by item.
class Fingerprint {
 public:
  explicit Fingerprint(const Frame& f) {
    Mix(head_, f.number);
    Mix(head_, f.background);
    Mix(head_, f.light);
    Mix(head_, f.view.kind);
    Mix(head_, f.view.window);
    Mix(head_, f.view.camera.eye);
    Mix(head_, f.view.camera.target);
    Mix(head_, f.view.camera.up);
    Mix(head_, f.view.camera.fov_degrees);
    Mix(head_, f.view.camera.ortho);
    Mix(head_, f.view.camera.ortho_height);
    for (std::size_t i = 0; i < f.items.size(); ++i) {
      std::uint64_t h = 1469598103934665603ull;
      Mix(h, f.IsEssential(i));
      std::visit([&](const auto& item) { MixItem(h, item); }, f.items[i]);
      items_.push_back(h);
    }
  }
  // "" when equal, else where the frames differ.
  std::string Difference(const Fingerprint& other) const {
    if (head_ != other.head_) return "the view, light, background or number differ";
    if (items_.size() != other.items_.size())
      return Format("%zu items instead of %zu", other.items_.size(), items_.size());
    for (std::size_t i = 0; i < items_.size(); ++i)
      if (items_[i] != other.items_[i]) return Format("item %zu differs", i);
    return "";
  }

 private:
  static void Bytes(std::uint64_t& h, const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  template <class T>
  static void Mix(std::uint64_t& h, const T& value) {
    if constexpr (std::is_same_v<T, P3d> || std::is_same_v<T, V3d>) {
      Mix(h, value.x), Mix(h, value.y), Mix(h, value.z);
    } else if constexpr (std::is_same_v<T, Color>) {
      Mix(h, value.r), Mix(h, value.g), Mix(h, value.b), Mix(h, value.a), Mix(h, value.none);
    } else if constexpr (std::is_same_v<T, Window2d>) {
      Mix(h, value.x1), Mix(h, value.x2), Mix(h, value.y1), Mix(h, value.y2);
    } else if constexpr (std::is_same_v<T, Style>) {
      Mix(h, value.color), Mix(h, value.weight), Mix(h, value.zbuffer), Mix(h, value.offset);
    } else {
      static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
      Bytes(h, &value, sizeof value);
    }
  }
  template <class T>
  static void MixAll(std::uint64_t& h, const std::vector<T>& values) {
    Mix(h, values.size());
    if constexpr (std::is_arithmetic_v<T>) {
      Bytes(h, values.data(), values.size() * sizeof(T));
    } else {
      for (const T& v : values) Mix(h, v);
    }
  }
  static void MixItem(std::uint64_t& h, const Polyline& l) { MixAll(h, l.points), Mix(h, l.closed), Mix(h, l.style); }
  static void MixItem(std::uint64_t& h, const FilledPolygon& p) {
    for (const auto& loop : p.loops) MixAll(h, loop);
    Mix(h, p.style);
  }
  static void MixItem(std::uint64_t& h, const CircleArc& a) {
    Mix(h, a.center.x), Mix(h, a.center.y), Mix(h, a.radius), Mix(h, a.start), Mix(h, a.sweep), Mix(h, a.filled);
    Mix(h, a.style);
  }
  static void MixItem(std::uint64_t& h, const Text& t) {
    Mix(h, t.position), Bytes(h, t.text.data(), t.text.size()), Mix(h, t.size), Mix(h, t.align), Mix(h, t.style);
  }
  static void MixItem(std::uint64_t& h, const Mesh& m) {
    MixAll(h, m.vertices), MixAll(h, m.normals), MixAll(h, m.indices), Mix(h, m.reflecting), Mix(h, m.style);
  }
  static void MixItem(std::uint64_t& h, const PixelImage& m) {
    Mix(h, m.width), Mix(h, m.height), Mix(h, m.x1), Mix(h, m.x2), Mix(h, m.y1), Mix(h, m.y2), Mix(h, m.style);
    if (m.rgba) MixAll(h, *m.rgba);
  }

  std::uint64_t head_ = 1469598103934665603ull;
  std::vector<std::uint64_t> items_;
};

// ---- the sampled frames ----

// Frames 1 (the gallery's thumbnail), 2 and the middle of the registered ones (fewer for stills).
std::vector<int> SampledFrames(const SceneInfo& info) {
  const int n = std::max(info.frames, 1);
  std::set<int> k = {1, std::min(2, n), (n + 1) / 2};
  return {k.begin(), k.end()};
}

// Scenes whose Init shows another model after each restart, as the handbook's do: a second runner
// in the same process starts differently, so their frame K is checked through `og render` instead.
bool ChangesOnRestart(const std::string& name) { return name == "manipulate_camera1" || name == "manipulate_camera2"; }

class GalleryPictures : public ::testing::TestWithParam<std::string> {};

TEST_P(GalleryPictures, ShowWhatTheSceneIsAbout) {
  const SceneInfo* info = SceneRegistry::Instance().Find(GetParam());
  ASSERT_NE(info, nullptr);
  const std::vector<int> sampled = SampledFrames(*info);
  static TextLayout layout;
  Findings findings;
  if (Report()) *Report() << "scene " << info->name << "\n";

  // The window's run: Draw, then Animate and Draw of the next frame, one frame after another.
  std::map<int, Fingerprint> sequential;
  bool uses_size = false;
  {
    SceneRunner runner(*info);
    runner.SetImageSize(kSizes[0].width, kSizes[0].height);
    runner.Start();
    for (int k = 1; k <= sampled.back(); ++k) {
      if (k > 1) runner.Advance();
      const Frame& frame = runner.Draw();
      if (!std::binary_search(sampled.begin(), sampled.end(), k)) continue;
      sequential.emplace(k, Fingerprint(frame));
      uses_size = uses_size || frame.uses_size;
      for (const Size& size : kSizes) {
        if (frame.uses_size && &size != &kSizes[0]) continue;  // drawn for 4:3: checked at 16:9 below
        CheckFraming(frame, size, layout, findings);
        CheckText(frame, size, layout, findings);
      }
      if (k == sampled[sampled.size() / 2]) CheckSvg(frame, info->name, findings);
    }
  }
  if (uses_size) {  // drawn again for 16:9
    SceneRunner runner(*info);
    runner.SetImageSize(kSizes[1].width, kSizes[1].height);
    runner.Start();
    for (int k : sampled) {
      const Frame& frame = runner.DrawFrame(k);
      CheckFraming(frame, kSizes[1], layout, findings);
      CheckText(frame, kSizes[1], layout, findings);
    }
  }

  // Frame K as `og render --frame K` draws it: straight to frame 2, on to the middle, back to 1.
  if (!ChangesOnRestart(info->name)) {
    SceneRunner runner(*info);
    runner.SetImageSize(kSizes[0].width, kSizes[0].height);
    runner.Start();
    std::vector<int> order(sampled.begin() + (sampled.size() > 1), sampled.end());
    order.push_back(1);
    for (int k : order) {
      const std::string d = sequential.at(k).Difference(Fingerprint(runner.DrawFrame(k)));
      if (!d.empty()) findings.Add(Check::Frame, Format("DrawFrame( %d ) is not frame %d of the run: %s", k, k, d.c_str()));
    }
  }

  if (Report()) Report()->flush();
  for (Check check : {Check::Frame, Check::Framing, Check::Text, Check::Svg}) {
    const Problems& p = findings.problems[check];
    std::string all;
    for (const std::string& s : p) all += "\n  " + s;
    if (Report())
      for (const std::string& s : p) *Report() << "FAIL " << Name(check) << " " << s << "\n";
    if (IsKnownFailure(info->name, check)) {
      EXPECT_FALSE(p.empty()) << info->name << " passes the " << Name(check)
                              << " check now: take it off the known-failures list";
    } else {
      EXPECT_TRUE(p.empty()) << info->name << " fails the " << Name(check) << " check:" << all;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, GalleryPictures, ::testing::ValuesIn(scene_tools::SceneNames()),
                         [](const auto& info) { return scene_tools::TestName(info.param); });

// Every listed scene exists and is listed once for each check.
TEST(GalleryPicturesKnownFailures, NameGalleryScenesOnce) {
  std::set<std::pair<std::string, Check>> seen;
  for (const KnownFailure& k : kKnownFailures) {
    EXPECT_NE(SceneRegistry::Instance().Find(k.scene), nullptr) << k.scene;
    EXPECT_TRUE(seen.insert({k.scene, k.check}).second) << k.scene << " is listed twice for " << Name(k.check);
    EXPECT_GT(std::strlen(k.what), 10u) << k.scene << ": say what is wrong";
  }
}

}  // namespace
}  // namespace og
