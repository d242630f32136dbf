#include "surface_shadows.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "shadow_polygons.h"

namespace og::frontend {

namespace {

bool IsOpaqueSurface(const Primitive& item) {
  const Mesh* mesh = std::get_if<Mesh>(&item);
  return mesh && mesh->style.zbuffer && !mesh->style.color.none && mesh->style.color.a >= 1;
}

bool Finite(const P3d& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

using Polygon2 = std::vector<P2d>;

Real TwiceArea(const Polygon2& p) {
  Real sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const P2d& a = p[i];
    const P2d& b = p[(i + 1) % p.size()];
    sum += a.x * b.y - a.y * b.x;
  }
  return sum;
}

// The part of a convex polygon on the left of the directed line a → b (`left` false: the right).
Polygon2 ClipToSide(const Polygon2& polygon, const P2d& a, const P2d& b, bool left) {
  const auto side = [&](const P2d& p) {
    const Real s = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    return left ? s : -s;
  };
  Polygon2 out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const P2d& p = polygon[i];
    const P2d& q = polygon[(i + 1) % polygon.size()];
    const Real sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) {
      const Real t = sp / (sp - sq);
      out.emplace_back(p.x + t * (q.x - p.x), p.y + t * (q.y - p.y));
    }
  }
  return out;
}

// The part of a convex polygon in space where s( p ) = n · p − d ≥ 0.
std::vector<P3d> ClipToHalfSpace(const std::vector<P3d>& polygon, const V3d& n, Real d) {
  std::vector<P3d> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const P3d& p = polygon[i];
    const P3d& q = polygon[(i + 1) % polygon.size()];
    const Real sp = n * p.ToVector() - d, sq = n * q.ToVector() - d;
    if (sp >= 0) out.push_back(p);
    if ((sp > 0 && sq < 0) || (sp < 0 && sq > 0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
  }
  return out;
}

// A triangle of an opaque mesh, with what the search for occluders needs: its box in the light's
// image and how near to the light it comes.
struct Caster {
  std::array<P3d, 3> corner;
  std::array<std::uint32_t, 3> index;
  std::size_t mesh;
  Real x0, y0, x1, y1;  // box in the light's image
  Real nearest;         // the largest "nearness to the light" of its points (see Nearness)
  bool binned;          // false: wholly or partly behind a lamp's image plane, a candidate everywhere
};

// How the light sees the scene: an image plane (orthographic along a parallel light, a perspective
// from a lamp toward the middle of the casters) and a measure that grows toward the light.
class LightImage {
 public:
  LightImage(const ShadowLight& light, const P3d& middle) : light_(light) {
    forward_ = light.central ? middle - light.position : -1.0 * light.direction;
    if (!(forward_.Length() > 0)) forward_ = V3d(0, 0, -1);
    forward_ = forward_.Normalized();
    e1_ = std::fabs(forward_.z) < 0.9 ? (V3d(0, 0, 1) ^ forward_).Normalized() : (V3d(1, 0, 0) ^ forward_).Normalized();
    e2_ = forward_ ^ e1_;
  }
  // The point in the image; nothing behind a lamp's image plane.
  std::optional<P2d> Image(const P3d& p) const {
    if (!light_.central) return P2d(p.ToVector() * e1_, p.ToVector() * e2_);
    const V3d r = p - light_.position;
    const Real w = r * forward_;
    if (!(w > 1e-9 * r.Length())) return std::nullopt;
    return P2d(r * e1_ / w, r * e2_ / w);
  }
  // Larger nearer to the light: the height along a parallel light, minus the distance from a lamp.
  Real Nearness(const P3d& p) const {
    return light_.central ? -(p - light_.position).Length() : p.ToVector() * light_.direction;
  }

 private:
  ShadowLight light_;
  V3d forward_, e1_, e2_;
};

// The triangles of all casters in bins over the light's image.
class CasterGrid {
 public:
  CasterGrid(std::vector<Caster> casters) : casters_(std::move(casters)), seen_(casters_.size(), 0) {
    x0_ = y0_ = HUGE_VAL;
    Real x1 = -HUGE_VAL, y1 = -HUGE_VAL;
    std::size_t binned = 0;
    for (const Caster& c : casters_)
      if (c.binned) {
        x0_ = std::min(x0_, c.x0), y0_ = std::min(y0_, c.y0), x1 = std::max(x1, c.x1), y1 = std::max(y1, c.y1);
        ++binned;
      }
    n_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(binned) / 2)), 1, 512);
    cell_x_ = binned ? std::max((x1 - x0_) / n_, 1e-300) : 1;
    cell_y_ = binned ? std::max((y1 - y0_) / n_, 1e-300) : 1;
    bins_.resize(static_cast<std::size_t>(n_) * n_);
    for (std::uint32_t k = 0; k < casters_.size(); ++k) {
      const Caster& c = casters_[k];
      if (!c.binned) {
        everywhere_.push_back(k);
        continue;
      }
      const auto [i0, i1] = Range(c.x0, c.x1, x0_, cell_x_);
      const auto [j0, j1] = Range(c.y0, c.y1, y0_, cell_y_);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) bins_[static_cast<std::size_t>(j) * n_ + i].push_back(k);
    }
  }

  const Caster& operator[](std::uint32_t k) const { return casters_[k]; }

  // Every caster whose box meets the given box (all of them for `everywhere`), each once.
  template <class F>
  void ForEachNear(const Caster& receiver, F visit) {
    ++stamp_;
    const auto once = [&](std::uint32_t k) {
      if (seen_[k] == stamp_) return;
      seen_[k] = stamp_;
      visit(casters_[k]);
    };
    for (const std::uint32_t k : everywhere_) once(k);
    if (!receiver.binned) {
      for (std::uint32_t k = 0; k < casters_.size(); ++k) once(k);
      return;
    }
    const auto [i0, i1] = Range(receiver.x0, receiver.x1, x0_, cell_x_);
    const auto [j0, j1] = Range(receiver.y0, receiver.y1, y0_, cell_y_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        for (const std::uint32_t k : bins_[static_cast<std::size_t>(j) * n_ + i]) {
          const Caster& c = casters_[k];
          if (c.x1 >= receiver.x0 && c.x0 <= receiver.x1 && c.y1 >= receiver.y0 && c.y0 <= receiver.y1) once(k);
        }
  }

 private:
  std::pair<int, int> Range(Real lo, Real hi, Real origin, Real cell) const {
    const auto at = [&](Real x) { return std::clamp(static_cast<int>(std::floor((x - origin) / cell)), 0, n_ - 1); };
    return {at(lo), at(hi)};
  }

  std::vector<Caster> casters_;
  std::vector<std::uint32_t> everywhere_;
  std::vector<std::vector<std::uint32_t>> bins_;
  std::vector<unsigned> seen_;
  unsigned stamp_ = 0;
  int n_ = 1;
  Real x0_, y0_, cell_x_, cell_y_;
};

