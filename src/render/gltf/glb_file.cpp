#include "glb_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <span>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

#include "../frontend/arc_tessellation.h"
#include "../frontend/chunked_file.h"
#include "../frontend/frame_meshes.h"
#include "../frontend/polygon_tessellator.h"
#include "og/core/error.h"
#include "og/core/finite.h"

namespace og::gltf {

namespace {

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kLines = 1, kTriangles = 4;

std::string N(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", std::isfinite(x) ? x : 0.0);
  return buffer;
}

// glTF's axes: y up, right-handed.
void ToGltf(const P3d& p, float* out) {
  out[0] = static_cast<float>(p.x);
  out[1] = static_cast<float>(p.z);
  out[2] = static_cast<float>(-p.y);
}

// glTF colours are linear; the frame's are sRGB.
double Linear(float c) {
  const double x = std::clamp<double>(c, 0, 1);
  return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
}

// The JSON that describes the file and the pieces of its binary chunk. The frame's own arrays
// (positions, normals, indices) are not copied: they are converted as the file is written, so a
// big mesh streams straight from the frame to the file.
class Document {
 public:
  // A material of this colour; lit ones get a roughness, unlit ones the extension.
  int Material(const Color& c, bool reflecting, bool unlit) {
    const auto key = std::make_tuple(c.r, c.g, c.b, c.a, reflecting, unlit);
    const auto [it, added] = materials_.try_emplace(key, static_cast<int>(materials_.size()));
    if (!added) return it->second;
    std::string m = "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[" + N(Linear(c.r)) + "," + N(Linear(c.g)) + "," +
                    N(Linear(c.b)) + "," + N(std::clamp<double>(c.a, 0, 1)) + "],\"metallicFactor\":0,\"roughnessFactor\":" +
                    (reflecting ? "0.3" : "0.9") + "}";
    if (c.a < 1) m += ",\"alphaMode\":\"BLEND\"";
    m += ",\"doubleSided\":true";
    if (unlit) {
      m += ",\"extensions\":{\"KHR_materials_unlit\":{}}";
      unlit_ = true;
    }
    material_json_.push_back(m + "}");
    return it->second;
  }

