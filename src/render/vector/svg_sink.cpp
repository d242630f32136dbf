#include "svg_sink.h"

#include <algorithm>
#include <cmath>

#include "../frontend/png_memory.h"

namespace og::vector {

namespace {

constexpr int kDecimals = 2;  // 1/100 pixel
// The enclosing group's stroke width, so that the fills' seams (this wide) need not repeat it.
constexpr Real kGroupStrokeWidth = 0.5;
constexpr int kPngLevel = 6;  // zlib's default: the data URIs are most of such a file

void Hex(OutputBuffer& out, const Color& c) {
  static constexpr char kDigits[] = "0123456789abcdef";
  const auto byte = [](float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255 + 0.5f); };
  const int bytes[3] = {byte(c.r), byte(c.g), byte(c.b)};
  char text[7] = {'#'};
  for (int i = 0; i < 3; ++i) {
    text[1 + 2 * i] = kDigits[bytes[i] >> 4];
    text[2 + 2 * i] = kDigits[bytes[i] & 15];
  }
  out << std::string_view(text, 7);
}

// Surfaces are written in units of 1/20 pixel: integers (a vertex moves by at most 1/40 pixel,
// a tenth of the seam stroke on either side of an outline).
constexpr Real kSurfaceScale = 20;

long long Scaled(Real v) { return std::llround(v * kSurfaceScale); }

int Byte(float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255 + 0.5f); }

// `#rgb` where each byte repeats its digit, else `#rrggbb` (as Hex).
void ShortHex(OutputBuffer& out, const Color& c) {
  const int bytes[3] = {Byte(c.r), Byte(c.g), Byte(c.b)};
  if (std::all_of(bytes, bytes + 3, [](int b) { return b % 17 == 0; })) {
    static constexpr char kDigits[] = "0123456789abcdef";
    const char text[4] = {'#', kDigits[bytes[0] / 17], kDigits[bytes[1] / 17], kDigits[bytes[2] / 17]};
    out << std::string_view(text, 4);
    return;
  }
  Hex(out, c);
}

// A colour as the file writes it back (each channel to 8 bits).
Color Written(const Color& c) {
  return {static_cast<float>(Byte(c.r)) / 255, static_cast<float>(Byte(c.g)) / 255, static_cast<float>(Byte(c.b)) / 255, c.a};
}

float Channel(const Color& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : c.b; }

// The channel that changes most from a to b.
int MainChannel(const Color& a, const Color& b) {
  int k = 0;
  for (int c = 1; c < 3; ++c)
    if (std::abs(Channel(b, c) - Channel(a, c)) > std::abs(Channel(b, k) - Channel(a, k))) k = c;
  return k;
}

// The largest difference (0 to 1) between the colours at the corners and what a linear
// gradient from p (colour low) to q (colour high), padded beyond, paints there.
float PaintedError(const PixelPoint& p, const PixelPoint& q, const Color& low, const Color& high,
                   std::span<const PixelPoint> corners, std::span<const Color> colors) {
  const Real dx = q.x - p.x, dy = q.y - p.y, length2 = dx * dx + dy * dy;
  float error = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const auto t = static_cast<float>(length2 > 0 ? std::clamp(((corners[i].x - p.x) * dx + (corners[i].y - p.y) * dy) / length2, 0.0, 1.0) : 0.0);
    for (int k = 0; k < 3; ++k)
      error = std::max(error, std::abs(Channel(low, k) + (Channel(high, k) - Channel(low, k)) * t - Channel(colors[i], k)));
  }
  return error;
}

// Ids in base 62, a letter first (an XML name).
void Id(OutputBuffer& out, int id) {
  static constexpr char kDigits[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  out << kDigits[id % 52];
  char rest[8];
  int n = 0;
  for (int r = id / 52; r > 0; r /= 62) rest[n++] = kDigits[r % 62];
  while (n > 0) out << rest[--n];
}

}  // namespace

