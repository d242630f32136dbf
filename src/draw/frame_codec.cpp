#include "og/draw/frame_codec.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <variant>

#include "og/core/error.h"
#include "og/draw/shape.h"

namespace og {

// The codec writes every field by name. A field added to one of these types must be added to the
// codec as well: the sizes stop the build until it is.
static_assert(sizeof(Color) == 20 && sizeof(Style) == 32, "update frame_codec.cpp for the new field of Color or Style");
static_assert(sizeof(Window2d) == 32 && sizeof(Camera) == 120 && sizeof(View) == 160,
              "update frame_codec.cpp for the new field of the view");
static_assert(sizeof(Polyline) == 64 && sizeof(FilledPolygon) == 56 && sizeof(CircleArc) == 80 && sizeof(Text) == 96 &&
                  sizeof(Mesh) == 152 && sizeof(PixelImage) == 88,
              "update frame_codec.cpp for the new field of a primitive");
static_assert(std::variant_size_v<Primitive> == 6, "update frame_codec.cpp for the new kind of primitive");
static_assert(std::variant_size_v<decltype(Shape::form)> == 6 && sizeof(Shape) == sizeof(Shape::form) + sizeof(Mat4),
              "update frame_codec.cpp for the new kind or field of a shape");
static_assert(sizeof(Frame) == 344, "update frame_codec.cpp for the new field of Frame");
static_assert(std::is_trivially_copyable_v<P3d> && sizeof(P3d) == 3 * sizeof(Real));

namespace {

constexpr std::uint32_t kMagic = 0x4f474652;  // "OGFR"
constexpr std::uint32_t kVersion = 4;  // 4: a patch shape holds a list of patches

[[noreturn]] void Malformed(const std::string& why) { throw Error("malformed frame: " + why); }

void WriteColor(ByteWriter& out, const Color& c) {
  out.Put(c.r);
  out.Put(c.g);
  out.Put(c.b);
  out.Put(c.a);
  out.Put<std::uint8_t>(c.none);
}

Color ReadColor(ByteReader& in) {
  Color c;
  c.r = in.Get<float>();
  c.g = in.Get<float>();
  c.b = in.Get<float>();
  c.a = in.Get<float>();
  c.none = in.GetBool();
  return c;
}

void WriteStyle(ByteWriter& out, const Style& s) {
  WriteColor(out, s.color);
  out.Put(s.weight);
  out.Put<std::uint8_t>(s.zbuffer);
  out.Put(s.offset);
}

Style ReadStyle(ByteReader& in) {
  Style s;
  s.color = ReadColor(in);
  s.weight = in.Get<float>();
  s.zbuffer = in.GetBool();
  s.offset = in.Get<float>();
  return s;
}

void WriteP3d(ByteWriter& out, const P3d& p) {
  out.Put(p.x);
  out.Put(p.y);
  out.Put(p.z);
}

P3d ReadP3d(ByteReader& in) {
  const Real x = in.Get<Real>(), y = in.Get<Real>();
  return P3d(x, y, in.Get<Real>());
}

V3d ReadV3d(ByteReader& in) {
  const Real x = in.Get<Real>(), y = in.Get<Real>();
  return V3d(x, y, in.Get<Real>());
}

// Arrays go as a count and the items' bytes, aligned for them, so that reading them is one copy.
template <class T>
void WriteArray(ByteWriter& out, const std::vector<T>& items) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.Put<std::uint64_t>(items.size());
  out.Align(alignof(T));
  out.PutBytes(items.data(), items.size() * sizeof(T));
}

template <class T>
void ReadArray(ByteReader& in, std::vector<T>& items) {
  const std::uint64_t n = in.Get<std::uint64_t>();
  if (n > in.Left() / sizeof(T)) Malformed("an array of " + std::to_string(n) + " items is longer than the bytes left");
  const std::uint8_t* bytes = in.Take(static_cast<std::size_t>(n), sizeof(T), alignof(T));
  const T* first = reinterpret_cast<const T*>(bytes);
  items.assign(first, first + n);
}

enum class Tag : std::uint8_t { Polyline, FilledPolygon, CircleArc, Text, Mesh, PixelImage };

void WriteItem(ByteWriter& out, const Polyline& p) {
  out.Put(Tag::Polyline);
  WriteStyle(out, p.style);
  out.Put<std::uint8_t>(p.closed);
  WriteArray(out, p.points);
}

void WriteItem(ByteWriter& out, const FilledPolygon& p) {
  out.Put(Tag::FilledPolygon);
  WriteStyle(out, p.style);
  out.Put<std::uint64_t>(p.loops.size());
  for (const auto& loop : p.loops) WriteArray(out, loop);
}

void WriteItem(ByteWriter& out, const CircleArc& a) {
  out.Put(Tag::CircleArc);
  WriteStyle(out, a.style);
  out.Put(a.center.x);
  out.Put(a.center.y);
  out.Put(a.radius);
  out.Put(a.start);
  out.Put(a.sweep);
  out.Put<std::uint8_t>(a.filled);
}

void WriteItem(ByteWriter& out, const Text& t) {
  out.Put(Tag::Text);
  WriteStyle(out, t.style);
  WriteP3d(out, t.position);
  out.PutString(t.text);
  out.Put(t.size);
  out.Put(static_cast<std::uint8_t>(t.align));
}

// Colours one by one, not as bytes: their flag `none` must come back 0 or 1.
void WriteColors(ByteWriter& out, const std::vector<Color>& colors) {
  out.Put<std::uint64_t>(colors.size());
  for (const Color& c : colors) WriteColor(out, c);
}

void ReadColors(ByteReader& in, std::vector<Color>& colors) {
  const std::uint64_t n = in.Get<std::uint64_t>();
  if (n > in.Left() / 17) Malformed("a mesh of " + std::to_string(n) + " colours is longer than the bytes left");
  colors.resize(static_cast<std::size_t>(n));
  for (Color& c : colors) c = ReadColor(in);
}

void WriteShapeForm(ByteWriter& out, const SphereShape& f) {
  WriteP3d(out, f.center);
  out.Put(f.radius);
}
void WriteShapeForm(ByteWriter& out, const TorusShape& f) {
  out.Put(f.major);
  out.Put(f.minor);
}
void WriteShapeForm(ByteWriter& out, const ConeShape& f) {
  out.Put(f.base_radius);
  out.Put(f.top_radius);
  out.Put(f.height);
  out.Put<std::uint8_t>(f.capped);
}
void WriteShapeForm(ByteWriter& out, const BoxShape& f) {
  WriteP3d(out, f.min);
  WriteP3d(out, f.max);
}
void WriteShapeForm(ByteWriter& out, const RevolutionShape& f) { WriteArray(out, f.meridian); }
void WriteShapeForm(ByteWriter& out, const BezierPatchShape& f) { WriteArray(out, f.patches); }

// A mesh's shape: 0 for none, else 1 + the kind, its numbers and the matrix to the world.
void WriteShape(ByteWriter& out, const std::shared_ptr<const Shape>& shape) {
  if (!shape) {
    out.Put<std::uint8_t>(0);
    return;
  }
  out.Put<std::uint8_t>(static_cast<std::uint8_t>(1 + shape->form.index()));
  std::visit([&](const auto& form) { WriteShapeForm(out, form); }, shape->form);
  for (const auto& row : shape->to_world.m)
    for (const Real x : row) out.Put(x);
}

std::shared_ptr<const Shape> ReadShape(ByteReader& in) {
  const auto kind = in.Get<std::uint8_t>();
  if (kind == 0) return nullptr;
  auto shape = std::make_shared<Shape>();
  switch (kind - 1) {
    case 0: shape->form = SphereShape{ReadP3d(in), in.Get<Real>()}; break;
    case 1: {
      const Real major = in.Get<Real>();
      shape->form = TorusShape{major, in.Get<Real>()};
      break;
    }
    case 2: {
      ConeShape cone;
      cone.base_radius = in.Get<Real>();
      cone.top_radius = in.Get<Real>();
      cone.height = in.Get<Real>();
      cone.capped = in.GetBool();
      shape->form = cone;
      break;
    }
    case 3: {
      const P3d min = ReadP3d(in);
      shape->form = BoxShape{min, ReadP3d(in)};
      break;
    }
    case 4: {
      RevolutionShape revolution;
      ReadArray(in, revolution.meridian);
      shape->form = std::move(revolution);
      break;
    }
    case 5: {
      BezierPatchShape patches;
      ReadArray(in, patches.patches);
      shape->form = std::move(patches);
      break;
    }
    default: Malformed("a shape of kind " + std::to_string(kind));
  }
  for (auto& row : shape->to_world.m)
    for (Real& x : row) x = in.Get<Real>();
  return shape;
}

void WriteItem(ByteWriter& out, const Mesh& m) {
  out.Put(Tag::Mesh);
  WriteStyle(out, m.style);
  out.Put<std::uint8_t>(m.reflecting);
  WriteArray(out, m.vertices);
  WriteArray(out, m.normals);
  WriteColors(out, m.colors);
  WriteArray(out, m.indices);
  WriteShape(out, m.shape);
}

void WriteItem(ByteWriter& out, const PixelImage& image) {
  out.Put(Tag::PixelImage);
  WriteStyle(out, image.style);
  out.Put<std::int32_t>(image.width);
  out.Put<std::int32_t>(image.height);
  out.Put(image.x1);
  out.Put(image.x2);
  out.Put(image.y1);
  out.Put(image.y2);
  static const std::vector<std::uint8_t> none;
  WriteArray(out, image.rgba ? *image.rgba : none);
}

void ReadPolyline(ByteReader& in, Frame& frame, const Style& style) {
  Polyline p;
  p.style = style;
  p.closed = in.GetBool();
  // The points go into storage the frame kept from its last contents, as a scene's own do.
  const std::uint64_t n = in.Get<std::uint64_t>();
  if (n > in.Left() / sizeof(P3d)) Malformed("a polyline of " + std::to_string(n) + " points is longer than the bytes left");
  const auto* first = reinterpret_cast<const P3d*>(in.Take(static_cast<std::size_t>(n), sizeof(P3d), alignof(P3d)));
  p.points = frame.NewPoints(static_cast<std::size_t>(n));
  p.points.assign(first, first + n);
  frame.items.push_back(std::move(p));
}

void ReadItem(ByteReader& in, Frame& frame) {
  const auto tag = in.Get<std::uint8_t>();
  const Style style = ReadStyle(in);
  switch (static_cast<Tag>(tag)) {
    case Tag::Polyline: ReadPolyline(in, frame, style); return;
    case Tag::FilledPolygon: {
      FilledPolygon p;
      p.style = style;
      const std::uint64_t loops = in.Get<std::uint64_t>();
      if (loops > in.Left() / sizeof(std::uint64_t)) Malformed("a polygon of " + std::to_string(loops) + " loops is longer than the bytes left");
      p.loops.resize(static_cast<std::size_t>(loops));
      for (auto& loop : p.loops) ReadArray(in, loop);
      frame.items.push_back(std::move(p));
      return;
    }
    case Tag::CircleArc: {
      CircleArc a;
      a.style = style;
      a.center.x = in.Get<Real>();
      a.center.y = in.Get<Real>();
      a.radius = in.Get<Real>();
      a.start = in.Get<Real>();
      a.sweep = in.Get<Real>();
      a.filled = in.GetBool();
      frame.items.push_back(a);
      return;
    }
    case Tag::Text: {
      Text t;
      t.style = style;
      t.position = ReadP3d(in);
      t.text = in.GetString(in.Left());
      t.size = in.Get<float>();
      const auto align = in.Get<std::uint8_t>();
      if (align > static_cast<std::uint8_t>(TextAlign::Right)) Malformed("a text alignment " + std::to_string(align));
      t.align = static_cast<TextAlign>(align);
      frame.items.push_back(std::move(t));
      return;
    }
    case Tag::Mesh: {
      Mesh m;
      m.style = style;
      m.reflecting = in.GetBool();
      ReadArray(in, m.vertices);
      ReadArray(in, m.normals);
      ReadColors(in, m.colors);
      ReadArray(in, m.indices);
      m.shape = ReadShape(in);
      if (!m.normals.empty() && m.normals.size() != m.vertices.size()) Malformed("a mesh with normals not one a vertex");
      if (m.indices.size() % 3 != 0) Malformed("a mesh whose indices are not three a triangle");
      for (const std::uint32_t i : m.indices)
        if (i >= m.vertices.size()) Malformed("a mesh index beyond its vertices");
      frame.items.push_back(std::move(m));
      return;
    }
    case Tag::PixelImage: {
      const int width = in.Get<std::int32_t>(), height = in.Get<std::int32_t>();
      const Real x1 = in.Get<Real>(), x2 = in.Get<Real>(), y1 = in.Get<Real>(), y2 = in.Get<Real>();
      auto rgba = std::make_shared<std::vector<std::uint8_t>>();
      ReadArray(in, *rgba);
      if (width <= 0 || height <= 0 || rgba->size() / 4 / static_cast<std::size_t>(width) != static_cast<std::size_t>(height) ||
          rgba->size() % (4 * static_cast<std::size_t>(width)) != 0)
        Malformed("an image whose pixels are not 4 bytes each of its " + std::to_string(width) + " x " +
                  std::to_string(height));
      frame.items.push_back(PixelImage{width, height, std::move(rgba), x1, x2, y1, y2, style});
      return;
    }
  }
  Malformed("an item of kind " + std::to_string(tag));
}

}  // namespace

