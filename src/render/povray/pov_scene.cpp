#include "pov_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <ostream>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <variant>

#include "../frontend/arc_tessellation.h"
#include "../frontend/polygon_tessellator.h"
#include "mesh2_encoder.h"
#include "og/core/error.h"
#include "og/core/finite.h"

namespace og::povray {

namespace {

// Lighting as the renderers do it: ambient 0.3, diffuse 0.7 and a Blinn highlight of 0.45 with
// exponent 40 for REFLECTING. The renderers shade and blend (alpha, antialiasing) sRGB values as
// they are, so the scene asks POV-Ray to work in that space too (assumed_gamma 2.2): lit colours,
// translucent surfaces and the rims of thin lines then come out as in the pictures, where linear
// light makes midtones, faint lines and translucency paler.
constexpr const char* kFinishes =
    "#declare OgLit=finish{ambient 0.3 diffuse 0.7}\n"
    "#declare OgShiny=finish{ambient 0.3 diffuse 0.7 specular 0.45 roughness 0.025}\n"
    "#declare OgUnlit=finish{ambient 1 diffuse 0}\n";

// A number, short: 7 significant digits; rounding noise (below 1e-12) is written as 0.
std::string N(Real x) {
  if (std::abs(x) < 1e-12) return "0";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.7g", x);
  return buffer;
}

// Text built by appending: GCC 12 warns falsely (-Wrestrict) about "literal" + string.
std::string Cat(std::initializer_list<std::string_view> parts) {
  std::string s;
  for (const std::string_view part : parts) s += part;
  return s;
}

std::string Vec(Real x, Real y, Real z) { return Cat({"<", N(x), ",", N(y), ",", N(z), ">"}); }

// A vector to 15 digits: POV-Ray checks the camera's vectors for being perpendicular more
// closely than 7 digits keep them.
std::string Exact(const V3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "<%.15g,%.15g,%.15g>", v.x, v.y, v.z);
  return buffer;
}
std::string Vec(const P3d& p) { return Vec(p.x, p.y, p.z); }
// A world point in POV-Ray's coordinates.
std::string At(const P3d& world) { return Vec(ToPov(world)); }

std::string Pigment(const Color& c) {
  // Opacity becomes transmission: what is behind shows through by 1 − alpha.
  if (c.a < 1) return Cat({"pigment{rgbt<", N(c.r), ",", N(c.g), ",", N(c.b), ",", N(1 - c.a), ">}"});
  return Cat({"pigment{rgb<", N(c.r), ",", N(c.g), ",", N(c.b), ">}"});
}

std::string Texture(const Color& c, const char* finish) {
  return Cat({"texture{", Pigment(c), "finish{", finish, "}}"});
}

// POV-Ray's "matrix" of an affine map given for world coordinates: the same map between POV-Ray
// coordinates (swapping y and z on both sides), rows of the images of x, y, z, then the shift.
std::string Matrix(const Mat4& world) {
  static constexpr int kAxis[3] = {0, 2, 1};
  std::string s = "matrix<";
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 3; ++column) {
      const Real v = row < 3 ? world.m[kAxis[column]][kAxis[row]] : world.m[kAxis[column]][3];
      s += N(v);
      if (row < 3 || column < 2) s += ',';
    }
  return s + ">";
}

bool IsAffineAndInvertible(const Mat4& m) {
  for (const auto& row : m.m)
    for (const Real x : row)
      if (!std::isfinite(x)) return false;
  if (m.m[3][0] != 0 || m.m[3][1] != 0 || m.m[3][2] != 0 || m.m[3][3] != 1) return false;
  const V3d c0(m.m[0][0], m.m[1][0], m.m[2][0]), c1(m.m[0][1], m.m[1][1], m.m[2][1]), c2(m.m[0][2], m.m[1][2], m.m[2][2]);
  const Real scale = c0.Length() * c1.Length() * c2.Length();
  return scale > 0 && std::fabs(c0 * (c1 ^ c2)) > 1e-12 * scale;
}

bool IsIdentity(const Mat4& m) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (m.m[r][c] != (r == c ? 1 : 0)) return false;
  return true;
}

