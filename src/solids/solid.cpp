#include "og/solids/solid.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <typeinfo>
#include <utility>

#include "og/core/error.h"
#include "og/core/type_name.h"
#include "og/geo3d/box.h"
#include "og/geo3d/cad3_data.h"
#include "og/geo3d/o3d.h"
#include "draw_cache.h"
#include "mesh_kernel.h"
#include "solid_data.h"

namespace og {

using solids_detail::BooleanOp;
using solids_detail::SolidData;

namespace {

const std::shared_ptr<const SolidData>& EmptyData() {
  static const std::shared_ptr<const SolidData> empty = std::make_shared<const SolidData>();
  return empty;
}

// "the RegPrism", "the model 'kardan_complete.stl'": what a solid was made from, for errors.
std::string Describe(const O3d& o) {
  if (const auto* member = dynamic_cast<const Cad3Member*>(&o); member && !member->GetFileName().empty())
    return "the model '" + member->GetFileName() + "'";
  return "the " + ClassName(typeid(o));
}

// Neumaier's compensated sum: volumes of large meshes stay accurate to the last digits.
struct Sum {
  Real s = 0, c = 0;
  void Add(Real x) {
    const Real t = s + x;
    c += std::fabs(s) >= std::fabs(x) ? (s - t) + x : (x - t) + s;
    s = t;
  }
  Real Value() const { return s + c; }
};

// The rotation of `degrees` about the line through a with the unit direction k; sine and cosine
// of multiples of 90° are exact, so that faces parallel to the axes stay parallel to them.
solids_detail::Affine ExactRotation(const P3d& a, const V3d& k, Real degrees) {
  const Real quarter = degrees / 90;
  Real c, s;
  if (quarter == std::round(quarter) && std::fabs(quarter) < 1e15) {
    const long q = ((static_cast<long>(std::fmod(quarter, 4.0)) % 4) + 4) % 4;
    c = q == 0 ? 1 : q == 2 ? -1 : 0;
    s = q == 1 ? 1 : q == 3 ? -1 : 0;
  } else {
    c = std::cos(Arc(degrees));
    s = std::sin(Arc(degrees));
  }
  // Rodrigues: R = c·I + s·[k]× + (1 − c)·k kᵀ; then p → R·(p − a) + a.
  const Real t = 1 - c;
  solids_detail::Affine r;
  r.m = {{{c + t * k.x * k.x, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y},
          {t * k.x * k.y + s * k.z, c + t * k.y * k.y, t * k.y * k.z - s * k.x},
          {t * k.x * k.z - s * k.y, t * k.y * k.z + s * k.x, c + t * k.z * k.z}}};
  const P3d ra = r(a);
  r.shift = a - ra;
  return r;
}

}  // namespace

Solid::Solid() : data_(EmptyData()) {}
Solid::~Solid() = default;
Solid::Solid(const Solid&) = default;
Solid::Solid(Solid&&) noexcept = default;
Solid& Solid::operator=(const Solid&) = default;
Solid& Solid::operator=(Solid&&) noexcept = default;

Solid::Solid(std::shared_ptr<const SolidData> data, std::vector<Color> colors, Real crease)
    : data_(std::move(data)), colors_(std::move(colors)), crease_degrees_(crease) {
  if (colors_.empty()) colors_.push_back(Gray);
}

void Solid::SetData(std::shared_ptr<const SolidData> data) {
  data_ = data ? std::move(data) : EmptyData();
  cache_.reset();
}

const std::vector<std::uint16_t>& Solid::Parts() const { return data_->part; }

// --- definitions from the library's objects

Solid& Solid::Def(const O3d& polyhedron) { return Def(polyhedron.GetColor(), polyhedron); }

Solid& Solid::Def(const Color& col, const O3d& polyhedron) {
  std::vector<std::vector<std::uint32_t>> faces(polyhedron.Faces().begin(), polyhedron.Faces().end());
  const std::vector<std::uint16_t> parts(faces.size(), 0);
  SetData(solids_detail::MakeSolid(polyhedron.Vertices(), faces, parts, "Solid::Def: " + Describe(polyhedron)));
  colors_ = {col};
  return *this;
}

Solid& Solid::Def(const Color& col, const Box& box) {
  // Corners: bit 0 → x, bit 1 → y, bit 2 → z (as Box keeps them); faces counter-clockwise outside.
  static const std::vector<std::vector<std::uint32_t>> kFaces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const std::vector<P3d> corners(box.Corners().begin(), box.Corners().end());
  SetData(solids_detail::MakeSolid(corners, kFaces, std::vector<std::uint16_t>(6, 0), "Solid::Def: the Box"));
  colors_ = {col};
  return *this;
}

Solid& Solid::Def(const Cad3Data& model) {
  if (model.NumberOfMembers() == 0) throw Error("Solid::Def: the Cad3Data has no members");
  std::vector<P3d> vertices;
  std::vector<std::vector<std::uint32_t>> faces;
  std::vector<std::uint16_t> parts;
  std::vector<Color> colors;
  std::string who = "Solid::Def: the Cad3Data";
  for (int i = 1; i <= model.NumberOfMembers(); ++i) {
    const Cad3Member& member = model[i];
    if (!member.GetFileName().empty()) who += (i == 1 ? " of '" : ", '") + member.GetFileName() + "'";
    // One part a colour: members of the same colour share it.
    const auto found = std::find(colors.begin(), colors.end(), member.GetColor());
    const auto part = static_cast<std::uint16_t>(found - colors.begin());
    if (found == colors.end()) colors.push_back(member.GetColor());
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), member.Vertices().begin(), member.Vertices().end());
    for (const O3d::Face& f : member.Faces()) {
      faces.emplace_back(f.begin(), f.end());
      for (std::uint32_t& k : faces.back()) k += base;
      parts.push_back(part);
    }
  }
  SetData(solids_detail::MakeSolid(std::move(vertices), faces, parts, who));
  colors_ = std::move(colors);
  return *this;
}