void ByteWriter::PutBytes(const void* data, std::size_t size) {
  if (size == 0) return;
  if (out_) std::memcpy(out_ + size_, data, size);
  if (vector_) vector_->insert(vector_->end(), static_cast<const std::uint8_t*>(data), static_cast<const std::uint8_t*>(data) + size);
  size_ += size;
}

void ByteWriter::PutString(const std::string& s) {
  Put<std::uint64_t>(s.size());
  PutBytes(s.data(), s.size());
}

void ByteWriter::Align(std::size_t alignment) {
  static constexpr std::uint8_t zeros[16] = {};
  const std::size_t pad = (alignment - size_ % alignment) % alignment;
  PutBytes(zeros, pad);
}

const std::uint8_t* ByteReader::Take(std::size_t count, std::size_t item_size, std::size_t alignment) {
  const std::size_t pad = (alignment - at_ % alignment) % alignment;
  if (pad > size_ - at_ || (item_size != 0 && count > (size_ - at_ - pad) / item_size))
    Malformed("it ends after " + std::to_string(size_) + " bytes");
  const std::uint8_t* p = data_ + at_ + pad;
  at_ += pad + count * item_size;
  return p;
}

bool ByteReader::GetBool() {
  const auto b = Get<std::uint8_t>();
  if (b > 1) Malformed("a flag of value " + std::to_string(b));
  return b == 1;
}