void SvgSink::Begin(int width, int height, const Color& background) {
  out_ << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"";
  out_.Integer(width) << "\" height=\"";
  out_.Integer(height) << "\" viewBox=\"0 0 ";
  out_.Integer(width) << ' ';
  out_.Integer(height) << "\">\n";
  if (!background.none && background.a > 0) {
    out_ << "<rect width=\"";
    out_.Integer(width) << "\" height=\"";
    out_.Integer(height) << '"';
    Colour("fill", background);
    out_ << "/>\n";
  }
  // xml:space keeps the spaces of labels (which count for their alignment).
  out_ << "<g stroke-linecap=\"round\" stroke-linejoin=\"round\" font-family=\"DejaVu Sans\" xml:space=\"preserve\" stroke-width=\"";
  out_.Fixed(kGroupStrokeWidth, 3) << "\">\n";
}

void SvgSink::PlainPath() {
  out_ << "<path d=\"";
  for (const Step& step : path_) {
    out_ << step.command;
    if (step.command == 'Z') continue;
    if (step.command == 'A') {
      // rx ry rotation large-arc sweep: sweep 1 turns toward increasing angles, as the sink's
      // arcs do. The viewer finds the centre from the end points and the radius. For half a
      // turn that is ill-conditioned: with the numbers rounded to 1/100 pixel, a radius 0.005
      // too large for the chord moves the centre by sqrt(2 r 0.005), 0.7 pixels for r = 50. Up
      // to a quarter turn the centre moves by about the rounding, so arcs are written in
      // quarters at most.
      out_.Fixed(step.r, kDecimals) << ' ';
      out_.Fixed(step.r, kDecimals) << " 0 0 1 ";
    }
    out_.Fixed(step.x, kDecimals) << ' ';
    out_.Fixed(step.y, kDecimals);
  }
}

void SvgSink::MoveTo(Real x, Real y) { Point('M', x, y); }

void SvgSink::LineTo(Real x, Real y) { Point('L', x, y); }

void SvgSink::Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) {
  Point(connect ? 'L' : 'M', cx + r * std::cos(a1), cy + r * std::sin(a1));
  const int pieces = std::max(1, static_cast<int>(std::ceil((a2 - a1) / PI_2 - 1e-9)));
  for (int i = 1; i <= pieces; ++i) {
    const Real t = a1 + (a2 - a1) * i / pieces;
    ArcTo(r, cx + r * std::cos(t), cy + r * std::sin(t));
  }
}

void SvgSink::Circle(Real cx, Real cy, Real r) {
  Point('M', cx + r, cy);
  ArcTo(r, cx, cy + r);
  ArcTo(r, cx - r, cy);
  ArcTo(r, cx, cy - r);
  ArcTo(r, cx + r, cy);
  path_.push_back({'Z'});
}

void SvgSink::ClosePath() {
  if (!path_.empty()) path_.push_back({'Z'});
}

void SvgSink::Colour(const char* attribute, const Color& c) {
  out_ << ' ' << attribute << "=\"";
  Hex(out_, c);
  out_ << '"';
  if (c.a < 1) {
    out_ << ' ' << attribute << "-opacity=\"";
    out_.Fixed(std::max(0.0f, c.a), 3) << '"';
  }
}

void SvgSink::SeamWidth(Real width) {
  if (width == kGroupStrokeWidth) return;
  out_ << " stroke-width=\"";
  out_.Fixed(width, 3) << '"';
}

void SvgSink::Paint(const PathPaint& paint) {
  if (path_.empty()) return;  // every point was clipped away
  if (paint.op != PathPaint::Stroke && paint.seam > 0 &&
      std::none_of(path_.begin(), path_.end(), [](const Step& s) { return s.command == 'A'; })) {
    SurfacePath();
    path_.clear();
    SurfacePaint(paint);
    return;
  }
  LeaveSurfaces();
  PlainPath();
  path_.clear();
  out_ << '"';
  if (paint.op == PathPaint::Stroke) {
    out_ << " fill=\"none\"";
    Colour("stroke", paint.color);
    out_ << " stroke-width=\"";
    out_.Fixed(paint.width, 3) << "\"/>\n";
    return;
  }
  Colour("fill", paint.color);
  if (paint.op == PathPaint::FillEvenOdd) out_ << " fill-rule=\"evenodd\"";
  if (paint.seam > 0) {
    Colour("stroke", paint.color);
    SeamWidth(paint.seam);
  }
  out_ << "/>\n";
}