std::optional<Caster> MakeCaster(const Mesh& mesh, std::size_t m, std::size_t t, const LightImage& image) {
  Caster c;
  c.mesh = m;
  c.binned = true;
  c.x0 = c.y0 = HUGE_VAL;
  c.x1 = c.y1 = -HUGE_VAL;
  c.nearest = -HUGE_VAL;
  for (int k = 0; k < 3; ++k) {
    c.index[k] = mesh.indices[3 * t + k];
    if (c.index[k] >= mesh.vertices.size()) return std::nullopt;
    c.corner[k] = mesh.vertices[c.index[k]];
    if (!Finite(c.corner[k])) return std::nullopt;
    c.nearest = std::max(c.nearest, image.Nearness(c.corner[k]));
    if (const std::optional<P2d> q = image.Image(c.corner[k])) {
      c.x0 = std::min(c.x0, q->x), c.x1 = std::max(c.x1, q->x), c.y0 = std::min(c.y0, q->y), c.y1 = std::max(c.y1, q->y);
    } else {
      c.binned = false;
    }
  }
  if (!(((c.corner[1] - c.corner[0]) ^ (c.corner[2] - c.corner[0])).Length() > 0)) return std::nullopt;
  // A lamp's distance to a triangle can be smaller than to its corners: nearness up to its size.
  const Real size = std::max({(c.corner[1] - c.corner[0]).Length(), (c.corner[2] - c.corner[1]).Length(),
                              (c.corner[0] - c.corner[2]).Length()});
  c.nearest += size;
  return c;
}

