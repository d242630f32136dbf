// The visibility computation of HiddenLines: occluding triangles, contours and the edges to draw
// in image space, a uniform grid over the image, and for every edge its cuts and the
// invisibility of each piece.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "hidden_lines_internal.h"
#include "og/core/error.h"
#include "og/geo3d/param_surface.h"

namespace og {

namespace {

struct Triangle {
  ImagePoint a, b, c;
  Real qa = 0, qb = 0, qc = 0;  // the plane q = qa x + qb y + qc
  Real x1 = 0, x2 = 0, y1 = 0, y2 = 0, qmax = 0;
  Real inv_area = 0;            // 1 / (twice the signed area), for barycentric coordinates
  int object = 0;
  std::uint32_t face = 0;       // polyhedra: the face; surfaces: the grid cell (i, j) as i·65536 + j
  P3d centroid;                 // in space (surfaces)
};

// A contour: where the invisibility of what lies behind can change.
struct Contour {
  ImagePoint a, b;
};

// An edge to draw: a segment in space with what it may not be hidden by.
struct Edge {
  P3d A, B;
  ImagePoint a, b;
  int line = 0;
  int object = -1;
  int face1 = -1, face2 = -1;       // polyhedra: its faces
  Real u0 = 0, v0 = 0, u1 = 0, v1 = 0;  // surfaces: the parameters of its ends
};

struct SurfaceGrid {
  Real u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  int n1 = 2, n2 = 2;
  bool closed_u = false, closed_v = false;
  std::vector<Real> diameter;  // of each cell in space: (n1 − 1) × (n2 − 1)
  Real Diameter(int i, int j) const { return diameter[static_cast<std::size_t>(i * (n2 - 1) + j)]; }
  int CellU(Real u) const { return std::clamp(static_cast<int>(std::floor((u - u1) / (u2 - u1) * (n1 - 1))), 0, n1 - 2); }
  int CellV(Real v) const { return std::clamp(static_cast<int>(std::floor((v - v1) / (v2 - v1) * (n2 - 1))), 0, n2 - 2); }
  bool Near(int i, int j, int ci, int cj) const {
    const int cu = n1 - 1, cv = n2 - 1;
    int di = std::abs(i - ci), dj = std::abs(j - cj);
    if (closed_u) di = std::min(di, cu - di);
    if (closed_v) dj = std::min(dj, cv - dj);
    return di <= 1 && dj <= 1;
  }
};

Real Cross2(Real ax, Real ay, Real bx, Real by) { return ax * by - ay * bx; }

class Scene {
 public:
  std::vector<Triangle> triangles;
  std::vector<Contour> contours;
  std::vector<Edge> edges;
  std::vector<SurfaceGrid> grids;  // by object (unused entries for other kinds)
  std::vector<bool> is_surface;