void SvgSink::EnterSurfaces() {
  if (surfaces_) return;
  surfaces_ = true;
  out_ << "<g transform=\"scale(.05)\" stroke-width=\"";
  out_.Fixed(kGroupStrokeWidth * kSurfaceScale, 3) << "\" fill=\"currentColor\" stroke=\"currentColor\">\n";
}

void SvgSink::LeaveSurfaces() {
  if (!surfaces_) return;
  surfaces_ = false;
  out_ << "</g>\n";
}

void SvgSink::BeginSurfacePath() {
  if (path_open_) return;
  EnterSurfaces();
  out_ << "<path d=\"";
  path_open_ = true;
}

void SvgSink::Loop(std::span<const PixelPoint> corners, bool closed) {
  if (corners.empty() || (closed && Collapses(corners))) return;
  // A minus sign separates two numbers as well as a space does.
  const auto number = [&](long long v, bool first) {
    if (!first && v >= 0) out_ << ' ';
    out_.Integer(v);
  };
  long long x = Scaled(corners[0].x), y = Scaled(corners[0].y);
  if (!path_open_ || !loop_closed_) {
    BeginSurfacePath();
    out_ << 'M';
    number(x, true);
    number(y, false);
  } else {
    // After `z` the current point is the last loop's first corner.
    out_ << 'm';
    number(x - loop_x_, true);
    number(y - loop_y_, false);
  }
  loop_x_ = x, loop_y_ = y, loop_closed_ = closed;
  bool first = true;
  for (std::size_t k = 1; k < corners.size(); ++k) {
    const long long px = Scaled(corners[k].x), py = Scaled(corners[k].y);
    if (px == x && py == y) continue;
    if (first) out_ << 'l';
    number(px - x, first);
    number(py - y, false);
    first = false;
    x = px, y = py;
  }
  if (closed) out_ << 'z';
}

// Whether a closed loop's corners rounded to the surfaces' grid enclose less than kSliverArea: a
// sliver the outlines' simplification or the rounding made (a thin spike, three corners in one
// point), which the seams of the pieces around it cover.
bool SvgSink::Collapses(std::span<const PixelPoint> corners) {
  long long twice = 0;
  const long long x0 = Scaled(corners[0].x), y0 = Scaled(corners[0].y);
  for (std::size_t i = 1; i + 1 < corners.size(); ++i)
    twice += (Scaled(corners[i].x) - x0) * (Scaled(corners[i + 1].y) - y0) -
             (Scaled(corners[i + 1].x) - x0) * (Scaled(corners[i].y) - y0);
  return static_cast<Real>(std::llabs(twice)) < 2 * kSliverArea * kSurfaceScale * kSurfaceScale;
}

void SvgSink::SurfacePath() {
  loop_points_.clear();
  bool closed = false;
  for (const Step& step : path_) {
    if (step.command == 'M' && !loop_points_.empty()) {
      Loop(loop_points_, false);
      loop_points_.clear();
    }
    if (step.command == 'Z') {
      Loop(loop_points_, true);
      loop_points_.clear();
      closed = true;
      continue;
    }
    loop_points_.push_back({step.x, step.y});
  }
  if (!loop_points_.empty() || !closed) Loop(loop_points_, false);
}

void SvgSink::SurfacePaint(const PathPaint& paint) {
  if (!path_open_) return;
  path_open_ = false;
  out_ << "\" color=\"";
  ShortHex(out_, paint.color);
  out_ << '"';
  if (paint.op == PathPaint::FillEvenOdd) out_ << " fill-rule=\"evenodd\"";
  SurfaceSeam(paint.seam);
  out_ << "/>\n";
}

void SvgSink::SurfaceSeam(Real width) {
  if (!(width > 0)) {
    out_ << " stroke=\"none\"";
  } else if (width != kGroupStrokeWidth) {
    out_ << " stroke-width=\"";
    out_.Fixed(width * kSurfaceScale, 3) << '"';
  }
}

