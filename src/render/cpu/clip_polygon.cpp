#include "clip_polygon.h"

namespace og::cpu {

namespace {

constexpr double kGuardBand = 4.0;
constexpr int kPlanes = 7;

// Signed distance of a vertex to plane k (inside ≥ 0).
double Distance(const ClipVertex& v, int plane) {
  const double* c = v.c;
  switch (plane) {
    case 0: return v.clip_distance;
    case 1: return c[3] + c[2];
    case 2: return c[3] - c[2];
    case 3: return kGuardBand * c[3] + c[0];
    case 4: return kGuardBand * c[3] - c[0];
    case 5: return kGuardBand * c[3] + c[1];
    default: return kGuardBand * c[3] - c[1];
  }
}

ClipVertex Mix(const ClipVertex& a, const ClipVertex& b, double t) {
  ClipVertex v;
  for (int k = 0; k < 4; ++k) v.c[k] = a.c[k] + t * (b.c[k] - a.c[k]);
  v.clip_distance = a.clip_distance + t * (b.clip_distance - a.clip_distance);
  const auto tf = static_cast<float>(t);
  for (int k = 0; k < kMaxAttributes; ++k) v.attr[k] = a.attr[k] + tf * (b.attr[k] - a.attr[k]);
  return v;
}

// Sutherland–Hodgman against one plane.
void ClipAgainst(const ClipPolygon& in, int plane, ClipPolygon& out) {
  out.count = 0;
  for (int i = 0; i < in.count; ++i) {
    const ClipVertex& p = in.corners[i];
    const ClipVertex& q = in.corners[(i + 1) % in.count];
    const double dp = Distance(p, plane), dq = Distance(q, plane);
    if (dp >= 0) out.corners[out.count++] = p;
    if ((dp >= 0) != (dq >= 0)) out.corners[out.count++] = Mix(p, q, dp / (dp - dq));
  }
}

bool Inside(const ClipVertex& v, bool use_clip_distance) {
  for (int plane = use_clip_distance ? 0 : 1; plane < kPlanes; ++plane)
    if (!(Distance(v, plane) >= 0)) return false;
  return true;
}

}  // namespace

ClipPolygon Clip(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, bool use_clip_distance) {
  ClipPolygon polygon;
  polygon.corners[0] = a;
  polygon.corners[1] = b;
  polygon.corners[2] = c;
  polygon.count = 3;
  // Nearly every triangle lies wholly inside: no copying then.
  if (Inside(a, use_clip_distance) && Inside(b, use_clip_distance) && Inside(c, use_clip_distance)) return polygon;
  ClipPolygon other;
  for (int plane = use_clip_distance ? 0 : 1; plane < kPlanes && polygon.count > 0; ++plane) {
    ClipAgainst(polygon, plane, other);
    std::swap(polygon, other);
  }
  if (polygon.count < 3) polygon.count = 0;
  return polygon;
}

}  // namespace og::cpu