// One receiving triangle: its plane and 2D axes, and the pieces it is split into.
class Receiver {
 public:
  Receiver(const Caster& t, const ShadowLight& light) : t_(t), light_(light) {
    const P3d &a = t.corner[0], &b = t.corner[1], &c = t.corner[2];
    n_ = ((b - a) ^ (c - a)).Normalized();
    d_ = n_ * a.ToVector();
    e1_ = (b - a).Normalized();
    e2_ = n_ ^ e1_;
    size_ = std::max({(b - a).Length(), (c - b).Length(), (a - c).Length()});
    tiny_ = 1e-12 * size_ * size_;
    // The light's side of the plane, and for a lamp its height above it.
    const Real toward = light.central ? n_ * light.position.ToVector() - d_ : n_ * light.direction;
    side_ = toward > 0 ? 1 : toward < 0 ? -1 : 0;
    lamp_height_ = light.central ? side_ * (n_ * light.position.ToVector() - d_) : 0;
  }

  P2d In(const P3d& p) const { return P2d((p - t_.corner[0]) * e1_, (p - t_.corner[0]) * e2_); }
  P3d Out(const P2d& q) const { return t_.corner[0] + q.x * e1_ + q.y * e2_; }

  // The triangle split where f (n · l at the corners) changes sign: the lit part and the dark part.
  void SplitAttached(const std::array<Real, 3>& f) {
    Polygon2 lit, dark;
    for (int k = 0; k < 3; ++k) {
      const P2d p = In(t_.corner[k]), q = In(t_.corner[(k + 1) % 3]);
      const Real fp = f[k], fq = f[(k + 1) % 3];
      (fp > 0 ? lit : dark).push_back(p);
      if ((fp > 0) != (fq > 0)) {
        const Real s = fp / (fp - fq);
        const P2d zero(p.x + s * (q.x - p.x), p.y + s * (q.y - p.y));
        lit.push_back(zero);
        dark.push_back(zero);
      }
    }
    Keep(lit, true);
    Keep(dark, false);
    whole_ = dark.size() < 3 || std::fabs(TwiceArea(dark)) <= tiny_;
  }

  bool HasLight() const {
    return std::any_of(pieces_.begin(), pieces_.end(), [](const auto& p) { return p.second; });
  }

  // Cuts the shadow of the occluder out of the lit pieces.
  void Occlude(const Caster& o) {
    if (side_ == 0) return;
    const Real eps = 1e-9 * size_;
    std::vector<P3d> part{o.corner[0], o.corner[1], o.corner[2]};
    part = ClipToHalfSpace(part, side_ * n_, side_ * d_ + eps);  // on the light's side
    if (light_.central && part.size() >= 3)  // and not beyond the lamp
      part = ClipToHalfSpace(part, -side_ * n_, -side_ * d_ - lamp_height_ + eps);
    if (part.size() < 3) return;
    Polygon2 shadow;
    for (const P3d& p : part) {
      const std::optional<P3d> s = light_.OnPlane(p, n_, d_);
      if (!s) return;
      shadow.push_back(In(*s));
    }
    const Real area = TwiceArea(shadow);
    if (std::fabs(area) <= tiny_) return;
    if (area < 0) std::reverse(shadow.begin(), shadow.end());
    std::vector<std::pair<Polygon2, bool>> next;
    for (auto& [piece, lit] : pieces_) {
      if (!lit) {
        next.emplace_back(std::move(piece), false);
        continue;
      }
      // Inside the convex shadow, and the pieces of the rest: one beyond each of its edges.
      Polygon2 inside = piece;
      std::vector<Polygon2> outside;
      for (std::size_t k = 0; k < shadow.size() && inside.size() >= 3; ++k) {
        const P2d& a = shadow[k];
        const P2d& b = shadow[(k + 1) % shadow.size()];
        Polygon2 beyond = ClipToSide(inside, a, b, false);
        if (beyond.size() >= 3 && std::fabs(TwiceArea(beyond)) > tiny_) outside.push_back(std::move(beyond));
        inside = ClipToSide(inside, a, b, true);
      }
      if (inside.size() < 3 || std::fabs(TwiceArea(inside)) <= tiny_) {
        next.emplace_back(std::move(piece), true);  // not in this shadow: stays as it was
        continue;
      }
      whole_ = false;
      next.emplace_back(std::move(inside), false);
      for (Polygon2& rest : outside) next.emplace_back(std::move(rest), true);
    }
    pieces_ = std::move(next);
  }

  // The pieces in space; nothing when the triangle stays whole and lit.
  std::vector<ShadowPiece> Pieces() const {
    std::vector<ShadowPiece> out;
    if (whole_) return out;
    for (const auto& [piece, lit] : pieces_) {
      ShadowPiece p;
      for (const P2d& q : piece) p.polygon.push_back(Out(q));
      p.lit = lit;
      out.push_back(std::move(p));
    }
    return out;
  }

