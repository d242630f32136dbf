// The CGAL side of making solids (the other CGAL translation unit is mesh_boolean.cpp): meshes to
// and from CGAL's, the crossing test, valid solids from polygons, motions, CGAL's checks, and the
// triangulation of cut faces.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <list>
#include <mutex>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "cgal_types.h"
#include "mesh_kernel.h"
#include "mesh_topology.h"
#include "og/core/error.h"

namespace og::solids_detail {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

constexpr const char* kPart = "f:og_part";

// Meshes with at least this many faces are scanned on two threads by the crossing test of a
// Boolean's result (a thread costs tens of microseconds, the scan of 100k faces milliseconds).
constexpr std::size_t kTwoThreadFaces = 100000;

std::string Format(const P3d& p) {
  std::ostringstream s;
  s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

template <class Point>
P3d ToP3d(const Point& p) {
  return P3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// A double within a few units in the last place of an exact number: the middle of its interval,
// which exact evaluation narrows first only when the interval is wide (a long chain of steps).
Real Rounded(const ExactKernel::FT& x) {
  const auto& i = x.approx();
  if (i.inf() == i.sup()) return i.inf();
  if (!(i.sup() - i.inf() <= 1e-14 * std::max(std::fabs(i.inf()), std::fabs(i.sup())))) x.exact();
  const auto& j = x.approx();
  return j.inf() == j.sup() ? j.inf() : 0.5 * (j.inf() + j.sup());
}

P3d ToP3d(const ExactKernel::Point_3& p) { return P3d(Rounded(p.x()), Rounded(p.y()), Rounded(p.z())); }

template <class Mesh>
Mesh ToMesh(const TriangleMesh& m) {
  Mesh mesh;
  mesh.reserve(static_cast<typename Mesh::size_type>(m.vertices.size()), static_cast<typename Mesh::size_type>(3 * m.triangles.size() / 2),
               static_cast<typename Mesh::size_type>(m.triangles.size()));
  using Point = typename Mesh::Point;
  for (const P3d& p : m.vertices) mesh.add_vertex(Point(p.x, p.y, p.z));
  for (const auto& t : m.triangles)
    if (mesh.add_face(typename Mesh::Vertex_index(t[0]), typename Mesh::Vertex_index(t[1]), typename Mesh::Vertex_index(t[2])) ==
        Mesh::null_face())
      throw Error("Solid: a triangle cannot join the surface (it is not a 2-manifold)");
  return mesh;
}

// Whether two triangles meet other than in what they share: a common edge (then only when they
// overlap, folded onto each other) or a common corner (then only when an edge of one passes
// through the other). Sharing is by position, so pieces that touch at duplicated vertices do not
// count as crossing there; otherwise this is CGAL's self-intersection test.
// Each corner of either triangle is matched once at most: where a triangle has two corners in one
// point (a degenerate face) they would both match one corner of the other, and the shared corners
// would not be distinct (AddressSanitizer found the read past `a` this made on menger_sponge).
template <class K>
bool Cross(const typename K::Point_3 (&a)[3], const typename K::Point_3 (&b)[3]) {
  int sa[3], sb[3], shared = 0;
  bool matched[3] = {false, false, false};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!matched[j] && a[i] == b[j]) {
        sa[shared] = i;
        sb[shared] = j;
        ++shared;
        matched[j] = true;
        break;
      }
  if (shared >= 3) return true;  // the same triangle twice
  typename K::Triangle_3 ta(a[0], a[1], a[2]), tb(b[0], b[1], b[2]);
  if (shared == 2) {
    const auto& p = a[3 - sa[0] - sa[1]];
    const auto& q = b[3 - sb[0] - sb[1]];
    return CGAL::coplanar(a[sa[0]], a[sa[1]], p, q) && CGAL::coplanar_orientation(a[sa[0]], a[sa[1]], p, q) == CGAL::POSITIVE;
  }
  if (shared == 1) {
    const typename K::Segment_3 opposite_a(a[(sa[0] + 1) % 3], a[(sa[0] + 2) % 3]), opposite_b(b[(sb[0] + 1) % 3], b[(sb[0] + 2) % 3]);
    return CGAL::do_intersect(ta, opposite_b) || CGAL::do_intersect(tb, opposite_a);
  }
  return CGAL::do_intersect(ta, tb);
}

struct StopSearch {};

// The faces of `some` (few, near the intersection curve) against every face of the mesh, through a
// uniform grid of cells about the size of their boxes: each face of the mesh costs its box and a
// few look-ups, where sorting all boxes (CGAL's box intersection) costs most of the check. Calls
// test(s, g) for s among `some`, g any face whose box meets the box of s. False when the boxes
// of `some` are too uneven for a grid (some would cover very many cells): the caller sorts then.
// With `two_threads` the faces of the mesh are scanned in two halves at once (test must allow it).
template <class Mesh, class Box, class Test>
bool GridPairs(const Mesh& mesh, const std::vector<Box>& some, Test test, bool two_threads) {
  if (some.empty()) return true;
  CGAL::Bbox_3 all_some;
  double extent = 0;
  for (const Box& b : some) {
    all_some += b.bbox();
    extent += std::max({b.max_coord(0) - b.min_coord(0), b.max_coord(1) - b.min_coord(1), b.max_coord(2) - b.min_coord(2)});
  }
  const double cell = 2 * extent / static_cast<double>(some.size());
  if (!(cell > 0)) return false;
  const double origin[3] = {all_some.xmin(), all_some.ymin(), all_some.zmin()};
  auto index = [&](double x, int d) { return static_cast<std::int64_t>(std::floor((x - origin[d]) / cell)); };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return static_cast<std::uint64_t>(i) | (static_cast<std::uint64_t>(j) << 21) | (static_cast<std::uint64_t>(k) << 42);
  };
  for (int d = 0; d < 3; ++d)
    if (index(all_some.max(d), d) >= (1 << 21)) return false;  // a grid too fine to number
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  cells.reserve(4 * some.size());
  std::size_t entries = 0;
  for (std::size_t s = 0; s < some.size(); ++s) {
    const Box& b = some[s];
    const std::int64_t lo[3] = {index(b.min_coord(0), 0), index(b.min_coord(1), 1), index(b.min_coord(2), 2)};
    const std::int64_t hi[3] = {index(b.max_coord(0), 0), index(b.max_coord(1), 1), index(b.max_coord(2), 2)};
    entries += static_cast<std::size_t>((hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1));
    if (entries > 64 * some.size() + 4096) return false;
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t k = lo[2]; k <= hi[2]; ++k) cells[key(i, j, k)].push_back(static_cast<std::uint32_t>(s));
  }
  std::int64_t last[3];
  for (int d = 0; d < 3; ++d) last[d] = index(all_some.max(d), d);
  // The faces numbered from `begin` to `end`.
  auto scan = [&](std::size_t begin, std::size_t end) {
    std::vector<std::uint32_t> met;
    for (std::size_t n = begin; n < end; ++n) {
      const typename Mesh::Face_index g(static_cast<typename Mesh::size_type>(n));
      if (mesh.is_removed(g)) continue;
      CGAL::Bbox_3 box;
      for (const auto v : vertices_around_face(mesh.halfedge(g), mesh)) box += mesh.point(v).bbox();
      if (!CGAL::do_overlap(box, all_some)) continue;
      met.clear();
      std::int64_t lo[3], hi[3], range = 1;
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::max<std::int64_t>(0, index(box.min(d), d));
        hi[d] = std::min(last[d], index(box.max(d), d));
        range *= hi[d] - lo[d] + 1;
      }
      if (range > static_cast<std::int64_t>(some.size())) {
        // A face far larger than the cells: fewer tests against every box of `some`.
        for (std::size_t s = 0; s < some.size(); ++s)
          if (CGAL::do_overlap(box, some[s].bbox())) test(some[s], Box(box, g));
        continue;
      }
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
        for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
          for (std::int64_t k = lo[2]; k <= hi[2]; ++k) {
            const auto it = cells.find(key(i, j, k));
            if (it == cells.end()) continue;
            for (const std::uint32_t s : it->second)
              if (CGAL::do_overlap(box, some[s].bbox())) met.push_back(s);
          }
      std::sort(met.begin(), met.end());
      met.erase(std::unique(met.begin(), met.end()), met.end());
      for (const std::uint32_t s : met) test(some[s], Box(box, g));
    }
  };
  const std::size_t n = mesh.num_faces();
  if (!two_threads) {
    scan(0, n);
    return true;
  }
  auto second = std::async(std::launch::async, scan, n / 2, n);
  try {
    scan(0, n / 2);
  } catch (...) {
    second.wait();
    throw;
  }
  second.get();
  return true;
}