std::string ByteReader::GetString(std::size_t max_size) {
  const std::uint64_t n = Get<std::uint64_t>();
  if (n > max_size) Malformed("a text of " + std::to_string(n) + " bytes");
  const std::uint8_t* p = Take(static_cast<std::size_t>(n), 1);
  return std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(n));
}

void WriteView(ByteWriter& out, const View& view) {
  out.Put<std::uint8_t>(view.kind);
  out.Put(view.window.x1);
  out.Put(view.window.x2);
  out.Put(view.window.y1);
  out.Put(view.window.y2);
  const Camera& c = view.camera;
  WriteP3d(out, c.eye);
  WriteP3d(out, c.target);
  out.Put(c.up.x);
  out.Put(c.up.y);
  out.Put(c.up.z);
  out.Put(c.fov_degrees);
  out.Put<std::uint8_t>(c.ortho);
  out.Put(c.ortho_height);
  out.Put<std::uint8_t>(c.has_depth_range);
  out.Put(c.depth_min);
  out.Put(c.depth_max);
}

View ReadView(ByteReader& in) {
  View view;
  const auto kind = in.Get<std::uint8_t>();
  if (kind > View::ThreeD) Malformed("a view of kind " + std::to_string(kind));
  view.kind = static_cast<View::Kind>(kind);
  view.window.x1 = in.Get<Real>();
  view.window.x2 = in.Get<Real>();
  view.window.y1 = in.Get<Real>();
  view.window.y2 = in.Get<Real>();
  Camera& c = view.camera;
  c.eye = ReadP3d(in);
  c.target = ReadP3d(in);
  c.up = ReadV3d(in);
  c.fov_degrees = in.Get<Real>();
  c.ortho = in.GetBool();
  c.ortho_height = in.Get<Real>();
  c.has_depth_range = in.GetBool();
  c.depth_min = in.Get<Real>();
  c.depth_max = in.Get<Real>();
  return view;
}

