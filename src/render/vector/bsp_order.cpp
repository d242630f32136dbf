#include "bsp_order.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace og::vector {

namespace {

// "On the plane" within this fraction of the image size (in the scaled pixel/depth space). Lines
// on faces are offset toward the eye by about a pixel in that space, far more than this.
constexpr Real kEpsilon = 1e-7;
// Segments are moved toward the eye by this much depth after the perspective divide (of [-1, 1]),
// about the resolution of a 16-bit depth buffer: near the target that is 0.15% of the eye
// distance, in perspective and in orthographic views alike (the near plane is at 1% of it).
constexpr Real kSegmentBias = 3e-5;
// A filled shape that crosses a plane by less than this fraction of the image size (in the scaled
// space) on one side is put on the other side whole instead of being cut: the neighbours of a
// triangle on a curved mesh reach through its plane by about the sagitta of the curvature, and
// cutting them would add pieces for no visible gain. The depth error stays below this fraction of
// the frame's depth range, less than one step of a 16-bit depth buffer.
constexpr Real kGraze = 3e-4;
// A polygon whose points leave its mean plane by more than this fraction of the image size is
// not planar: it is cut like a segment instead of cutting others.
constexpr Real kPlanarity = 1e-5;
// Pieces of split areas smaller than this on screen (px²) are slivers that show nothing.
constexpr Real kMinPieceArea = 1e-9;
// Cells larger than this also try a plane along the view rays, to stay balanced.
constexpr std::size_t kBalancedCell = 192;
// Cells are scored on a sample of this many pieces, with at most this many candidate planes.
constexpr std::size_t kSample = 32, kCandidates = 5;
// A cut costs as much as this much imbalance within the sample.
constexpr Real kCutCost = 8;
// The pair search of the topological sort gives up beyond this many box pairs a shape.
constexpr std::size_t kPairsPerShape = 256;
// Splitting stops (remaining cells are sorted by mean depth) beyond this many pieces a shape,
// so that no frame can make the order take unbounded time or memory (smooth surfaces need 2).
constexpr std::size_t kMaxPiecesPerShape = 4;

Real SignedArea(const std::vector<PixelPoint>& loop) { return 0.5 * TwiceSignedArea(loop); }

PixelPoint Between(const PixelPoint& p, const PixelPoint& q, Real t) {
  return {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)};
}

// The strongly connected components of the constraint graph (Tarjan's, without recursion):
// shapes in a cycle of constraints, or in a conflict, share one. Returns their number.
std::uint32_t StrongComponents(const Adjacency& after, std::vector<std::uint32_t>& component) {
  const auto n = static_cast<std::uint32_t>(after.size());
  component.assign(n, 0);
  std::uint32_t components = 0;
  constexpr std::uint32_t kUnvisited = 0xffffffff;
  std::vector<std::uint32_t> index(n, kUnvisited), low(n), open;
  std::vector<bool> is_open(n, false);
  std::vector<std::pair<std::uint32_t, std::size_t>> calls;  // a shape and its next successor
  std::uint32_t counter = 0;
  const auto visit = [&](std::uint32_t v) {
    index[v] = low[v] = counter++;
    open.push_back(v);
    is_open[v] = true;
    calls.push_back({v, 0});
  };
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    visit(root);
    while (!calls.empty()) {
      const std::uint32_t v = calls.back().first;
      if (calls.back().second < after[v].size()) {
        const std::uint32_t w = after[v][calls.back().second++];
        if (index[w] == kUnvisited) visit(w);
        else if (is_open[w]) low[v] = std::min(low[v], index[w]);
        continue;
      }
      if (low[v] == index[v]) {
        std::uint32_t w;
        do {
          w = open.back();
          open.pop_back();
          is_open[w] = false;
          component[w] = components;
        } while (w != v);
        ++components;
      }
      calls.pop_back();
      if (!calls.empty()) low[calls.back().first] = std::min(low[calls.back().first], low[v]);
    }
  }
  return components;
}

}  // namespace

