#include "segment_stage.h"

#include <algorithm>
#include <cmath>

namespace og::cpu {

namespace {

using Capsule = SegmentStage::Capsule;
using Mode = SegmentStage::Mode;

Vec4 ToClip(const float (&p)[3], float offset, const frontend::Uniforms& u) {
  const V3d world = ToV3d(p) + static_cast<Real>(offset) * u.TowardEye(ToV3d(p));
  return u.world_to_clip.Apply(P3d(world.x, world.y, world.z));
}

// Moves a clip-space end point that lies in front of the near plane onto it, along the segment.
Vec4 ClipToNear(const Vec4& p, const Vec4& other, bool clip_near) {
  const double dp = p.z + p.w, dother = other.z + other.w;
  if (!(clip_near && dp < 0 && dother > 0)) return p;
  const double t = dp / (dp - dother);
  return {p.x + t * (other.x - p.x), p.y + t * (other.y - p.y), p.z + t * (other.z - p.z), p.w + t * (other.w - p.w)};
}

// On which side of the cut through (ox, oy) with the normal n a pixel centre lies.
double Side(double x, double y, double ox, double oy, const double (&n)[2]) { return (x - ox) * n[0] + (y - oy) * n[1]; }

// The fragment shader; the flat value is the segment's index among the capsules.
struct Shade {
  std::shared_ptr<const std::vector<Capsule>> capsules;
  Mode mode;
  int samples;

  bool operator()(int px, int py, const TriangleWeights&, const float (&)[3], float (&rgba)[4], unsigned& mask,
                  std::uint32_t index) const {
    const Capsule& k = (*capsules)[index];
    const double x = px + 0.5, y = py + 0.5;
    // The same expressions at both sides of a joint, so that its two segments split it exactly.
    if (k.cut_a && Side(x, y, k.ax, k.ay, k.cut0) < 0) return false;
    if (k.cut_b && Side(x, y, k.bx, k.by, k.cut1) >= 0) return false;
    const double abx = k.bx - k.ax, aby = k.by - k.ay;
    const double t = std::clamp(((x - k.ax) * abx + (y - k.ay) * aby) / std::max(abx * abx + aby * aby, 1e-12), 0.0, 1.0);
    const double dx = x - (k.ax + t * abx), dy = y - (k.ay + t * aby);
    const double d = std::sqrt(dx * dx + dy * dy);
    // Lines thinner than a pixel are drawn one pixel wide and correspondingly fainter.
    double coverage = std::clamp(std::max(k.half_width, 0.5) + 0.5 - d, 0.0, 1.0) * std::min(1.0, 2.0 * k.half_width);
    if (coverage <= 0) return false;
    if ((mode == Mode::Cores && coverage < 1) || (mode == Mode::Rims && coverage >= 1) ||
        (mode == Mode::RimDepths && (coverage >= 1 || coverage < 0.5)))
      return false;
    std::copy(k.rgba, k.rgba + 4, rgba);
    if (mode == Mode::Translucent && samples > 1) {
      const int n = static_cast<int>(coverage * samples + 0.5);
      if (n == 0) return false;
      mask &= (1u << n) - 1;
      return true;
    }
    rgba[3] = static_cast<float>(k.rgba[3] * coverage);
    return true;
  }
};

// The vertex shader for one segment: its capsule, and its quad (as clip-space corners) added.
void AddSegment(const frontend::SegmentInstance& s, const frontend::Uniforms& u, Geometry& geometry, std::vector<Capsule>& capsules) {
  const Vec4 c0 = ToClip(s.p0, s.offset, u), c1 = ToClip(s.p1, s.offset, u);
  if (u.clip_near && c0.z + c0.w < 0 && c1.z + c1.w < 0) return;  // wholly behind the near plane
  const Vec4 n0 = ClipToNear(c0, c1, u.clip_near), n1 = ClipToNear(c1, c0, u.clip_near);
  Capsule k;
  k.ax = (n0.x / n0.w * 0.5 + 0.5) * u.viewport[0];
  k.ay = (n0.y / n0.w * 0.5 + 0.5) * u.viewport[1];
  k.bx = (n1.x / n1.w * 0.5 + 0.5) * u.viewport[0];
  k.by = (n1.y / n1.w * 0.5 + 0.5) * u.viewport[1];
  k.half_width = s.half_width;
  for (int i = 0; i < 4; ++i) k.rgba[i] = Unorm(s.color[i]);
  for (int i = 0; i < 2; ++i) k.cut0[i] = s.cut0[i], k.cut1[i] = s.cut1[i];
  // An end moved onto the near plane is no longer at its joint.
  k.cut_a = (s.cut0[0] != 0 || s.cut0[1] != 0) && !(u.clip_near && c0.z + c0.w < 0);
  k.cut_b = (s.cut1[0] != 0 || s.cut1[1] != 0) && !(u.clip_near && c1.z + c1.w < 0);
  if (!std::isfinite(k.ax) || !std::isfinite(k.ay) || !std::isfinite(k.bx) || !std::isfinite(k.by)) return;

  // The quad covers the capsule plus one pixel for the antialiased rim.
  double dx = k.bx - k.ax, dy = k.by - k.ay;
  const double length = std::sqrt(dx * dx + dy * dy);
  if (length > 1e-6) {
    dx /= length;
    dy /= length;
  } else {
    dx = 1;
    dy = 0;
  }
  const double r = std::max(k.half_width, 0.5) + 1.0;
  const double z0 = LayerDepth(n0.z / n0.w, s.layer), z1 = LayerDepth(n1.z / n1.w, s.layer);
  ClipVertex corner[4];
  for (int i = 0; i < 4; ++i) {
    const bool at_end = i >= 2;
    const double side = (i & 1) == 0 ? -1.0 : 1.0;
    const double x = (at_end ? k.bx + dx * r : k.ax - dx * r) - dy * side * r;
    const double y = (at_end ? k.by + dy * r : k.ay - dy * r) + dx * side * r;
    corner[i].c[0] = x / u.viewport[0] * 2 - 1;
    corner[i].c[1] = y / u.viewport[1] * 2 - 1;
    corner[i].c[2] = at_end ? z1 : z0;
    corner[i].c[3] = 1;
  }
  const auto index = static_cast<std::uint32_t>(capsules.size());
  capsules.push_back(k);
  geometry.Add(Clip(corner[0], corner[1], corner[2], false), index);
  geometry.Add(Clip(corner[2], corner[1], corner[3], false), index);
}

}  // namespace

SegmentStage::Prepared SegmentStage::Prepare(const std::vector<frontend::SegmentInstance>& segments, std::size_t first,
                                             std::size_t count, const frontend::Uniforms& u, const BandLayout& layout) {
  auto geometry = std::make_shared<Geometry>(layout, 0);
  auto capsules = std::make_shared<std::vector<Capsule>>();
  capsules->reserve(count);
  geometry->Reserve(2 * count);
  for (std::size_t i = first; i < first + count && i < segments.size(); ++i) AddSegment(segments[i], u, *geometry, *capsules);
  return {std::move(geometry), std::move(capsules)};
}

std::unique_ptr<DrawCommand> SegmentStage::Command(const Prepared& prepared, Mode mode, int samples,
                                                   const MergeState& state) {
  return MakeCommand(prepared.geometry, Shade{prepared.capsules, mode, samples}, state);
}

}  // namespace og::cpu