  // The positions of a mesh (POSITION needs its bounds), or its unit normals.
  int Positions(const std::vector<P3d>& points) {
    float low[3] = {INFINITY, INFINITY, INFINITY}, high[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const P3d& p : points) {
      float f[3];
      ToGltf(Finite(p) ? p : P3d(0, 0, 0), f);
      for (int k = 0; k < 3; ++k) low[k] = std::min(low[k], f[k]), high[k] = std::max(high[k], f[k]);
    }
    Block b;
    b.kind = Block::Points;
    b.points = &points;
    return Vec3Accessor(std::move(b), points.size(), low, high);
  }
  int Normals(const std::vector<V3d>& normals) {
    Block b;
    b.kind = Block::Normals;
    b.normals = &normals;
    return Vec3Accessor(std::move(b), normals.size(), nullptr, nullptr);
  }
  // Positions of the exporter's own (lines, filled areas), in glTF's axes already.
  int Floats(std::vector<float> xyz) {
    float low[3] = {INFINITY, INFINITY, INFINITY}, high[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (std::size_t i = 0; i < xyz.size(); i += 3)
      for (int k = 0; k < 3; ++k) low[k] = std::min(low[k], xyz[i + k]), high[k] = std::max(high[k], xyz[i + k]);
    const std::size_t count = xyz.size() / 3;
    Block b;
    b.kind = Block::Floats;
    b.floats = std::move(xyz);
    return Vec3Accessor(std::move(b), count, low, high);
  }

  // Indices, as 16-bit numbers where they fit.
  int Indices(std::span<const std::uint32_t> indices, std::size_t vertex_count, std::vector<std::uint32_t> own = {}) {
    const bool small = vertex_count <= 65535;
    Block b;
    b.kind = small ? Block::Shorts : Block::Ints;
    b.own = std::move(own);
    b.indices = b.own.empty() ? indices : std::span<const std::uint32_t>(b.own);
    const std::size_t count = b.indices.size();
    b.bytes = count * (small ? 2 : 4);
    const int view = View(std::move(b), kElementArrayBuffer);
    accessor_json_.push_back("{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" +
                             std::to_string(small ? kUnsignedShort : kUnsignedInt) + ",\"count\":" +
                             std::to_string(count) + ",\"type\":\"SCALAR\"}");
    return static_cast<int>(accessor_json_.size()) - 1;
  }

  // A mesh of one primitive, and the node that shows it.
  void AddMesh(int position, int normal, int indices, int material, int mode) {
    std::string p = "{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position);
    if (normal >= 0) p += ",\"NORMAL\":" + std::to_string(normal);
    p += "},\"indices\":" + std::to_string(indices) + ",\"material\":" + std::to_string(material) +
         ",\"mode\":" + std::to_string(mode) + "}]}";
    mesh_json_.push_back(p);
    node_json_.push_back("{\"mesh\":" + std::to_string(mesh_json_.size() - 1) + "}");
  }

  void AddCamera(const std::string& camera, const std::string& node) {
    camera_json_.push_back(camera);
    node_json_.push_back(node);
  }

  bool Empty() const { return mesh_json_.empty(); }

  void Write(const std::string& path) const {
    std::string json = "{\"asset\":{\"version\":\"2.0\",\"generator\":\"opengeom\"}";
    if (unlit_) json += ",\"extensionsUsed\":[\"KHR_materials_unlit\"]";
    json += ",\"scene\":0,\"scenes\":[{\"nodes\":[";
    for (std::size_t i = 0; i < node_json_.size(); ++i) {
      if (i) json += ',';
      json += std::to_string(i);
    }
    json += "]}]";
    List(json, "nodes", node_json_);
    List(json, "meshes", mesh_json_);
    List(json, "materials", material_json_);
    List(json, "cameras", camera_json_);
    List(json, "accessors", accessor_json_);
    List(json, "bufferViews", view_json_);
    json += ",\"buffers\":[{\"byteLength\":" + std::to_string(bin_size_) + "}]}";
    while (json.size() % 4) json += ' ';
    const std::uint64_t total = 12 + 8 + json.size() + 8 + bin_size_;
    if (total > std::numeric_limits<std::uint32_t>::max())
      throw Error("the frame takes " + std::to_string(total >> 20) + " MiB as glTF, more than a GLB file can hold (4 GiB)");
    frontend::ChunkedFile out(path);
    out.Put(std::uint32_t{0x46546C67});  // "glTF"
    out.Put(std::uint32_t{2});
    out.Put(static_cast<std::uint32_t>(total));
    out.Put(static_cast<std::uint32_t>(json.size()));
    out.Put(std::uint32_t{0x4E4F534A});  // "JSON"
    out.Bytes(json);
    out.Put(static_cast<std::uint32_t>(bin_size_));
    out.Put(std::uint32_t{0x004E4942});  // "BIN"
    for (const Block& b : blocks_) WriteBlock(b, out);
    out.Close();
  }

 private:
  struct Block {
    enum Kind { Points, Normals, Floats, Shorts, Ints } kind = Floats;
    const std::vector<P3d>* points = nullptr;
    const std::vector<V3d>* normals = nullptr;
    std::vector<float> floats;
    std::span<const std::uint32_t> indices;
    std::vector<std::uint32_t> own;
    std::size_t bytes = 0;
  };

  int Vec3Accessor(Block b, std::size_t count, const float* low, const float* high) {
    b.bytes = count * 12;
    const int view = View(std::move(b), kArrayBuffer);
    std::string a = "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" + std::to_string(kFloat) +
                    ",\"count\":" + std::to_string(count) + ",\"type\":\"VEC3\"";
    if (low)
      a += ",\"min\":[" + N(low[0]) + "," + N(low[1]) + "," + N(low[2]) + "],\"max\":[" + N(high[0]) + "," +
           N(high[1]) + "," + N(high[2]) + "]";
    accessor_json_.push_back(a + "}");
    return static_cast<int>(accessor_json_.size()) - 1;
  }

  static void List(std::string& json, const char* name, const std::vector<std::string>& items) {
    if (items.empty()) return;
    json += ",\"";
    json += name;
    json += "\":[";
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (i) json += ',';
      json += items[i];
    }
    json += ']';
  }