// Calls found(f, g) for every pair of crossing faces, f among `faces` (all when null); stops when
// it returns true. With `two_threads`, found may be called from two threads at once.
template <class Mesh, class Found>
void ForEachCrossing(const Mesh& mesh, const std::vector<typename Mesh::Face_index>* faces, Found found, bool two_threads = false) {
  using K = typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel;
  using Face = typename Mesh::Face_index;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, Face>;
  auto box_of = [&](Face f) {
    CGAL::Bbox_3 b;
    for (const auto v : vertices_around_face(mesh.halfedge(f), mesh)) b += mesh.point(v).bbox();
    return Box(b, f);
  };
  auto test = [&](const Box& x, const Box& y) {
    if (x.info() == y.info()) return;
    typename K::Point_3 a[3], b[3];
    int k = 0;
    for (const auto v : vertices_around_face(mesh.halfedge(x.info()), mesh)) a[k++] = mesh.point(v);
    k = 0;
    for (const auto v : vertices_around_face(mesh.halfedge(y.info()), mesh)) b[k++] = mesh.point(v);
    if (Cross<K>(a, b) && found(x.info(), y.info())) throw StopSearch();
  };
  try {
    std::vector<Box> some;
    if (faces) {
      some.reserve(faces->size());
      for (const Face f : *faces) some.push_back(box_of(f));
      if (GridPairs(mesh, some, test, two_threads)) return;
    }
    std::vector<Box> all;
    all.reserve(mesh.number_of_faces());
    for (const Face f : mesh.faces()) all.push_back(box_of(f));
    if (faces) CGAL::box_intersection_d(some.begin(), some.end(), all.begin(), all.end(), test);
    else CGAL::box_self_intersection_d(all.begin(), all.end(), test);
  } catch (const StopSearch&) {
  }
}

}  // namespace