void EncodeFrame(const Frame& frame, ByteWriter& out) {
  out.Put(kMagic);
  out.Put(kVersion);
  WriteView(out, frame.view);
  WriteColor(out, frame.background);
  out.Put<std::int32_t>(frame.number);
  out.Put<std::int32_t>(frame.width);
  out.Put<std::int32_t>(frame.height);
  out.Put<std::uint8_t>(frame.uses_size);
  out.Put(frame.light.x);
  out.Put(frame.light.y);
  out.Put(frame.light.z);
  // The runs of items recorded while Essential( true ) was on, as [first, last) pairs.
  std::vector<std::uint64_t> essential;
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const bool on = frame.IsEssential(i);
    if (on == (essential.size() % 2 == 1)) continue;
    essential.push_back(i);
  }
  if (essential.size() % 2 == 1) essential.push_back(frame.items.size());
  out.Put<std::uint64_t>(essential.size() / 2);
  for (const std::uint64_t i : essential) out.Put(i);
  out.Put<std::uint64_t>(frame.items.size());
  for (const Primitive& item : frame.items) std::visit([&](const auto& p) { WriteItem(out, p); }, item);
  // The shadows (CastShadows, PointLight) after the items: frames without this tail (written
  // before it existed, the fuzz seeds among them) decode as frames without shadows.
  out.Put<std::uint8_t>(frame.shadows);
  out.Put<std::uint8_t>(frame.central_light);
  out.Put(frame.light_point.x);
  out.Put(frame.light_point.y);
  out.Put(frame.light_point.z);
}