Solid& Solid::Def(const Color& col, TriangleMesh mesh, const std::string& name) {
  std::vector<std::vector<std::uint32_t>> faces;
  faces.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) faces.push_back({t[0], t[1], t[2]});
  SetData(solids_detail::MakeSolid(std::move(mesh.vertices), faces, std::vector<std::uint16_t>(faces.size(), 0),
                                   "Solid::Def: " + name));
  colors_ = {col};
  return *this;
}

// --- Boolean operations

Solid Solid::Combined(const Solid& other, int op) const {
  // The colours of both; the other's parts renumbered after this one's, equal colours merged.
  std::vector<Color> colors = colors_;
  std::vector<std::uint16_t> remap(other.colors_.size());
  for (std::size_t k = 0; k < other.colors_.size(); ++k) {
    const auto found = std::find(colors.begin(), colors.end(), other.colors_[k]);
    remap[k] = static_cast<std::uint16_t>(found - colors.begin());
    if (found == colors.end()) colors.push_back(other.colors_[k]);
  }
  if (colors.size() > 65535) throw Error("Solid: more than 65535 colours in one solid");
  std::vector<std::uint16_t> b_parts(other.data_->part.size());
  std::transform(other.data_->part.begin(), other.data_->part.end(), b_parts.begin(), [&](std::uint16_t p) { return remap[p]; });
  return Solid(solids_detail::Boolean(data_, other.data_, b_parts, static_cast<BooleanOp>(op)), std::move(colors), crease_degrees_);
}

Solid Solid::Union(const Solid& other) const { return Combined(other, static_cast<int>(BooleanOp::Union)); }
Solid Solid::Intersection(const Solid& other) const { return Combined(other, static_cast<int>(BooleanOp::Intersection)); }
Solid Solid::Difference(const Solid& other) const { return Combined(other, static_cast<int>(BooleanOp::Difference)); }

// --- transformations

Solid& Solid::Translate(const V3d& v) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) throw Error("Solid::Translate: the vector is not finite");
  solids_detail::Affine t;
  // On the grid of the solids' coordinates, so that moving a solid made by Def is exact.
  t.shift = V3d(solids_detail::Snap(v.x), solids_detail::Snap(v.y), solids_detail::Snap(v.z));
  SetData(solids_detail::Transformed(data_, t));
  return *this;
}

