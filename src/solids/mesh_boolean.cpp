// The Boolean operations of solids: CGAL's corefinement (Polygon Mesh Processing) on Surface_mesh.
// One of the two CGAL translation units (with mesh_repair.cpp).
//
// A step is tried first on doubles (the fast kernel: exact predicates; CGAL computes the new
// intersection points exactly, decides everything with the exact points and rounds them at the
// end). Where every rounded point is still exactly the intersection point — axis-aligned faces on
// a common grid, as in the Menger sponge, whatever their coplanar faces — the result is the exact
// one and valid; otherwise the triangles at the rounded points are checked, and when some cross
// the step is done with exact constructions. An exact result keeps its exact coordinates only
// when rounding them would make triangles cross.
// Results CGAL refuses because they are not 2-manifold (solids touching along an edge) are put
// together from the classified patches of the corefined surfaces and made manifold by splitting
// the pinched edges and vertices.
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <ctime>
#include <future>
#include <map>

#include "cgal_types.h"
#include "mesh_kernel.h"
#include "mesh_topology.h"
#include "og/core/error.h"

namespace og::solids_detail {

namespace PMP = CGAL::Polygon_mesh_processing;

namespace {

constexpr const char* kPart = "f:og_part";
constexpr const char* kNode = "v:og_node";

BooleanTimes last_times;

// The thread's processor time: what a stage costs, whatever else the machine runs.
double Seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Operands at least this large (both together, in triangles) are made into CGAL's meshes on two
// threads at once, and the result's triangles are copied out beside its check: a thread costs
// tens of microseconds, the copies of a 2 × 131k operation tens of milliseconds.
constexpr std::size_t kTwoThreads = 40000;

// f() on another thread when `parallel`, else when get() is called; the processor time it took
// into *seconds.
template <class F>
std::future<std::invoke_result_t<F>> Start(bool parallel, double* seconds, F f) {
  return std::async(parallel ? std::launch::async : std::launch::deferred, [f = std::move(f), seconds] {
    const double t = Seconds();
    auto result = f();
    *seconds = Seconds() - t;
    return result;
  });
}

struct CoplanarFaces {};  // ends the attempt on doubles

// What an intersection point was constructed from: the line of an edge (p[0], p[1]) and the plane
// of a face (p[2], p[3], p[4]) or the line of another edge (p[2], p[3]); or it is a vertex of an
// operand. Enough to tell afterwards, with exact predicates, whether its rounded coordinates are
// the point itself.
template <class Point>
struct NodeSource {
  enum Kind : std::uint8_t { Vertex, EdgeFace, EdgeEdge } kind = Vertex;
  Point p[5];
};

// Whether the rounded point q is the intersection point exactly: it lies on both of the lines or
// on the line and the plane it was constructed from (which meet in one point only).
template <class Point>
bool IsExactNode(const NodeSource<Point>& s, const Point& q) {
  switch (s.kind) {
    case NodeSource<Point>::Vertex: return true;
    case NodeSource<Point>::EdgeFace: return CGAL::collinear(s.p[0], s.p[1], q) && CGAL::coplanar(s.p[2], s.p[3], s.p[4], q);
    case NodeSource<Point>::EdgeEdge: return CGAL::collinear(s.p[0], s.p[1], q) && CGAL::collinear(s.p[2], s.p[3], q);
  }
  return false;
}

// Carries the parts of the faces through the splits and copies of the corefinement, and marks the
// vertices it creates (the intersection points) with their node number + 1.
template <class Mesh>
struct Tracker : PMP::Corefinement::Default_visitor<Mesh> {
  using Face = typename Mesh::Face_index;
  using Vertex = typename Mesh::Vertex_index;
  using Halfedge = typename Mesh::Halfedge_index;
  struct Maps {
    const Mesh* mesh;
    typename Mesh::template Property_map<Face, std::uint16_t> part;
    typename Mesh::template Property_map<Vertex, std::uint32_t> node;
  };
  struct State {
    Maps maps[2];
    std::uint16_t splitting = 0;
    // Where the intersection points come from (recorded on doubles only, where they are rounded).
    bool record_sources = false;
    std::vector<NodeSource<typename Mesh::Point>> sources;
    // Whether some point will not be exact in doubles (by a rounded construction of our own), and
    // whether there are coplanar faces: both together end the attempt on doubles (see
    // start_handling_intersection_of_coplanar_faces).
    bool rounded = false, coplanar = false;
    Maps& Of(const Mesh& m) { return maps[&m == maps[0].mesh ? 0 : 1]; }
  };
  State* state;