std::size_t EncodedSize(const Frame& frame) {
  ByteWriter count;
  EncodeFrame(frame, count);
  return count.Size();
}

void DecodeFrame(ByteReader& in, Frame& frame) {
  frame.Clear();
  try {
    if (in.Get<std::uint32_t>() != kMagic) Malformed("it does not start as a frame");
    if (in.Get<std::uint32_t>() != kVersion) Malformed("it is of another version");
    frame.view = ReadView(in);
    frame.background = ReadColor(in);
    frame.number = in.Get<std::int32_t>();
    frame.width = in.Get<std::int32_t>();
    frame.height = in.Get<std::int32_t>();
    frame.uses_size = in.GetBool();
    frame.light = ReadV3d(in);
    const std::uint64_t runs = in.Get<std::uint64_t>();
    if (runs > in.Left() / 16) Malformed(std::to_string(runs) + " essential runs are more than the bytes left");
    std::vector<std::uint64_t> essential(static_cast<std::size_t>(2 * runs));
    for (std::uint64_t& i : essential) i = in.Get<std::uint64_t>();
    const std::uint64_t n = in.Get<std::uint64_t>();
    if (n > in.Left()) Malformed(std::to_string(n) + " items are more than the bytes left");
    for (std::size_t k = 0; k < essential.size(); ++k)
      if (essential[k] > n || (k > 0 && essential[k] <= essential[k - 1]))
        Malformed("the essential items are not runs of increasing, distinct items");
    frame.items.reserve(static_cast<std::size_t>(n));
    std::size_t next = 0;  // the next boundary of an essential run
    for (std::uint64_t i = 0; i < n; ++i) {
      for (; next < essential.size() && essential[next] == i; ++next) frame.SetEssential(next % 2 == 0);
      ReadItem(in, frame);
    }
    frame.SetEssential(false);
    frame.shadows = frame.central_light = false;
    if (in.Left() > 0) {
      frame.shadows = in.GetBool();
      frame.central_light = in.GetBool();
      const V3d light_point = ReadV3d(in);
      frame.light_point = P3d(light_point.x, light_point.y, light_point.z);
    }
  } catch (const Error&) {
    frame.Clear();
    throw;
  }
}

}  // namespace og