void Adjacency::Build(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  start.assign(n + 1, 0);
  for (const auto& e : edges) ++start[e.first + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  to.resize(edges.size());
  std::vector<std::uint32_t> cursor(start.begin(), start.end() - 1);
  for (const auto& e : edges) to[cursor[e.first]++] = e.second;
}

BspOrder::BspOrder(std::vector<PointRange>& loops, std::vector<PixelPoint>& points, std::span<const PathPaint> paints,
                   Real image_size)
    : loops_(loops), points_(points), paints_(paints), image_size_(std::max<Real>(image_size, 1)) {}

std::vector<DepthShape> BspOrder::Order(const std::vector<DepthShape>& shapes) {
  // All at one depth (2D frames): everything is coplanar, and drawing order is the order.
  if (!FindDepthScale(shapes)) return shapes;
  epsilon_ = kEpsilon * image_size_;
  graze_ = kGraze * image_size_;
  MoveSegmentsForward(shapes);
  max_pieces_ = kMaxPiecesPerShape * shapes.size() + 1024;
  pieces_.reserve(shapes.size() * 2);
  std::vector<std::uint32_t> all;
  all.reserve(shapes.size());
  for (const DepthShape& s : shapes) {
    all.push_back(static_cast<std::uint32_t>(pieces_.size()));
    pieces_.push_back({s, IsArea(s) ? MakePlane(s) : kNoPlane});
  }
  out_.reserve(shapes.size() * 2);
  Sort(std::move(all));
  return std::move(out_);
}

void BspOrder::Partitioned(std::vector<std::uint32_t> ids) {
  stack_.push_back({Task::Cell, std::move(ids)});
  while (!stack_.empty()) {
    Task task = std::move(stack_.back());
    stack_.pop_back();
    switch (task.kind) {
      case Task::Cell: Partition(std::move(task.ids)); break;
      case Task::Emit:
        for (const std::uint32_t id : task.ids) out_.push_back(pieces_[id].shape);
        break;
      case Task::Mark: marks_[task.first] = out_.size(); break;
      case Task::Merge: MergeSides(marks_[task.first], marks_[task.second]); break;
    }
  }
}

// A stable merge of out_[begin, middle) and out_[middle, end) by mean depth, farther first.
void BspOrder::MergeSides(std::size_t begin, std::size_t middle) {
  merged_.clear();
  std::size_t i = begin, j = middle;
  const std::size_t end = out_.size();
  while (i < middle && j < end) merged_.push_back(out_[j].depth > out_[i].depth ? out_[j++] : out_[i++]);
  merged_.insert(merged_.end(), out_.begin() + static_cast<std::ptrdiff_t>(i), out_.begin() + static_cast<std::ptrdiff_t>(middle));
  merged_.insert(merged_.end(), out_.begin() + static_cast<std::ptrdiff_t>(j), out_.end());
  std::copy(merged_.begin(), merged_.end(), out_.begin() + static_cast<std::ptrdiff_t>(begin));
}

// Depths after the perspective divide crowd near 1; scaling them to the image size makes the
// space roughly isotropic, so that one tolerance fits x, y and z.
bool BspOrder::FindDepthScale(const std::vector<DepthShape>& shapes) {
  Real low = INFINITY, high = -INFINITY;
  for (const DepthShape& s : shapes)
    for (std::uint32_t l = 0; l < s.loop_count; ++l) {
      const PointRange& r = loops_[s.first_loop + l];
      for (std::uint32_t i = r.first; i < r.first + r.count; ++i)
        if (std::isfinite(points_[i].z)) low = std::min(low, points_[i].z), high = std::max(high, points_[i].z);
    }
  // (Depth differences below 1e-12 are rounding noise: no scale blows them up.)
  depth_scale_ = high - low > 1e-12 ? image_size_ / (high - low) : 1;
  return high > low;
}

// Only the order reads the depths, so they may be changed.
void BspOrder::MoveSegmentsForward(const std::vector<DepthShape>& shapes) {
  const Real shift = kSegmentBias;
  for (const DepthShape& s : shapes)
    if (!IsArea(s))
      for (std::uint32_t l = 0; l < s.loop_count; ++l) {
        const PointRange& r = loops_[s.first_loop + l];
        for (std::uint32_t i = r.first; i < r.first + r.count; ++i) points_[i].z -= shift;
      }
}

std::uint32_t BspOrder::MakePlane(const DepthShape& shape) {
  // Newell's normal and the mean point, in the scaled space.
  Real nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
  std::size_t count = 0;
  for (std::uint32_t l = 0; l < shape.loop_count; ++l) {
    const PointRange& r = loops_[shape.first_loop + l];
    for (std::uint32_t k = 0; k < r.count; ++k) {
      const PixelPoint& p = points_[r.first + k];
      const PixelPoint& q = points_[r.first + (k + 1) % r.count];
      const Real pz = p.z * depth_scale_, qz = q.z * depth_scale_;
      nx += (p.y - q.y) * (pz + qz);
      ny += (pz - qz) * (p.x + q.x);
      nz += (p.x - q.x) * (p.y + q.y);
      cx += p.x, cy += p.y, cz += pz;
      ++count;
    }
  }
  const Real length = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(length > 0) || !std::isfinite(length) || count < 3) return kNoPlane;
  nx /= length, ny /= length, nz /= length;
  Plane plane{nx, ny, nz * depth_scale_, -(nx * cx + ny * cy + nz * cz) / count};
  const Real tolerance = kPlanarity * image_size_;
  for (std::uint32_t l = 0; l < shape.loop_count; ++l) {
    const PointRange& r = loops_[shape.first_loop + l];
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i)
      if (!(std::abs(plane.At(points_[i])) <= tolerance)) return kNoPlane;
  }
  planes_.push_back(plane);
  return static_cast<std::uint32_t>(planes_.size() - 1);
}

