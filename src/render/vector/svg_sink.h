// SvgSink: writes SVG 1.1 directly, in pixel units, with true arcs and text as <text>.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "../frontend/file_writer.h"
#include "color_bands.h"
#include "fragment_merge.h"
#include "output_buffer.h"
#include "vector_sink.h"

namespace og::vector {

// The linear gradient closest to a shaded piece's colours: the affine function of the page that
// fits the corners' colours best (least squares; exact for a triangle), reduced to its direction
// of steepest change (the largest singular vector), and the colours along it fitted to the
// corners'. `from` and `to` are the piece's extreme points along that direction.
struct SvgGradient {
  explicit SvgGradient(const ShadedPiece& piece);
  Real x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  Color from, to;
  bool flat = true;  // no change of colour across the piece
};

// One <path> a painted batch (d with M, L, A and Z; a circle is four quarter arcs), stroke and fill
// as presentation attributes; round caps and joins, the font and whitespace handling are set once
// on the enclosing group. Text stays text (searchable, and rendered by the viewer's own DejaVu
// Sans).
//
// Surfaces (fills with a seam, and every shaded piece) are most of a 3D frame's bytes and are
// written compactly, in a group of their own scaled to 1/20 pixel (EnterSurfaces): integer
// coordinates, each loop's corners after the first as relative `l` steps with implicit
// repetition, the colour as `color` (the group fills and strokes with currentColor), the seam's
// width set on the group, gradients inheriting their units (and, on a line of colours, their
// stops) through `href` from a template, ids in base 62. librsvg 2.54 and Chromium draw all of it
// alike. Lines, text, images and 2D fills stay in pixels, to 1/100.
class SvgSink final : public VectorSink {
 public:
  // Creates the file. Throws og::Error(reason).
  explicit SvgSink(const std::string& file) : file_(file), out_(&file_) {}

  void Begin(int width, int height, const Color& background) override;
  void MoveTo(Real x, Real y) override;
  void LineTo(Real x, Real y) override;
  void Arc(Real cx, Real cy, Real r, Real a1, Real a2, bool connect) override;
  void Circle(Real cx, Real cy, Real r) override;
  void ClosePath() override;
  void Paint(const PathPaint& paint) override;
  void Text(const TextRun& text) override;
  // <image> with the pixels as a PNG data URI (RGB when opaque), pixelated when magnified.
  void Image(const ImageRun& image) override;
  // SVG has no Gouraud shading. Opaque pieces crossed by few 8-bit levels (kMaxBandLevels) are
  // split into the cells of one 8-bit colour (ColorBands), and the cells of one colour across the
  // call are one path, the outline of their union (FragmentMerge), filled and its seam stroked in
  // that colour; the others keep gradients, consecutive ones that one fits sharing it. The painter hands this
  // sink opaque pieces that do not overlap (ReordersShadedRuns), so the colours may be painted in
  // any order. A translucent piece (alone in its call) is filled with a linear gradient along the
  // direction its colour changes most (see SvgGradient) instead, so that each pixel is blended
  // once; equal gradients are written once.
  void Shaded(std::span<const ShadedPiece> pieces) override;
  bool ReordersShadedRuns() const override { return true; }
  // The more pieces a call, the more cells of one colour share a path.
  int MaxShadedPieces() const override { return 1 << 16; }
  void End() override;

 private:
  // A step of the path being built (MoveTo, LineTo, ClosePath and the arcs): the path is written
  // when it is painted, in pixels or, if it is a surface, in the surfaces' group.
  struct Step {
    char command;  // 'M', 'L', 'A' (a clockwise arc of at most a quarter turn, radius r) or 'Z'
    Real x = 0, y = 0, r = 0;
  };
  void Point(char command, Real x, Real y) { path_.push_back({command, x, y}); }
  void ArcTo(Real r, Real x, Real y) { path_.push_back({'A', x, y, r}); }
  void PlainPath();    // path_ as `<path d="M12.5 3L…Z"` in pixels
  void SurfacePath();  // path_'s loops in the surfaces' group (it has no arcs)
  // Opens the surfaces' group unless it is open; closes it before anything else is written.
  void EnterSurfaces();
  void LeaveSurfaces();
  // `<path d="` in the surfaces' group, then each loop from its first corner on in relative
  // steps of 1/20 pixel; Loop ends with `z` if `closed`.
  void BeginSurfacePath();
  void Loop(std::span<const PixelPoint> corners, bool closed);
  static bool Collapses(std::span<const PixelPoint> corners);  // a closed loop rounds to a sliver
  // Ends the surface path filled, and its seam stroked, in one colour.
  void SurfacePaint(const PathPaint& paint);
  void SurfaceSeam(Real width);  // the seam's stroke unless it is the group's (none for 0)
  void Colour(const char* attribute, const Color& c);  // ` fill="#rrggbb"` (+ opacity)
  void SeamWidth(Real width);  // ` stroke-width="…"` unless it is the group's
  void Escaped(std::string_view utf8);
  // Paints opaque pieces of one seam width as bands of one colour.
  void Bands(std::span<const ShadedPiece> pieces);
  // The colours of the cells from `first` on (one piece's) into cell_colours_, a sliver cell's
  // its neighbour's.
  void AbsorbSliverCells(std::size_t first);
  // Paints opaque pieces with gradients, consecutive ones that one gradient fits as one path.
  void Gradients(std::span<const ShadedPiece> pieces);
  // How many of the first pieces form a group (at least one); their corners and colours are
  // left in group_corners_ and group_colors_.
  std::size_t Group(std::span<const ShadedPiece> pieces);
  void ShadedAlone(const ShadedPiece& piece);
  void OutlinePath();  // the subpaths of outline_loops_, as a surface path
  // Writes the gradient unless an equal one was, and returns its id. `corners`: where the
  // gradient's colour counts, so that its ends are written only as precisely as it needs there.
  int GradientId(const SvgGradient& fit, std::span<const PixelPoint> corners, std::span<const Color> colors);
  // The id of a template of stops on the line of colours through the fit's ends, whose colours
  // are within a level of that line; -1 if there is none (see GradientId).
  int LineTemplate(const SvgGradient& fit);