FastMesh ToFastMesh(const TriangleMesh& mesh) { return ToMesh<FastMesh>(mesh); }
ExactMesh ToExactMesh(const TriangleMesh& mesh) { return ToMesh<ExactMesh>(mesh); }

ExactMesh ToExactMesh(const FastMesh& mesh) {
  // Index by index (CGAL's copy_face_graph renumbers), so vertex i stays vertex i.
  ExactMesh out;
  out.reserve(mesh.number_of_vertices(), mesh.number_of_edges(), mesh.number_of_faces());
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.add_vertex(ExactKernel::Point_3(p.x(), p.y(), p.z()));
  }
  for (const auto f : mesh.faces()) {
    ExactMesh::Vertex_index t[3];
    int k = 0;
    for (const auto v : vertices_around_face(mesh.halfedge(f), mesh)) t[k++] = ExactMesh::Vertex_index(v.idx());
    out.add_face(t[0], t[1], t[2]);
  }
  return out;
}

template <class Mesh>
void FromMesh(const Mesh& mesh, TriangleMesh& out, std::vector<std::uint16_t>* parts) {
  out.vertices.resize(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) out.vertices[v.idx()] = ToP3d(mesh.point(v));
  out.triangles.resize(mesh.number_of_faces());
  const auto part = mesh.template property_map<typename Mesh::Face_index, std::uint16_t>(kPart);
  if (parts) parts->assign(mesh.number_of_faces(), 0);
  for (const auto f : mesh.faces()) {
    int k = 0;
    for (const auto v : vertices_around_face(mesh.halfedge(f), mesh)) out.triangles[f.idx()][static_cast<std::size_t>(k++)] = v.idx();
    if (parts && part.second) (*parts)[f.idx()] = part.first[f];
  }
}
template void FromMesh<FastMesh>(const FastMesh&, TriangleMesh&, std::vector<std::uint16_t>*);
template void FromMesh<ExactMesh>(const ExactMesh&, TriangleMesh&, std::vector<std::uint16_t>*);