SvgGradient::SvgGradient(const ShadedPiece& piece) {
  const std::size_t n = piece.corners.size();
  Real mx = 0, my = 0;
  for (const PixelPoint& p : piece.corners) mx += p.x / n, my += p.y / n;
  Real mean[3] = {0, 0, 0};
  for (const Color& c : piece.colors) mean[0] += c.r / n, mean[1] += c.g / n, mean[2] += c.b / n;
  const auto channel = [&](std::size_t i, int k) -> Real {
    const Color& c = piece.colors[i];
    return (k == 0 ? c.r : k == 1 ? c.g : c.b) - mean[k];
  };
  // The gradient of each channel by least squares: A g = Σ d (c − c̄), A = Σ d dᵀ.
  Real axx = 0, axy = 0, ayy = 0, b[3][2] = {};
  for (std::size_t i = 0; i < n; ++i) {
    const Real dx = piece.corners[i].x - mx, dy = piece.corners[i].y - my;
    axx += dx * dx, axy += dx * dy, ayy += dy * dy;
    for (int k = 0; k < 3; ++k) b[k][0] += dx * channel(i, k), b[k][1] += dy * channel(i, k);
  }
  const Real det = axx * ayy - axy * axy;
  if (!(std::abs(det) > 1e-12 * (axx * ayy + 1e-300))) return;
  // The direction v of steepest change: the leading eigenvector of Σ g gᵀ.
  Real mxx = 0, mxy = 0, myy = 0;
  for (int k = 0; k < 3; ++k) {
    const Real gx = (ayy * b[k][0] - axy * b[k][1]) / det, gy = (axx * b[k][1] - axy * b[k][0]) / det;
    mxx += gx * gx, mxy += gx * gy, myy += gy * gy;
  }
  const Real half_trace = (mxx + myy) / 2, root = std::sqrt(std::max(0.0, half_trace * half_trace - (mxx * myy - mxy * mxy)));
  const Real largest = half_trace + root;
  Real vx = mxy, vy = largest - mxx;
  if (std::abs(mxx - largest) < std::abs(myy - largest)) vx = largest - myy, vy = mxy;
  const Real length = std::hypot(vx, vy);
  if (!(length > 0)) return;
  vx /= length, vy /= length;
  // The colours along v: c̄ + β t by least squares on the corners, t = v·(p − p̄).
  Real t_low = HUGE_VAL, t_high = -HUGE_VAL, tt = 0, beta[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const Real t = vx * (piece.corners[i].x - mx) + vy * (piece.corners[i].y - my);
    t_low = std::min(t_low, t), t_high = std::max(t_high, t), tt += t * t;
    for (int k = 0; k < 3; ++k) beta[k] += t * channel(i, k);
  }
  if (!(tt > 0)) return;
  const auto at = [&](Real t) {
    const auto value = [&](int k) { return static_cast<float>(std::clamp(mean[k] + beta[k] / tt * t, 0.0, 1.0)); };
    return Color(value(0), value(1), value(2), piece.colors[0].a);
  };
  x1 = mx + t_low * vx, y1 = my + t_low * vy, x2 = mx + t_high * vx, y2 = my + t_high * vy;
  from = at(t_low);
  to = at(t_high);
  constexpr float kLevel = 1.0f / 255;
  flat = std::max({std::abs(to.r - from.r), std::abs(to.g - from.g), std::abs(to.b - from.b)}) <= kLevel;
}

namespace {

// The largest difference (0 to 1) between the corners' colours and what the fit paints there:
// the gradient's colour along its direction, or for a flat fit the corners' mean.
float FitError(const SvgGradient& fit, const ShadedPiece& piece) {
  Color mean(0, 0, 0);
  const auto n = static_cast<float>(piece.colors.size());
  for (const Color& c : piece.colors) mean = {mean.r + c.r / n, mean.g + c.g / n, mean.b + c.b / n};
  const Real dx = fit.x2 - fit.x1, dy = fit.y2 - fit.y1, length2 = dx * dx + dy * dy;
  float error = 0;
  for (std::size_t i = 0; i < piece.corners.size(); ++i) {
    Color at = mean;
    if (!fit.flat && length2 > 0) {
      const auto t = static_cast<float>(std::clamp(((piece.corners[i].x - fit.x1) * dx + (piece.corners[i].y - fit.y1) * dy) / length2, 0.0, 1.0));
      at = {fit.from.r + (fit.to.r - fit.from.r) * t, fit.from.g + (fit.to.g - fit.from.g) * t, fit.from.b + (fit.to.b - fit.from.b) * t};
    }
    const Color& c = piece.colors[i];
    error = std::max({error, std::abs(c.r - at.r), std::abs(c.g - at.g), std::abs(c.b - at.b)});
  }
  return error;
}

}  // namespace