  // A buffer view at the end of the binary chunk, 4-byte aligned.
  int View(Block b, int target) {
    view_json_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(bin_size_) + ",\"byteLength\":" +
                         std::to_string(b.bytes) + ",\"target\":" + std::to_string(target) + "}");
    bin_size_ += (b.bytes + 3) / 4 * 4;
    blocks_.push_back(std::move(b));
    return static_cast<int>(view_json_.size()) - 1;
  }

  static void WriteBlock(const Block& b, frontend::ChunkedFile& out) {
    float f[3];
    switch (b.kind) {
      case Block::Points:
        for (const P3d& p : *b.points) {
          ToGltf(Finite(p) ? p : P3d(0, 0, 0), f);
          out.Put(f);
        }
        break;
      case Block::Normals:
        for (const V3d& n : *b.normals) {
          ToGltf(P3d(n / n.Length()), f);  // every normal was checked to have a length
          out.Put(f);
        }
        break;
      case Block::Floats:
        out.Bytes(std::string_view(reinterpret_cast<const char*>(b.floats.data()), b.floats.size() * sizeof(float)));
        break;
      case Block::Shorts:
        for (const std::uint32_t i : b.indices) out.Put(static_cast<std::uint16_t>(i));
        break;
      case Block::Ints:
        out.Bytes(std::string_view(reinterpret_cast<const char*>(b.indices.data()), b.indices.size() * 4));
        break;
    }
    for (std::size_t pad = b.bytes; pad % 4; ++pad) out.Put(char{0});
  }

  std::vector<Block> blocks_;
  std::size_t bin_size_ = 0;
  std::vector<std::string> accessor_json_, view_json_, mesh_json_, node_json_, material_json_, camera_json_;
  std::map<std::tuple<float, float, float, float, bool, bool>, int> materials_;
  bool unlit_ = false;
};

class Exporter {
 public:
  Exporter(const Frame& frame, int width, int height) : frame_(frame), width_(width), height_(height) {}

  void Write(const std::string& path) {
    meshes_ = frontend::DrawableMeshes(frame_);
    for (const frontend::MeshPart& part : meshes_) AddMesh(part);
    for (const Primitive& item : frame_.items) {
      if (const auto* line = std::get_if<Polyline>(&item)) AddChain(line->points, line->closed, line->style);
      if (const auto* arc = std::get_if<CircleArc>(&item)) AddArc(*arc);
      if (const auto* polygon = std::get_if<FilledPolygon>(&item)) AddFilled(polygon->loops, polygon->style);
    }
    for (auto& [material, lines] : lines_) {
      const std::size_t count = lines.xyz.size() / 3;
      const int position = doc_.Floats(std::move(lines.xyz));
      doc_.AddMesh(position, -1, doc_.Indices({}, count, std::move(lines.indices)), material, kLines);
    }
    if (doc_.Empty()) throw Error("the frame has no meshes or lines to write");
    AddCamera();
    doc_.Write(path);
  }

 private:
  static bool Visible(const Color& c) { return !c.none && c.a > 0; }

  void AddMesh(const frontend::MeshPart& part) {
    const Mesh& m = *part.mesh;
    // Smooth meshes keep their normals when every one is usable (glTF requires unit length).
    bool smooth = part.smooth;
    for (std::size_t i = 0; i < m.normals.size() && smooth; ++i) {
      const Real length = m.normals[i].Length();
      smooth = length > 0 && std::isfinite(length);
    }
    const int position = doc_.Positions(m.vertices);
    const int normal = smooth ? doc_.Normals(m.normals) : -1;
    const int material = doc_.Material(m.style.color, m.reflecting, false);
    doc_.AddMesh(position, normal, doc_.Indices(part.indices, m.vertices.size()), material, kTriangles);
  }

  // Lines of one material share one primitive of line segments.
  struct Lines {
    std::vector<float> xyz;
    std::vector<std::uint32_t> indices;
  };