void BspOrder::Sort(std::vector<std::uint32_t> ids) {
  // "i must be painted before j" for every pair that overlaps on screen; a conflict both ways.
  Adjacency after;
  if (ids.size() < 2 || !OverlapConstraints(ids, after)) {
    Partitioned(std::move(ids));
    return;
  }
  std::vector<std::uint32_t> component;
  const std::uint32_t components = StrongComponents(after, component);
  PaintComponents(ids, after, component, components);
}

bool BspOrder::OverlapConstraints(const std::vector<std::uint32_t>& ids, Adjacency& after) {
  const std::size_t n = ids.size();
  std::vector<Box> boxes(n);
  Real x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    boxes[i] = BoxOf(ids[i]);
    x0 = std::min(x0, boxes[i].x0), y0 = std::min(y0, boxes[i].y0);
    x1 = std::max(x1, boxes[i].x1), y1 = std::max(y1, boxes[i].y1);
  }
  // A grid over the shapes' boxes (points far outside the image in the border cells), about one
  // cell for four shapes, finds the pairs whose boxes meet.
  x0 = std::max(x0, -image_size_), y0 = std::max(y0, -image_size_);
  x1 = std::min(x1, 2 * image_size_), y1 = std::min(y1, 2 * image_size_);
  const Real cell = std::max<Real>(4, std::sqrt(std::max<Real>((x1 - x0) * (y1 - y0), 1) / static_cast<Real>(n))) * 2;
  const int columns = std::clamp(static_cast<int>((x1 - x0) / cell) + 1, 1, 4096);
  const int rows = std::clamp(static_cast<int>((y1 - y0) / cell) + 1, 1, 4096);
  const auto column = [&](Real x) { return std::clamp(static_cast<int>((x - x0) / cell), 0, columns - 1); };
  const auto row = [&](Real y) { return std::clamp(static_cast<int>((y - y0) / cell), 0, rows - 1); };
  // The cells' lists of boxes in one array (counted, then filled), each sorted by left edge.
  const std::size_t cells = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  std::vector<std::uint32_t> cell_start(cells + 1, 0);
  std::vector<std::pair<int, int>> first_cell(n);  // column and row of each box's corner
  const auto for_cells = [&](std::size_t i, const auto& f) {
    for (int r = first_cell[i].second; r <= row(boxes[i].y1); ++r)
      for (int c = first_cell[i].first; c <= column(boxes[i].x1); ++c) f(static_cast<std::size_t>(r) * columns + c);
  };
  for (std::size_t i = 0; i < n; ++i) {
    first_cell[i] = {column(boxes[i].x0), row(boxes[i].y0)};
    for_cells(i, [&](std::size_t k) { ++cell_start[k + 1]; });
  }
  for (std::size_t k = 0; k < cells; ++k) cell_start[k + 1] += cell_start[k];
  std::vector<std::uint32_t> in_cells(cell_start.back());
  {
    std::vector<std::uint32_t> cursor(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) for_cells(i, [&](std::size_t k) { in_cells[cursor[k]++] = static_cast<std::uint32_t>(i); });
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;  // i must be painted before j
  edges.reserve(4 * n);
  // A frame whose shapes pile up in one spot (thousands of lines through one point) would make
  // the pairs quadratic: beyond this budget the BSP tree orders everything.
  std::size_t budget = kPairsPerShape * n + 1000000;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      // Sorted by left edge, each box meets only the following ones that start before it ends.
      const std::size_t k = static_cast<std::size_t>(r) * columns + c;
      const std::span<std::uint32_t> here(in_cells.data() + cell_start[k], cell_start[k + 1] - cell_start[k]);
      std::sort(here.begin(), here.end(), [&](std::uint32_t i, std::uint32_t j) { return boxes[i].x0 < boxes[j].x0; });
      for (std::size_t u = 0; u < here.size(); ++u)
        for (std::size_t v = u + 1; v < here.size() && boxes[here[v]].x0 <= boxes[here[u]].x1; ++v) {
          if (budget-- == 0) return false;
          const std::uint32_t i = std::min(here[u], here[v]), j = std::max(here[u], here[v]);
          const Box &a = boxes[i], &b = boxes[j];
          if (a.y0 > b.y1 || b.y0 > a.y1) continue;
          // Each pair once: in the cell of the corner of the two boxes' intersection.
          if (std::max(first_cell[i].first, first_cell[j].first) != c ||
              std::max(first_cell[i].second, first_cell[j].second) != r)
            continue;
          switch (Relate(ids[i], ids[j], a, b)) {
            case Unrelated: break;
            case FirstBehind: edges.push_back({i, j}); break;
            case SecondBehind: edges.push_back({j, i}); break;
            case Conflict: edges.push_back({i, j}), edges.push_back({j, i}); break;
          }
        }
    }
  after.Build(n, edges);
  return true;
}