std::size_t SvgSink::Group(std::span<const ShadedPiece> pieces) {
  const ShadedPiece& first = pieces.front();
  if (!(first.flat.color.a >= 1)) return 1;
  group_corners_.assign(first.corners.begin(), first.corners.end());
  group_colors_.assign(first.colors.begin(), first.colors.end());
  std::size_t count = 1;
  for (; count < pieces.size() && count < kMaxGroup; ++count) {
    const ShadedPiece& next = pieces[count];
    if (!(next.flat.color.a >= 1) || next.flat.seam != first.flat.seam) break;
    const std::size_t corners = group_corners_.size();
    group_corners_.insert(group_corners_.end(), next.corners.begin(), next.corners.end());
    group_colors_.insert(group_colors_.end(), next.colors.begin(), next.colors.end());
    const ShadedPiece together{group_corners_, group_colors_, first.flat};
    if (FitError(SvgGradient(together), together) > kGroupTolerance) {
      group_corners_.resize(corners);
      group_colors_.resize(corners);
      break;
    }
  }
  return count;
}

void SvgSink::Gradients(std::span<const ShadedPiece> pieces) {
  for (std::size_t i = 0; i < pieces.size();) {
    const std::size_t count = Group(pieces.subspan(i));
    if (count == 1) {
      ShadedAlone(pieces[i]);
    } else {
      merge_.Clear();
      for (std::size_t k = i; k < i + count; ++k) merge_.Add(pieces[k].corners);
      merge_.Outline(outline_points_, outline_loops_);
      const ShadedPiece together{group_corners_, group_colors_, pieces[i].flat};
      const SvgGradient fit(together);
      if (fit.flat) {
        Color mean(0, 0, 0);
        const auto n = static_cast<float>(group_colors_.size());
        for (const Color& c : group_colors_) mean = {mean.r + c.r / n, mean.g + c.g / n, mean.b + c.b / n};
        PathPaint paint = pieces[i].flat;
        paint.color = mean;
        OutlinePath();
        SurfacePaint(paint);
      } else {
        const int id = GradientId(fit, group_corners_, group_colors_);
        OutlinePath();
        GradientPaint(id, pieces[i].flat);
      }
    }
    i += count;
  }
}

void SvgSink::Shaded(std::span<const ShadedPiece> pieces) {
  for (std::size_t i = 0; i < pieces.size();) {
    if (!(pieces[i].flat.color.a >= 1)) {
      ShadedAlone(pieces[i++]);
      continue;
    }
    banded_.clear();
    graded_.clear();
    for (const float seam = pieces[i].flat.seam; i < pieces.size() && pieces[i].flat.color.a >= 1 && pieces[i].flat.seam == seam; ++i)
      (ColorBands::Levels(pieces[i]) <= kMaxBandLevels ? banded_ : graded_).push_back(pieces[i]);
    Bands(banded_);
    Gradients(graded_);
  }
}