template <class Mesh>
bool FindCrossing(const Mesh& mesh, const std::vector<typename Mesh::Face_index>* faces, std::string* which) {
  bool crossing = false;
  std::mutex first;
  // The faces near a Boolean's new points against a large result: the scan of the result's faces
  // (most of the check) in two halves at once.
  const bool two_threads = std::is_same_v<Mesh, FastMesh> && faces && mesh.number_of_faces() >= kTwoThreadFaces;
  ForEachCrossing(
      mesh, faces,
      [&](typename Mesh::Face_index f, typename Mesh::Face_index g) {
        const std::lock_guard<std::mutex> lock(first);
        if (!crossing && which) *which = "triangles " + std::to_string(f.idx() + 1) + " and " + std::to_string(g.idx() + 1) + " cross";
        crossing = true;
        return true;
      },
      two_threads);
  return crossing;
}
template bool FindCrossing<FastMesh>(const FastMesh&, const std::vector<FastMesh::Face_index>*, std::string*);
template bool FindCrossing<ExactMesh>(const ExactMesh&, const std::vector<ExactMesh::Face_index>*, std::string*);

bool HasExactCoordinates(const SolidData& solid) { return (solid.kernel && solid.kernel->exact) || solid.source; }

KernelMesh KernelCopy(const SolidData& solid, bool exact, const std::vector<std::uint16_t>* parts) {
  KernelMesh out;
  if (solid.source) {
    // The source's exact coordinates, moved exactly.
    KernelMesh source = KernelCopy(*solid.source, true);
    ExactMesh& mesh = *source.exact;
    for (const Affine& t : solid.motions) {
      for (const auto v : mesh.vertices()) {
        const ExactKernel::Point_3& p = mesh.point(v);
        const auto& m = t.m;
        mesh.point(v) = ExactKernel::Point_3(m[0][0] * p.x() + m[0][1] * p.y() + m[0][2] * p.z() + t.shift.x,
                                             m[1][0] * p.x() + m[1][1] * p.y() + m[1][2] * p.z() + t.shift.y,
                                             m[2][0] * p.x() + m[2][1] * p.y() + m[2][2] * p.z() + t.shift.z);
      }
      if (t.Determinant() < 0) PMP::reverse_face_orientations(mesh);
    }
    out.exact = std::move(mesh);
  } else if (solid.kernel && solid.kernel->exact) {
    out.exact = *solid.kernel->exact;
  } else if (exact) {
    out.exact = solid.kernel && solid.kernel->fast ? ToExactMesh(*solid.kernel->fast) : ToExactMesh(solid.mesh);
  } else {
    out.fast = solid.kernel && solid.kernel->fast ? *solid.kernel->fast : ToFastMesh(solid.mesh);
  }
  auto set_parts = [&](auto& mesh) {
    auto part = mesh.template add_property_map<typename std::decay_t<decltype(mesh)>::Face_index, std::uint16_t>(kPart, 0).first;
    const std::vector<std::uint16_t>& source = parts ? *parts : solid.part;
    if (!source.empty())
      for (const auto f : mesh.faces()) part[f] = source[f.idx()];
  };
  if (out.exact) set_parts(*out.exact);
  if (out.fast) set_parts(*out.fast);
  return out;
}

std::shared_ptr<const SolidData> TrustedSolid(TriangleMesh mesh, std::vector<std::uint16_t> parts) {
  auto data = std::make_shared<SolidData>();
  data->mesh = std::move(mesh);
  data->part = std::move(parts);
  if (data->part.size() != data->mesh.triangles.size()) data->part.assign(data->mesh.triangles.size(), 0);
  return data;
}