void BspOrder::PaintComponents(const std::vector<std::uint32_t>& ids, const Adjacency& after,
                               const std::vector<std::uint32_t>& component, std::uint32_t components) {
  const auto n = static_cast<std::uint32_t>(ids.size());
  // The components in topological order (Kahn's), farthest mean depth first among the free ones;
  // a single shape is painted as it is, a cycle by the BSP tree (whose pieces keep the whole
  // shape's relations to the others). Members and successors of the components in compressed
  // rows: a frame has about as many components as shapes.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (std::uint32_t i = 0; i < n; ++i) edges.push_back({component[i], i});
  Adjacency members;
  members.Build(components, edges);  // each component's shapes in increasing order
  edges.clear();
  std::vector<std::uint32_t> before_count(components, 0);
  std::vector<Real> depth(components, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    depth[component[i]] += pieces_[ids[i]].shape.depth / static_cast<Real>(members[component[i]].size());
    for (const std::uint32_t j : after[i])
      if (component[i] != component[j]) {
        edges.push_back({component[i], component[j]});
        ++before_count[component[j]];
      }
  }
  Adjacency next;
  next.Build(components, edges);
  edges = {};
  const auto later = [&](std::uint32_t a, std::uint32_t b) {
    return depth[a] != depth[b] ? depth[a] < depth[b] : members[a].front() > members[b].front();
  };
  std::vector<std::uint32_t> free;
  for (std::uint32_t c = 0; c < components; ++c)
    if (before_count[c] == 0) free.push_back(c);
  std::make_heap(free.begin(), free.end(), later);
  while (!free.empty()) {
    std::pop_heap(free.begin(), free.end(), later);
    const std::uint32_t c = free.back();
    free.pop_back();
    if (members[c].size() == 1) {
      out_.push_back(pieces_[ids[members[c].front()]].shape);
    } else {
      std::vector<std::uint32_t> cycle;
      for (const std::uint32_t i : members[c]) cycle.push_back(ids[i]);
      Partitioned(std::move(cycle));
    }
    for (const std::uint32_t d : next[c])
      if (--before_count[d] == 0) {
        free.push_back(d);
        std::push_heap(free.begin(), free.end(), later);
      }
  }
}

BspOrder::Box BspOrder::BoxOf(std::uint32_t id) const {
  const DepthShape& s = pieces_[id].shape;
  Box box{INFINITY, INFINITY, -INFINITY, -INFINITY, INFINITY, -INFINITY, s.loop_count == 1};
  for (std::uint32_t l = 0; l < s.loop_count; ++l) {
    const PointRange& r = loops_[s.first_loop + l];
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i) {
      const PixelPoint& p = points_[i];
      box.x0 = std::min(box.x0, p.x), box.x1 = std::max(box.x1, p.x);
      box.y0 = std::min(box.y0, p.y), box.y1 = std::max(box.y1, p.y);
      box.z0 = std::min(box.z0, p.z), box.z1 = std::max(box.z1, p.z);
    }
  }
  if (!IsArea(s)) {
    const Real widen = 0.5 * paints_[s.paint].width + 1;
    box.x0 -= widen, box.y0 -= widen, box.x1 += widen, box.y1 += widen;
    return box;
  }
  // Convex: every turn of the loop the same way.
  const PointRange& r = loops_[s.first_loop];
  int sign = 0;
  for (std::uint32_t k = 0; k < r.count && box.convex; ++k) {
    const PixelPoint &a = points_[r.first + k], &b = points_[r.first + (k + 1) % r.count],
                     &c = points_[r.first + (k + 2) % r.count];
    const Real turn = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    const int t = turn > 0 ? 1 : turn < 0 ? -1 : 0;
    if (t != 0 && sign != 0 && t != sign) box.convex = false;
    if (t != 0) sign = t;
  }
  return box;
}