void SvgSink::Bands(std::span<const ShadedPiece> pieces) {
  if (pieces.empty()) return;
  bands_.Clear();
  const int primary = ColorBands::Primary(pieces);
  cell_colours_.clear();
  for (const ShadedPiece& piece : pieces) {
    const std::size_t first = bands_.Cells().size();
    bands_.Split(piece, primary);
    AbsorbSliverCells(first);
  }
  for (auto& [rgb, cells] : cells_by_colour_) cells.clear();
  colours_.clear();
  const std::vector<ColorBands::Cell>& cells = bands_.Cells();
  for (std::uint32_t c = 0; c < cells.size(); ++c) {
    std::vector<std::uint32_t>& same = cells_by_colour_[cell_colours_[c]];
    if (same.empty()) colours_.push_back(cell_colours_[c]);
    same.push_back(c);
  }
  const std::span<const PixelPoint> points(bands_.Points());
  PathPaint paint = pieces.front().flat;
  paint.op = PathPaint::FillNonZero;
  for (const std::uint32_t rgb : colours_) {
    // A merge of its own for each colour: clearing one that a large colour grew costs its whole
    // hash table each time, and a run has thousands of colours.
    FragmentMerge merge;
    for (const std::uint32_t c : cells_by_colour_[rgb]) merge.Add(points.subspan(cells[c].loop.first, cells[c].loop.count));
    merge.Outline(outline_points_, outline_loops_, kBandTolerance);
    OutlinePath();
    paint.color = ColorBands::ColorOf(rgb);
    SurfacePaint(paint);
  }
}

// A piece's cells are strips along its level lines, each beside the one before it. A cell under
// kSliverArea (a level line just cutting a corner) would be a loop of its own in its colour's
// path, so it takes the colour of the strip beside it (a level away) and merges with it.
void SvgSink::AbsorbSliverCells(std::size_t first) {
  const std::vector<ColorBands::Cell>& cells = bands_.Cells();
  const std::span<const PixelPoint> points(bands_.Points());
  for (std::size_t c = first; c < cells.size(); ++c) cell_colours_.push_back(cells[c].rgb);
  if (cells.size() - first < 2) return;
  for (std::size_t c = first; c < cells.size(); ++c)
    if (LoopArea(points.subspan(cells[c].loop.first, cells[c].loop.count)) < kSliverArea)
      cell_colours_[c] = c > first ? cell_colours_[c - 1] : cells[c + 1].rgb;
}

void SvgSink::OutlinePath() {
  for (const PointRange& loop : outline_loops_) Loop(std::span(outline_points_).subspan(loop.first, loop.count), true);
}

namespace {

// Whether the colour lies within `tolerance` of the line of colours from low to high.
bool OnLine(const Color& c, const Color& low, const Color& high, float tolerance) {
  const int k = MainChannel(low, high);
  const float span = Channel(high, k) - Channel(low, k);
  if (!(std::abs(span) > 0)) return false;
  const float u = (Channel(c, k) - Channel(low, k)) / span;
  if (!(u >= -tolerance && u <= 1 + tolerance)) return false;
  for (int j = 0; j < 3; ++j)
    if (!(std::abs(Channel(low, j) + (Channel(high, j) - Channel(low, j)) * u - Channel(c, j)) <= tolerance)) return false;
  return true;
}

}  // namespace

int SvgSink::LineTemplate(const SvgGradient& fit) {
  const auto fits = [&](const Line& line) {
    return OnLine(fit.from, line.low, line.high, kLineTolerance) && OnLine(fit.to, line.low, line.high, kLineTolerance);
  };
  // Most recent first: a surface's pieces come together.
  for (std::ptrdiff_t i = std::ssize(lines_) - 1; i >= 0 && i >= std::ssize(lines_) - kLinesSearched; --i)
    if (fits(lines_[static_cast<std::size_t>(i)])) return static_cast<int>(i);
  // A new line: the colours where the main channel is 0 and 1, if they are colours.
  const int k = MainChannel(fit.from, fit.to);
  const float span = Channel(fit.to, k) - Channel(fit.from, k);
  if (!(std::abs(span) >= 1.0f / 255)) return -1;
  const auto at = [&](float m, Color& c) {
    const float s = (m - Channel(fit.from, k)) / span;
    const float v[3] = {fit.from.r + (fit.to.r - fit.from.r) * s, fit.from.g + (fit.to.g - fit.from.g) * s, fit.from.b + (fit.to.b - fit.from.b) * s};
    for (const float x : v)
      if (!(x >= -0.5f / 255 && x <= 1 + 0.5f / 255)) return false;
    c = Written(Color(v[0], v[1], v[2]));
    return true;
  };
  Line line;
  if (!at(0, line.low) || !at(1, line.high) || !fits(line)) return -1;
  line.id = next_id_++;
  lines_.push_back(line);
  out_ << "<linearGradient id=\"";
  Id(out_, line.id);
  out_ << "\" gradientUnits=\"userSpaceOnUse\"><stop stop-color=\"";
  ShortHex(out_, line.low);
  out_ << "\"/><stop offset=\"1\" stop-color=\"";
  ShortHex(out_, line.high);
  out_ << "\"/></linearGradient>\n";
  return static_cast<int>(lines_.size() - 1);
}

