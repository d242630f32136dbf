// FrameCodec: every kind of item comes back as it went, to the bit; every cut or damaged copy of
// the bytes is an og::Error, not a read out of bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/draw/frame_codec.h"
#include "og/draw/shape.h"

namespace og {
namespace {

// A frame with one item of each kind and unusual values in every field.
Frame Sample() {
  Frame f;
  f.view.kind = View::ThreeD;
  f.view.window = {-3, 4, -5, 6};
  f.view.camera.eye = P3d(1, 2, 3);
  f.view.camera.target = P3d(-1, 0.5, 0.25);
  f.view.camera.up = V3d(0, 1, 0);
  f.view.camera.fov_degrees = 42.5;
  f.view.camera.ortho = true;
  f.view.camera.ortho_height = 7;
  f.view.camera.has_depth_range = true;
  f.view.camera.depth_min = -2;
  f.view.camera.depth_max = 9;
  f.background = Color(0.1f, 0.2f, 0.3f, 0.4f);
  f.number = 17;
  f.width = 640;
  f.height = 480;
  f.uses_size = true;
  f.light = V3d(0.5, -1, 2);
  f.shadows = true;
  f.central_light = true;
  f.light_point = P3d(3, -4, 12.5);
  Style s;
  s.color = Color(0.9f, 0.8f, 0.7f, 0.6f);
  s.weight = 2.5f;
  s.zbuffer = false;
  s.offset = 0.125f;
  std::vector<P3d> chain;
  for (int i = 0; i < 5000; ++i) chain.emplace_back(i * 0.1, std::sin(i * 0.1), -i);
  f.SetEssential(true);  // the first two items and the mesh are what the picture is about
  f.Add(Polyline{chain, true, s});
  f.Add(FilledPolygon{{{P3d(0, 0, 0), P3d(1, 0, 0), P3d(0, 1, 0)}, {P3d(0.1, 0.1, 0), P3d(0.2, 0.1, 0), P3d(0.1, 0.2, 0)}}, s});
  f.SetEssential(false);
  f.Add(CircleArc{P2d(1, -2), 3.5, 0.25, -1.5, true, s});
  f.Add(Text{P3d(1, 2, 3), "γ=65.772 \x01\xff", 21.5f, TextAlign::Right, s});
  Mesh m;
  m.vertices = {P3d(0, 0, 0), P3d(1, 0, 0), P3d(0, 1, 0), P3d(0, 0, 1)};
  m.normals = {V3d(0, 0, 1), V3d(0, 0, 1), V3d(0, 0, 1), V3d(1, 0, 0)};
  m.indices = {0, 1, 2, 0, 2, 3};
  m.colors = {Color(1, 0, 0), Color(0, 1, 0), Color(0, 0, 1), Color(0.5f, 0.5f, 0.5f, 0.25f)};
  m.reflecting = true;
  m.style = s;
  auto patch = std::make_shared<Shape>();
  BezierPatchShape control;
  control.patches.resize(2);
  for (int k = 0; k < 16; ++k) control.patches[0][k] = P3d(k % 4, k / 4, 0.125 * k);
  for (int k = 0; k < 16; ++k) control.patches[1][k] = P3d(3 + k % 4, k / 4, -0.25 * k);
  patch->form = control;
  patch->to_world = Mat4::Translation(V3d(1, 2, 3));
  m.shape = patch;
  f.SetEssential(true);
  f.Add(m);
  f.SetEssential(false);
  Style nothing;
  nothing.color = NoColor;
  f.Add(Polyline{{P3d(0, 0, 0), P3d(1, 1, 1)}, false, nothing});  // kept as drawn, invisible
  f.AddImage(3, 2, std::vector<std::uint8_t>(24, 7), -1, 1, -2, 2, s);
  return f;
}

std::vector<std::uint8_t> Bytes(const Frame& f) {
  std::vector<std::uint8_t> bytes;
  ByteWriter out(bytes);
  EncodeFrame(f, out);
  EXPECT_EQ(bytes.size(), EncodedSize(f));
  return bytes;
}

template <class T>
const T& Item(const Frame& f, std::size_t i) {
  return std::get<T>(f.items.at(i));
}

TEST(FrameCodec, EveryItemComesBackAsItWent) {
  const Frame a = Sample();
  const std::vector<std::uint8_t> bytes = Bytes(a);
  Frame b;
  ByteReader in(bytes.data(), bytes.size());
  DecodeFrame(in, b);
  EXPECT_EQ(in.Left(), 0u);
  EXPECT_EQ(b.view.kind, a.view.kind);
  EXPECT_EQ(b.view.window, a.view.window);
  EXPECT_EQ(b.view.camera, a.view.camera);
  EXPECT_EQ(b.background, a.background);
  EXPECT_EQ(b.number, 17);
  EXPECT_EQ(b.width, 640);
  EXPECT_EQ(b.height, 480);
  EXPECT_TRUE(b.uses_size);
  for (std::size_t i = 0; i < a.items.size(); ++i) EXPECT_EQ(b.IsEssential(i), a.IsEssential(i)) << i;
  EXPECT_TRUE(b.IsEssential(4) && !b.IsEssential(3));
  EXPECT_EQ(b.light, a.light);
  EXPECT_TRUE(b.shadows);
  EXPECT_TRUE(b.central_light);
  EXPECT_EQ(b.light_point.ToVector(), a.light_point.ToVector());
  ASSERT_EQ(b.items.size(), a.items.size());
  EXPECT_EQ(Item<Polyline>(b, 0).points, Item<Polyline>(a, 0).points);
  EXPECT_TRUE(Item<Polyline>(b, 0).closed);
  EXPECT_EQ(Item<Polyline>(b, 0).style, Item<Polyline>(a, 0).style);
  EXPECT_EQ(Item<FilledPolygon>(b, 1).loops, Item<FilledPolygon>(a, 1).loops);
  const CircleArc& arc = Item<CircleArc>(b, 2);
  EXPECT_EQ(arc.center, P2d(1, -2));
  EXPECT_EQ(arc.radius, 3.5);
  EXPECT_EQ(arc.start, 0.25);
  EXPECT_EQ(arc.sweep, -1.5);
  EXPECT_TRUE(arc.filled);
  EXPECT_EQ(Item<Text>(b, 3).text, Item<Text>(a, 3).text);
  EXPECT_EQ(Item<Text>(b, 3).size, 21.5f);
  EXPECT_EQ(Item<Text>(b, 3).align, TextAlign::Right);
  EXPECT_EQ(Item<Text>(b, 3).position, P3d(1, 2, 3));
  EXPECT_EQ(Item<Mesh>(b, 4).vertices, Item<Mesh>(a, 4).vertices);
  EXPECT_EQ(Item<Mesh>(b, 4).normals, Item<Mesh>(a, 4).normals);
  EXPECT_EQ(Item<Mesh>(b, 4).indices, Item<Mesh>(a, 4).indices);
  EXPECT_EQ(Item<Mesh>(b, 4).colors, Item<Mesh>(a, 4).colors);
  EXPECT_TRUE(Item<Mesh>(b, 4).reflecting);
  ASSERT_TRUE(Item<Mesh>(b, 4).shape);
  EXPECT_EQ(std::get<BezierPatchShape>(Item<Mesh>(b, 4).shape->form).patches,
            std::get<BezierPatchShape>(Item<Mesh>(a, 4).shape->form).patches);
  EXPECT_EQ(Item<Mesh>(b, 4).shape->to_world.m, Item<Mesh>(a, 4).shape->to_world.m);
  EXPECT_TRUE(Item<Polyline>(b, 5).style.color.none);
  const PixelImage& image = Item<PixelImage>(b, 6);
  EXPECT_EQ(image.width, 3);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(*image.rgba, std::vector<std::uint8_t>(24, 7));
  EXPECT_EQ(image.x2, 1);
  EXPECT_EQ(image.y1, -2);
}

// Non-finite numbers are the frame's business (the renderers skip them): they pass unchanged.
TEST(FrameCodec, NumbersPassBitForBit) {
  Frame a;
  const Real nan = std::numeric_limits<Real>::quiet_NaN(), inf = std::numeric_limits<Real>::infinity();
  a.Add(Polyline{{P3d(nan, -inf, -0.0), P3d(5e-324, 1e308, 0.1)}, false, Style()});
  const std::vector<std::uint8_t> bytes = Bytes(a);
  Frame b;
  ByteReader in(bytes.data(), bytes.size());
  DecodeFrame(in, b);
  const auto& p = Item<Polyline>(b, 0).points;
  EXPECT_TRUE(std::isnan(p[0].x));
  EXPECT_EQ(p[0].y, -inf);
  EXPECT_TRUE(std::signbit(p[0].z));
  EXPECT_EQ(p[1].x, 5e-324);
  EXPECT_EQ(p[1].z, 0.1);
}

// The decoder reuses the frame's point storage for large polylines, as a scene drawing does.
TEST(FrameCodec, DecodingReusesThePointStorage) {
  const std::vector<std::uint8_t> bytes = Bytes(Sample());
  Frame b;
  ByteReader first(bytes.data(), bytes.size());
  DecodeFrame(first, b);
  const P3d* storage = Item<Polyline>(b, 0).points.data();
  ByteReader second(bytes.data(), bytes.size());
  DecodeFrame(second, b);
  EXPECT_EQ(Item<Polyline>(b, 0).points.data(), storage);
}

TEST(FrameCodec, EveryCutCopyIsAnError) {
  const std::vector<std::uint8_t> bytes = Bytes(Sample());
  for (std::size_t n = 0; n < bytes.size(); n += n < 400 ? 1 : 97) {
    Frame b;
    ByteReader in(bytes.data(), n);
    EXPECT_THROW(DecodeFrame(in, b), Error) << n;
    EXPECT_TRUE(b.items.empty()) << n;
  }
}

TEST(FrameCodec, DamagedCountsAndKindsAreErrors) {
  const std::vector<std::uint8_t> bytes = Bytes(Sample());
  const auto decode = [](std::vector<std::uint8_t> damaged) {
    Frame b;
    ByteReader in(damaged.data(), damaged.size());
    try {
      DecodeFrame(in, b);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The head is 217 bytes (magic, version, view, background, number, size, light, the essential
  // runs, item count) with the sample's runs at 201 (a count and two pairs of 8 bytes: 33 bytes);
  // then the first item's kind and style, whose colour's "none" flag is 17 bytes after the kind.
  const std::size_t magic = 0, version = 4, view_kind = 8, runs = 201, count = 201 + 40, kind = 249, flag = 266;
  for (const std::size_t at : {magic, version, view_kind, runs + 5, count + 5, kind, flag}) {
    for (const std::uint8_t value : {std::uint8_t(9), std::uint8_t(0xff)}) {
      std::vector<std::uint8_t> damaged = bytes;
      damaged[at] = value;
      const std::string message = decode(damaged);
      EXPECT_EQ(message.rfind("malformed frame: ", 0), 0u) << "byte " << at << " = " << int(value) << ": " << message;
    }
  }
  // Any byte of the head and the first items damaged: a frame or an og::Error, never more.
  for (std::size_t i = 0; i < 600; ++i)
    for (const std::uint8_t value : {std::uint8_t(0), std::uint8_t(0x7f), std::uint8_t(0xff)}) {
      std::vector<std::uint8_t> damaged = bytes;
      damaged[i] = value;
      decode(damaged);
    }
}

// The fuzzer's seed frames (tests/fuzz/corpus/frame_codec) are frames of the current format.
TEST(FrameCodec, TheFuzzSeedsAreFrames) {
  namespace fs = std::filesystem;
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(OG_SOURCE_DIR) / "tests/fuzz/corpus/frame_codec")) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Frame f;
    ByteReader reader(bytes.data(), bytes.size());
    EXPECT_NO_THROW(DecodeFrame(reader, f)) << entry.path();
    EXPECT_EQ(reader.Left(), 0u) << entry.path();
    ++seeds;
  }
  EXPECT_GE(seeds, 3);
}

}  // namespace
}  // namespace og