// The object of a shape, in POV-Ray's axes (its own z-axis, the axis of revolution, becomes
// POV-Ray's y-axis, around which lathe and torus turn); empty when POV-Ray has none for it.
struct NativeText {
  std::string operator()(const SphereShape& s) const {
    return s.radius > 0 ? Cat({"sphere{", At(s.center), ",", N(s.radius)}) : "";
  }
  std::string operator()(const TorusShape& t) const {
    return t.major > 0 && t.minor > 0 ? Cat({"torus{", N(t.major), ",", N(t.minor)}) : "";
  }
  std::string operator()(const ConeShape& c) const {
    if (!(c.height > 0) || !(c.base_radius >= 0) || !(c.top_radius >= 0) || !(c.base_radius + c.top_radius > 0)) return "";
    const std::string end = Vec(0, c.height, 0);
    std::string s = c.base_radius == c.top_radius ? Cat({"cylinder{<0,0,0>,", end, ",", N(c.base_radius)})
                                                   : Cat({"cone{<0,0,0>,", N(c.base_radius), ",", end, ",", N(c.top_radius)});
    return c.capped ? s : s + " open";
  }
  std::string operator()(const BoxShape& b) const {
    const bool valid = b.max.x > b.min.x && b.max.y > b.min.y && b.max.z > b.min.z;
    return valid ? Cat({"box{", At(b.min), ",", At(b.max)}) : "";
  }
  std::string operator()(const RevolutionShape& r) const {
    const auto& m = r.meridian;
    if (m.size() < 2) return "";
    for (const P2d& p : m)
      if (!(p.x >= 0) || !std::isfinite(p.y)) return "";
    // A cubic spline through the points; its first and last points only steer the ends.
    const P2d before = m.front() + (m.front() - m[1]), after = m.back() + (m.back() - m[m.size() - 2]);
    std::string s = "lathe{cubic_spline " + std::to_string(m.size() + 2);
    const auto point = [&](Real r, Real h) { s += Cat({",<", N(std::max<Real>(r, 0)), ",", N(h), ">"}); };
    point(before.x, before.y);
    for (const P2d& p : m) point(p.x, p.y);
    point(after.x, after.y);
    return s;
  }
  // One patch is a bicubic_patch; several (a spline surface split at its knots) are the union
  // of theirs, so that the surface takes its matrix and texture once. The caller closes the brace.
  std::string operator()(const BezierPatchShape& b) const {
    std::string patches;
    for (const BezierPatchShape::Patch& patch : b.patches) {
      std::string s = "bicubic_patch{type 1 flatness 0.001 u_steps 4 v_steps 4";
      for (const P3d& p : patch) {
        if (!Finite(p)) return "";
        s += ',';
        s += Vec(p.x, p.z, p.y);
      }
      if (b.patches.size() == 1) return s;
      patches += s + "}\n";
    }
    return patches.empty() ? "" : Cat({"union{", patches});
  }
};

class Writer {
 public:
  Writer(const Frame& frame, int width, int height, std::ostream& out)
      : frame_(frame), width_(width), height_(height), out_(out) {}

  PovStats Write() {
    Header();
    for (const Primitive& item : frame_.items) std::visit([&](const auto& p) { Add(p); }, item);
    if (stats_.left_out > 0)
      out_ << "// " << stats_.left_out << " labels and pixel images of the frame have no POV-Ray counterpart\n";
    return stats_;
  }

 private:
  void Header() {
    const Camera& c = frame_.view.camera;
    V3d right, top, forward;
    c.Basis(right, top, forward);  // og::Error when the eye is the target
    const Real aspect = static_cast<Real>(width_) / height_;
    out_ << "// A frame of opengeom (frame " << frame_.number << ") for POV-Ray 3.7; render it at its size:\n"
         << "//   povray +W" << width_ << " +H" << height_ << " +A0.3 +FN scene.pov\n"
         << "#version 3.7;\nglobal_settings{assumed_gamma 2.2}\n";
    const Color& b = frame_.background.none ? PureWhite : frame_.background;
    out_ << "background{rgb<" << N(b.r) << "," << N(b.g) << "," << N(b.b) << ">}\n";
    // The image's axes as vectors, so POV-Ray takes them as they are (look_at would recompute them
    // for its own handedness).
    if (c.ortho) {
      const Real h = c.ortho_height;
      out_ << "camera{orthographic location" << At(c.eye) << " direction" << Exact(ToPov(forward)) << " right"
           << Exact(ToPov(right * (h * aspect))) << " up" << Exact(ToPov(top * h)) << "}\n";
    } else {
      const Real d = 0.5 / std::tan(Arc(c.fov_degrees) / 2);
      out_ << "camera{perspective location" << At(c.eye) << " direction" << Exact(ToPov(forward * d)) << " right"
           << Exact(ToPov(right * aspect)) << " up" << Exact(ToPov(top)) << "}\n";
    }
    Bounds();
    const Real length = frame_.light.Length();
    const V3d toward_light = length > 0 && std::isfinite(length) ? frame_.light / length : V3d(0, 0, 1);
    if (frame_.central_light)  // a lamp: a point light where the frame's is
      out_ << "light_source{" << At(frame_.light_point) << " color rgb 1}\n" << kFinishes;
    else
      out_ << "light_source{" << At(center_ + (100 * radius_) * toward_light) << " color rgb 1 parallel point_at"
           << At(center_) << "}\n"
           << kFinishes;
  }