int SvgSink::GradientId(const SvgGradient& fit, std::span<const PixelPoint> corners, std::span<const Color> colors) {
  // On a line of colours (a surface of one base colour lit diffusely), the gradient takes the
  // line's stops from its template and runs from where the line is at its low end to where it is
  // at its high end (beyond the piece: padded, the piece sees only its part).
  PixelPoint p{fit.x1, fit.y1}, q{fit.x2, fit.y2};
  Color low = Written(fit.from), high = Written(fit.to);
  int line = -1;
  if (const int l = LineTemplate(fit); l >= 0) {
    const Line& t = lines_[static_cast<std::size_t>(l)];
    const int k = MainChannel(t.low, t.high);
    const float span = Channel(t.high, k) - Channel(t.low, k);
    const Real u1 = (Channel(fit.from, k) - Channel(t.low, k)) / span, u2 = (Channel(fit.to, k) - Channel(t.low, k)) / span;
    if (std::abs(u2 - u1) > 1e-6) {
      const auto along = [&](Real u) {
        const Real s = (u - u1) / (u2 - u1);
        return PixelPoint{fit.x1 + s * (fit.x2 - fit.x1), fit.y1 + s * (fit.y2 - fit.y1)};
      };
      const PixelPoint a = along(0), b = along(1);
      const bool near = std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)}) < kFarthestEnd;
      // Unlike the piece's own gradient, the line's goes on changing past the piece's corners,
      // under the outer half of the seam: only where it changes slowly there.
      const Real levels_a_pixel = 255 * std::abs(span) / std::max(std::hypot(b.x - a.x, b.y - a.y), 1e-9);
      if (near && levels_a_pixel * kGroupStrokeWidth / 2 <= kOuterSeamLevels && PaintedError(a, b, t.low, t.high, corners, colors) <= PaintedError(p, q, low, high, corners, colors) + kLineSlack) {
        p = a, q = b, low = t.low, high = t.high;
        line = t.id;
      }
    }
  }
  // The ends to the precision the colour at the corners needs: a thin piece's gradient is short
  // across it and its corners far along it.
  const float exact = PaintedError(p, q, low, high, corners, colors);
  int decimals = 0;
  const auto rounded = [&](Real v) { return std::round(v * kSurfaceScale * std::pow(10, decimals)) / (kSurfaceScale * std::pow(10, decimals)); };
  for (; decimals < 3; ++decimals) {
    const PixelPoint rp{rounded(p.x), rounded(p.y)}, rq{rounded(q.x), rounded(q.y)};
    if (PaintedError(rp, rq, low, high, corners, colors) <= exact + kEndTolerance) break;
  }
  gradient_ = OutputBuffer();
  gradient_ << " x1=\"";
  gradient_.Fixed(p.x * kSurfaceScale, decimals) << "\" y1=\"";
  gradient_.Fixed(p.y * kSurfaceScale, decimals) << "\" x2=\"";
  gradient_.Fixed(q.x * kSurfaceScale, decimals) << "\" y2=\"";
  gradient_.Fixed(q.y * kSurfaceScale, decimals) << '"';
  if (line >= 0) {
    gradient_ << "/>";
  } else {
    gradient_ << "><stop stop-color=\"";
    ShortHex(gradient_, low);
    gradient_ << "\"/><stop offset=\"1\" stop-color=\"";
    ShortHex(gradient_, high);
    gradient_ << "\"/></linearGradient>";
    if (units_id_ < 0) {
      units_id_ = next_id_++;
      out_ << "<linearGradient id=\"";
      Id(out_, units_id_);
      out_ << "\" gradientUnits=\"userSpaceOnUse\"/>\n";
    }
  }
  const int from = line >= 0 ? line : units_id_;
  std::string key = std::to_string(from);
  key += gradient_.View();
  const auto [it, added] = gradients_.try_emplace(std::move(key), 0);
  if (added) {
    it->second = next_id_++;
    EnterSurfaces();
    out_ << "<linearGradient id=\"";
    Id(out_, it->second);
    out_ << "\" href=\"#";
    Id(out_, from);
    out_ << '"' << gradient_.View() << '\n';
  }
  return it->second;
}