  void AddTriangle(const ImagePoint& a, const ImagePoint& b, const ImagePoint& c, int object, std::uint32_t face,
                   const P3d& centroid = P3d()) {
    const Real area = Cross2(b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y);
    const Real size = std::max({std::fabs(b.x - a.x), std::fabs(b.y - a.y), std::fabs(c.x - a.x), std::fabs(c.y - a.y)});
    if (!(std::fabs(area) > 1e-12 * size * size)) return;  // seen edge-on: it covers nothing
    Triangle t;
    t.a = a, t.b = area > 0 ? b : c, t.c = area > 0 ? c : b;  // counter-clockwise
    // The plane through the three image points: solve q = qa x + qb y + qc.
    t.qa = Cross2(b.q - a.q, b.y - a.y, c.q - a.q, c.y - a.y) / area;
    t.qb = Cross2(b.x - a.x, b.q - a.q, c.x - a.x, c.q - a.q) / area;
    t.qc = a.q - t.qa * a.x - t.qb * a.y;
    t.inv_area = 1 / std::fabs(area);
    t.x1 = std::min({a.x, b.x, c.x}), t.x2 = std::max({a.x, b.x, c.x});
    t.y1 = std::min({a.y, b.y, c.y}), t.y2 = std::max({a.y, b.y, c.y});
    t.qmax = std::max({a.q, b.q, c.q});
    t.object = object;
    t.face = face;
    t.centroid = centroid;
    triangles.push_back(t);
  }
};

// Whether (x, y) lies in the triangle (counter-clockwise). Each edge's function is computed with
// its ends in a fixed order, so the two triangles of a shared edge get exactly opposite values,
// and points on an edge belong to the triangle for which it is a left or top edge: a point on an
// inner edge of a face is covered once, never twice or not at all.
bool OnInside(const ImagePoint& p, const ImagePoint& q, Real x, Real y) {
  const bool swap = p.x > q.x || (p.x == q.x && p.y > q.y);
  const ImagePoint& a = swap ? q : p;
  const ImagePoint& b = swap ? p : q;
  Real e = Cross2(b.x - a.x, b.y - a.y, x - a.x, y - a.y);
  if (swap) e = -e;
  if (e != 0) return e > 0;
  const Real dx = q.x - p.x, dy = q.y - p.y;
  return dy < 0 || (dy == 0 && dx < 0);  // a left or a top edge (y up, counter-clockwise)
}

bool Inside(const Triangle& t, Real x, Real y) {
  return OnInside(t.a, t.b, x, y) && OnInside(t.b, t.c, x, y) && OnInside(t.c, t.a, x, y);
}

// Inside or on the border, with a relative margin (for piercing points).
bool Touches(const Triangle& t, Real x, Real y, Real margin) {
  const Real w0 = Cross2(t.b.x - x, t.b.y - y, t.c.x - x, t.c.y - y) * t.inv_area;
  const Real w1 = Cross2(t.c.x - x, t.c.y - y, t.a.x - x, t.a.y - y) * t.inv_area;
  const Real w2 = 1 - w0 - w1;
  return w0 >= -margin && w1 >= -margin && w2 >= -margin;
}

// A uniform grid over the image; cells hold the triangles and contours whose boxes meet them.
class Grid {
 public:
  Grid(Real x1, Real x2, Real y1, Real y2, std::size_t items) {
    const int n = std::clamp(static_cast<int>(std::sqrt(static_cast<Real>(items) / 2)), 1, 1024);
    const Real w = std::max(x2 - x1, 1e-12), h = std::max(y2 - y1, 1e-12);
    // Square cells.
    const Real cell = std::max(w, h) / n;
    nx_ = std::max(1, static_cast<int>(std::ceil(w / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil(h / cell)));
    x1_ = x1, y1_ = y1, cell_ = cell;
    tris_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    cons_.resize(tris_.size());
  }
  int CellX(Real x) const { return std::clamp(static_cast<int>(std::floor((x - x1_) / cell_)), 0, nx_ - 1); }
  std::size_t Cell(Real x, Real y) const {
    return static_cast<std::size_t>(CellY(y)) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(CellX(x));
  }
  int CellY(Real y) const { return std::clamp(static_cast<int>(std::floor((y - y1_) / cell_)), 0, ny_ - 1); }
  template <class F>
  void ForBox(Real x1, Real x2, Real y1, Real y2, F f) const {
    const Real m = 1e-9 * cell_;
    for (int j = CellY(y1 - m); j <= CellY(y2 + m); ++j)
      for (int i = CellX(x1 - m); i <= CellX(x2 + m); ++i) f(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i));
  }
  // The cells a segment passes through (column by column), with a small margin.
  template <class F>
  void ForSegment(const ImagePoint& a, const ImagePoint& b, F f) const {
    const Real m = 1e-9 * cell_;
    const int c0 = CellX(std::min(a.x, b.x) - m), c1 = CellX(std::max(a.x, b.x) + m);
    const Real dx = b.x - a.x;
    for (int i = c0; i <= c1; ++i) {
      Real ya = a.y, yb = b.y;
      if (c0 != c1 && std::fabs(dx) > 0) {
        const Real xl = std::max(std::min(a.x, b.x), x1_ + i * cell_), xr = std::min(std::max(a.x, b.x), x1_ + (i + 1) * cell_);
        ya = a.y + (b.y - a.y) * (xl - a.x) / dx;
        yb = a.y + (b.y - a.y) * (xr - a.x) / dx;
      }
      for (int j = CellY(std::min(ya, yb) - m); j <= CellY(std::max(ya, yb) + m); ++j)
        f(static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i));
    }
  }
  std::vector<std::vector<std::uint32_t>> tris_, cons_;