BspOrder::Relation BspOrder::Relate(std::uint32_t a, std::uint32_t b, const Box& box_a, const Box& box_b) {
  const DepthShape &s = pieces_[a].shape, &t = pieces_[b].shape;
  const bool area_a = IsArea(s), area_b = IsArea(t);
  if (!area_a && !area_b) return RelateSegments(a, b);
  // Apart in depth: the farther first, whether or not they overlap on screen (a needless
  // constraint of this kind agrees with every order by depth, and is cheaper than the test). An
  // area meets a segment with its depths moved back (ForSegments).
  const Real tolerance = epsilon_ / depth_scale_;
  const Real shift_a = area_a && !area_b ? SegmentShift(a) : 0, shift_b = area_b && !area_a ? SegmentShift(b) : 0;
  const Real a0 = box_a.z0 + shift_a, a1 = box_a.z1 + shift_a, b0 = box_b.z0 + shift_b, b1 = box_b.z1 + shift_b;
  if (a0 >= b1 - tolerance && a1 > b0) return FirstBehind;
  if (b0 >= a1 - tolerance && b1 > a0) return SecondBehind;
  if (box_a.convex && box_b.convex) {
    const Real margin = !area_a ? 0.5 * paints_[s.paint].width + 1 : !area_b ? 0.5 * paints_[t.paint].width + 1 : 0;
    if (!Overlap(a, b, margin)) return Unrelated;
  }
  // Where two shapes overlap on screen, one wholly in front of the other's plane is in front.
  const int b_of_a = SideOf(b, a), a_of_b = SideOf(a, b);
  // In one plane (a segment in an area's plane included): drawing order.
  if ((b_of_a == 0 && (a_of_b == 0 || !area_b)) || (a_of_b == 0 && !area_a)) return s.order < t.order ? FirstBehind : SecondBehind;
  if (b_of_a == 1 || a_of_b == -1) return FirstBehind;
  if (b_of_a == -1 || a_of_b == 1) return SecondBehind;
  return Conflict;
}

// Two lines are ordered where they come nearest on screen (where they cross, or a point of the
// stretch they share): the farther there first, and at one depth there (two lines drawn on each
// other) in drawing order, as a depth buffer's "less or equal" paints the later one on top. Lines
// farther apart on screen than their half widths and a pixel are not related.
BspOrder::Relation BspOrder::RelateSegments(std::uint32_t a, std::uint32_t b) const {
  const DepthShape &s = pieces_[a].shape, &t = pieces_[b].shape;
  const auto by_order = [&] { return s.order < t.order ? FirstBehind : SecondBehind; };
  const PointRange &ra = loops_[s.first_loop], &rb = loops_[t.first_loop];
  if (s.loop_count != 1 || t.loop_count != 1 || ra.count != 2 || rb.count != 2)  // by mean depth
    return s.depth > t.depth || (s.depth == t.depth && s.order < t.order) ? FirstBehind : SecondBehind;
  const PixelPoint &p = points_[ra.first], &p1 = points_[ra.first + 1], &q = points_[rb.first], &q1 = points_[rb.first + 1];
  // The nearest points p + u (p1 − p) and q + v (q1 − q) on screen (Ericson, Real-Time Collision
  // Detection 5.1.9), u and v in [0, 1].
  const Real dx = p1.x - p.x, dy = p1.y - p.y, ex = q1.x - q.x, ey = q1.y - q.y, rx = p.x - q.x, ry = p.y - q.y;
  const Real aa = dx * dx + dy * dy, ee = ex * ex + ey * ey, f = ex * rx + ey * ry;
  Real u = 0, v = 0;
  if (aa <= 0 && ee > 0) {
    v = std::clamp(f / ee, Real{0}, Real{1});
  } else if (aa > 0) {
    const Real c = dx * rx + dy * ry;
    if (ee <= 0) {
      u = std::clamp(-c / aa, Real{0}, Real{1});
    } else {
      const Real bb = dx * ex + dy * ey, denominator = aa * ee - bb * bb;
      u = denominator > 0 ? std::clamp((bb * f - c * ee) / denominator, Real{0}, Real{1}) : 0;
      v = (bb * u + f) / ee;
      if (v < 0) v = 0, u = std::clamp(-c / aa, Real{0}, Real{1});
      else if (v > 1) v = 1, u = std::clamp((bb - c) / aa, Real{0}, Real{1});
    }
  }
  const Real gx = rx + u * dx - v * ex, gy = ry + u * dy - v * ey;
  const Real reach = 0.5 * (paints_[s.paint].width + paints_[t.paint].width) + 1;
  if (gx * gx + gy * gy > reach * reach) return Unrelated;
  // A depth buffer gives a line's fragments the depth of its centre line beside them, so where
  // two lines overlap their depths differ from those at the nearest points by up to the lines'
  // depth slopes times their reach: closer than that (curves drawn on one surface crossing each
  // other, lines on each other) the pixels go either way, and drawing order decides.
  const Real zs = p.z + u * (p1.z - p.z), zt = q.z + v * (q1.z - q.z);
  const Real slopes = std::abs(p1.z - p.z) / std::max<Real>(std::sqrt(aa), 1) * (0.5 * paints_[s.paint].width + 1) +
                      std::abs(q1.z - q.z) / std::max<Real>(std::sqrt(ee), 1) * (0.5 * paints_[t.paint].width + 1);
  if (std::abs(zs - zt) <= std::max(epsilon_ / depth_scale_, slopes)) return by_order();
  return zs > zt ? FirstBehind : SecondBehind;
}

