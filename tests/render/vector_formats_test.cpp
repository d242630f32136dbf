// The structure of the direct writers' files: EPS comments, procedures and glyphs, the PDF
// cross-reference table and streams, SVG arcs, colours and escaping, and the number printing
// they share.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "../../src/render/vector/output_buffer.h"
#include "og/core/error.h"
#include "og/render/vector_writer.h"

#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;

namespace fs = std::filesystem;

constexpr int kWidth = 960, kHeight = 640;

// ---- files and tools -------------------------------------------------------------------------

// A path quoted for the shell (built by appending: GCC 12 warns falsely about "'" + string).
std::string Quote(const fs::path& path) {
  std::string quoted = "'";
  quoted += path.string();
  quoted += '\'';
  return quoted;
}

fs::path Write(const Frame& frame, VectorFormat format, const std::string& name) {
  const fs::path path = Folder() / name;
  WriteVector(frame, kWidth, kHeight, format, path.string());
  return path;
}

std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// ---- frames ------------------------------------------------------------------------------------

Style Pen(const Color& color, float weight = 2) {
  Style s;
  s.color = color;
  s.weight = weight;
  return s;
}

View Window() {
  View view;
  view.window = {-12, 12, -8, 8};
  return view;
}

P3d Pixel(const P2d& world) { return Window().ToPixel(world, kWidth, kHeight); }

Real PixelsPerUnit() { return Window().PixelsPerUnit(kWidth, kHeight); }

const char* const kLabel = "\xCE\xB3=65.772";  // γ=65.772: 8 characters, 7 distinct

// A circle of radius 5 about the origin, a translucent disc, a label.
Frame SmallFrame() {
  Frame frame;
  frame.view = Window();
  frame.AddArc({0, 0}, 5, 0, 2 * PI, false, Pen(Black));
  frame.AddArc({6, 3}, 1, 0, 2 * PI, true, Pen(Color(0.1f, 0.2f, 0.85f, 0.5f)));
  frame.AddText({-3, 6, 0}, kLabel, 24, TextAlign::Left, Pen(Black));
  return frame;
}

// Enough segments that the files are written in many pieces (the buffer hands on 128 KiB).
Frame BigFrame() {
  Frame frame;
  frame.view = Window();
  for (int i = 0; i < 20000; ++i) {
    const Real t = i * 0.001;
    frame.AddSegment({10 * std::cos(7 * t), 7 * std::sin(5 * t), 0}, {10 * std::cos(7 * t + 0.3), 7 * std::sin(5 * t + 0.2), 0},
                     Pen(i % 2 ? Blue : Red, 1));
    if (i % 10 == 0) frame.AddArc({std::cos(t), std::sin(t)}, 0.5 + t / 10, 0, 2 * PI, i % 20 == 0, Pen(Black, 1));
  }
  frame.AddText({0, 0, 0}, "big \xCE\xB1", 20, TextAlign::Center, Pen(Black));
  return frame;
}

// ---- numbers -----------------------------------------------------------------------------------

std::string Printed(Real value, int decimals) {
  vector::OutputBuffer out;
  out.Fixed(value, decimals);
  return std::string(out.View());
}

TEST(VectorNumbers, FixedDecimalsWithoutTrailingZeros) {
  EXPECT_EQ(Printed(0, 2), "0");
  EXPECT_EQ(Printed(12.5, 2), "12.5");
  EXPECT_EQ(Printed(12.345678, 2), "12.35");
  EXPECT_EQ(Printed(-12.345678, 3), "-12.346");
  EXPECT_EQ(Printed(100, 2), "100");
  EXPECT_EQ(Printed(0.999, 2), "1");
  EXPECT_EQ(Printed(0.05, 2), "0.05");
  EXPECT_EQ(Printed(-0.001, 2), "0") << "no negative zero";
  EXPECT_EQ(Printed(0.0078125, 6), "0.007813");
  EXPECT_EQ(Printed(7.5, 0), "8");
}

