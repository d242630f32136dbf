/// Frame: the backend-neutral record of what a scene drew, in world coordinates and drawing order.
/// Every renderer (OpenGL, Cairo, JSON) reads the same frame; geometry never calls a renderer.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "og/core/p2d.h"
#include "og/core/p3d.h"
#include "og/draw/point_buffers.h"
#include "og/draw/shadow_light.h"
#include "og/draw/shape.h"
#include "og/draw/style.h"
#include "og/draw/view.h"

namespace og {

/// An open or closed chain of segments.
struct Polyline {
  std::vector<P3d> points;
  bool closed = false;
  Style style;
};

/// A filled area bounded by one or more loops (even-odd rule, so inner loops are holes).
struct FilledPolygon {
  std::vector<std::vector<P3d>> loops;
  Style style;
};

/// A circle, arc, disc or sector in the plane z = 0, kept exact so that each backend
/// tessellates it to its own device tolerance (SVG and PDF write true arcs).
struct CircleArc {
  P2d center;
  Real radius = 1;
  Real start = 0;     // radians
  Real sweep = 2 * PI;  // radians, counter-clockwise positive
  bool filled = false;  // a disc or, with sweep < 2π, a sector
  Style style;
  bool IsFullCircle() const { return std::abs(sweep) >= 2 * PI - 1e-12; }
};

enum class TextAlign { Left, Center, Right };

/// UTF-8 text at a world position (its left end of the baseline unless aligned otherwise).
struct Text {
  P3d position;
  std::string text;
  float size = 16;  // reference pixels (1/720 of the image height)
  TextAlign align = TextAlign::Left;
  Style style;
};

/// A triangle mesh in space; one normal a vertex (smooth) or empty (flat, computed by the renderer).
/// Colours: one a vertex (their red, green and blue; the style's alpha is the opacity), or empty
/// for the style's colour everywhere.
struct Mesh {
  std::vector<P3d> vertices;
  std::vector<V3d> normals;
  std::vector<Color> colors;
  std::vector<std::uint32_t> indices;  // three a triangle
  bool reflecting = false;             // specular highlight
  Style style;
  // What the triangles approximate, where the object that recorded them knows (a sphere, a
  // cylinder, …): backends with native objects draw that instead. Shared, so frames copy cheaply.
  std::shared_ptr<const Shape> shape;
};

/// An RGBA8 picture on the world rectangle [x1, x2] × [y1, y2] of the plane z = 0 (in 3D frames
/// too): pixel column 0 starts at x = x1 and row 0, the top row, at y = y2, so pixel (i, j) covers
/// [x1 + i·dx, x1 + (i+1)·dx] × [y2 − (j+1)·dy, y2 − j·dy] with dx = (x2 − x1)/width and
/// dy = (y2 − y1)/height (x1 > x2 or y1 > y2 mirror it). The pixels are shared and must not change
/// once the image is in a frame that was drawn: frames copy it cheaply, and a renderer may keep
/// its texture for as long as the same pixels come back.
struct PixelImage {
  int width = 0, height = 0;
  std::shared_ptr<const std::vector<std::uint8_t>> rgba;  // 4·width·height bytes, not premultiplied
  Real x1 = 0, x2 = 1, y1 = 0, y2 = 1;
  Style style;  // only the colour's alpha is used: the opacity of the whole image

  // The bytes of pixel (i, j): r, g, b, a.
  const std::uint8_t* Pixel(int i, int j) const {
    return rgba->data() + (static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)) * 4;
  }
  // Whether it has pixels of the stated size and a finite rectangle of non-zero area.
  bool IsValid() const;
  // Whether every pixel is opaque (alpha 255); the style's opacity is not considered.
  bool IsOpaque() const;
};

using Primitive = std::variant<Polyline, FilledPolygon, CircleArc, Text, Mesh, PixelImage>;