namespace {

// Whether every coordinate of the motion's image is exact: a translation, or a signed permutation
// (the rotations by multiples of 90° about the axes) with one, whose sums do not round.
bool MovesExactly(const TriangleMesh& mesh, const Affine& t) {
  for (int i = 0; i < 3; ++i) {
    int nonzero = 0;
    for (int j = 0; j < 3; ++j) {
      const Real a = t.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      if (a != 0 && a != 1 && a != -1) return false;
      nonzero += a != 0;
    }
    if (nonzero != 1) return false;
  }
  const Real shift[3] = {t.shift.x, t.shift.y, t.shift.z};
  for (const P3d& p : mesh.vertices) {
    const Real c[3] = {p.x, p.y, p.z};
    for (std::size_t i = 0; i < 3; ++i) {
      const Real a = t.m[i][0] * c[0] + t.m[i][1] * c[1] + t.m[i][2] * c[2];  // one term, exact
      const Real sum = a + shift[i];
      // Knuth's two-sum: the rounding error of a + shift, zero only when the sum is exact.
      const Real b = sum - a;
      if ((a - (sum - b)) + (shift[i] - b) != 0) return false;
    }
  }
  return true;
}

}  // namespace

std::shared_ptr<const SolidData> Transformed(const std::shared_ptr<const SolidData>& solid, const Affine& t) {
  if (solid->mesh.triangles.empty()) return solid;
  auto data = std::make_shared<SolidData>();
  data->part = solid->part;
  data->exact_prone = solid->exact_prone;
  data->mesh.triangles = solid->mesh.triangles;
  data->mesh.vertices.reserve(solid->mesh.vertices.size());
  const bool reflects = t.Determinant() < 0;
  if (reflects)
    for (auto& tri : data->mesh.triangles) std::swap(tri[1], tri[2]);  // keep the faces outward
  const bool exact = !HasExactCoordinates(*solid) && MovesExactly(solid->mesh, t);
  if (exact || !solid->source) {
    for (const P3d& p : solid->mesh.vertices) data->mesh.vertices.push_back(t(p));
  }
  if (exact) {
    if (solid->kernel && solid->kernel->fast && !reflects) {
      auto kernel = std::make_shared<KernelMesh>();
      kernel->fast = *solid->kernel->fast;
      for (const auto v : kernel->fast->vertices()) {
        const P3d& p = data->mesh.vertices[v.idx()];
        kernel->fast->point(v) = FastKernel::Point_3(p.x, p.y, p.z);
      }
      data->kernel = std::move(kernel);
    }
    return data;
  }
  // Rounded coordinates to draw; the exact ones when a Boolean operation asks for them.
  if (solid->source && solid->motions.size() < 8) {
    data->source = solid->source;
    data->motions = solid->motions;
  } else {
    data->source = solid;
  }
  data->motions.push_back(t);
  if (data->mesh.vertices.empty()) {
    // Moved from the exact coordinates, so that a chain of motions does not gather errors.
    KernelMesh exact = KernelCopy(*data, true);
    TriangleMesh rounded;
    FromMesh(*exact.exact, rounded, nullptr);
    data->mesh.vertices = std::move(rounded.vertices);
  }
  return data;
}