int BspOrder::SideOf(std::uint32_t id, std::uint32_t by) {
  const std::uint32_t plane_id = pieces_[by].plane;
  if (plane_id == kNoPlane) return 2;
  const Plane& plane = planes_[plane_id];
  if (plane.c == 0) return 2;  // seen edge-on: no side is in front
  const Side side = Classify(id, plane, plane_id);
  if (side == Coplanar) return 0;
  if (side == Straddles) return 2;
  // The eye is at z → −∞: on the negative side when c > 0.
  return (side == Negative) == (plane.c > 0) ? 1 : -1;
}

// The separating axis test of two convex outlines (a segment is one of two points), apart by
// `margin` (a stroke's half width); touching counts as apart.
bool BspOrder::Overlap(std::uint32_t a, std::uint32_t b, Real margin) const {
  const PointRange ra = loops_[pieces_[a].shape.first_loop], rb = loops_[pieces_[b].shape.first_loop];
  const Real tolerance = epsilon_;
  const auto separated_along = [&](Real nx, Real ny) {
    const Real length = std::sqrt(nx * nx + ny * ny);
    if (!(length > 0)) return false;
    Real a0 = INFINITY, a1 = -INFINITY, b0 = INFINITY, b1 = -INFINITY;
    for (std::uint32_t i = ra.first; i < ra.first + ra.count; ++i) {
      const Real d = nx * points_[i].x + ny * points_[i].y;
      a0 = std::min(a0, d), a1 = std::max(a1, d);
    }
    for (std::uint32_t i = rb.first; i < rb.first + rb.count; ++i) {
      const Real d = nx * points_[i].x + ny * points_[i].y;
      b0 = std::min(b0, d), b1 = std::max(b1, d);
    }
    return std::max(b0 - a1, a0 - b1) >= (margin - tolerance) * length;
  };
  for (const PointRange& r : {ra, rb}) {
    for (std::uint32_t k = 0; k < r.count; ++k) {
      const PixelPoint &p = points_[r.first + k], &q = points_[r.first + (k + 1) % r.count];
      if (separated_along(q.y - p.y, p.x - q.x)) return false;
      if (r.count == 2 && separated_along(q.x - p.x, q.y - p.y)) return false;  // a segment's ends
      if (r.count == 2) break;
    }
  }
  return true;
}

void BspOrder::Partition(std::vector<std::uint32_t> ids) {
  Choice choice;
  if (ids.size() <= 1 || pieces_.size() > max_pieces_ || !ChoosePlane(ids, choice)) {
    EmitLeaf(ids);
    return;
  }
  std::vector<std::uint32_t> positive, negative, coplanar;
  if (choice.id == kNoPlane && !Separates(ids, choice.plane)) choice = FirstSplitter(ids);
  const bool along_rays = choice.id == kNoPlane;
  for (const std::uint32_t id : ids) {
    switch (Classify(id, choice.plane, choice.id)) {
      case Coplanar:
        // Beside a plane along the view rays nothing is in front of anything: what lies in it may
        // go to either side.
        (along_rays ? positive : coplanar).push_back(id);
        break;
      case Positive: positive.push_back(id); break;
      case Negative: negative.push_back(id); break;
      case Straddles: {
        std::uint32_t p, n;
        Split(id, p, n);
        if (p != kNoPlane) positive.push_back(p);
        if (n != kNoPlane) negative.push_back(n);
        break;
      }
    }
  }
  if (along_rays) {
    // Both sides are ordered, then merged (the top of the stack is done first).
    const std::size_t first = marks_.size();
    marks_.push_back(out_.size());
    marks_.push_back(0);
    stack_.push_back({Task::Merge, {}, first, first + 1});
    stack_.push_back({Task::Cell, std::move(positive)});
    stack_.push_back({Task::Mark, {}, first + 1});
    stack_.push_back({Task::Cell, std::move(negative)});
    return;
  }
  // The eye is at z → −∞: on the negative side when c > 0.
  const bool positive_is_far = choice.plane.c > 0;
  std::vector<std::uint32_t>& far = positive_is_far ? positive : negative;
  std::vector<std::uint32_t>& near = positive_is_far ? negative : positive;
  std::stable_sort(coplanar.begin(), coplanar.end(), [this](std::uint32_t a, std::uint32_t b) {
    return pieces_[a].shape.order < pieces_[b].shape.order;
  });
  // The top of the stack is done first: far side, the plane, near side.
  if (!near.empty()) stack_.push_back({Task::Cell, std::move(near)});
  if (!coplanar.empty()) stack_.push_back({Task::Emit, std::move(coplanar)});
  if (!far.empty()) stack_.push_back({Task::Cell, std::move(far)});
}

