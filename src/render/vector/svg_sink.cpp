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

void SvgSink::Point(char command, Real x, Real y) {
  if (!path_open_) {
    out_ << "<path d=\"";
    path_open_ = true;
  }
  out_ << command;
  out_.Fixed(x, kDecimals) << ' ';
  out_.Fixed(y, kDecimals);
}

void SvgSink::MoveTo(Real x, Real y) { Point('M', x, y); }

void SvgSink::LineTo(Real x, Real y) { Point('L', x, y); }

void SvgSink::ArcTo(Real r, Real x, Real y) {
  // rx ry rotation large-arc sweep: sweep 1 turns toward increasing angles, as the sink's arcs do.
  // The viewer finds the centre from the end points and the radius. For half a turn that is
  // ill-conditioned: with the numbers rounded to 1/100 pixel, a radius 0.005 too large for the
  // chord moves the centre by sqrt(2 r 0.005), 0.7 pixels for r = 50. Up to a quarter turn the
  // centre moves by about the rounding, so arcs are written in quarters at most.
  out_ << 'A';
  out_.Fixed(r, kDecimals) << ' ';
  out_.Fixed(r, kDecimals) << " 0 0 1 ";
  out_.Fixed(x, kDecimals) << ' ';
  out_.Fixed(y, kDecimals);
}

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
  out_ << 'Z';
}

void SvgSink::ClosePath() {
  if (path_open_) out_ << 'Z';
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
  if (!path_open_) return;  // every point was clipped away
  path_open_ = false;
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
        Paint(paint);
      } else {
        const int id = GradientId(fit);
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
  for (const ShadedPiece& piece : pieces) bands_.Split(piece, primary);
  for (auto& [rgb, cells] : cells_by_colour_) cells.clear();
  colours_.clear();
  const std::vector<ColorBands::Cell>& cells = bands_.Cells();
  for (std::uint32_t c = 0; c < cells.size(); ++c) {
    std::vector<std::uint32_t>& same = cells_by_colour_[cells[c].rgb];
    if (same.empty()) colours_.push_back(cells[c].rgb);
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
    RelativeOutlinePath();
    paint.color = ColorBands::ColorOf(rgb);
    Paint(paint);
  }
}

void SvgSink::OutlinePath() {
  for (const PointRange& loop : outline_loops_) {
    for (std::uint32_t k = 0; k < loop.count; ++k) {
      const PixelPoint& p = outline_points_[loop.first + k];
      Point(k == 0 ? 'M' : 'L', p.x, p.y);
    }
    out_ << 'Z';
  }
}

void SvgSink::RelativeOutlinePath() {
  // The steps between the corners as written, in hundredths, so that the rounding does not add up.
  const auto hundredths = [](Real v) { return static_cast<long long>(std::llround(v * 100)); };
  const auto step = [&](long long d, bool first) {
    if (!first && d >= 0) out_ << ' ';
    out_.Fixed(static_cast<Real>(d) / 100, kDecimals);
  };
  for (const PointRange& loop : outline_loops_) {
    const PixelPoint& start = outline_points_[loop.first];
    Point('M', start.x, start.y);
    long long x = hundredths(start.x), y = hundredths(start.y);
    out_ << 'l';
    for (std::uint32_t k = 1; k < loop.count; ++k) {
      const PixelPoint& p = outline_points_[loop.first + k];
      const long long px = hundredths(p.x), py = hundredths(p.y);
      step(px - x, k == 1);
      step(py - y, false);
      x = px, y = py;
    }
    out_ << 'Z';
  }
}

int SvgSink::GradientId(const SvgGradient& fit) {
  gradient_ = OutputBuffer();
  // A thin piece's gradient is short across it and its corners far along: one more decimal
  // keeps the direction, and so the colour at those corners, within a hundredth of a pixel.
  constexpr int decimals = kDecimals + 1;
  gradient_ << "gradientUnits=\"userSpaceOnUse\" x1=\"";
  gradient_.Fixed(fit.x1, decimals) << "\" y1=\"";
  gradient_.Fixed(fit.y1, decimals) << "\" x2=\"";
  gradient_.Fixed(fit.x2, decimals) << "\" y2=\"";
  gradient_.Fixed(fit.y2, decimals) << "\"><stop stop-color=\"";
  Hex(gradient_, fit.from);
  gradient_ << "\"/><stop offset=\"1\" stop-color=\"";
  Hex(gradient_, fit.to);
  gradient_ << "\"/>";
  const auto [it, added] = gradients_.try_emplace(std::string(gradient_.View()), static_cast<int>(gradients_.size()));
  if (added) {
    out_ << "<linearGradient id=\"g";
    out_.Integer(it->second) << "\" " << gradient_.View() << "</linearGradient>\n";
  }
  return it->second;
}

void SvgSink::GradientPaint(int id, const PathPaint& flat) {
  if (!path_open_) return;
  out_ << "\" fill=\"url(#g";
  out_.Integer(id) << ")\"";
  if (flat.color.a < 1) {
    out_ << " fill-opacity=\"";
    out_.Fixed(std::max(0.0f, flat.color.a), 3) << '"';
  }
  if (flat.seam > 0) {
    out_ << " stroke=\"url(#g";
    out_.Integer(id) << ")\"";
    SeamWidth(flat.seam);
  }
  out_ << "/>\n";
  path_open_ = false;
}

void SvgSink::ShadedAlone(const ShadedPiece& piece) {
  const SvgGradient fit(piece);
  if (fit.flat) {
    PaintFlat(*this, piece);
    return;
  }
  const int id = GradientId(fit);
  for (std::size_t i = 0; i < piece.corners.size(); ++i) Point(i == 0 ? 'M' : 'L', piece.corners[i].x, piece.corners[i].y);
  out_ << 'Z';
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
  out_ << "</g>\n</svg>\n";
  out_.Flush();
  file_.Close();
}

}  // namespace og::vector
