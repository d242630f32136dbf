#include "og/geo3d/o3d.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "og/core/error.h"
#include "og/core/type_name.h"
#include "og/draw/frame.h"
#include "og/geo3d/drawing3d.h"

namespace og {

namespace {

// Whether the faces close up: every edge is shared by exactly two of them.
bool IsClosed(const std::vector<O3d::Face>& faces) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const O3d::Face& face : faces)
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  return !uses.empty() && std::all_of(uses.begin(), uses.end(), [](const auto& use) { return use.second == 2; });
}

Real Determinant(const RotMatrix& m) {
  const V3d c0(m(0, 0), m(1, 0), m(2, 0)), c1(m(0, 1), m(1, 1), m(2, 1)), c2(m(0, 2), m(1, 2), m(2, 2));
  return c0 * (c1 ^ c2);
}

// Whether the point's side of a face with normal n looks toward the eye of the current view.
struct EyeTest {
  bool ortho = true;
  P3d eye;
  V3d toward_eye{0, 0, 1};
  explicit EyeTest(const View& view) {
    if (view.Is2d()) return;
    ortho = view.camera.ortho;
    eye = view.camera.eye;
    const V3d d = view.camera.eye - view.camera.target;
    if (d.Length() > 0) toward_eye = d.Normalized();
  }
  Real operator()(const P3d& p, const V3d& n) const { return n * (ortho ? toward_eye : eye - p); }
};