// Whether a plane along the view rays leaves something on each side (else the cell would come
// back unchanged, as when all of it lies in that plane).
bool BspOrder::Separates(const std::vector<std::uint32_t>& ids, const Plane& plane) {
  bool positive = false, negative = false;
  for (const std::uint32_t id : ids) {
    const Side side = Classify(id, plane, kNoPlane);
    positive = positive || side != Negative;
    negative = negative || side == Negative || side == Straddles;
    if (positive && negative) return true;
  }
  return false;
}

BspOrder::Choice BspOrder::FirstSplitter(const std::vector<std::uint32_t>& ids) const {
  for (const std::uint32_t id : ids)
    if (pieces_[id].plane != kNoPlane) return {planes_[pieces_[id].plane], pieces_[id].plane};
  return {};
}

// Segments and non-planar polygons that no plane separates: by mean depth, then drawing order.
void BspOrder::EmitLeaf(std::vector<std::uint32_t>& ids) {
  std::sort(ids.begin(), ids.end(), [this](std::uint32_t a, std::uint32_t b) {
    const DepthShape &s = pieces_[a].shape, &t = pieces_[b].shape;
    return s.depth != t.depth ? s.depth > t.depth : s.order < t.order;
  });
  for (const std::uint32_t id : ids) out_.push_back(pieces_[id].shape);
}

bool BspOrder::ChoosePlane(const std::vector<std::uint32_t>& ids, Choice& choice) {
  std::vector<std::uint32_t> splitters;
  for (const std::uint32_t id : ids)
    if (pieces_[id].plane != kNoPlane) splitters.push_back(id);
  if (splitters.empty()) return false;
  choice = {planes_[pieces_[splitters.front()].plane], pieces_[splitters.front()].plane};
  if (ids.size() <= 2 || splitters.size() == 1) return true;
  std::vector<std::uint32_t> sample;
  const std::size_t step = std::max<std::size_t>(1, ids.size() / kSample);
  for (std::size_t i = 0; i < ids.size() && sample.size() < kSample; i += step) sample.push_back(ids[i]);
  const bool large = ids.size() > kBalancedCell;
  Real best = INFINITY;
  const std::size_t candidates = std::min(kCandidates, splitters.size());
  for (std::size_t k = 0; k < candidates; ++k) {
    const std::uint32_t plane_id = pieces_[splitters[k * splitters.size() / candidates]].plane;
    const Real score = Score(sample, planes_[plane_id], plane_id, large);
    if (score < best) best = score, choice = {planes_[plane_id], plane_id};
    if (!large && best == 0) return true;  // nothing cut: as good as it gets in a small cell
  }
  if (!large) return true;
  // A plane along the view rays through the median of the sample, across its wider extent.
  std::vector<Real> xs, ys;
  for (const std::uint32_t id : sample) {
    const DepthShape& s = pieces_[id].shape;
    const PixelPoint& p = points_[loops_[s.first_loop].first];
    xs.push_back(p.x);
    ys.push_back(p.y);
  }
  const auto [x0, x1] = std::minmax_element(xs.begin(), xs.end());
  const auto [y0, y1] = std::minmax_element(ys.begin(), ys.end());
  const bool across_x = *x1 - *x0 >= *y1 - *y0;
  std::vector<Real>& values = across_x ? xs : ys;
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  const Real median = values[values.size() / 2];
  const Plane along = across_x ? Plane{1, 0, 0, -median} : Plane{0, 1, 0, -median};
  if (Score(sample, along, kNoPlane, true) < best) choice = {along, kNoPlane};
  return true;
}

Real BspOrder::Score(const std::vector<std::uint32_t>& sample, const Plane& plane, std::uint32_t plane_id, bool balance) {
  Real cuts = 0, positive = 0, negative = 0;
  for (const std::uint32_t id : sample) {
    switch (Classify(id, plane, plane_id)) {
      case Coplanar: break;
      case Positive: ++positive; break;
      case Negative: ++negative; break;
      case Straddles: ++cuts, ++positive, ++negative; break;
    }
  }
  return kCutCost * cuts + (balance ? std::abs(positive - negative) : 0);
}

// The far side is where c points; z − Δz on the moved plane is z on the plane, so d changes by
// −c Δz with Δz = reach · max( |dz/dx|, |dz/dy| ) = reach · max( |a|, |b| ) / |c|, and at most
// the whole depth range (the renderers clamp the moved depth to the far plane).
BspOrder::Plane BspOrder::ForSegments(const Plane& plane) const {
  if (!(line_reach_ > 0) || plane.c == 0) return plane;
  const Real shift = std::min(line_reach_ * std::max(std::abs(plane.a), std::abs(plane.b)), 2 * std::abs(plane.c));
  return {plane.a, plane.b, plane.c, plane.d - std::copysign(shift, plane.c)};
}