  // Ends the open path filled (and its seam stroked) with the gradient.
  void GradientPaint(int id, const PathPaint& flat);

  // Within a level and a half of 8 bits: less than the steps of a flat shade a triangle, and
  // below what Gouraud shading itself is off from the lit surface between the corners.
  static constexpr float kGroupTolerance = 1.5f / 255;
  // Pieces a group: the fit takes time in the group's corners.
  static constexpr std::size_t kMaxGroup = 48;
  // Pieces across which the colour changes by at most this many 8-bit levels are bands, the
  // others gradients: a piece crossed by more level lines costs more bytes as bands than as a
  // gradient (VectorBytes: 4, 8 and 16 give 154, 136 and 151 bytes a visible triangle on
  // torus_as_locus2, but 242, 292 and 387 on sweep_frames, 183, 205 and 305 on tube_knot).
  static constexpr int kMaxBandLevels = 4;

  // How far (pixels) a band's outline may be simplified: far under the seam stroke (a quarter
  // of a pixel on either side of an outline), which covers the gaps this leaves between bands.
  static constexpr Real kBandTolerance = 0.1;
  // A fit's ends lie within a level of a template's line of colours to share its stops (and the
  // colours painted at the corners are checked, see kLineSlack).
  static constexpr float kLineTolerance = 1.0f / 255;
  // How much farther than the piece's own gradient a template's may be from the corners' colours.
  static constexpr float kLineSlack = 0.5f / 255;
  // Templates tried for a gradient, the most recent first.
  static constexpr std::ptrdiff_t kLinesSearched = 16;
  // A gradient on a template runs between the line's ends, which may lie far off the piece: no
  // farther than this from the page's origin (pixels), where viewers' numbers stay exact.
  static constexpr Real kFarthestEnd = 30000;
  // How many levels a template's gradient may change across the outer half of a seam.
  static constexpr Real kOuterSeamLevels = 6;
  // The ends are rounded (to 1/20 pixel or finer) while the colour at the corners moves by at
  // most a quarter of a level.
  static constexpr float kEndTolerance = 0.25f / 255;

  frontend::FileWriter file_;
  OutputBuffer out_;
  std::vector<Step> path_;  // the path being built
  bool surfaces_ = false;   // the surfaces' group is open
  bool path_open_ = false;  // a surface path's `<path d="` is written and awaits its paint
  long long loop_x_ = 0, loop_y_ = 0;  // the last loop's first corner (1/20 pixel)
  bool loop_closed_ = false;
  std::vector<PixelPoint> loop_points_;
  int next_id_ = 0;
  int units_id_ = -1;  // the template of userSpaceOnUse, once written
  // Templates of two stops: their ends' colours (0 to 1, as written) and id.
  struct Line {
    Color low, high;
    int id;
  };
  std::vector<Line> lines_;
  std::unordered_map<std::string, int> gradients_;  // the text of each gradient written → its id
  OutputBuffer gradient_;  // the text of one gradient
  std::vector<PixelPoint> group_corners_, outline_points_;
  std::vector<Color> group_colors_;
  std::vector<ShadedPiece> banded_, graded_;
  ColorBands bands_;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> cells_by_colour_;  // rgb → cells
  std::vector<std::uint32_t> colours_;  // in the order they first appear
  std::vector<std::uint32_t> cell_colours_;  // each cell's colour, a sliver's its neighbour's
  std::vector<PointRange> outline_loops_;
  FragmentMerge merge_;
};

}  // namespace og::vector