class Frame {
 public:
  std::vector<Primitive> items;
  View view;
  Color background = PureWhite;
  int number = 1;  // the handbook's FrameNum( )
  // The size of the picture the frame is drawn for (the output's, or the window's): what pixel
  // pictures are computed at. A renderer may still show the frame at any size.
  int width = 1280, height = 720;
  // Set when Draw read that size (PixelCanvas::Fit), so that a new size needs a new Draw.
  bool uses_size = false;
  V3d light{1, 1, 1};  // direction toward the parallel light
  // CastShadows( true ): the renderers darken what the light does not reach (raster: a shadow
  // map; vector files: the shadows on planes as polygons). PointLight( P ) makes the light
  // central, from `light_point`, for the shading as well.
  bool shadows = false;
  bool central_light = false;
  P3d light_point;
  // The light as the shadows see it: parallel from `light`, or central from `light_point`.
  ShadowLight Light() const;
  PointBuffers buffers;

  void Add(Primitive p) { items.push_back(std::move(p)); }
  // Convenience recorders; a NoColor style records nothing, nor a segment, arc, text or filled
  // area at a point that is not finite, and a polyline has a gap there (a point at infinity is not
  // drawn, as curves have gaps where their points are not finite): the frame stays finite.
  void AddSegment(const P3d& a, const P3d& b, const Style& style);
  void AddPolyline(std::vector<P3d> points, bool closed, const Style& style);
  void AddPolygon(std::vector<P3d> loop, const Style& style);
  void AddPolygon(std::vector<std::vector<P3d>> loops, const Style& style);  // even-odd: inner loops are holes
  void AddArc(const P2d& center, Real radius, Real start, Real sweep, bool filled, const Style& style);
  void AddText(const P3d& position, std::string text, float size, TextAlign align, const Style& style);
  // An image of width × height RGBA8 pixels (row 0 at the top) on [x1, x2] × [y1, y2] in z = 0;
  // style.color.a is its opacity. Throws og::Error when the pixels are not 4·width·height bytes.
  void AddImage(int width, int height, std::vector<std::uint8_t> rgba, Real x1, Real x2, Real y1, Real y2,
                const Style& style = Style());
  void AddImage(int width, int height, std::shared_ptr<const std::vector<std::uint8_t>> rgba, Real x1, Real x2,
                Real y1, Real y2, const Style& style = Style());
  // An empty point vector for a polyline of about `capacity` points, reusing the storage of the
  // polylines of the frame's previous contents (see PointBuffers).
  std::vector<P3d> NewPoints(std::size_t capacity) { return buffers.Take(capacity); }
  // Removes every item; large polylines leave their storage for NewPoints.
  void Clear();
  std::size_t Size() const { return items.size(); }

  // The handbook's Zbuffer( on_off ): items recorded while it is off are drawn on top of what came
  // before, in drawing order, without the depth test. Each mesh among them is reordered back to
  // front for the frame's camera, so a convex solid drawn alone still hides its own back faces.
  void SetZbuffer(bool on);
  // Essential( on_off ): items recorded while it is on are what the picture is about — the
  // figure the handbook's caption names. The gallery's checks require them to lie whole inside
  // the picture at 4:3 and 16:9; the renderers draw them as any other item.
  void SetEssential(bool on);
  // Whether item i was recorded while Essential( true ) was on.
  bool IsEssential(std::size_t i) const;
  // Whether the scene marked any item of this frame as essential.
  bool HasEssential() const;
  // Closes a Zbuffer( false ) or an Essential( true ) that Draw left open.
  void EndRecording() {
    SetZbuffer(true);
    SetEssential(false);
  }

 private:
  static constexpr std::size_t kZbufferOn = static_cast<std::size_t>(-1);
  std::size_t zbuffer_off_from_ = kZbufferOn;
  static constexpr std::size_t kEssentialOff = static_cast<std::size_t>(-1);
  std::size_t essential_from_ = kEssentialOff;
  std::vector<std::pair<std::size_t, std::size_t>> essential_;  // [first, last) item ranges, ascending
};

// The frame that Draw/Mark/Shade calls append to. A default frame exists so that drawing outside
// a scene is harmless; the runtime swaps in its own (imgui's SetCurrentContext pattern).
Frame& CurrentFrame();
void SetCurrentFrame(Frame* frame);  // nullptr restores the default frame

/// Sets a frame as current for the lifetime of this object.
class ScopedFrame {
 public:
  explicit ScopedFrame(Frame& frame);
  ~ScopedFrame();
  ScopedFrame(const ScopedFrame&) = delete;
  ScopedFrame& operator=(const ScopedFrame&) = delete;

 private:
  Frame* previous_;
};

}  // namespace og