Real BspOrder::SegmentShift(std::uint32_t id) const {
  const std::uint32_t plane_id = pieces_[id].plane;
  if (!(line_reach_ > 0) || plane_id == kNoPlane) return 0;
  const Plane& plane = planes_[plane_id];
  const Real slope = std::max(std::abs(plane.a), std::abs(plane.b));
  return plane.c == 0 ? 2 : std::min(line_reach_ * slope / std::abs(plane.c), Real{2});
}

BspOrder::Side BspOrder::Classify(std::uint32_t id, const Plane& splitter, std::uint32_t plane_id) {
  const Piece& piece = pieces_[id];
  if (plane_id != kNoPlane && piece.plane == plane_id) return Coplanar;
  // A segment meets a filled shape's plane moved back; a plane along the view rays stays.
  const Plane plane = plane_id != kNoPlane && !IsArea(piece.shape) ? ForSegments(splitter) : splitter;
  Real high = 0, low = 0;  // the farthest points on either side
  dist_.clear();
  for (std::uint32_t l = 0; l < piece.shape.loop_count; ++l) {
    const PointRange& r = loops_[piece.shape.first_loop + l];
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i) {
      const Real d = plane.At(points_[i]);
      dist_.push_back(d);
      high = std::max(high, d);
      low = std::min(low, d);
    }
  }
  const bool positive = high > epsilon_, negative = low < -epsilon_;
  if (positive && negative && piece.plane != kNoPlane) {
    // An area that only grazes the plane is not cut (see kGraze).
    if (-low <= graze_) return Positive;
    if (high <= graze_) return Negative;
  }
  return positive ? (negative ? Straddles : Positive) : (negative ? Negative : Coplanar);
}

void BspOrder::Split(std::uint32_t id, std::uint32_t& positive, std::uint32_t& negative) {
  const Piece piece = pieces_[id];  // a copy: AddPiece grows pieces_
  const bool segment = !IsArea(piece.shape);
  const auto side = [this](Real d) { return d > epsilon_ ? 1 : d < -epsilon_ ? -1 : 0; };
  positive_loops_.clear();
  negative_loops_.clear();
  std::size_t k = 0;  // index into dist_, which Classify filled for this piece
  for (std::uint32_t l = 0; l < piece.shape.loop_count; ++l) {
    const PointRange r = loops_[piece.shape.first_loop + l];
    std::vector<PixelPoint> pos, neg;
    // Sutherland–Hodgman: points on the plane belong to both pieces; an edge from one side to
    // the other gets a point where it crosses (|d| > ε at both ends, so no division by zero).
    const std::uint32_t edges = segment ? r.count - 1 : r.count;
    for (std::uint32_t i = 0; i < r.count; ++i) {
      const PixelPoint& p = points_[r.first + i];
      const Real dp = dist_[k + i];
      const int sp = side(dp);
      if (sp >= 0) pos.push_back(p);
      if (sp <= 0) neg.push_back(p);
      if (i >= edges) continue;
      const std::uint32_t j = (i + 1) % r.count;
      const Real dq = dist_[k + j];
      const int sq = side(dq);
      if (sp * sq < 0) {
        const PixelPoint x = Between(p, points_[r.first + j], dp / (dp - dq));
        pos.push_back(x);
        neg.push_back(x);
      }
    }
    k += r.count;
    const auto keep = [segment](const std::vector<PixelPoint>& loop) {
      return segment ? loop.size() == 2 : loop.size() >= 3 && std::abs(SignedArea(loop)) > kMinPieceArea;
    };
    if (keep(pos)) positive_loops_.push_back(std::move(pos));
    if (keep(neg)) negative_loops_.push_back(std::move(neg));
  }
  positive = positive_loops_.empty() ? kNoPlane : AddPiece(piece, positive_loops_);
  negative = negative_loops_.empty() ? kNoPlane : AddPiece(piece, negative_loops_);
}

std::uint32_t BspOrder::AddPiece(const Piece& parent, const std::vector<std::vector<PixelPoint>>& loops) {
  Piece piece = parent;
  piece.shape.first_loop = static_cast<std::uint32_t>(loops_.size());
  piece.shape.loop_count = static_cast<std::uint32_t>(loops.size());
  Real sum = 0;
  std::size_t count = 0;
  for (const std::vector<PixelPoint>& loop : loops) {
    loops_.push_back({static_cast<std::uint32_t>(points_.size()), static_cast<std::uint32_t>(loop.size())});
    points_.insert(points_.end(), loop.begin(), loop.end());
    for (const PixelPoint& p : loop) sum += p.z;
    count += loop.size();
  }
  piece.shape.depth = sum / static_cast<Real>(count);
  pieces_.push_back(piece);
  return static_cast<std::uint32_t>(pieces_.size() - 1);
}

}  // namespace og::vector