 private:
  int nx_ = 1, ny_ = 1;
  Real x1_ = 0, y1_ = 0, cell_ = 1;
};

// Whether p lies inside the closed polyhedron: the parity of the crossings of a ray in a direction
// no face of a usual model is parallel to.
bool InsideSolid(const HiddenLines::Object& o, const P3d& p) {
  const V3d dir(0.5773502691896257, 0.5773502691896258 * 1.0001, 0.5773502691896257 * 0.9998);
  int crossings = 0;
  for (const auto& t : o.triangles) {
    const P3d& a = o.vertices[t[0]];
    const P3d& b = o.vertices[t[1]];
    const P3d& c = o.vertices[t[2]];
    const V3d e1 = b - a, e2 = c - a, h = dir ^ e2;
    const Real det = e1 * h;
    if (std::fabs(det) < 1e-300) continue;
    const V3d w = p - a;
    const Real u = (w * h) / det;
    if (u < 0 || u > 1) continue;
    const V3d qv = w ^ e1;
    const Real v = (dir * qv) / det;
    if (v < 0 || u + v > 1) continue;
    if ((e2 * qv) / det > 0) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace

const std::vector<HiddenLines::Piece>& HiddenLines::Run(const Projector& projector, const Camera& camera) {
  pieces_.clear();
  lines_.clear();
  Scene scene;
  scene.grids.resize(objects_.size());
  auto project = [&](const P3d& p) {
    if (projector.perspective && !(projector.W(p) > 1e-9))
      throw Error("HiddenLines::Compute: an object reaches behind the eye of the perspective");
    return projector(p);
  };
  auto new_line = [&](const Object& o) {
    lines_.push_back({o.col, o.weight});
    return static_cast<int>(lines_.size() - 1);
  };
  auto add_chain = [&](const std::vector<P3d>& points, bool closed, int line, int object, bool contour,
                       const std::vector<P2d>* uv = nullptr) {
    const std::size_t n = points.size();
    const std::size_t count = closed ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t k1 = (k + 1) % n;
      Edge e;
      e.A = points[k], e.B = points[k1];
      if (e.A == e.B) continue;
      e.a = project(e.A), e.b = project(e.B);
      e.line = line;
      e.object = object;
      if (uv) e.u0 = (*uv)[k].x, e.v0 = (*uv)[k].y, e.u1 = (*uv)[k1].x, e.v1 = (*uv)[k1].y;
      scene.edges.push_back(e);
      if (contour) scene.contours.push_back({e.a, e.b});
    }
  };

  for (std::size_t oi = 0; oi < objects_.size(); ++oi) {
    const Object& o = objects_[oi];
    const int object = static_cast<int>(oi);
    if (o.kind == Object::LINE) {
      if (o.points.size() >= 2) add_chain(o.points, o.line_closed, new_line(o), -1, false);
      continue;
    }
    if (o.kind == Object::SURFACE) {
      ParamSurface& s = *o.surface;
      SurfaceGrid& g = scene.grids[oi];
      g.u1 = s.u1, g.u2 = s.u2, g.v1 = s.v1, g.v2 = s.v2, g.n1 = o.n1, g.n2 = o.n2;
      std::vector<ImagePoint> image(static_cast<std::size_t>(o.n1) * static_cast<std::size_t>(o.n2));
      std::vector<P3d> space(image.size());
      Real scale = 0;
      for (int i = 0; i < o.n1; ++i)
        for (int j = 0; j < o.n2; ++j) {
          const Real u = s.u1 + (s.u2 - s.u1) * i / (o.n1 - 1), v = s.v1 + (s.v2 - s.v1) * j / (o.n2 - 1);
          const P3d p = s.Point(u, v);
          if (!std::isfinite(p.x + p.y + p.z)) throw Error("HiddenLines::Add: a surface point is not finite");
          space[static_cast<std::size_t>(i * o.n2 + j)] = p;
          image[static_cast<std::size_t>(i * o.n2 + j)] = project(p);
          scale = std::max(scale, p.ToVector().Length());
        }
      // A direction is closed when its first and last parameter lines coincide.
      auto seam = [&](bool along_u) {
        const int m = along_u ? o.n2 : o.n1;
        for (int k = 0; k < m; ++k) {
          const std::size_t first = along_u ? static_cast<std::size_t>(k) : static_cast<std::size_t>(k * o.n2);
          const std::size_t last = along_u ? static_cast<std::size_t>((o.n1 - 1) * o.n2 + k) : static_cast<std::size_t>(k * o.n2 + o.n2 - 1);
          if (space[first].Distance(space[last]) > 1e-9 * (1 + scale)) return false;
        }
        return true;
      };
      g.closed_u = seam(true);
      g.closed_v = seam(false);
      scene.is_surface.resize(objects_.size(), false);
      scene.is_surface[oi] = true;
      // Closed: every border is a seam or collapses to a point (a pole). Then, as for solids, only
      // the triangles turned toward the eye hide — those turned like the nearest one.
      auto collapsed = [&](bool fixed_u, int k) {
        const int m = fixed_u ? o.n2 : o.n1;
        const P3d& first = space[static_cast<std::size_t>(fixed_u ? k * o.n2 : k)];
        for (int t = 1; t < m; ++t)
          if (space[static_cast<std::size_t>(fixed_u ? k * o.n2 + t : t * o.n2 + k)].Distance(first) > 1e-9 * (1 + scale)) return false;
        return true;
      };
      const bool closed = (g.closed_u || (collapsed(true, 0) && collapsed(true, o.n1 - 1))) &&
                          (g.closed_v || (collapsed(false, 0) && collapsed(false, o.n2 - 1)));
      const auto at = [&](int a, int b) { return image[static_cast<std::size_t>(a * o.n2 + b)]; };
      const auto sp = [&](int a, int b) { return space[static_cast<std::size_t>(a * o.n2 + b)]; };
      auto orientation = [&](const ImagePoint& a, const ImagePoint& b, const ImagePoint& c) {
        return Cross2(b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y);
      };
      int front = 0;  // 0: both sides hide
      if (closed) {
        Real nearest = -1e300;
        for (int i = 0; i + 1 < o.n1; ++i)
          for (int j = 0; j + 1 < o.n2; ++j) {
            const Real area = orientation(at(i, j), at(i + 1, j), at(i + 1, j + 1));
            const Real q = (at(i, j).q + at(i + 1, j).q + at(i + 1, j + 1).q) / 3;
            if (area != 0 && q > nearest) nearest = q, front = area > 0 ? 1 : -1;
          }
      }
      g.diameter.assign(static_cast<std::size_t>((o.n1 - 1) * (o.n2 - 1)), 0);
      for (int i = 0; i + 1 < o.n1; ++i)
        for (int j = 0; j + 1 < o.n2; ++j) {
          const auto cell = static_cast<std::uint32_t>(i * 65536 + j);
          g.diameter[static_cast<std::size_t>(i * (o.n2 - 1) + j)] =
              std::max(sp(i, j).Distance(sp(i + 1, j + 1)), sp(i + 1, j).Distance(sp(i, j + 1)));
          const int corners[2][3][2] = {{{i, j}, {i + 1, j}, {i + 1, j + 1}}, {{i, j}, {i + 1, j + 1}, {i, j + 1}}};
          for (const auto& c : corners) {
            const ImagePoint a = at(c[0][0], c[0][1]), b = at(c[1][0], c[1][1]), d = at(c[2][0], c[2][1]);
            if (front != 0 && orientation(a, b, d) * front <= 0) continue;  // turned away
            const P3d centroid((sp(c[0][0], c[0][1]).ToVector() + sp(c[1][0], c[1][1]).ToVector() + sp(c[2][0], c[2][1]).ToVector()) / 3);
            scene.AddTriangle(a, b, d, object, cell, centroid);
          }
        }
      // The silhouette for the view. On the surface it is a set of closed curves (its cusps are
      // cusps of the image only), but the grid search ends chains at seams and poles: ends that
      // are close in space are joined, the joining segment taking the parameters of one end.
      Real cell = 0;
      for (Real dm : g.diameter) cell = std::max(cell, dm);
      struct SilhouetteChain {
        std::vector<P3d> points;
        std::vector<P2d> uv;
        bool closed = false;
      };
      std::vector<SilhouetteChain> chains;
      for (const auto& c : s.ContourParameters(camera)) {
        SilhouetteChain chain;
        for (const P2d& uv : c) {
          const P3d p = s.Point(uv.x, uv.y);
          if (!chain.points.empty() && chain.points.back().Distance(p) <= 1e-12 * (1 + scale)) continue;
          chain.points.push_back(p);
          chain.uv.push_back(uv);
        }
        if (chain.points.size() >= 2) chains.push_back(std::move(chain));
      }
      for (bool joined = true; joined;) {
        joined = false;
        Real best = 3 * cell;
        std::size_t bi = 0, bj = 0;
        bool bi_front = false, bj_front = false;
        for (std::size_t i = 0; i < chains.size(); ++i) {
          if (chains[i].closed) continue;
          for (std::size_t j = i; j < chains.size(); ++j) {
            if (chains[j].closed) continue;
            for (bool fi : {false, true})
              for (bool fj : {false, true}) {
                if (i == j && fi == fj) continue;
                const P3d& a = fi ? chains[i].points.front() : chains[i].points.back();
                const P3d& b = fj ? chains[j].points.front() : chains[j].points.back();
                if (a.Distance(b) < best) best = a.Distance(b), bi = i, bj = j, bi_front = fi, bj_front = fj;
              }
          }
        }
        if (best >= 3 * cell) break;
        joined = true;
        if (bi == bj) {
          chains[bi].closed = true;  // its ends meet
          continue;
        }
        SilhouetteChain& a = chains[bi];
        SilhouetteChain b = std::move(chains[bj]);
        chains.erase(chains.begin() + static_cast<std::ptrdiff_t>(bj));
        if (bi_front) std::reverse(a.points.begin(), a.points.end()), std::reverse(a.uv.begin(), a.uv.end());
        if (!bj_front) std::reverse(b.points.begin(), b.points.end()), std::reverse(b.uv.begin(), b.uv.end());
        // a now ends where b starts; the joining segment carries a's last parameters (b's first
        // point comes twice, the empty segment between the copies is skipped).
        a.points.push_back(b.points.front());
        a.uv.push_back(a.uv.back());
        a.points.insert(a.points.end(), b.points.begin(), b.points.end());
        a.uv.insert(a.uv.end(), b.uv.begin(), b.uv.end());
      }
      const int line = new_line(o);
      for (auto& chain : chains) {
        if (chain.closed && chain.points.size() > 2) {
          // The closing segment takes the parameters of its start (it may cross a seam).
          chain.points.push_back(chain.points.front());
          chain.uv.push_back(chain.uv.back());
        }
        add_chain(chain.points, false, line, object, true, &chain.uv);
      }
      if (o.border) {
        const int m = 4 * std::max(o.n1, o.n2);
        auto border = [&](bool fixed_u, Real value) {
          std::vector<P3d> points;
          std::vector<P2d> uv;
          for (int k = 0; k <= m; ++k) {
            const Real t = static_cast<Real>(k) / m;
            const Real u = fixed_u ? value : s.u1 + (s.u2 - s.u1) * t, v = fixed_u ? s.v1 + (s.v2 - s.v1) * t : value;
            points.push_back(s.Point(u, v));
            uv.emplace_back(u, v);
          }
          add_chain(points, false, line, object, true, &uv);
        };
        if (!g.closed_u) border(true, s.u1), border(true, s.u2);
        if (!g.closed_v) border(false, s.v1), border(false, s.v2);
      }
      continue;
    }
    // Polyhedra and polygons: the facing of every face in this view, the occluding triangles
    // (front faces only for closed solids: a back face never hides alone), the edges to draw.
    std::vector<ImagePoint> image(o.vertices.size());
    for (std::size_t k = 0; k < o.vertices.size(); ++k) image[k] = project(o.vertices[k]);
    std::vector<int> facing(o.faces.size());
    for (std::size_t f = 0; f < o.faces.size(); ++f) {
      Real area = 0;
      const auto& face = o.faces[f];
      for (std::size_t k = 0; k < face.size(); ++k) {
        const ImagePoint& a = image[face[k]];
        const ImagePoint& b = image[face[(k + 1) % face.size()]];
        area += Cross2(a.x, a.y, b.x, b.y);
      }
      facing[f] = area > 0 ? 1 : area < 0 ? -1 : 0;
    }
    for (std::size_t t = 0; t < o.triangles.size(); ++t) {
      const std::uint32_t f = o.triangle_face[t];
      if (o.closed && facing[f] <= 0) continue;
      const auto& tri = o.triangles[t];
      scene.AddTriangle(image[tri[0]], image[tri[1]], image[tri[2]], object, f);
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edge_faces;
    for (std::size_t f = 0; f < o.faces.size(); ++f) {
      const auto& face = o.faces[f];
      for (std::size_t k = 0; k < face.size(); ++k) {
        const std::uint32_t a = face[k], b = face[(k + 1) % face.size()];
        edge_faces[{std::min(a, b), std::max(a, b)}].push_back(static_cast<std::uint32_t>(f));
      }
    }
    const int line = new_line(o);
    for (const auto& [key, faces] : edge_faces) {
      bool contour = faces.size() != 2, draw = contour;
      if (faces.size() == 2) {
        contour = facing[faces[0]] != facing[faces[1]];
        draw = contour || o.normals[faces[0]] * o.normals[faces[1]] < o.cos_crease;
      }
      if (!draw) continue;
      Edge e;
      e.A = o.vertices[key.first], e.B = o.vertices[key.second];
      e.a = image[key.first], e.b = image[key.second];
      e.line = line;
      e.object = object;
      e.face1 = static_cast<int>(faces[0]);
      e.face2 = faces.size() > 1 ? static_cast<int>(faces[1]) : -1;
      scene.edges.push_back(e);
      if (contour) scene.contours.push_back({e.a, e.b});
    }
  }
  scene.is_surface.resize(objects_.size(), false);
  segment_count_ = scene.edges.size();
  occluder_count_ = scene.triangles.size();
  if (scene.edges.empty()) {
    computed_ = true;
    return pieces_;
  }

  // The grid over everything's image.
  Real x1 = 1e300, x2 = -1e300, y1 = 1e300, y2 = -1e300, qscale = 0;
  auto extend = [&](const ImagePoint& p) {
    x1 = std::min(x1, p.x), x2 = std::max(x2, p.x), y1 = std::min(y1, p.y), y2 = std::max(y2, p.y);
    qscale = std::max(qscale, std::fabs(p.q));
  };
  for (const Edge& e : scene.edges) extend(e.a), extend(e.b);
  for (const Triangle& t : scene.triangles) extend(t.a), extend(t.b), extend(t.c);
  Grid grid(x1, x2, y1, y2, std::max(scene.triangles.size(), scene.edges.size()));
  for (std::size_t k = 0; k < scene.triangles.size(); ++k) {
    const Triangle& t = scene.triangles[k];
    grid.ForBox(t.x1, t.x2, t.y1, t.y2, [&](std::size_t c) { grid.tris_[c].push_back(static_cast<std::uint32_t>(k)); });
  }
  for (std::size_t k = 0; k < scene.contours.size(); ++k) {
    const Contour& c = scene.contours[k];
    grid.ForBox(std::min(c.a.x, c.b.x), std::max(c.a.x, c.b.x), std::min(c.a.y, c.b.y), std::max(c.a.y, c.b.y),
                [&](std::size_t cell) { grid.cons_[cell].push_back(static_cast<std::uint32_t>(k)); });
  }

  // Tolerances: in the image relative to its extent, in nearness relative to its scale.
  const Real eps_s = 1e-9;
  const Real eps_q = 1e-9 * std::max(qscale, 1e-300);
  const Real margin = 1e-9;
  std::vector<std::uint32_t> tri_stamp(scene.triangles.size(), 0), con_stamp(scene.contours.size(), 0);
  std::uint32_t stamp = 0;
  std::vector<std::uint32_t> candidate_tris, candidate_cons;
  std::vector<Real> cuts;

  for (const Edge& e : scene.edges) {
    ++stamp;
    candidate_tris.clear();
    candidate_cons.clear();
    grid.ForSegment(e.a, e.b, [&](std::size_t c) {
      for (std::uint32_t t : grid.tris_[c])
        if (tri_stamp[t] != stamp) tri_stamp[t] = stamp, candidate_tris.push_back(t);
      for (std::uint32_t k : grid.cons_[c])
        if (con_stamp[k] != stamp) con_stamp[k] = stamp, candidate_cons.push_back(k);
    });
    const Real dx = e.b.x - e.a.x, dy = e.b.y - e.a.y, dq = e.b.q - e.a.q;
    cuts.assign({0.0, 1.0});
    // Where a contour in front crosses the edge's image.
    for (std::uint32_t k : candidate_cons) {
      const Contour& c = scene.contours[k];
      const Real ex = c.b.x - c.a.x, ey = c.b.y - c.a.y;
      const Real denom = Cross2(dx, dy, ex, ey);
      if (!(std::fabs(denom) > 1e-14 * (std::hypot(dx, dy) * std::hypot(ex, ey)))) continue;
      const Real wx = c.a.x - e.a.x, wy = c.a.y - e.a.y;
      const Real s = Cross2(wx, wy, ex, ey) / denom, r = Cross2(wx, wy, dx, dy) / denom;
      if (!(s > eps_s && s < 1 - eps_s && r >= -eps_s && r <= 1 + eps_s)) continue;
      const Real qc = c.a.q + r * (c.b.q - c.a.q), qe = e.a.q + s * dq;
      if (qc > qe + eps_q) cuts.push_back(s);
    }
    // Where the edge pierces a triangle of another object.
    for (std::uint32_t k : candidate_tris) {
      const Triangle& t = scene.triangles[k];
      if (t.object == e.object) continue;
      const Real f0 = e.a.q - (t.qa * e.a.x + t.qb * e.a.y + t.qc), f1 = e.b.q - (t.qa * e.b.x + t.qb * e.b.y + t.qc);
      if (!(f0 * f1 < 0)) continue;
      const Real s = f0 / (f0 - f1);
      if (s > eps_s && s < 1 - eps_s && Touches(t, e.a.x + s * dx, e.a.y + s * dy, margin)) cuts.push_back(s);
    }
    std::sort(cuts.begin(), cuts.end());
    // Cuts closer than the tolerance are one.
    std::size_t kept = 1;
    for (std::size_t k = 1; k < cuts.size(); ++k)
      if (cuts[k] - cuts[kept - 1] > eps_s) cuts[kept++] = cuts[k];
    cuts.resize(kept);
    cuts.back() = 1;
    if (cuts.size() < 2) cuts.push_back(1), cuts[0] = 0;
    const bool surface_edge = e.object >= 0 && scene.is_surface[static_cast<std::size_t>(e.object)];
    const SurfaceGrid* g = surface_edge ? &scene.grids[static_cast<std::size_t>(e.object)] : nullptr;
    const Real wa = projector.W(e.A), wb = projector.W(e.B);
    auto point_at = [&](Real s) {
      if (s <= 0) return e.A;
      if (s >= 1) return e.B;
      return e.A + projector.SpaceParameter(s, wa, wb) * (e.B - e.A);
    };
    // The invisibility at the middle of every interval; runs of equal invisibility become one
    // piece. For the union, intervals inside another closed polyhedron are left out.
    const bool test_union = union_ && e.object >= 0 && objects_[static_cast<std::size_t>(e.object)].kind == Object::POLYHEDRON;
    auto inside_other = [&](const P3d& p) {
      for (std::size_t k = 0; k < objects_.size(); ++k) {
        const Object& other = objects_[k];
        if (static_cast<int>(k) != e.object && other.kind == Object::POLYHEDRON && other.closed && InsideSolid(other, p)) return true;
      }
      return false;
    };
    Real run_start = 0;
    int run_invisibility = -1;
    bool run_inside = false;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const Real s = 0.5 * (cuts[k] + cuts[k + 1]);
      const Real x = e.a.x + s * dx, y = e.a.y + s * dy, q = e.a.q + s * dq;
      int ci = 0, cj = 0;
      P3d m;
      Real reach = 0;  // same-surface triangles this close in space cannot hide the point
      if (g) {
        ci = g->CellU(e.u0 + s * (e.u1 - e.u0));
        cj = g->CellV(e.v0 + s * (e.v1 - e.v0));
        m = point_at(s);
        reach = 2 * g->Diameter(ci, cj);
      }
      int invisibility = 0;
      for (std::uint32_t i : grid.tris_[grid.Cell(x, y)]) {
        const Triangle& t = scene.triangles[i];
        if (t.qmax + eps_q <= q) continue;  // wholly behind the point
        if (x < t.x1 || x > t.x2 || y < t.y1 || y > t.y2) continue;
        if (t.object == e.object) {
          if (static_cast<int>(t.face) == e.face1 || static_cast<int>(t.face) == e.face2) continue;
          if (g && (g->Near(static_cast<int>(t.face >> 16), static_cast<int>(t.face & 0xffff), ci, cj) ||
                    t.centroid.Distance(m) < reach))
            continue;
        }
        if (!(t.qa * x + t.qb * y + t.qc > q + eps_q)) continue;
        if (Inside(t, x, y)) ++invisibility;
      }
      const bool inside = test_union && inside_other(point_at(s));
      if (invisibility != run_invisibility || inside != run_inside) {
        if (run_invisibility >= 0 && !run_inside) pieces_.push_back({e.line, point_at(run_start), point_at(cuts[k]), run_invisibility});
        run_start = cuts[k];
        run_invisibility = invisibility;
        run_inside = inside;
      }
    }
    if (!run_inside) pieces_.push_back({e.line, point_at(run_start), e.B, run_invisibility});
  }
  computed_ = true;
  return pieces_;
}

}  // namespace og