std::uint64_t EdgeKey(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

void O3d::SetGeometry(const char* who, std::vector<P3d> vertices, std::vector<Face> faces) {
  for (const P3d& p : vertices)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(std::string(who) + ": a vertex has a non-finite coordinate");
  for (const Face& f : faces) {
    if (f.size() < 3) throw Error(std::string(who) + ": a face has fewer than three vertices");
    for (const std::uint32_t i : f)
      if (i >= vertices.size())
        throw Error(std::string(who) + ": a face uses vertex " + std::to_string(i + 1) + " of only " +
                    std::to_string(vertices.size()));
  }
  vertices_ = std::move(vertices);
  faces_ = std::move(faces);
}

O3d& O3d::Translate(const V3d& v) {
  for (P3d& p : vertices_) p.Translate(v);
  return *this;
}

O3d& O3d::Rotate(const StrL3d& axis, Real degrees) {
  for (P3d& p : vertices_) p = Rotated(p, axis, degrees);
  return *this;
}

O3d& O3d::MatrixMult(const RotMatrix& m) {
  const Real det = Determinant(m);
  if (!(std::fabs(det) > 1e-12) || !std::isfinite(det)) throw Error("O3d::MatrixMult: the matrix is singular");
  for (P3d& p : vertices_) p = m * p;
  if (det < 0)  // a reflection turns the faces inside out: keep them counter-clockwise from outside
    for (Face& f : faces_) std::reverse(f.begin(), f.end());
  return *this;
}

O3d& O3d::Scale(Real factor) {
  if (!(factor != 0) || !std::isfinite(factor)) throw Error("O3d::Scale: the factor must be finite and not zero");
  for (P3d& p : vertices_) p = P3d(factor * p.ToVector());
  if (factor < 0)  // a point reflection turns the faces inside out: keep them counter-clockwise
    for (Face& f : faces_) std::reverse(f.begin(), f.end());
  return *this;
}

V3d O3d::FaceNormal(std::size_t f) const {
  const Face& face = faces_[f];
  V3d n;
  for (std::size_t k = 0; k < face.size(); ++k) {
    const P3d& a = vertices_[face[k]];
    const P3d& b = vertices_[face[(k + 1) % face.size()]];
    n += V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const Real length = n.Length();
  return length > 0 && std::isfinite(length) ? n / length : V3d(0, 0, 0);
}

std::optional<Shape> O3d::NativeShape(ShadeMode) const { return std::nullopt; }

void O3d::Shade(ShadeMode mode, Reflection reflection) const {
  if (color_.none || faces_.empty()) return;
  std::vector<V3d> face_normal(faces_.size());
  for (std::size_t f = 0; f < faces_.size(); ++f) face_normal[f] = FaceNormal(f);
  // The faces around each vertex, for the smooth normals.
  std::vector<std::vector<std::uint32_t>> around;
  if (mode == SMOOTH) {
    around.resize(vertices_.size());
    for (std::size_t f = 0; f < faces_.size(); ++f)
      for (const std::uint32_t i : faces_[f]) around[i].push_back(static_cast<std::uint32_t>(f));
  }
  const Real cos_crease = std::cos(Arc(crease_degrees_));
  Mesh mesh;
  mesh.reflecting = reflection == REFLECTING;
  mesh.style = Style{color_, 0};
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const V3d& nf = face_normal[f];
    if (!(nf.Length() > 0)) continue;  // degenerate: nothing to see
    const Face& face = faces_[f];
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    // Faces of many vertices (the caps of a 100-sided prism) are fanned from their centre: no
    // long slivers, which a depth sort of the vector formats would order badly.
    const bool centred = face.size() > 4;
    if (centred) {
      V3d sum;
      for (const std::uint32_t i : face) sum += vertices_[i].ToVector();
      mesh.vertices.push_back(P3d(sum / static_cast<Real>(face.size())));
      mesh.normals.push_back(nf);
    }
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (const std::uint32_t i : face) {
      mesh.vertices.push_back(vertices_[i]);
      V3d n = nf;
      if (mode == SMOOTH) {
        V3d sum;
        for (const std::uint32_t g : around[i])
          if (face_normal[g] * nf >= cos_crease) sum += face_normal[g];
        if (sum.Length() > 0) n = sum.Normalized();
      }
      mesh.normals.push_back(n);
    }
    // A fan: the faces of the solids are convex, and Cad3Data's are triangles.
    const auto n = static_cast<std::uint32_t>(face.size());
    if (centred) {
      for (std::uint32_t k = 0; k < n; ++k) mesh.indices.insert(mesh.indices.end(), {base, first + k, first + (k + 1) % n});
    } else {
      for (std::uint32_t k = 1; k + 1 < n; ++k) mesh.indices.insert(mesh.indices.end(), {first, first + k, first + k + 1});
    }
  }
  if (std::optional<Shape> shape = NativeShape(mode)) mesh.shape = std::make_shared<const Shape>(std::move(*shape));
  Frame& frame = CurrentFrame();
  if (frame.shadows && frame.central_light && color_.a >= 1 && IsClosed(faces_))
    CheckLampOutside(frame, {&mesh, 1}, ClassName(typeid(*this)) + "::Shade");
  frame.items.push_back(std::move(mesh));
}

void O3d::Contour(const Color& col, ThinOrThick weight, Real offset) const {
  if (col.none) return;
  Frame& frame = CurrentFrame();
  const EyeTest facing(frame.view);
  const Real cos_crease = std::cos(Arc(crease_degrees_));
  // Each edge with the (up to two) faces that share it.
  std::map<std::uint64_t, std::pair<int, int>> edges;
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const Face& face = faces_[f];
    for (std::size_t k = 0; k < face.size(); ++k) {
      auto [it, fresh] = edges.try_emplace(EdgeKey(face[k], face[(k + 1) % face.size()]), static_cast<int>(f), -1);
      if (!fresh) it->second.second = static_cast<int>(f);
    }
  }
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  for (const auto& [key, faces] : edges) {
    const P3d& a = vertices_[static_cast<std::uint32_t>(key >> 32)];
    const P3d& b = vertices_[static_cast<std::uint32_t>(key & 0xffffffffu)];
    bool show = faces.second < 0;  // a border
    if (!show) {
      const V3d n1 = FaceNormal(static_cast<std::size_t>(faces.first)), n2 = FaceNormal(static_cast<std::size_t>(faces.second));
      const P3d m = 0.5 * (a + b);
      show = n1 * n2 < cos_crease || (facing(m, n1) > 0) != (facing(m, n2) > 0);
    }
    if (show) frame.AddSegment(a, b, style);
  }
}

void O3d::ShadeWithContour(const Color& col, ThinOrThick weight) const {
  Shade();
  Contour(col, weight);
}

void O3d::WireFrame(const Color& col, ThinOrThick weight, Real offset) const {
  if (col.none) return;
  std::map<std::uint64_t, bool> seen;
  Style style{col, static_cast<float>(weight)};
  style.offset = static_cast<float>(offset < 0 ? 10 * DefaultOffset() : offset);
  for (const Face& face : faces_)
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      if (seen.emplace(EdgeKey(a, b), true).second) CurrentFrame().AddSegment(vertices_[a], vertices_[b], style);
    }
}

void O3d::GetBoundingBox(P3d& min, P3d& max) const {
  if (vertices_.empty()) throw Error("O3d::GetBoundingBox: the object has no vertices");
  min = max = vertices_.front();
  for (const P3d& p : vertices_) {
    min = P3d(std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z));
    max = P3d(std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z));
  }
}

P3d O3d::GetCenterOfBoundingBox() const {
  P3d a, b;
  GetBoundingBox(a, b);
  return 0.5 * (a + b);
}

}  // namespace og