void SvgSink::GradientPaint(int id, const PathPaint& flat) {
  if (!path_open_) return;
  path_open_ = false;
  out_ << "\" fill=\"url(#";
  Id(out_, id);
  out_ << ")\"";
  if (flat.color.a < 1) {
    out_ << " fill-opacity=\"";
    out_.Fixed(std::max(0.0f, flat.color.a), 3) << '"';
  }
  if (flat.seam > 0) {
    out_ << " stroke=\"url(#";
    Id(out_, id);
    out_ << ")\"";
  }
  SurfaceSeam(flat.seam);
  out_ << "/>\n";
}

void SvgSink::ShadedAlone(const ShadedPiece& piece) {
  const SvgGradient fit(piece);
  if (fit.flat) {
    PaintFlat(*this, piece);
    return;
  }
  const int id = GradientId(fit, piece.corners, piece.colors);
  Loop(piece.corners, true);
  GradientPaint(id, piece.flat);
}

void SvgSink::Escaped(std::string_view utf8) {
  for (char ch : utf8) {
    switch (ch) {
      case '&': out_ << "&amp;"; break;
      case '<': out_ << "&lt;"; break;
      case '>': out_ << "&gt;"; break;
      default:
        // Control characters other than white space are not allowed in XML 1.0.
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') out_ << '?';
        else out_ << ch;
    }
  }
}

void SvgSink::Text(const TextRun& text) {
  LeaveSurfaces();
  out_ << "<text x=\"";
  out_.Fixed(text.x, kDecimals) << "\" y=\"";
  out_.Fixed(text.y, kDecimals) << "\" font-size=\"";
  out_.Fixed(text.size, kDecimals) << '"';
  if (text.align == TextAlign::Center) out_ << " text-anchor=\"middle\"";
  if (text.align == TextAlign::Right) out_ << " text-anchor=\"end\"";
  Colour("fill", text.color);
  out_ << '>';
  Escaped(text.utf8);
  out_ << "</text>\n";
}

void SvgSink::Image(const ImageRun& image) {
  LeaveSurfaces();
  out_ << "<image";
  if (image.Upright()) {
    out_ << " x=\"";
    out_.Fixed(image.e, 4) << "\" y=\"";
    out_.Fixed(image.f, 4) << "\" width=\"";
    out_.Fixed(image.a * image.width, 4) << "\" height=\"";
    out_.Fixed(image.d * image.height, 4) << '"';
  } else {
    out_ << " width=\"";
    out_.Integer(image.width) << "\" height=\"";
    out_.Integer(image.height) << "\" transform=\"matrix(";
    out_.Number(image.a, 6).Number(image.b, 6).Number(image.c, 6).Number(image.d, 6).Number(image.e, 4);
    out_.Fixed(image.f, 4) << ")\"";
  }
  out_ << " preserveAspectRatio=\"none\"";
  if (image.opacity < 1) {
    out_ << " opacity=\"";
    out_.Fixed(image.opacity, 3) << '"';
  }
  // optimizeSpeed for SVG 1.1 viewers (librsvg: nearest), pixelated for those that know CSS 3.
  if (image.Magnified()) out_ << " style=\"image-rendering:optimizeSpeed;image-rendering:pixelated\"";
  const std::string png = frontend::EncodePng(image.rgba, image.width, image.height,
                                    image.opaque ? frontend::PngChannels::Rgb : frontend::PngChannels::Rgba, kPngLevel);
  out_ << " xmlns:xlink=\"http://www.w3.org/1999/xlink\" xlink:href=\"data:image/png;base64,";
  out_ << frontend::Base64(png) << "\"/>\n";
}

void SvgSink::End() {
  LeaveSurfaces();
  out_ << "</g>\n</svg>\n";
  out_.Flush();
  file_.Close();
}

}  // namespace og::vector