 private:
  void Keep(const Polygon2& p, bool lit) {
    if (p.size() >= 3 && std::fabs(TwiceArea(p)) > tiny_) pieces_.emplace_back(p, lit);
  }

  const Caster& t_;
  ShadowLight light_;
  V3d n_, e1_, e2_;
  Real d_ = 0, size_ = 0, tiny_ = 0, lamp_height_ = 0;
  int side_ = 0;
  bool whole_ = true;
  std::vector<std::pair<Polygon2, bool>> pieces_;
};

// n · l at the triangle's corners, the normals (the mesh's, or the face's) turned toward the eye
// as the renderers light the side that is seen.
std::array<Real, 3> Facing(const Mesh& mesh, const Caster& t, const Camera& camera, const ShadowLight& light) {
  const V3d face = ((t.corner[1] - t.corner[0]) ^ (t.corner[2] - t.corner[0])).Normalized();
  std::array<Real, 3> f{};
  for (int k = 0; k < 3; ++k) {
    const P3d& p = t.corner[k];
    V3d n = mesh.normals.size() == mesh.vertices.size() ? mesh.normals[t.index[k]] : face;
    const V3d eye = camera.ortho ? camera.eye - camera.target : camera.eye - p;
    if (n * eye < 0) n = -1.0 * n;
    f[k] = n * light.TowardLight(p);
  }
  return f;
}

// Neighbours on the mesh (a corner in common, also across a seam of repeated vertices) cast no
// shadow on each other: where the light grazes the surface they would only show its facets.
bool SharesCorner(const Caster& a, const Caster& b) {
  if (a.mesh != b.mesh) return false;
  const Real close = 1e-9 * (a.corner[1] - a.corner[0]).Length();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a.index[i] == b.index[j] || (a.corner[i] - b.corner[j]).Length() <= close) return true;
  return false;
}

}  // namespace

SurfaceShadowMap SurfaceShadows(const Frame& frame) {
  SurfaceShadowMap result;
  if (!frame.shadows || frame.view.Is2d()) return result;
  const ShadowLight light = frame.Light();
  // The middle of the casters, where a lamp's image looks.
  P3d low(HUGE_VAL, HUGE_VAL, HUGE_VAL), high(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
  for (const Primitive& item : frame.items)
    if (IsOpaqueSurface(item))
      for (const P3d& p : std::get<Mesh>(item).vertices)
        if (Finite(p)) {
          low = P3d(std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z));
          high = P3d(std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z));
        }
  if (!(low.x <= high.x)) return result;
  const LightImage image(light, P3d(0.5 * (low.ToVector() + high.ToVector())));
  std::vector<Caster> casters;
  std::vector<std::pair<std::size_t, std::size_t>> receivers;  // (caster index, triangle) of curved meshes
  for (std::size_t m = 0; m < frame.items.size(); ++m) {
    if (!IsOpaqueSurface(frame.items[m])) continue;
    const Mesh& mesh = std::get<Mesh>(frame.items[m]);
    const bool curved = !IsPlaneMesh(mesh);
    for (std::size_t t = 0; 3 * t + 2 < mesh.indices.size(); ++t)
      if (std::optional<Caster> c = MakeCaster(mesh, m, t, image)) {
        if (curved) receivers.emplace_back(casters.size(), t);
        casters.push_back(*c);
      }
  }
  CasterGrid grid(std::move(casters));
  const Camera& camera = frame.view.camera;
  for (const auto& [k, t] : receivers) {
    const Caster& tri = grid[static_cast<std::uint32_t>(k)];
    const Mesh& mesh = std::get<Mesh>(frame.items[tri.mesh]);
    Receiver receiver(tri, light);
    receiver.SplitAttached(Facing(mesh, tri, camera, light));
    if (receiver.HasLight()) {
      Real farthest = HUGE_VAL;
      for (const P3d& p : tri.corner) farthest = std::min(farthest, image.Nearness(p));
      grid.ForEachNear(tri, [&](const Caster& o) {
        if (&o == &tri || o.nearest <= farthest || SharesCorner(o, tri)) return;
        receiver.Occlude(o);
      });
    }
    std::vector<ShadowPiece> pieces = receiver.Pieces();
    if (pieces.empty()) continue;
    SplitTriangles& split = result[tri.mesh];
    split.resize(mesh.indices.size() / 3);
    split[t] = std::move(pieces);
  }
  return result;
}

}  // namespace og::frontend