std::shared_ptr<const SolidData> MakeSolid(std::vector<P3d> vertices, const std::vector<std::vector<std::uint32_t>>& polygons,
                                           const std::vector<std::uint16_t>& parts, const std::string& who) {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const P3d& p = vertices[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(who + ": vertex " + std::to_string(i + 1) + " has a non-finite coordinate " + Format(p));
  }
  for (P3d& p : vertices) p = P3d(Snap(p.x), Snap(p.y), Snap(p.z));
  std::vector<std::uint16_t> tri_parts = parts;
  TriangleMesh mesh;
  mesh.triangles = TriangulatePolygons(vertices, polygons, tri_parts, who);
  mesh.vertices = std::move(vertices);
  if (mesh.triangles.empty()) throw Error(who + " has no faces with area");
  MakeManifold(mesh, tri_parts, who);

  // The pieces, each closed; none may cross itself.
  int count = 0;
  std::vector<std::uint32_t> piece = PieceOfTriangle(mesh, count);
  FastMesh fast = ToFastMesh(mesh);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> touching;  // pieces that cross or touch
  std::string fault;
  ForEachCrossing(fast, nullptr, [&](FastMesh::Face_index f, FastMesh::Face_index g) {
    const std::uint32_t a = piece[f.idx()], b = piece[g.idx()];
    if (a == b) {
      fault = who + " intersects itself: triangles " + std::to_string(f.idx() + 1) + " and " + std::to_string(g.idx() + 1) + " cross";
      return true;
    }
    touching.emplace_back(std::min(a, b), std::max(a, b));
    return false;
  });
  if (!fault.empty()) throw Error(fault);

  // Signed volumes: a piece turned inward is a cavity when it lies inside another piece, else it
  // is turned outward.
  std::vector<Real> volume(static_cast<std::size_t>(count), 0);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    const V3d a = mesh.vertices[t[0]].ToVector(), b = mesh.vertices[t[1]].ToVector(), c = mesh.vertices[t[2]].ToVector();
    volume[piece[f]] += a * (b ^ c) / 6;
  }
  for (int k = 0; k < count; ++k)
    if (!(std::fabs(volume[static_cast<std::size_t>(k)]) > 0)) throw Error(who + " has a part that encloses no volume");
  std::vector<std::uint32_t> first_vertex(static_cast<std::size_t>(count), UINT32_MAX);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    if (first_vertex[piece[f]] == UINT32_MAX) first_vertex[piece[f]] = mesh.triangles[f][0];
  // Whether piece k lies inside piece j (tested at its first vertex; a vertex on j's surface
  // leaves the question to the union below).
  std::vector<std::unique_ptr<FastMesh>> piece_mesh(static_cast<std::size_t>(count));
  auto inside = [&](int k, int j) {
    if (!piece_mesh[static_cast<std::size_t>(j)]) {
      TriangleMesh m;
      m.vertices = mesh.vertices;
      for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        if (piece[f] == static_cast<std::uint32_t>(j)) m.triangles.push_back(mesh.triangles[f]);
      FastMesh pm;
      for (const P3d& p : m.vertices) pm.add_vertex(FastKernel::Point_3(p.x, p.y, p.z));
      for (const auto& t : m.triangles) pm.add_face(FastMesh::Vertex_index(t[0]), FastMesh::Vertex_index(t[1]), FastMesh::Vertex_index(t[2]));
      piece_mesh[static_cast<std::size_t>(j)] = std::make_unique<FastMesh>(std::move(pm));
    }
    const FastMesh& pm = *piece_mesh[static_cast<std::size_t>(j)];
    CGAL::Side_of_triangle_mesh<FastMesh, FastKernel> side(pm);
    const P3d& p = mesh.vertices[first_vertex[static_cast<std::size_t>(k)]];
    return side(FastKernel::Point_3(p.x, p.y, p.z)) == CGAL::ON_BOUNDED_SIDE;
  };
  std::vector<int> owner(static_cast<std::size_t>(count), -1);  // the piece a cavity belongs to
  bool nested = false;
  for (int k = 0; k < count && count > 1; ++k) {
    for (int j = 0; j < count; ++j) {
      if (j == k || volume[static_cast<std::size_t>(j)] < 0) continue;
      if (!inside(k, j)) continue;
      if (volume[static_cast<std::size_t>(k)] < 0) owner[static_cast<std::size_t>(k)] = j;
      else nested = true;  // a part inside another: their union is the outer one
      break;
    }
  }
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const std::uint32_t k = piece[f];
    if (volume[k] < 0 && owner[k] < 0) std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
  }
  if (touching.empty() && !nested) {
    auto data = std::make_shared<SolidData>();
    data->mesh = std::move(mesh);
    data->part = std::move(tri_parts);
    auto kernel = std::make_shared<KernelMesh>();
    kernel->fast = ToFastMesh(data->mesh);
    data->kernel = std::move(kernel);
    return data;
  }
  // Parts that overlap or touch (the pieces of a model) become their union; a cavity goes with the
  // piece around it.
  std::vector<TriangleMesh> group(static_cast<std::size_t>(count));
  std::vector<std::vector<std::uint16_t>> group_parts(static_cast<std::size_t>(count));
  std::vector<std::uint32_t> index(mesh.vertices.size(), UINT32_MAX);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    int k = static_cast<int>(piece[f]);
    if (owner[static_cast<std::size_t>(k)] >= 0) k = owner[static_cast<std::size_t>(k)];
    TriangleMesh& g = group[static_cast<std::size_t>(k)];
    TriangleMesh::Triangle t{};
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t v = mesh.triangles[f][static_cast<std::size_t>(j)];
      if (index[v] == UINT32_MAX) {
        index[v] = static_cast<std::uint32_t>(g.vertices.size());
        g.vertices.push_back(mesh.vertices[v]);
      }
      t[static_cast<std::size_t>(j)] = index[v];
    }
    g.triangles.push_back(t);
    group_parts[static_cast<std::size_t>(k)].push_back(tri_parts.empty() ? 0 : tri_parts[f]);
  }
  std::shared_ptr<const SolidData> result;
  for (std::size_t k = 0; k < group.size(); ++k) {
    if (group[k].triangles.empty()) continue;
    auto g = TrustedSolid(std::move(group[k]), std::move(group_parts[k]));
    result = result ? Boolean(result, g, g->part, BooleanOp::Union) : g;
  }
  return result;
}