  // A sphere around everything drawn in 3D, for placing the light.
  void Bounds() {
    P3d low(HUGE_VAL, HUGE_VAL, HUGE_VAL), high(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
    const auto add = [&](const P3d& p) {
      if (!Finite(p)) return;
      low = P3d(std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z));
      high = P3d(std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z));
    };
    for (const Primitive& item : frame_.items) {
      if (const auto* m = std::get_if<Mesh>(&item))
        for (const P3d& p : m->vertices) add(p);
      if (const auto* l = std::get_if<Polyline>(&item))
        for (const P3d& p : l->points) add(p);
    }
    if (!(low.x <= high.x)) {
      center_ = frame_.view.camera.target;
      radius_ = 1;
      return;
    }
    center_ = P3d(0.5 * (low.ToVector() + high.ToVector()));
    radius_ = std::max<Real>(0.5 * (high - low).Length(), 1e-6);
  }

  // ---- meshes ----

  void Add(const Mesh& mesh) {
    if (!Visible(mesh.style.color)) return;
    ++stats_.meshes;
    // Translucent surfaces are helpers seen through (planes, bounding solids): in the pictures
    // they darken nothing behind them, so here they cast no shadow either.
    const char* shadow = mesh.style.color.a < 1 ? " no_shadow" : "";
    const std::string texture = Texture(mesh.style.color, mesh.reflecting ? "OgShiny" : "OgLit");
    if (mesh.shape && IsAffineAndInvertible(mesh.shape->to_world)) {
      const std::string object = std::visit(NativeText{}, mesh.shape->form);
      if (!object.empty()) {
        out_ << object;
        if (!IsIdentity(mesh.shape->to_world)) out_ << " " << Matrix(mesh.shape->to_world);
        out_ << " " << texture << shadow << "}\n";
        ++stats_.native_objects;
        return;
      }
    }
    AddMesh2(mesh, texture, shadow);
  }

  void AddMesh2(const Mesh& mesh, const std::string& texture, const char* extra = "") {
    const std::optional<Mesh2> encoded = EncodeMesh2(mesh);
    if (!encoded) return;
    // The same mesh elsewhere (translated copies too: the text is in the mesh's own frame) is
    // declared once.
    auto [it, added] = declared_.try_emplace(encoded->body, "");
    if (added) {
      it->second = "OgMesh" + std::to_string(declared_.size());
      out_ << "#declare " << it->second << "=" << encoded->body << "\n";
      stats_.mesh2_bytes += encoded->body.size();
      stats_.mesh2_triangles += encoded->triangles;
    }
    out_ << "object{" << it->second << " scale " << N(encoded->unit) << " translate" << Vec(encoded->origin) << " "
         << texture << extra << "}\n";
  }

  // ---- lines and points ----

  static bool Visible(const Color& c) { return !c.none && c.a > 0; }

  // The world length of `pixels` at p: the drawn width is in pixels of the picture, so in a
  // perspective it grows with the distance.
  Real PixelsToWorld(Real pixels, const P3d& p) const {
    const Camera& c = frame_.view.camera;
    if (c.ortho) return pixels * c.ortho_height / height_;
    const V3d forward = (c.target - c.eye).Normalized();
    const Real depth = (p - c.eye) * forward;
    return pixels * 2 * depth * std::tan(Arc(c.fov_degrees) / 2) / height_;
  }

  P3d TowardEye(const P3d& p, float offset) const {
    if (!(offset != 0) || !std::isfinite(offset)) return p;
    const Camera& c = frame_.view.camera;
    const V3d d = c.ortho ? c.eye - c.target : c.eye - p;
    const Real length = d.Length();
    return length > 0 ? p + (offset / length) * d : p;
  }

  void AddChain(const std::vector<P3d>& points, bool closed, const Style& style) {
    if (!Visible(style.color) || !(style.weight > 0) || points.empty()) return;
    // The weight is in reference pixels. Lines carry as much ink as in the pictures: there the 3D
    // line shader paints solid where a pixel is at least half covered and an antialiased rim of half a
    // pixel around, and lines thinner than a pixel one pixel wide and fainter (see the segment
    // shader); so a cylinder as wide as that ink, or of one pixel and correspondingly fainter.
    const Real half = 0.5 * style.weight * height_ / kReferenceHeight;
    const Real ink = half < 0.25 ? 2 * half : half < 0.5 ? 2 - 0.75 / (2 * half) : 2 * half + 0.25;
    const Real half_pixels = 0.5 * std::max<Real>(ink, 1);
    Color color = style.color;
    color.a *= static_cast<float>(std::min<Real>(1, ink));
    std::vector<P3d> p;
    std::vector<Real> r;
    p.reserve(points.size() + 1);
    for (const P3d& q : points) {
      if (!Finite(q)) continue;
      const P3d moved = TowardEye(q, style.offset);
      const Real radius = PixelsToWorld(half_pixels, moved);
      if (!(radius > 0) || !std::isfinite(radius)) continue;  // behind the eye
      p.push_back(moved);
      r.push_back(radius);
    }
    if (closed && p.size() > 2) {
      p.push_back(p.front());
      r.push_back(r.front());
    }
    if (p.empty()) return;
    ++stats_.lines;
    // merge, not union, for translucent lines, so that the joints are not seen twice; but merge
    // tests every part for every ray, so thin lines, faint only for their width, use union.
    out_ << (style.color.a < 1 ? "merge{\n" : "union{\n");
    // Ends compared as written: points that differ only beyond the digits written would make a
    // cone of length 0, which POV-Ray refuses.
    std::string here = At(p[0]);
    for (std::size_t i = 0; i < p.size(); ++i) {
      out_ << "sphere{" << here << "," << N(r[i]) << "}";
      if (i + 1 < p.size()) {
        std::string next = At(p[i + 1]);
        if (next != here) out_ << "cone{" << here << "," << N(r[i]) << "," << next << "," << N(r[i + 1]) << "}";
        here = std::move(next);
      }
      out_ << "\n";
    }
    out_ << Texture(color, "OgUnlit") << " no_shadow}\n";
  }

  void Add(const Polyline& line) { AddChain(line.points, line.closed, line.style); }

  Real PixelRadius(const CircleArc& arc) const {
    const P3d c = frame_.view.ToPixel(P3d(arc.center), width_, height_);
    Real best = 0;
    for (const V3d& d : {V3d(arc.radius, 0, 0), V3d(0, arc.radius, 0)}) {
      const P3d q = frame_.view.ToPixel(P3d(arc.center) + d, width_, height_);
      if (Finite(q) && Finite(c)) best = std::max(best, std::hypot(q.x - c.x, q.y - c.y));
    }
    return best;
  }

  void Add(const CircleArc& arc) {
    if (!Visible(arc.style.color) || !(arc.radius > 0) || !std::isfinite(arc.radius)) return;
    const Real sweep = arc.IsFullCircle() ? 2 * PI : arc.sweep;
    std::vector<P3d> points = frontend::ArcPoints(arc, frontend::ArcSegmentCount(sweep, PixelRadius(arc)));
    if (!arc.filled) {
      AddChain(points, false, arc.style);
      return;
    }
    if (!arc.IsFullCircle()) points.push_back(P3d(arc.center));
    AddFilled({std::move(points)}, arc.style);
  }

  void Add(const FilledPolygon& polygon) { AddFilled(polygon.loops, polygon.style); }

  // Filled areas are unlit in the pictures too.
  void AddFilled(const std::vector<std::vector<P3d>>& loops, const Style& style) {
    if (!Visible(style.color)) return;
    std::vector<P3d> corners;
    tessellator_.Triangulate(loops, V3d(0, 0, 0), corners);
    Mesh mesh;
    mesh.vertices = std::move(corners);
    for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) mesh.indices.push_back(i);
    AddMesh2(mesh, Texture(style.color, "OgUnlit"), " no_shadow");
  }

  void Add(const Text&) { ++stats_.left_out; }
  void Add(const PixelImage&) { ++stats_.left_out; }

  const Frame& frame_;
  int width_, height_;
  std::ostream& out_;
  PovStats stats_;
  P3d center_;
  Real radius_ = 1;
  std::unordered_map<std::string, std::string> declared_;
  frontend::PolygonTessellator tessellator_;
};

}  // namespace

PovStats WritePovScene(const Frame& frame, int width, int height, std::ostream& out) {
  if (frame.view.Is2d()) throw Error("POV-Ray export needs a 3D frame, and this one is 2D: nothing was written");
  return Writer(frame, width, height, out).Write();
}

}  // namespace og::povray