  void AddChain(const std::vector<P3d>& points, bool closed, const Style& style) {
    if (!Visible(style.color) || points.size() < 2) return;
    Lines& lines = lines_[doc_.Material(style.color, false, true)];
    std::uint32_t previous = 0;
    bool have_previous = false;
    std::uint32_t first = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!Finite(points[i])) {
        have_previous = false;  // a gap
        continue;
      }
      const auto index = static_cast<std::uint32_t>(lines.xyz.size() / 3);
      lines.xyz.resize(lines.xyz.size() + 3);
      ToGltf(points[i], &lines.xyz[lines.xyz.size() - 3]);
      if (i == 0) first = index;
      if (have_previous) lines.indices.insert(lines.indices.end(), {previous, index});
      previous = index;
      have_previous = true;
    }
    if (closed && have_previous && Finite(points.front()) && points.size() > 2) lines.indices.insert(lines.indices.end(), {previous, first});
  }

  void AddArc(const CircleArc& arc) {
    if (!Visible(arc.style.color) || !(arc.radius > 0) || !std::isfinite(arc.radius)) return;
    const P3d c = frame_.view.ToPixel(P3d(arc.center), width_, height_);
    const P3d e = frame_.view.ToPixel(P3d(arc.center) + V3d(arc.radius, 0, 0), width_, height_);
    const Real pixels = Finite(c) && Finite(e) ? std::hypot(e.x - c.x, e.y - c.y) : 0;
    std::vector<P3d> points = frontend::ArcPoints(arc, frontend::ArcSegmentCount(arc.IsFullCircle() ? 2 * PI : arc.sweep, pixels));
    if (!arc.filled) return AddChain(points, false, arc.style);
    if (!arc.IsFullCircle()) points.push_back(P3d(arc.center));
    AddFilled({points}, arc.style);
  }

  void AddFilled(const std::vector<std::vector<P3d>>& loops, const Style& style) {
    if (!Visible(style.color)) return;
    std::vector<P3d> corners;
    tessellator_.Triangulate(loops, V3d(0, 0, 0), corners);
    if (corners.empty()) return;
    std::vector<float> xyz(3 * corners.size());
    std::vector<std::uint32_t> indices(corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i) {
      ToGltf(corners[i], &xyz[3 * i]);
      indices[i] = static_cast<std::uint32_t>(i);
    }
    const int position = doc_.Floats(std::move(xyz));
    doc_.AddMesh(position, -1, doc_.Indices({}, corners.size(), std::move(indices)), doc_.Material(style.color, false, true),
                 kTriangles);
  }

  // The camera node: its local −z looks along the view, +y is the image's up.
  void AddCamera() {
    const Camera& c = frame_.view.camera;
    V3d right, top, forward;
    c.Basis(right, top, forward);
    Real near, far;
    c.NearFar(near, far);
    const double aspect = static_cast<double>(width_) / height_;
    std::string camera;
    if (c.ortho) {
      camera = "{\"type\":\"orthographic\",\"orthographic\":{\"xmag\":" + N(c.ortho_height / 2 * aspect) + ",\"ymag\":" +
               N(c.ortho_height / 2) + ",\"znear\":" + N(std::max<Real>(near, 0)) + ",\"zfar\":" + N(far) + "}}";
    } else {
      camera = "{\"type\":\"perspective\",\"perspective\":{\"aspectRatio\":" + N(aspect) + ",\"yfov\":" +
               N(Arc(c.fov_degrees)) + ",\"znear\":" + N(near) + ",\"zfar\":" + N(far) + "}}";
    }
    float x[3], y[3], z[3], t[3];
    ToGltf(P3d(right), x);
    ToGltf(P3d(top), y);
    ToGltf(P3d(-1 * forward), z);
    ToGltf(c.eye, t);
    std::string node = "{\"camera\":0,\"matrix\":[";
    for (const float* column : {x, y, z}) node += N(column[0]) + "," + N(column[1]) + "," + N(column[2]) + ",0,";
    node += N(t[0]) + "," + N(t[1]) + "," + N(t[2]) + ",1]}";
    doc_.AddCamera(camera, node);
  }

  const Frame& frame_;
  int width_, height_;
  Document doc_;
  std::vector<frontend::MeshPart> meshes_;  // the frame's: the document refers to them until written
  std::map<int, Lines> lines_;
  frontend::PolygonTessellator tessellator_;
};

}  // namespace

void WriteGlb(const Frame& frame, int width, int height, const std::string& path) {
  if (frame.view.Is2d()) throw Error("glTF export needs a 3D frame, and this one is 2D");
  Exporter(frame, width, height).Write(path);
}

}  // namespace og::gltf