namespace {

template <class Mesh>
std::string DiagnoseMesh(const Mesh& mesh) {
  if (!CGAL::is_closed(mesh)) return "not closed";
  std::string which;
  if (FindCrossing(mesh, nullptr, &which)) return "self-intersecting: " + which;
  if (!PMP::does_bound_a_volume(mesh)) return "does not bound a volume";
  if (!PMP::is_outward_oriented(mesh)) return "not oriented outward";
  return "";
}

}  // namespace

std::string Diagnose(const SolidData& solid) {
  if (solid.mesh.triangles.empty()) return "";
  try {
    if (HasExactCoordinates(solid)) return DiagnoseMesh(*KernelCopy(solid, true).exact);
    return DiagnoseMesh(ToFastMesh(solid.mesh));
  } catch (const Error&) {
    return "not a 2-manifold: a triangle cannot join the surface";
  }
}

TriangleMesh TriangulatePolygons(const std::vector<std::vector<P3d>>& loops, const V3d& normal) {
  // In the plane's own coordinates; the loops are constraints, and the triangles inside an odd
  // number of them are the cut face.
  using K = FastKernel;
  struct Index {
    std::uint32_t value = 0;  // from 1; 0: not numbered yet (CGAL leaves the info uninitialised)
  };
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<Index, K>;
  using Fb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<int, K>>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
  const V3d n = normal.Normalized();
  const V3d u = (std::fabs(n.x) < 0.9 ? V3d(1, 0, 0) ^ n : V3d(0, 1, 0) ^ n).Normalized(), w = n ^ u;
  TriangleMesh out;
  Cdt cdt;
  for (const auto& loop : loops) {
    std::vector<Cdt::Vertex_handle> handles;
    for (const P3d& p : loop) {
      const auto h = cdt.insert(K::Point_2(p.ToVector() * u, p.ToVector() * w));
      if (h->info().value == 0) {  // a new vertex, with its point as the loop has it
        out.vertices.push_back(p);
        h->info().value = static_cast<std::uint32_t>(out.vertices.size());
      }
      handles.push_back(h);
    }
    for (std::size_t k = 0; k < handles.size(); ++k)
      if (handles[k] != handles[(k + 1) % handles.size()]) cdt.insert_constraint(handles[k], handles[(k + 1) % handles.size()]);
  }
  // Nesting levels from the infinite face: odd levels are inside.
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::queue<std::pair<Cdt::Face_handle, int>> todo;
  todo.push({cdt.infinite_face(), 0});
  std::list<std::pair<Cdt::Face_handle, int>> next_level;
  while (!todo.empty()) {
    while (!todo.empty()) {
      auto [f, level] = todo.front();
      todo.pop();
      if (f->info() != -1) continue;
      f->info() = level;
      for (int i = 0; i < 3; ++i) {
        const auto g = f->neighbor(i);
        if (g->info() != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) next_level.push_back({g, level + 1});
        else todo.push({g, level});
      }
    }
    for (const auto& e : next_level) todo.push(e);
    next_level.clear();
  }
  // Constraints that cross make vertices of their own: in the plane, at their 2D position.
  const Real height = loops.front().front().ToVector() * n;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().value == 0) {
      out.vertices.push_back(P3d(v->point().x() * u + v->point().y() * w + height * n));
      v->info().value = static_cast<std::uint32_t>(out.vertices.size());
    }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    out.triangles.push_back({f->vertex(0)->info().value - 1, f->vertex(1)->info().value - 1, f->vertex(2)->info().value - 1});
  }
  return out;
}

}  // namespace og::solids_detail