Solid& Solid::Rotate(const StrL3d& axis, Real degrees) {
  if (!std::isfinite(degrees)) throw Error("Solid::Rotate: the angle is not finite");
  SetData(solids_detail::Transformed(data_, ExactRotation(axis.GetPoint(), axis.GetDir(), degrees)));
  return *this;
}

Solid& Solid::MatrixMult(const RotMatrix& m) {
  solids_detail::Affine t;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = m(i, j);
  const Real det = t.Determinant();
  if (!(std::fabs(det) > 1e-12) || !std::isfinite(det)) throw Error("Solid::MatrixMult: the matrix is singular");
  SetData(solids_detail::Transformed(data_, t));
  return *this;
}

Solid& Solid::Scale(Real factor) {
  if (!(factor != 0) || !std::isfinite(factor)) throw Error("Solid::Scale: the factor must be finite and not zero");
  solids_detail::Affine t;
  t.m = {{{factor, 0, 0}, {0, factor, 0}, {0, 0, factor}}};
  SetData(solids_detail::Transformed(data_, t));
  return *this;
}

// --- measures

bool Solid::IsEmpty() const { return data_->mesh.triangles.empty(); }
int Solid::NumberOfVertices() const { return static_cast<int>(data_->mesh.vertices.size()); }
int Solid::NumberOfTriangles() const { return static_cast<int>(data_->mesh.triangles.size()); }
const TriangleMesh& Solid::Mesh() const { return data_->mesh; }

void Solid::GetBoundingBox(P3d& min, P3d& max) const {
  const auto& v = data_->mesh.vertices;
  if (IsEmpty()) throw Error("Solid::GetBoundingBox: the solid is empty");
  min = max = v.front();
  for (const P3d& p : v) {
    min = P3d(std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z));
    max = P3d(std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z));
  }
}

Real Solid::Volume() const {
  if (IsEmpty()) return 0;
  // About a point near the solid, so that coordinates far from the origin cancel less.
  const V3d o = data_->mesh.vertices.front().ToVector();
  Sum sum;
  for (const auto& t : data_->mesh.triangles) {
    const V3d a = data_->mesh.vertices[t[0]].ToVector() - o, b = data_->mesh.vertices[t[1]].ToVector() - o,
              c = data_->mesh.vertices[t[2]].ToVector() - o;
    sum.Add(a * (b ^ c));
  }
  return sum.Value() / 6;
}

Real Solid::Area() const {
  Sum sum;
  for (const auto& t : data_->mesh.triangles) {
    const P3d &a = data_->mesh.vertices[t[0]], &b = data_->mesh.vertices[t[1]], &c = data_->mesh.vertices[t[2]];
    sum.Add(((b - a) ^ (c - a)).Length());
  }
  return sum.Value() / 2;
}

P3d Solid::Centroid() const {
  if (IsEmpty()) throw Error("Solid::Centroid: the solid is empty");
  const V3d o = data_->mesh.vertices.front().ToVector();
  Sum volume, x, y, z;
  for (const auto& t : data_->mesh.triangles) {
    const V3d a = data_->mesh.vertices[t[0]].ToVector() - o, b = data_->mesh.vertices[t[1]].ToVector() - o,
              c = data_->mesh.vertices[t[2]].ToVector() - o;
    const Real v = a * (b ^ c);  // six times the tetrahedron (o, a, b, c)
    volume.Add(v);
    const V3d m = (a + b + c) * v;  // its centroid (o + a + b + c)/4, times 4·6·volume
    x.Add(m.x);
    y.Add(m.y);
    z.Add(m.z);
  }
  if (!(std::fabs(volume.Value()) > 0)) throw Error("Solid::Centroid: the solid has no volume");
  return P3d(o + V3d(x.Value(), y.Value(), z.Value()) / (4 * volume.Value()));
}