  explicit Tracker(State* s) : state(s) {}
  void before_subface_creations(Face f, Mesh& tm) { state->splitting = state->Of(tm).part[f]; }
  void after_subface_created(Face f, Mesh& tm) { state->Of(tm).part[f] = state->splitting; }
  void after_face_copy(Face f, const Mesh& from, Face g, Mesh& to) { state->Of(to).part[g] = state->Of(from).part[f]; }
  void new_vertex_added(std::size_t id, Vertex v, const Mesh& tm) { state->Of(tm).node[v] = static_cast<std::uint32_t>(id + 1); }
  void after_vertex_copy(Vertex v, const Mesh& from, Vertex w, Mesh& to) { state->Of(to).node[w] = state->Of(from).node[v]; }
  void intersection_point_detected(std::size_t id, int type, Halfedge h1, Halfedge h2, const Mesh& tm1, const Mesh& tm2,
                                   bool target_coplanar, bool source_coplanar) {
    if (!state->record_sources) return;
    if (state->sources.size() <= id) state->sources.resize(id + 1);
    auto& s = state->sources[id];
    using Source = NodeSource<typename Mesh::Point>;
    // At a vertex of either operand the point is that vertex.
    if (target_coplanar || source_coplanar || type == PMP::Corefinement::ON_VERTEX) return;
    s.p[0] = tm1.point(tm1.source(h1));
    s.p[1] = tm1.point(tm1.target(h1));
    s.p[2] = tm2.point(tm2.source(h2));
    s.p[3] = tm2.point(tm2.target(h2));
    using K = typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel;
    const typename K::Line_3 line(s.p[0], s.p[1]);
    std::optional<typename Mesh::Point> q;
    if (type == PMP::Corefinement::ON_FACE) {
      s.kind = Source::EdgeFace;
      s.p[4] = tm2.point(tm2.target(tm2.next(h2)));
      if (const auto x = CGAL::intersection(typename K::Plane_3(s.p[2], s.p[3], s.p[4]), line))
        if (const auto* p = boost::get<typename Mesh::Point>(&*x)) q = *p;
    } else {
      s.kind = Source::EdgeEdge;
      if (const auto x = CGAL::intersection(typename K::Line_3(s.p[2], s.p[3]), line))
        if (const auto* p = boost::get<typename Mesh::Point>(&*x)) q = *p;
    }
    if (!q || !IsExactNode(s, *q)) state->rounded = true;
    if (state->rounded && state->coplanar) throw CoplanarFaces();
  }
  // Coplanar faces with rounded points are where results on doubles go wrong (the Menger sponge,
  // where the diagonals of the faces cut), and the attempt costs as much as exact constructions
  // then: it ends at once. Coplanar faces whose points all come out exact stay on doubles.
  void start_handling_intersection_of_coplanar_faces(std::size_t n) {
    if (n == 0 || !state->record_sources) return;
    state->coplanar = true;
    if (state->rounded) throw CoplanarFaces();
  }
};

template <class Mesh>
typename Tracker<Mesh>::Maps MapsOf(Mesh& mesh) {
  return {&mesh, mesh.template add_property_map<typename Mesh::Face_index, std::uint16_t>(kPart, 0).first,
          mesh.template add_property_map<typename Mesh::Vertex_index, std::uint32_t>(kNode, 0).first};
}

PMP::Corefinement::Boolean_operation_type CgalOp(BooleanOp op) {
  switch (op) {
    case BooleanOp::Union: return PMP::Corefinement::UNION;
    case BooleanOp::Intersection: return PMP::Corefinement::INTERSECTION;
    case BooleanOp::Difference: break;
  }
  return PMP::Corefinement::TM1_MINUS_TM2;
}

// The result into `a` (in place); false when CGAL refuses a result that is not 2-manifold. On
// doubles, `sources` gets where each intersection point comes from.
template <class Mesh>
bool Corefine(Mesh& a, Mesh& b, BooleanOp op, std::vector<NodeSource<typename Mesh::Point>>* sources = nullptr) {
  typename Tracker<Mesh>::State state{{MapsOf(a), MapsOf(b)}, 0, false, {}, false, false};
  state.record_sources = sources != nullptr;
  Tracker<Mesh> tracker(&state);
  std::array<boost::optional<Mesh*>, 4> output;
  output[CgalOp(op)] = &a;
  const auto done = PMP::corefine_and_compute_boolean_operations(a, b, output, PMP::parameters::visitor(tracker));
  if (sources) *sources = std::move(state.sources);
  return done[CgalOp(op)];
}

// The faces at the flagged vertices.
template <class Mesh>
std::vector<typename Mesh::Face_index> FacesAt(const Mesh& mesh, const std::vector<bool>& at) {
  std::vector<typename Mesh::Face_index> faces;
  for (const auto f : mesh.faces())
    for (const auto v : vertices_around_face(mesh.halfedge(f), mesh))
      if (at[v.idx()]) {
        faces.push_back(f);
        break;
      }
  return faces;
}

// The vertices of a garbage-free result at intersection points whose coordinates were rounded:
// the only ones that can make its triangles cross (with every point exact the result is the one
// exact constructions give, which is valid). Sets `any` when there is one.
std::vector<bool> RoundedNodes(const FastMesh& mesh, const std::vector<NodeSource<FastMesh::Point>>& sources, bool& any) {
  std::vector<bool> at(mesh.number_of_vertices(), false);
  any = false;
  const auto node = mesh.property_map<FastMesh::Vertex_index, std::uint32_t>(kNode);
  if (!node.second) return at;
  for (const auto v : mesh.vertices()) {
    const std::uint32_t n = node.first[v];
    if (n == 0 || (n <= sources.size() && IsExactNode(sources[n - 1], mesh.point(v)))) continue;
    at[v.idx()] = any = true;
    ++last_times.rounded_points;
  }
  return at;
}

// The triangles and parts of a garbage-free result on doubles.
std::shared_ptr<SolidData> Arrays(const FastMesh& mesh) {
  auto data = std::make_shared<SolidData>();
  FromMesh(mesh, data->mesh, &data->part);
  return data;
}

// The result on doubles kept as the kernel form of `data` (which has its triangles).
void FromFast(FastMesh&& mesh, SolidData& data) {
  // The next step numbers its intersection points afresh.
  if (auto node = mesh.property_map<FastMesh::Vertex_index, std::uint32_t>(kNode); node.second) mesh.remove_property_map(node.first);
  auto kernel = std::make_shared<KernelMesh>();
  kernel->fast = std::move(mesh);
  data.kernel = std::move(kernel);
}

// The rounded coordinates of an exact result, and the exact ones kept only where rounding makes
// triangles cross.
std::shared_ptr<SolidData> FromExact(ExactMesh&& mesh) {
  auto data = std::make_shared<SolidData>();
  data->exact_prone = true;
  FromMesh(mesh, data->mesh, &data->part);
  std::vector<bool> rounded(mesh.number_of_vertices(), false);
  bool any = false;
  for (const auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    for (const auto& c : {p.x(), p.y(), p.z()}) {
      const auto& i = c.approx();  // a point interval: the number is that double
      if (i.inf() != i.sup()) rounded[v.idx()] = any = true;
    }
  }
  FastMesh fast = ToFastMesh(data->mesh);
  auto kernel = std::make_shared<KernelMesh>();
  if (any) {
    const std::vector<FastMesh::Face_index> faces = FacesAt(fast, rounded);
    if (FindCrossing(fast, &faces, nullptr)) {
      kernel->exact = std::move(mesh);
      last_times.kept_exact = true;
      data->kernel = std::move(kernel);
      return data;
    }
  }
  kernel->fast = std::move(fast);
  data->kernel = std::move(kernel);
  return data;
}

// --- results CGAL does not make: not 2-manifold ---

enum class Side { Inside, Outside, SameBoundary, OppositeBoundary };

// Where the patch of `face` lies with respect to the other solid, tested at the face's centroid.
Side SideOf(const ExactMesh& mesh, ExactMesh::Face_index face, const ExactMesh& other,
            const CGAL::Side_of_triangle_mesh<ExactMesh, ExactKernel>& side) {
  ExactKernel::Point_3 p[3];
  int k = 0;
  for (const auto v : vertices_around_face(mesh.halfedge(face), mesh)) p[k++] = mesh.point(v);
  const ExactKernel::Point_3 c = CGAL::centroid(p[0], p[1], p[2]);
  switch (side(c)) {
    case CGAL::ON_BOUNDED_SIDE: return Side::Inside;
    case CGAL::ON_UNBOUNDED_SIDE: return Side::Outside;
    default: break;
  }
  // On the other surface: a face of it holds the centroid; compare the directions of the normals.
  const ExactKernel::Vector_3 n = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
  for (const auto g : other.faces()) {
    ExactKernel::Point_3 q[3];
    int j = 0;
    for (const auto v : vertices_around_face(other.halfedge(g), other)) q[j++] = other.point(v);
    const ExactKernel::Triangle_3 t(q[0], q[1], q[2]);
    if (t.is_degenerate() || !t.has_on(c)) continue;
    return CGAL::cross_product(q[1] - q[0], q[2] - q[0]) * n > 0 ? Side::SameBoundary : Side::OppositeBoundary;
  }
  return Side::Outside;
}

// Which patches of a (first) and b (second) the operation keeps, and whether b's are turned over.
bool Keeps(BooleanOp op, bool of_a, Side s) {
  switch (op) {
    case BooleanOp::Union: return s == Side::Outside || (of_a && s == Side::SameBoundary);
    case BooleanOp::Intersection: return s == Side::Inside || (of_a && s == Side::SameBoundary);
    case BooleanOp::Difference:
      return of_a ? (s == Side::Outside || s == Side::OppositeBoundary) : s == Side::Inside;
  }
  return false;
}

std::shared_ptr<SolidData> AssembledFromPatches(const SolidData& a_data, const SolidData& b_data, const std::vector<std::uint16_t>& b_parts,
                                                BooleanOp op) {
  KernelMesh ka = KernelCopy(a_data, true), kb = KernelCopy(b_data, true, &b_parts);
  ExactMesh& a = *ka.exact;
  ExactMesh& b = *kb.exact;
  auto ecm_a = a.add_property_map<ExactMesh::Edge_index, bool>("e:og_cut", false).first;
  auto ecm_b = b.add_property_map<ExactMesh::Edge_index, bool>("e:og_cut", false).first;
  {
    Tracker<ExactMesh>::State state{{MapsOf(a), MapsOf(b)}, 0, false, {}, false, false};
    Tracker<ExactMesh> tracker(&state);
    PMP::corefine(a, b, PMP::parameters::visitor(tracker).edge_is_constrained_map(ecm_a), PMP::parameters::edge_is_constrained_map(ecm_b));
  }
  // The soup of kept faces, vertices welded by their exact coordinates.
  std::map<ExactKernel::Point_3, std::uint32_t> index;
  std::vector<ExactKernel::Point_3> points;
  TriangleMesh soup;
  std::vector<std::uint16_t> parts;
  auto add = [&](ExactMesh& mesh, const ExactMesh& other, auto ecm, bool of_a) {
    auto patch = mesh.add_property_map<ExactMesh::Face_index, std::size_t>("f:og_patch", 0).first;
    const std::size_t count = PMP::connected_components(mesh, patch, PMP::parameters::edge_is_constrained_map(ecm));
    CGAL::Side_of_triangle_mesh<ExactMesh, ExactKernel> side(other);
    std::vector<int> keep(count, -1);
    const auto part = mesh.property_map<ExactMesh::Face_index, std::uint16_t>(kPart).first;
    for (const auto f : mesh.faces()) {
      int& k = keep[patch[f]];
      if (k < 0) k = Keeps(op, of_a, SideOf(mesh, f, other, side)) ? 1 : 0;
      if (!k) continue;
      TriangleMesh::Triangle t{};
      int j = 0;
      for (const auto v : vertices_around_face(mesh.halfedge(f), mesh)) {
        const auto [it, fresh] = index.try_emplace(mesh.point(v), static_cast<std::uint32_t>(points.size()));
        if (fresh) points.push_back(mesh.point(v));
        t[static_cast<std::size_t>(j++)] = it->second;
      }
      if (!of_a && op == BooleanOp::Difference) std::swap(t[1], t[2]);
      soup.triangles.push_back(t);
      parts.push_back(part[f]);
    }
  };
  add(a, b, ecm_a, true);
  add(b, a, ecm_b, false);
  for (const auto& p : points) soup.vertices.push_back(P3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  if (soup.triangles.empty()) return std::make_shared<SolidData>();
  std::vector<std::uint32_t> origin;
  MakeManifold(soup, parts, "Solid: the Boolean operation's result", false, &origin);
  ExactMesh result;
  for (const std::uint32_t o : origin) result.add_vertex(points[o]);
  for (const auto& t : soup.triangles)
    result.add_face(ExactMesh::Vertex_index(t[0]), ExactMesh::Vertex_index(t[1]), ExactMesh::Vertex_index(t[2]));
  auto part = result.add_property_map<ExactMesh::Face_index, std::uint16_t>(kPart, 0).first;
  for (const auto f : result.faces()) part[f] = parts[f.idx()];
  return FromExact(std::move(result));
}

// --- the shortcuts ---

bool Disjoint(const TriangleMesh& a, const TriangleMesh& b) {
  auto box = [](const TriangleMesh& m, P3d& lo, P3d& hi) {
    lo = hi = m.vertices.front();
    for (const P3d& p : m.vertices) {
      lo = P3d(std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z));
      hi = P3d(std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z));
    }
  };
  P3d alo, ahi, blo, bhi;
  box(a, alo, ahi);
  box(b, blo, bhi);
  // A gap wider than rounding could close.
  const Real eps = 1e-12 * std::max({1.0, std::fabs(alo.x), std::fabs(ahi.x), std::fabs(alo.y), std::fabs(ahi.y), std::fabs(alo.z),
                                      std::fabs(ahi.z), std::fabs(blo.x), std::fabs(bhi.x), std::fabs(blo.y), std::fabs(bhi.y),
                                      std::fabs(blo.z), std::fabs(bhi.z)});
  return ahi.x + eps < blo.x || bhi.x + eps < alo.x || ahi.y + eps < blo.y || bhi.y + eps < alo.y || ahi.z + eps < blo.z ||
         bhi.z + eps < alo.z;
}

std::shared_ptr<const SolidData> WithParts(const std::shared_ptr<const SolidData>& b, const std::vector<std::uint16_t>& parts) {
  if (parts == b->part) return b;
  auto copy = std::make_shared<SolidData>(*b);
  copy->part = parts;
  return copy;
}

std::shared_ptr<const SolidData> Concatenated(const SolidData& a, const SolidData& b, const std::vector<std::uint16_t>& b_parts) {
  auto data = std::make_shared<SolidData>();
  data->mesh = a.mesh;
  data->part = a.part;
  data->part.resize(a.mesh.triangles.size(), 0);
  const auto base = static_cast<std::uint32_t>(a.mesh.vertices.size());
  data->mesh.vertices.insert(data->mesh.vertices.end(), b.mesh.vertices.begin(), b.mesh.vertices.end());
  for (auto t : b.mesh.triangles) {
    for (auto& i : t) i += base;
    data->mesh.triangles.push_back(t);
  }
  data->part.insert(data->part.end(), b_parts.begin(), b_parts.end());
  data->part.resize(data->mesh.triangles.size(), 0);
  return data;
}

}  // namespace