TEST(VectorNumbers, NeverNanInfinityOrExponent) {
  const Real nan = std::numeric_limits<Real>::quiet_NaN(), inf = std::numeric_limits<Real>::infinity();
  EXPECT_EQ(Printed(nan, 2), "0");
  EXPECT_EQ(Printed(inf, 2), "1000000000000");
  EXPECT_EQ(Printed(-inf, 2), "-1000000000000");
  EXPECT_EQ(Printed(1e300, 6), "1000000000000");
  EXPECT_EQ(Printed(1e-300, 6), "0");
}

// ---- EPS ---------------------------------------------------------------------------------------

TEST(EpsWriter, HeaderBoundingBoxesAndProcedures) {
  const std::string eps = Slurp(Write(SmallFrame(), VectorFormat::Eps, "small.eps"));
  EXPECT_EQ(eps.rfind("%!PS-Adobe-3.0 EPSF-3.0\n", 0), 0u);
  EXPECT_NE(eps.find("\n%%BoundingBox: 0 0 960 640\n"), std::string::npos);
  EXPECT_NE(eps.find("\n%%HiResBoundingBox: 0 0 960 640\n"), std::string::npos);
  EXPECT_NE(eps.find("\n%%EndProlog\n"), std::string::npos);
  EXPECT_NE(eps.find("0 640 translate 1 -1 scale\n1 setlinecap 1 setlinejoin\n"), std::string::npos) << "pixel coordinates";
  EXPECT_NE(eps.find("/c { 3 copy 3 -1 roll add exch moveto 0 360 arc closepath } bind def"), std::string::npos);
  EXPECT_EQ(eps.substr(eps.size() - 6), "%%EOF\n");
  std::istringstream lines(eps);
  for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 255u) << "DSC line length";
}