bool Solid::IsClosed() const {
  // Every directed edge once, and its reverse once.
  const auto& tris = data_->mesh.triangles;
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * tris.size());
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) directed.push_back((std::uint64_t(t[k]) << 32) | t[(k + 1) % 3]);
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end()) return false;
  for (const std::uint64_t e : directed) {
    const std::uint64_t reverse = (e << 32) | (e >> 32);
    if (!std::binary_search(directed.begin(), directed.end(), reverse)) return false;
  }
  return true;
}

namespace {

// Union–find over the vertices: the pieces of the surface.
std::vector<std::uint32_t> PieceOfVertex(const TriangleMesh& mesh, int& count) {
  std::vector<std::uint32_t> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& t : mesh.triangles) {
    const std::uint32_t a = find(t[0]);
    parent[find(t[1])] = a;
    parent[find(t[2])] = a;
  }
  std::vector<std::uint32_t> label(mesh.vertices.size(), UINT32_MAX), piece(mesh.vertices.size(), UINT32_MAX);
  count = 0;
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = true;
  for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!used[i]) continue;
    const std::uint32_t r = find(i);
    if (label[r] == UINT32_MAX) label[r] = static_cast<std::uint32_t>(count++);
    piece[i] = label[r];
  }
  return piece;
}

}  // namespace

int Solid::NumberOfPieces() const {
  int count = 0;
  PieceOfVertex(data_->mesh, count);
  return count;
}

int Solid::Genus() const {
  const auto& mesh = data_->mesh;
  int pieces = 0;
  PieceOfVertex(mesh, pieces);
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) used[t[0]] = used[t[1]] = used[t[2]] = true;
  const long v = std::count(used.begin(), used.end(), true);
  const long f = static_cast<long>(mesh.triangles.size());
  const long e = 3 * f / 2;  // closed: every edge has two triangles
  const long chi = v - e + f;
  return static_cast<int>((2 * pieces - chi) / 2);
}

std::vector<Solid> Solid::Pieces() const {
  int count = 0;
  const std::vector<std::uint32_t> piece = PieceOfVertex(data_->mesh, count);
  std::vector<TriangleMesh> meshes(static_cast<std::size_t>(count));
  std::vector<std::vector<std::uint16_t>> parts(static_cast<std::size_t>(count));
  std::vector<std::uint32_t> index(data_->mesh.vertices.size(), UINT32_MAX);
  for (std::size_t f = 0; f < data_->mesh.triangles.size(); ++f) {
    const auto& t = data_->mesh.triangles[f];
    const std::uint32_t k = piece[t[0]];
    TriangleMesh& m = meshes[k];
    TriangleMesh::Triangle out{};
    for (int j = 0; j < 3; ++j) {
      if (index[t[j]] == UINT32_MAX) {
        index[t[j]] = static_cast<std::uint32_t>(m.vertices.size());
        m.vertices.push_back(data_->mesh.vertices[t[j]]);
      }
      out[j] = index[t[j]];
    }
    m.triangles.push_back(out);
    parts[k].push_back(data_->part.empty() ? 0 : data_->part[f]);
  }
  std::vector<Solid> result;
  for (std::size_t k = 0; k < meshes.size(); ++k)
    result.push_back(Solid(solids_detail::TrustedSolid(std::move(meshes[k]), std::move(parts[k])), colors_, crease_degrees_));
  return result;
}

bool Solid::IsValid(std::string* why) const {
  const std::string fault = solids_detail::Diagnose(*data_);
  if (why) *why = fault;
  return fault.empty();
}

// --- colours

void Solid::SetColor(const Color& col) {
  colors_ = {col};
  if (std::any_of(data_->part.begin(), data_->part.end(), [](std::uint16_t p) { return p != 0; })) {
    auto copy = std::make_shared<SolidData>(*data_);
    std::fill(copy->part.begin(), copy->part.end(), 0);
    SetData(std::move(copy));
  }
  cache_.reset();
}

void Solid::SetCreaseAngle(Real degrees) {
  if (!std::isfinite(degrees)) throw Error("Solid::SetCreaseAngle: the angle is not finite");
  crease_degrees_ = degrees;
  cache_.reset();
}

}  // namespace og
