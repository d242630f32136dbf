#include "og/descriptive/hidden_lines.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "hidden_lines_internal.h"
#include "og/core/error.h"
#include "og/core/finite.h"
#include "og/draw/frame.h"
#include "og/geo3d/o3d.h"
#include "og/geo3d/param_surface.h"

namespace og {

HiddenLines::HiddenLines() = default;
HiddenLines::~HiddenLines() = default;
HiddenLines::HiddenLines(const HiddenLines&) = default;
HiddenLines& HiddenLines::operator=(const HiddenLines&) = default;

namespace {

// Newell's normal of a face (not normalised: its length is twice the area).
V3d Newell(const std::vector<P3d>& v, const std::vector<std::uint32_t>& face) {
  V3d n;
  for (std::size_t k = 0; k < face.size(); ++k) {
    const P3d& a = v[face[k]];
    const P3d& b = v[face[(k + 1) % face.size()]];
    n += V3d((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  return n;
}

// Ear clipping of a planar face (convex or not) in its own plane; the triangles keep the face's
// orientation.
std::vector<std::array<std::uint32_t, 3>> Triangulate(const std::vector<P3d>& v, const std::vector<std::uint32_t>& face) {
  std::vector<std::array<std::uint32_t, 3>> out;
  if (face.size() < 3) return out;
  const V3d n = Newell(v, face);
  // Drop the coordinate of the normal's largest component; flip so the polygon runs counter-clockwise.
  const int drop = std::fabs(n.x) >= std::fabs(n.y) && std::fabs(n.x) >= std::fabs(n.z) ? 0 : std::fabs(n.y) >= std::fabs(n.z) ? 1 : 2;
  const Real sign = (drop == 0 ? n.x : drop == 1 ? n.y : n.z) >= 0 ? 1 : -1;
  auto flat = [&](std::uint32_t i) {
    const P3d& p = v[i];
    return drop == 0 ? P2d(p.y, p.z) : drop == 1 ? P2d(p.z, p.x) : P2d(p.x, p.y);
  };
  std::vector<std::uint32_t> ring(face.begin(), face.end());
  auto cross = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { return sign * Cross(flat(b) - flat(a), flat(c) - flat(a)); };
  std::size_t guard = 0;
  while (ring.size() > 3 && guard++ < 4 * face.size() * face.size()) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const std::uint32_t a = ring[(k + ring.size() - 1) % ring.size()], b = ring[k], c = ring[(k + 1) % ring.size()];
      if (cross(a, b, c) <= 0) continue;  // a reflex corner
      bool empty = true;
      for (std::uint32_t p : ring) {
        if (p == a || p == b || p == c) continue;
        if (cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate: fan the rest
  }
  for (std::size_t k = 1; k + 1 < ring.size(); ++k) out.push_back({ring[0], ring[k], ring[k + 1]});
  return out;
}

// Fills the triangles, their faces and the face normals; whether every edge has two faces.
void Prepare(HiddenLines::Object& o, const char* who) {
  for (const P3d& p : o.vertices)
    if (!Finite(p)) throw Error(std::string(who) + ": a vertex is not finite");
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t f = 0; f < o.faces.size(); ++f) {
    const auto& face = o.faces[f];
    if (face.size() < 3) throw Error(std::string(who) + ": a face has fewer than three vertices");
    for (std::uint32_t i : face)
      if (i >= o.vertices.size()) throw Error(std::string(who) + ": a face refers to a vertex that does not exist");
    const V3d n = Newell(o.vertices, face);
    o.normals.push_back(n.Length() > 0 ? n.Normalized() : V3d(0, 0, 0));
    for (const auto& t : Triangulate(o.vertices, face)) {
      o.triangles.push_back(t);
      o.triangle_face.push_back(static_cast<std::uint32_t>(f));
    }
    for (std::size_t k = 0; k < face.size(); ++k) {
      const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  o.closed = !edges.empty();
  for (const auto& [key, count] : edges) o.closed = o.closed && count == 2;
}

}  // namespace

HiddenLines& HiddenLines::Clear() {
  objects_.clear();
  lines_.clear();
  pieces_.clear();
  computed_ = false;
  return *this;
}

HiddenLines& HiddenLines::Add(const O3d& solid, const Color& col, ThinOrThick weight, Real crease_degrees) {
  Object o;
  o.kind = Object::POLYHEDRON;
  o.col = col;
  o.weight = static_cast<float>(weight);
  o.vertices = solid.Vertices();
  for (const auto& face : solid.Faces()) o.faces.emplace_back(face.begin(), face.end());
  o.cos_crease = std::cos(Arc(crease_degrees));
  Prepare(o, "HiddenLines::Add");
  objects_.push_back(std::move(o));
  computed_ = false;
  return *this;
}

HiddenLines& HiddenLines::Add(const std::vector<P3d>& vertices, const std::vector<std::uint32_t>& triangles, const Color& col,
                              ThinOrThick weight, Real crease_degrees) {
  if (triangles.size() % 3 != 0) throw Error("HiddenLines::Add: the triangle indices are not a multiple of three");
  Object o;
  o.kind = Object::POLYHEDRON;
  o.col = col;
  o.weight = static_cast<float>(weight);
  o.vertices = vertices;
  for (std::size_t k = 0; k < triangles.size(); k += 3) o.faces.push_back({triangles[k], triangles[k + 1], triangles[k + 2]});
  o.cos_crease = std::cos(Arc(crease_degrees));
  Prepare(o, "HiddenLines::Add");
  objects_.push_back(std::move(o));
  computed_ = false;
  return *this;
}

HiddenLines& HiddenLines::AddPolygon(const std::vector<P3d>& loop, const Color& col, ThinOrThick weight) {
  if (loop.size() < 3) throw Error("HiddenLines::AddPolygon: a polygon needs at least three vertices");
  Object o;
  o.kind = Object::POLYGON;
  o.col = col;
  o.weight = static_cast<float>(weight);
  o.vertices = loop;
  std::vector<std::uint32_t> face(loop.size());
  for (std::size_t k = 0; k < loop.size(); ++k) face[k] = static_cast<std::uint32_t>(k);
  o.faces.push_back(face);
  o.cos_crease = 2;  // every edge of a polygon is a border anyway
  Prepare(o, "HiddenLines::AddPolygon");
  objects_.push_back(std::move(o));
  computed_ = false;
  return *this;
}

HiddenLines& HiddenLines::Add(ParamSurface& surface, const Color& col, ThinOrThick weight, int n1, int n2, bool border) {
  if (n1 < 0 || n2 < 0 || n1 == 1 || n2 == 1)
    throw Error("HiddenLines::Add: a surface's grid needs at least 2 × 2 points (0 for the default)");
  Object o;
  o.kind = Object::SURFACE;
  o.col = col;
  o.weight = static_cast<float>(weight);
  o.surface = &surface;
  o.n1 = n1 ? n1 : 120;
  o.n2 = n2 ? n2 : 60;
  o.border = border;
  objects_.push_back(std::move(o));
  computed_ = false;
  return *this;
}

HiddenLines& HiddenLines::AddLine(const std::vector<P3d>& points, const Color& col, ThinOrThick weight, bool closed) {
  for (const P3d& p : points)
    if (!Finite(p)) throw Error("HiddenLines::AddLine: a point is not finite");
  Object o;
  o.kind = Object::LINE;
  o.col = col;
  o.weight = static_cast<float>(weight);
  o.points = points;
  o.line_closed = closed;
  objects_.push_back(std::move(o));
  computed_ = false;
  return *this;
}

const std::vector<HiddenLines::Piece>& HiddenLines::Compute() {
  const View& view = CurrentFrame().view;
  if (view.Is2d()) throw Error("HiddenLines::Compute: the current view is 2D; give a camera or a projection direction");
  return Compute(view.camera);
}

const std::vector<HiddenLines::Piece>& HiddenLines::Compute(const Camera& camera) { return Run(Projector::For(camera), camera); }

const std::vector<HiddenLines::Piece>& HiddenLines::Compute(const V3d& direction, const V3d& right, const V3d& up) {
  const Projector projector = Projector::Parallel(direction, right, up);
  // Surfaces find their silhouettes with an orthographic camera along the direction.
  Camera camera;
  camera.ortho = true;
  camera.target = Origin;
  camera.eye = Origin - 100 * direction.Normalized();
  camera.up = up;
  return Run(projector, camera);
}

HiddenLines::Projector HiddenLines::Projector::For(const Camera& camera) {
  V3d r, t, f;
  camera.Basis(r, t, f);
  const P3d& e = camera.eye;
  Projector p;
  if (camera.ortho) {
    // Reference pixels: 720 for the visible height.
    const Real k = kReferenceHeight / camera.ortho_height;
    p.rx = {k * r.x, k * r.y, k * r.z, -k * (r * e.ToVector())};
    p.ry = {k * t.x, k * t.y, k * t.z, -k * (t * e.ToVector())};
    p.rq = {-f.x, -f.y, -f.z, f * e.ToVector()};
    p.rw = {0, 0, 0, 1};
  } else {
    const Real k = 0.5 * kReferenceHeight / std::tan(Arc(camera.fov_degrees) / 2);
    p.rx = {k * r.x, k * r.y, k * r.z, -k * (r * e.ToVector())};
    p.ry = {k * t.x, k * t.y, k * t.z, -k * (t * e.ToVector())};
    p.rq = {0, 0, 0, 1};
    p.rw = {f.x, f.y, f.z, -(f * e.ToVector())};
    p.perspective = true;
  }
  return p;
}

HiddenLines::Projector HiddenLines::Projector::Parallel(const V3d& d, const V3d& right, const V3d& up) {
  // P = a·right + b·up + c·d: the image is (a, b), the nearness −c.
  const Real det = right * (up ^ d);
  const Real size = d.Length() * right.Length() * up.Length();
  if (!(std::fabs(det) > 1e-9 * size) || !std::isfinite(det))
    throw Error("HiddenLines::Compute: the projection direction is parallel to the image plane (or the image axes are parallel)");
  const V3d ra = (up ^ d) / det, rb = (d ^ right) / det, rc = (right ^ up) / det;
  Projector p;
  p.rx = {ra.x, ra.y, ra.z, 0};
  p.ry = {rb.x, rb.y, rb.z, 0};
  p.rq = {-rc.x, -rc.y, -rc.z, 0};
  p.rw = {0, 0, 0, 1};
  return p;
}

// ---- drawing -------------------------------------------------------------------------------

namespace {

// Consecutive pieces of one line with the same visibility, joined end to start, as chains.
struct Chain {
  int line = 0;
  bool visible = true;
  std::vector<P3d> points;
};

std::vector<Chain> Chains(const std::vector<HiddenLines::Piece>& pieces) {
  std::vector<Chain> chains;
  for (const auto& p : pieces) {
    const bool visible = p.invisibility == 0;
    if (!chains.empty()) {
      Chain& c = chains.back();
      if (c.line == p.line && c.visible == visible && c.points.back() == p.a) {
        c.points.push_back(p.b);
        continue;
      }
    }
    chains.push_back({p.line, visible, {p.a, p.b}});
  }
  return chains;
}

// Cuts a chain into dashes of `dash` with gaps of `gap`, lengths measured by `length` between
// consecutive points (the chain's image is straight between them); `at` interpolates.
template <class Length, class At>
std::vector<std::vector<P3d>> Dashes(const std::vector<P3d>& chain, Real dash, Real gap, Length length, At at) {
  std::vector<std::vector<P3d>> out;
  const Real period = dash + gap;
  Real phase = 0;  // position within the period at the start of the current segment
  std::vector<P3d> current;
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const Real l = length(chain[k], chain[k + 1]);
    if (!(l > 0)) continue;
    Real s = 0;  // along this segment
    while (s < l) {
      const Real in_period = std::fmod(phase + s, period);
      if (in_period < dash) {
        const Real end = std::min(l, s + (dash - in_period));
        if (current.empty()) current.push_back(at(chain[k], chain[k + 1], s / l));
        current.push_back(at(chain[k], chain[k + 1], end / l));
        if (end < l) {
          out.push_back(std::move(current));
          current.clear();
        }
        s = end;
      } else {
        if (!current.empty()) {
          out.push_back(std::move(current));
          current.clear();
        }
        s = std::min(l, s + (period - in_period));
      }
    }
    phase = std::fmod(phase + l, period);
  }
  if (current.size() >= 2) out.push_back(std::move(current));
  return out;
}

}  // namespace

void HiddenLines::Draw(HiddenMode mode, ThinOrThick hidden_weight, Real dash, Real gap) {
  Frame& frame = CurrentFrame();
  if (frame.view.Is2d()) throw Error("HiddenLines::Draw: the current view is 2D; draw through a map into the plane");
  if (!computed_) Compute();
  const Projector image = Projector::For(frame.view.camera);
  auto length = [&](const P3d& a, const P3d& b) {
    const ImagePoint p = image(a), q = image(b);
    return std::hypot(q.x - p.x, q.y - p.y);
  };
  auto at = [&](const P3d& a, const P3d& b, Real s) { return a + image.SpaceParameter(s, image.W(a), image.W(b)) * (b - a); };
  // Hidden parts first, so that a visible line lying over a hidden one (they coincide in the
  // image) is drawn on top.
  const std::vector<Chain> chains = Chains(pieces_);
  for (const bool visible : {false, true})
    for (const Chain& c : chains) {
      if (c.visible != visible) continue;
      const Line& line = lines_[static_cast<std::size_t>(c.line)];
      Style style{line.col, line.weight};
      style.zbuffer = false;
      if (c.visible) {
        frame.AddPolyline(c.points, false, style);
      } else if (mode == HIDDEN_DASHED) {
        style.weight = static_cast<float>(hidden_weight);
        for (auto& d : Dashes(c.points, dash, gap, length, at)) frame.AddPolyline(std::move(d), false, style);
      }
    }
}

void HiddenLines::Draw(const std::function<P2d(const P3d&)>& map, HiddenMode mode, ThinOrThick hidden_weight, Real dash,
                       Real gap) const {
  Frame& frame = CurrentFrame();
  const View& view = frame.view;
  const Real world_per_pixel = view.Is2d() ? (view.window.y2 - view.window.y1) * View::kWindowMargin / kReferenceHeight
                                           : 2 * view.camera.HalfHeightAtTarget() / kReferenceHeight;
  auto flat = [&](const P3d& p) { return P3d(map(p)); };
  auto length = [&](const P3d& a, const P3d& b) { return flat(a).Distance(flat(b)) / world_per_pixel; };
  auto at = [&](const P3d& a, const P3d& b, Real s) { return a + s * (b - a); };  // parallel maps keep ratios
  const std::vector<Chain> chains = Chains(pieces_);
  for (const bool visible : {false, true})
    for (const Chain& c : chains) {
      if (c.visible != visible) continue;
      const Line& line = lines_[static_cast<std::size_t>(c.line)];
      Style style{line.col, line.weight};
      if (c.visible) {
        std::vector<P3d> points;
        points.reserve(c.points.size());
        for (const P3d& p : c.points) points.push_back(flat(p));
        frame.AddPolyline(std::move(points), false, style);
      } else if (mode == HIDDEN_DASHED) {
        style.weight = static_cast<float>(hidden_weight);
        for (auto& d : Dashes(c.points, dash, gap, length, at)) {
          for (P3d& p : d) p = flat(p);
          frame.AddPolyline(std::move(d), false, style);
        }
      }
    }
}

}  // namespace og