TEST(EpsWriter, CircleIsOneArcProcedureCall) {
  const std::string eps = Slurp(Write(SmallFrame(), VectorFormat::Eps, "circle.eps"));
  const P3d c = Pixel({0, 0});
  const std::regex call(R"(\n([\d.]+) ([\d.]+) ([\d.]+) c\n)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(eps, m, call));
  EXPECT_NEAR(std::stod(m[1]), c.x, 0.006);
  EXPECT_NEAR(std::stod(m[2]), c.y, 0.006);
  EXPECT_NEAR(std::stod(m[3]), 5 * PixelsPerUnit(), 0.006);
}

TEST(EpsWriter, TranslucencyIsBlendedAndSaysSo) {
  const std::string eps = Slurp(Write(SmallFrame(), VectorFormat::Eps, "blend.eps"));
  EXPECT_NE(eps.find("% PostScript has no transparency: translucent colours are blended with the background"), std::string::npos);
  EXPECT_NE(eps.find("\n0.55 0.6 0.925 k\n"), std::string::npos) << "blue at half opacity over white";
}

TEST(EpsWriter, GlyphsAreProceduresOfTheProlog) {
  const std::string eps = Slurp(Write(SmallFrame(), VectorFormat::Eps, "glyphs.eps"));
  const std::size_t prolog_end = eps.find("%%EndProlog");
  const std::string prolog = eps.substr(0, prolog_end), body = eps.substr(prolog_end);
  const std::regex definition(R"(/G(\d+) \{)");
  std::set<std::string> defined;
  for (auto it = std::sregex_iterator(prolog.begin(), prolog.end(), definition); it != std::sregex_iterator(); ++it)
    defined.insert((*it)[1]);
  EXPECT_EQ(defined.size(), 7u) << "one procedure a distinct character of γ=65.772";
  const std::regex use(R"([\n ]G(\d+)(?=\n))");  // "G840" or "1212 0 translate G32"
  int uses = 0;
  for (auto it = std::sregex_iterator(body.begin(), body.end(), use); it != std::sregex_iterator(); ++it, ++uses)
    EXPECT_TRUE(defined.count((*it)[1])) << "G" << (*it)[1] << " is not defined";
  EXPECT_EQ(uses, 8);
  EXPECT_NE(prolog.find(" C"), std::string::npos) << "TrueType's quadratic curves as curveto";
}

TEST(EpsWriter, BigFrameIsReadByGhostscript) {
  const fs::path eps = Write(BigFrame(), VectorFormat::Eps, "big.eps");
  EXPECT_GT(fs::file_size(eps), 300'000u) << "written in several pieces";
  if (!HasTool("gs")) GTEST_SKIP() << "ghostscript is not installed";
  EXPECT_EQ(RunTool("gs -q -dSAFER -dBATCH -dNOPAUSE -dEPSCrop -sDEVICE=nullpage " + Quote(eps)), 0);
}

// ---- PDF ---------------------------------------------------------------------------------------

// Checks the cross-reference table against the file: every offset is where its object starts,
// the trailer's /Size counts the entries, startxref points at the table.
void ExpectValidXref(const std::string& pdf) {
  ASSERT_EQ(pdf.rfind("%PDF-1.4\n", 0), 0u);
  const std::size_t startxref = pdf.rfind("startxref\n");
  ASSERT_NE(startxref, std::string::npos);
  const std::size_t xref = std::stoul(pdf.substr(startxref + 10));
  ASSERT_EQ(pdf.compare(xref, 7, "xref\n0 "), 0) << "startxref points at the table";
  const std::size_t count = std::stoul(pdf.substr(xref + 7));
  const std::size_t entries = pdf.find('\n', xref + 7) + 1;
  EXPECT_EQ(pdf.substr(entries, 20), "0000000000 65535 f \n");
  for (std::size_t i = 1; i < count; ++i) {
    const std::string entry = pdf.substr(entries + 20 * i, 20);
    ASSERT_EQ(entry.substr(10), " 00000 n \n") << "entry " << i;
    const std::size_t offset = std::stoul(entry.substr(0, 10));
    const std::string header = std::to_string(i) + " 0 obj\n";
    EXPECT_EQ(pdf.compare(offset, header.size(), header), 0) << "object " << i << " at " << offset;
  }
  EXPECT_EQ(pdf.compare(entries + 20 * count, 8, "trailer\n"), 0);
  EXPECT_NE(pdf.find("/Size " + std::to_string(count) + " "), std::string::npos);
  EXPECT_EQ(pdf.substr(pdf.size() - 6), "%%EOF\n");
}

// The content stream's length (an indirect object) is the number of bytes up to "endstream".
void ExpectContentLength(const std::string& pdf) {
  const std::regex stream(R"((\d+) 0 obj\n<< (/Filter /FlateDecode )?/Length (\d+) 0 R >>\nstream\n)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(pdf, m, stream));
  const std::size_t start = static_cast<std::size_t>(m.position(0) + m.length(0));
  std::string pattern = "\n";
  pattern += m[3].str();
  pattern += R"( 0 obj\n(\d+)\nendobj)";
  const std::regex length_object(pattern);
  std::smatch l;
  ASSERT_TRUE(std::regex_search(pdf, l, length_object));
  EXPECT_EQ(pdf.compare(start + std::stoul(l[1]), 11, "\nendstream\n"), 0);
}

void ExpectQpdfAccepts(const fs::path& pdf) {
  if (!HasTool("qpdf")) GTEST_SKIP() << "qpdf is not installed";
  EXPECT_EQ(RunTool("qpdf --check " + Quote(pdf)), 0);
}

// A label of spaces has glyphs without outlines: empty glyph paths must still be valid files.
TEST(VectorWriters, LabelOfSpacesIsValidEverywhere) {
  Frame frame;
  frame.view = Window();
  frame.AddText({0, 0, 0}, "   ", 20, TextAlign::Center, Pen(Black));
  const fs::path eps = Write(frame, VectorFormat::Eps, "spaces.eps");
  const fs::path pdf = Write(frame, VectorFormat::Pdf, "spaces.pdf");
  const fs::path svg = Write(frame, VectorFormat::Svg, "spaces.svg");
  ExpectValidXref(Slurp(pdf));
  if (HasTool("gs")) {
    EXPECT_EQ(RunTool("gs -q -dSAFER -dBATCH -dNOPAUSE -dEPSCrop -sDEVICE=nullpage " + Quote(eps)), 0);
  }
  if (HasTool("qpdf")) {
    EXPECT_EQ(RunTool("qpdf --check " + Quote(pdf)), 0);
  }
  if (HasTool("pdftoppm")) {
    EXPECT_EQ(RunTool("pdftoppm -png -r 10 " + Quote(pdf) + " " + Quote(Folder() / "spaces")), 0);
  }
  if (HasTool("rsvg-convert")) {
    EXPECT_EQ(RunTool("rsvg-convert -o " + Quote(Folder() / "spaces.png") + " " + Quote(svg)), 0);
  }
}

TEST(PdfWriter, XrefStreamsAndQpdf) {
  const fs::path path = Write(SmallFrame(), VectorFormat::Pdf, "small.pdf");
  const std::string raw = Slurp(path), pdf = InflatePdfStreams(raw);
  ExpectValidXref(raw);
  ExpectContentLength(raw);
  EXPECT_NE(raw.find("/Filter /FlateDecode"), std::string::npos) << "the content is compressed";
  EXPECT_NE(pdf.find("/MediaBox [0 0 960 640]"), std::string::npos);
  EXPECT_NE(pdf.find("1 0 0 -1 0 640 cm\n"), std::string::npos) << "pixel coordinates";
  ExpectQpdfAccepts(path);
}

TEST(PdfWriter, BigFrameAcrossManyPieces) {
  const fs::path path = Write(BigFrame(), VectorFormat::Pdf, "big.pdf");
  const std::string raw = Slurp(path), pdf = InflatePdfStreams(raw);
  EXPECT_GT(pdf.size(), 300'000u) << "written in several pieces";
  ExpectValidXref(raw);
  ExpectContentLength(raw);
  ExpectQpdfAccepts(path);
}

TEST(PdfWriter, CircleIsTheUnitCircleFormPlacedWithCm) {
  const std::string pdf = InflatePdfStreams(Slurp(Write(SmallFrame(), VectorFormat::Pdf, "circle.pdf")));
  const P3d c = Pixel({0, 0});
  const Real r = 5 * PixelsPerUnit(), width = 2.0 * kHeight / 720;
  const std::regex place(R"(\nq ([\d.]+) 0 0 ([\d.]+) ([\d.]+) ([\d.]+) cm ([\d.]+) w /C Do Q\n)");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(pdf, m, place));
  EXPECT_NEAR(std::stod(m[1]), r, 0.0006);
  EXPECT_NEAR(std::stod(m[2]), r, 0.0006);
  EXPECT_NEAR(std::stod(m[3]), c.x, 0.006);
  EXPECT_NEAR(std::stod(m[4]), c.y, 0.006);
  EXPECT_NEAR(std::stod(m[5]) * r, width, 0.001) << "the line width compensates the scale";
  EXPECT_NE(pdf.find("/Subtype /Form /BBox ["), std::string::npos);
  EXPECT_NE(pdf.find("\n1 0 m\n1 0.552285 0.552285 1 0 1 c\n"), std::string::npos) << "the unit circle";
  EXPECT_NE(pdf.find("/D Do"), std::string::npos) << "the disc";
}

TEST(PdfWriter, OpacityIsAnExtGState) {
  const std::string pdf = InflatePdfStreams(Slurp(Write(SmallFrame(), VectorFormat::Pdf, "alpha.pdf")));
  EXPECT_NE(pdf.find("<< /Type /ExtGState /CA 0.5 /ca 0.5 >>"), std::string::npos);
  EXPECT_NE(pdf.find("\n/a0 gs\n"), std::string::npos);
}

TEST(PdfWriter, TextIsAType3FontOfOutlinesWithToUnicode) {
  const fs::path path = Write(SmallFrame(), VectorFormat::Pdf, "text.pdf");
  const std::string pdf = InflatePdfStreams(Slurp(path));
  EXPECT_NE(pdf.find("/Subtype /Type3"), std::string::npos);
  EXPECT_EQ(pdf.find("/FontFile"), std::string::npos) << "no embedded font program";
  EXPECT_NE(pdf.find("<01> <03B3>"), std::string::npos) << "γ in the ToUnicode map";
  EXPECT_NE(pdf.find("<0102030405060607> Tj"), std::string::npos) << "γ=65.772 in codes of first use";
  EXPECT_EQ(Count(pdf, " d1\n"), 7u) << "one glyph procedure a distinct character";
}

// More than 255 distinct glyphs need more than one simple font; the text still reads back.
TEST(PdfWriter, ManyGlyphsSpanSeveralFonts) {
  std::string text;
  const auto append = [&](char32_t c) {
    if (c < 0x800) {
      text += static_cast<char>(0xC0 | (c >> 6));
      text += static_cast<char>(0x80 | (c & 0x3F));
    }
  };
  for (char c = '!'; c <= '~'; ++c) text += c;
  for (char32_t c = 0x100; c < 0x180; ++c) append(c);  // Latin Extended-A
  for (char32_t c = 0x410; c < 0x450; ++c) append(c);  // Cyrillic
  Frame frame;
  frame.view = Window();
  frame.AddText({-11, 0, 0}, text, 4, TextAlign::Left, Pen(Black));
  const fs::path path = Write(frame, VectorFormat::Pdf, "many.pdf");
  const std::string raw = Slurp(path), pdf = InflatePdfStreams(raw);
  EXPECT_NE(pdf.find("/T1 "), std::string::npos) << "a second font";
  ExpectValidXref(raw);
  ExpectQpdfAccepts(path);
  if (!HasTool("pdftotext")) GTEST_SKIP() << "pdftotext is not installed";
  const fs::path txt = Folder() / "many.txt";
  ASSERT_EQ(RunTool("pdftotext -enc UTF-8 " + Quote(path) + " " + Quote(txt)), 0);
  std::string read = Slurp(txt);
  std::erase_if(read, [](char c) { return c == '\n' || c == '\f' || c == ' '; });
  EXPECT_EQ(read, text);
}

TEST(PdfWriter, AFolderInTheWayThrowsTheUsualError) {
  const fs::path path = Folder() / "in the way.pdf";
  fs::create_directories(path);
  try {
    WriteVector(SmallFrame(), kWidth, kHeight, VectorFormat::Pdf, path.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot write " + path.string() + ": ", 0), 0u) << e.what();
  }
}

// ---- SVG ---------------------------------------------------------------------------------------

TEST(SvgWriter, OpacityEscapingAndFillRule) {
  Frame frame = SmallFrame();
  frame.AddText({0, -6, 0}, "a < b & c > d", 20, TextAlign::Center, Pen(Black));
  FilledPolygon ring;
  ring.loops = {{{-10, -7, 0}, {-4, -7, 0}, {-4, -1, 0}}, {{-8, -5, 0}, {-6, -5, 0}, {-6, -3, 0}}};
  ring.style = Pen(Orange);
  frame.Add(ring);
  const std::string svg = Slurp(Write(frame, VectorFormat::Svg, "escape.svg"));
  EXPECT_NE(svg.find("fill=\"#1a33d9\" fill-opacity=\"0.5\""), std::string::npos);
  EXPECT_NE(svg.find(" text-anchor=\"middle\" fill=\"#000000\">a &lt; b &amp; c &gt; d</text>"), std::string::npos);
  EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
  EXPECT_NE(svg.find("xml:space=\"preserve\""), std::string::npos) << "spaces of labels are kept";
}

TEST(SvgWriter, BigFrameIsReadByLibrsvg) {
  const fs::path svg = Write(BigFrame(), VectorFormat::Svg, "big.svg");
  const std::string text = Slurp(svg);
  EXPECT_GT(text.size(), 300'000u) << "written in several pieces";
  EXPECT_EQ(text.substr(text.size() - 12), "</g>\n</svg>\n");
  EXPECT_EQ(text.find("nan"), std::string::npos);
  if (!HasTool("rsvg-convert")) GTEST_SKIP() << "rsvg-convert is not installed";
  EXPECT_EQ(RunTool("rsvg-convert -o " + Quote(Folder() / "big.png") + " " + Quote(svg)), 0);
}

}  // namespace
}  // namespace og
