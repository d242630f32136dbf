#include "mesh_files.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>

#include "../frontend/chunked_file.h"
#include "og/core/error.h"

namespace og::mesh {

namespace {

using frontend::ChunkedFile;
using frontend::MeshPart;

void PutPoint(ChunkedFile& out, const P3d& p) {
  out.Put(static_cast<float>(p.x));
  out.Put(static_cast<float>(p.y));
  out.Put(static_cast<float>(p.z));
}

void PutVector(ChunkedFile& out, const V3d& v) { PutPoint(out, P3d(v)); }

// A unit normal, or the fallback for a zero or broken one.
V3d UnitOr(const V3d& n, const V3d& fallback) {
  const Real length = n.Length();
  return length > 0 && std::isfinite(length) ? n / length : fallback;
}

std::uint8_t Byte(float c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255)); }

// ---- STL: 80 bytes of header, the count, 50 bytes a triangle ----

void WriteStl(const std::vector<MeshPart>& parts, ChunkedFile& out) {
  const std::size_t count = frontend::TriangleCount(parts);
  if (count > std::numeric_limits<std::uint32_t>::max())
    throw Error("the frame has " + std::to_string(count) + " triangles, more than binary STL can hold (2^32 - 1)");
  // The whole file in one buffer and one write: the 1 MB chunks of ChunkedFile checked for room
  // every triangle cost more than the triangles' arithmetic.
  constexpr std::size_t kHeader = 84, kRecord = 50;
  // (Not zeroed first: every byte is written below.)
  const std::size_t size = kHeader + kRecord * count;
  const std::unique_ptr<char[]> file = std::make_unique_for_overwrite<char[]>(size);
  const char header[80] = "binary STL written by opengeom";
  std::memcpy(file.get(), header, sizeof header);
  const auto count32 = static_cast<std::uint32_t>(count);
  std::memcpy(file.get() + 80, &count32, sizeof count32);
  char* record = file.get() + kHeader;
  for (const MeshPart& part : parts) {
    const std::vector<P3d>& v = part.mesh->vertices;
    for (std::size_t t = 0; t < part.indices.size(); t += 3, record += kRecord) {
      const P3d &a = v[part.indices[t]], &b = v[part.indices[t + 1]], &c = v[part.indices[t + 2]];
      const V3d n = frontend::TriangleNormal(a, b, c);
      const float xyz[12] = {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z),
                             static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z),
                             static_cast<float>(b.x), static_cast<float>(b.y), static_cast<float>(b.z),
                             static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z)};
      std::memcpy(record, xyz, sizeof xyz);
      record[48] = record[49] = 0;  // the attribute byte count
    }
  }
  out.Bytes(std::string_view(file.get(), size));
}

// ---- OBJ ----

void Append(std::string& out, float x) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}
void Append(std::string& out, std::uint64_t x) {
  char buffer[24];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}
void Append3(std::string& out, const char* tag, Real x, Real y, Real z) {
  out += tag;
  Append(out, static_cast<float>(x));
  out += ' ';
  Append(out, static_cast<float>(y));
  out += ' ';
  Append(out, static_cast<float>(z));
}

// Positions with their colour ("v x y z r g b", which MeshLab, Blender and assimp read), normals
// where the mesh is smooth, faces indexed from 1 across the whole file; a line at a time.
void WriteObj(const std::vector<MeshPart>& parts, ChunkedFile& out) {
  out.Bytes("# written by opengeom: one object a mesh, z up\n");
  std::uint64_t base = 1;
  int number = 0;
  std::string line;
  for (const MeshPart& part : parts) {
    const Mesh& m = *part.mesh;
    const Color& c = m.style.color;
    out.Bytes("o mesh" + std::to_string(++number) + "\n");
    for (const P3d& p : m.vertices) {
      line.clear();
      Append3(line, "v ", p.x, p.y, p.z);
      Append3(line, " ", c.r, c.g, c.b);
      line += '\n';
      out.Bytes(line);
    }
    if (part.smooth)
      for (const V3d& n : m.normals) {
        line.clear();
        const V3d u = UnitOr(n, V3d(0, 0, 1));
        Append3(line, "vn ", u.x, u.y, u.z);
        line += '\n';
        out.Bytes(line);
      }
    for (std::size_t t = 0; t < part.indices.size(); t += 3) {
      line.clear();
      line += 'f';
      for (int k = 0; k < 3; ++k) {
        const std::uint64_t i = base + part.indices[t + static_cast<std::size_t>(k)];
        line += ' ';
        Append(line, i);
        if (part.smooth) {
          line += "//";
          Append(line, i);
        }
      }
      line += '\n';
      out.Bytes(line);
    }
    base += m.vertices.size();
  }
}

// ---- PLY: binary, one vertex list and one face list for all meshes ----

void WritePly(const std::vector<MeshPart>& parts, ChunkedFile& out) {
  std::size_t vertices = 0;
  for (const MeshPart& part : parts) vertices += part.mesh->vertices.size();
  const std::size_t faces = frontend::TriangleCount(parts);
  if (vertices > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error("the frame has " + std::to_string(vertices) + " vertices, more than PLY's int indices can address");
  out.Bytes("ply\nformat binary_little_endian 1.0\ncomment written by opengeom, z up\nelement vertex " +
            std::to_string(vertices) +
            "\nproperty float x\nproperty float y\nproperty float z\n"
            "property float nx\nproperty float ny\nproperty float nz\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
            "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n");
  std::vector<V3d> flat;
  for (const MeshPart& part : parts) {
    const Mesh& m = *part.mesh;
    const Color& c = m.style.color;
    const std::uint8_t rgba[4] = {Byte(c.r), Byte(c.g), Byte(c.b), Byte(c.a)};
    // A flat mesh's vertices get the normal of a triangle that uses them.
    if (!part.smooth) {
      flat.assign(m.vertices.size(), V3d(0, 0, 1));
      for (std::size_t t = 0; t < part.indices.size(); t += 3) {
        const V3d n = frontend::TriangleNormal(m.vertices[part.indices[t]], m.vertices[part.indices[t + 1]],
                                               m.vertices[part.indices[t + 2]]);
        for (int k = 0; k < 3; ++k) flat[part.indices[t + static_cast<std::size_t>(k)]] = n;
      }
    }
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      PutPoint(out, m.vertices[i]);
      PutVector(out, part.smooth ? UnitOr(m.normals[i], V3d(0, 0, 1)) : flat[i]);
      out.Put(rgba);
    }
  }
  std::uint32_t base = 0;
  for (const MeshPart& part : parts) {
    for (std::size_t t = 0; t < part.indices.size(); t += 3) {
      out.Put(std::uint8_t{3});
      for (int k = 0; k < 3; ++k) out.Put(static_cast<std::int32_t>(base + part.indices[t + static_cast<std::size_t>(k)]));
    }
    base += static_cast<std::uint32_t>(part.mesh->vertices.size());
  }
}

}  // namespace

void WriteMeshFile(const std::vector<MeshPart>& parts, MeshFormat format, const std::string& path) {
  ChunkedFile out(path);
  switch (format) {
    case MeshFormat::Stl: WriteStl(parts, out); break;
    case MeshFormat::Obj: WriteObj(parts, out); break;
    case MeshFormat::Ply: WritePly(parts, out); break;
  }
  out.Close();
}

}  // namespace og::mesh
