#include "og/geo3d/box.h"

#include <algorithm>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"

namespace og {

namespace {
// Corners: bit 0 → x, bit 1 → y, bit 2 → z. Faces counter-clockwise seen from outside.
constexpr int kFaces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
}  // namespace

Box& Box::Def(const Color& col, Real x, Real y, Real z) {
  if (!(x > 0) || !(y > 0) || !(z > 0)) throw Error("Box::Def: the sizes must be positive");
  color_ = col;
  for (int i = 0; i < 8; ++i) corners_[static_cast<std::size_t>(i)] = P3d(i & 1 ? x : 0, i & 2 ? y : 0, i & 4 ? z : 0);
  return *this;
}

Box& Box::Def(const Color& col, const P3d& a, const P3d& b) {
  const P3d lo(std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z));
  const P3d hi(std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z));
  if (!(hi.x > lo.x) || !(hi.y > lo.y) || !(hi.z > lo.z))
    throw Error("Box::Def: the two corners must differ in x, y and z");
  Def(col, hi.x - lo.x, hi.y - lo.y, hi.z - lo.z);
  return Translate(lo.ToVector());
}

Box& Box::MatrixMult(const RotMatrix& m) {
  for (auto& c : corners_) c = m * c;
  return *this;
}

Box& Box::Translate(const V3d& v) {
  for (auto& c : corners_) c.Translate(v);
  return *this;
}

Box& Box::Rotate(const StrL3d& axis, Real degrees) {
  for (auto& c : corners_) c = Rotated(c, axis, degrees);
  return *this;
}

void Box::Shade() const {
  if (color_.none) return;
  Mesh mesh;
  for (const auto& face : kFaces) {
    const P3d& a = corners_[static_cast<std::size_t>(face[0])];
    const V3d n = ((corners_[static_cast<std::size_t>(face[1])] - a) ^ (corners_[static_cast<std::size_t>(face[3])] - a)).Normalized();
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int k = 0; k < 4; ++k) {
      mesh.vertices.push_back(corners_[static_cast<std::size_t>(face[k])]);
      mesh.normals.push_back(n);
    }
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  mesh.style = Style{color_, 0};
  // The unit cube placed on the corners: the edges from corner 0 are the images of x, y, z.
  Shape shape{BoxShape{P3d(0, 0, 0), P3d(1, 1, 1)}, Mat4::Identity()};
  const P3d& o = corners_[0];
  const V3d ex = corners_[1] - o, ey = corners_[2] - o, ez = corners_[4] - o;
  shape.to_world.m[0] = {ex.x, ey.x, ez.x, o.x};
  shape.to_world.m[1] = {ex.y, ey.y, ez.y, o.y};
  shape.to_world.m[2] = {ex.z, ey.z, ez.z, o.z};
  mesh.shape = std::make_shared<const Shape>(std::move(shape));
  Frame& frame = CurrentFrame();
  if (color_.a >= 1) CheckLampOutside(frame, {&mesh, 1}, "Box::Shade");
  frame.items.push_back(std::move(mesh));
}

void Box::WireFrame(const Color& col, ThinOrThick weight) const {
  for (const auto& e : kEdges)
    CurrentFrame().AddSegment(corners_[static_cast<std::size_t>(e[0])], corners_[static_cast<std::size_t>(e[1])],
                              Style{col, static_cast<float>(weight)});
}

void Box::ShadeWithContour(const Color& col, ThinOrThick weight) const {
  Shade();
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(10 * DefaultOffset());
  for (const auto& e : kEdges)
    CurrentFrame().AddSegment(corners_[static_cast<std::size_t>(e[0])], corners_[static_cast<std::size_t>(e[1])], style);
}

}  // namespace og