const BooleanTimes& LastBooleanTimes() { return last_times; }

std::shared_ptr<const SolidData> Boolean(const std::shared_ptr<const SolidData>& a, const std::shared_ptr<const SolidData>& b,
                                         const std::vector<std::uint16_t>& b_parts, BooleanOp op) {
  last_times = BooleanTimes();
  static const auto empty = std::make_shared<const SolidData>();
  const bool a_empty = a->mesh.triangles.empty(), b_empty = b->mesh.triangles.empty();
  if (a_empty || b_empty) {
    switch (op) {
      case BooleanOp::Union: return a_empty ? WithParts(b, b_parts) : a;
      case BooleanOp::Intersection: return empty;
      case BooleanOp::Difference: return a;
    }
  }
  if (a == b && b_parts == a->part) return op == BooleanOp::Difference ? empty : a;
  const bool exact_input = HasExactCoordinates(*a) || HasExactCoordinates(*b) || a->exact_prone || b->exact_prone;
  if (Disjoint(a->mesh, b->mesh)) {
    if (op == BooleanOp::Intersection) return empty;
    if (op == BooleanOp::Difference) return a;
    if (!exact_input) return Concatenated(*a, *b, b_parts);
  }
  double t = Seconds();
  if (!exact_input) {
    // On doubles, unless rounded intersection points make triangles cross or meet coplanar
    // faces: then with exact constructions. Points that come out exact in doubles (axis-aligned
    // faces on a common grid) need no check at all.
    const bool parallel = a->mesh.triangles.size() + b->mesh.triangles.size() >= kTwoThreads;
    double other = 0;  // the processor time of what ran on the other thread
    auto copy_b = Start(parallel, &other, [&] { return KernelCopy(*b, false, &b_parts); });
    KernelMesh ka = KernelCopy(*a, false);
    last_times.to_kernel = Seconds() - t;
    KernelMesh kb = copy_b.get();
    last_times.to_kernel = parallel ? std::max(last_times.to_kernel, other) : last_times.to_kernel + other;
    t = Seconds();
    FastMesh& fa = *ka.fast;
    std::vector<NodeSource<FastMesh::Point>> sources;
    bool done = false, coplanar = false;
    try {
      done = Corefine(fa, *kb.fast, op, &sources);
    } catch (const CoplanarFaces&) {
      coplanar = true;
    }
    last_times.fast = Seconds() - t;
    if (!coplanar && !done) return AssembledFromPatches(*a, *b, b_parts, op);
    if (!coplanar) {
      t = Seconds();
      fa.collect_garbage();
      // The result's triangles are copied out while the check reads the same mesh.
      auto arrays = Start(parallel, &other, [&] { return Arrays(fa); });
      bool any_rounded = false;
      const std::vector<bool> rounded = RoundedNodes(fa, sources, any_rounded);
      const bool crossing = any_rounded && [&] {
        const std::vector<FastMesh::Face_index> faces = FacesAt(fa, rounded);
        return FindCrossing(fa, &faces, nullptr);
      }();
      last_times.check = Seconds() - t;
      t = Seconds();
      std::shared_ptr<SolidData> result = arrays.get();
      if (!crossing) {
        FromFast(std::move(fa), *result);
        const double here = Seconds() - t;  // with the copy of the triangles when it ran here
        last_times.from_kernel = parallel ? other + here : here;
        const double checked = parallel ? std::max(last_times.check, other) : last_times.check;
        last_times.step = last_times.to_kernel + last_times.fast + checked + here;
        return result;
      }
    }
  }
  // Exact constructions.
  t = Seconds();
  last_times.used_exact = true;
  KernelMesh ka = KernelCopy(*a, true), kb = KernelCopy(*b, true, &b_parts);
  ExactMesh& ea = *ka.exact;
  if (!Corefine(ea, *kb.exact, op)) return AssembledFromPatches(*a, *b, b_parts, op);
  ea.collect_garbage();
  last_times.exact = Seconds() - t;
  t = Seconds();
  auto result = FromExact(std::move(ea));
  last_times.from_kernel = Seconds() - t;
  return result;
}

}  // namespace og::solids_detail
