#include "og/solids/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "og/core/atomic_file.h"
#include "og/core/error.h"
#include "og/geo3d/cad3_data.h"
#include "og/solids/solid.h"

namespace og {

namespace {

std::string Extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

std::string Number(Real x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

template <class T>
void Put(std::ostream& out, T value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof value);  // little-endian, as the formats have it here
}

void WriteStl(std::ostream& out, const TriangleMesh& m) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "opengeom solid, %zu triangles", m.triangles.size());
  out.write(header, sizeof header);
  Put(out, static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    const P3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    V3d n = (b - a) ^ (c - a);
    if (n.Length() > 0) n = n.Normalized();
    for (const Real x : {n.x, n.y, n.z}) Put(out, static_cast<float>(x));
    for (const P3d* p : {&a, &b, &c})
      for (const Real x : {p->x, p->y, p->z}) Put(out, static_cast<float>(x));
    Put(out, std::uint16_t{0});
  }
}

void WriteObj(std::ostream& out, const TriangleMesh& m) {
  out << "# opengeom solid: " << m.vertices.size() << " vertices, " << m.triangles.size() << " triangles\n";
  for (const P3d& p : m.vertices) out << "v " << Number(p.x) << ' ' << Number(p.y) << ' ' << Number(p.z) << '\n';
  for (const auto& t : m.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
}

void WriteOff(std::ostream& out, const TriangleMesh& m) {
  out << "OFF\n# opengeom solid\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  for (const P3d& p : m.vertices) out << Number(p.x) << ' ' << Number(p.y) << ' ' << Number(p.z) << '\n';
  for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
}

void WritePly(std::ostream& out, const TriangleMesh& m) {
  out << "ply\nformat binary_little_endian 1.0\ncomment opengeom solid\nelement vertex " << m.vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << m.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const P3d& p : m.vertices)
    for (const Real x : {p.x, p.y, p.z}) Put(out, x);
  for (const auto& t : m.triangles) {
    Put(out, std::uint8_t{3});
    for (const std::uint32_t i : t) Put(out, static_cast<std::int32_t>(i));
  }
}

// --- what a file's header promises, checked before assimp reads it (assimp reads many short
// files without complaint)

[[noreturn]] void Bad(const std::string& file, const std::string& what) { throw Error("'" + file + "' " + what); }

std::vector<char> Bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) Bad(file, "cannot be opened");
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void CheckStl(const std::string& file, const std::vector<char>& bytes) {
  const std::string start(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(bytes.size(), 512)));
  if (start.rfind("solid", 0) == 0 && start.find("facet") != std::string::npos) {
    const std::string text(bytes.begin(), bytes.end());
    std::size_t facets = 0, ends = 0, vertices = 0;
    for (std::size_t at = 0; (at = text.find("facet normal", at)) != std::string::npos; at += 12) ++facets;
    for (std::size_t at = 0; (at = text.find("endfacet", at)) != std::string::npos; at += 8) ++ends;
    for (std::size_t at = 0; (at = text.find("vertex", at)) != std::string::npos; at += 6) ++vertices;
    if (text.find("endsolid") == std::string::npos || ends != facets || vertices != 3 * facets)
      Bad(file, "is truncated: " + std::to_string(facets) + " facets begin, " + std::to_string(ends) + " end, with " +
                    std::to_string(vertices) + " vertices");
    return;
  }
  if (bytes.size() < 84) Bad(file, "is too short for a binary STL file (" + std::to_string(bytes.size()) + " bytes)");
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, 4);
  const std::size_t holds = (bytes.size() - 84) / 50;
  if (holds < n) Bad(file, "is truncated: its header counts " + std::to_string(n) + " triangles, it holds " + std::to_string(holds));
}

// Whitespace-separated words of the lines that are not comments.
std::vector<std::vector<std::string>> Lines(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (!w.empty()) lines.push_back(std::move(w));
  }
  return lines;
}

void CheckOff(const std::string& file, const std::vector<char>& bytes) {
  const auto lines = Lines(std::string(bytes.begin(), bytes.end()));
  if (lines.empty() || lines[0][0].find("OFF") == std::string::npos) Bad(file, "does not begin with OFF");
  std::size_t at = 1;
  std::vector<std::string> counts = lines[0].size() >= 4 ? std::vector<std::string>(lines[0].begin() + 1, lines[0].end())
                                                         : (at < lines.size() ? lines[at++] : std::vector<std::string>());
  if (counts.size() < 2) Bad(file, "has no vertex and face counts");
  std::size_t nv = 0, nf = 0;
  try {
    nv = std::stoul(counts[0]);
    nf = std::stoul(counts[1]);
  } catch (const std::exception&) {
    Bad(file, "has no vertex and face counts");
  }
  if (lines.size() < at + nv + nf)
    Bad(file, "is truncated: its header counts " + std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces, it holds " +
                  std::to_string(lines.size() - at) + " lines of them");
  for (std::size_t f = 0; f < nf; ++f) {
    const auto& w = lines[at + nv + f];
    std::size_t k = 0;
    try {
      k = std::stoul(w[0]);
      if (w.size() < k + 1) Bad(file, "has a face of " + std::to_string(k) + " vertices that lists " + std::to_string(w.size() - 1));
      for (std::size_t j = 1; j <= k; ++j)
        if (std::stoul(w[j]) >= nv) Bad(file, "has a face that uses vertex " + w[j] + " of only " + std::to_string(nv));
    } catch (const std::logic_error&) {
      Bad(file, "has a face line that is not numbers");
    }
  }
}

void CheckObj(const std::string& file, const std::vector<char>& bytes) {
  std::size_t vertices = 0;
  for (const auto& w : Lines(std::string(bytes.begin(), bytes.end()))) {
    if (w[0] == "v") ++vertices;
    if (w[0] != "f") continue;
    for (std::size_t j = 1; j < w.size(); ++j) {
      long i = 0;
      try {
        i = std::stol(w[j].substr(0, w[j].find('/')));
      } catch (const std::exception&) {
        Bad(file, "has a face index '" + w[j] + "' that is not a number");
      }
      const long resolved = i < 0 ? static_cast<long>(vertices) + i + 1 : i;
      if (resolved < 1 || resolved > static_cast<long>(vertices))
        Bad(file, "has a face that uses vertex " + std::to_string(i) + " of only " + std::to_string(vertices) + " defined before it");
    }
  }
}

void CheckPly(const std::string& file, const std::vector<char>& bytes) {
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t end = text.find("end_header");
  if (text.rfind("ply", 0) != 0 || end == std::string::npos) Bad(file, "has no PLY header");
  const std::size_t body = text.find('\n', end) + 1;
  std::istringstream header(text.substr(0, end));
  std::string format;
  struct Element {
    std::string name;
    std::size_t count;
    std::vector<std::vector<std::string>> properties;
  };
  std::vector<Element> elements;
  for (std::string line; std::getline(header, line);) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "format") w >> format;
    if (key == "element") {
      Element e;
      w >> e.name >> e.count;
      elements.push_back(e);
    }
    if (key == "property" && !elements.empty()) {
      std::vector<std::string> p;
      for (std::string s; w >> s;) p.push_back(s);
      elements.back().properties.push_back(p);
    }
  }
  std::size_t total = 0;
  for (const Element& e : elements) total += e.count;
  if (format == "ascii") {
    const std::size_t lines = Lines(text.substr(body)).size();
    if (lines < total) Bad(file, "is truncated: its header counts " + std::to_string(total) + " items, it holds " + std::to_string(lines) + " lines");
    return;
  }
  // Binary: walk the elements; lists carry their own lengths.
  auto size_of = [](const std::string& type) -> std::size_t {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "double" || type == "float64") return 8;
    return 4;
  };
  const bool big = format == "binary_big_endian";
  std::size_t at = body;
  auto read_count = [&](std::size_t size) -> std::size_t {
    if (at + size > bytes.size()) return SIZE_MAX;
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < size; ++k)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + (big ? size - 1 - k : k)])) << (8 * k);
    at += size;
    return static_cast<std::size_t>(v);
  };
  for (const Element& e : elements)
    for (std::size_t i = 0; i < e.count; ++i)
      for (const auto& p : e.properties) {
        std::size_t n = 1, size = p.size() >= 2 ? size_of(p[0]) : 4;
        if (!p.empty() && p[0] == "list" && p.size() >= 3) {
          n = read_count(size_of(p[1]));
          size = size_of(p[2]);
        }
        if (n == SIZE_MAX || at + n * size > bytes.size())
          Bad(file, "is truncated: its header counts " + std::to_string(e.count) + " " + e.name + " items, the data ends in item " +
                        std::to_string(i + 1));
        at += n * size;
      }
}

}  // namespace

void WriteMeshFile(const TriangleMesh& mesh, const std::string& path) {
  const std::string e = Extension(path);
  void (*write)(std::ostream&, const TriangleMesh&) = e == ".stl" ? WriteStl : e == ".obj" ? WriteObj : e == ".off" ? WriteOff : e == ".ply" ? WritePly : nullptr;
  if (!write) throw Error("WriteMeshFile: '" + path + "': the extension must be .stl, .obj, .ply or .off");
  AtomicFile file(path);
  {
    std::ofstream out(file.TempPath(), std::ios::binary);
    if (!out) throw Error("WriteMeshFile: cannot write '" + path + "'");
    write(out, mesh);
    out.flush();
    if (!out) throw Error("WriteMeshFile: writing '" + path + "' failed");
  }
  file.Commit();
}

TriangleMesh ReadMeshFile(const std::string& path, Real scale) {
  const std::string file = Cad3Data::FindFile(path);
  const std::vector<char> bytes = Bytes(file);
  const std::string e = Extension(file);
  if (e == ".stl") CheckStl(file, bytes);
  if (e == ".off") CheckOff(file, bytes);
  if (e == ".obj") CheckObj(file, bytes);
  if (e == ".ply") CheckPly(file, bytes);
  Cad3Data data;
  data.ReadNewMember(file, scale);
  const Cad3Member& member = data[1];
  TriangleMesh mesh;
  mesh.vertices = member.Vertices();
  for (const auto& f : member.Faces())
    for (std::size_t k = 1; k + 1 < f.size(); ++k) mesh.triangles.push_back({f[0], f[k], f[k + 1]});
  return mesh;
}

Solid& Solid::ReadFile(const std::string& path, Real scale) {
  TriangleMesh mesh;
  try {
    mesh = ReadMeshFile(path, scale);
  } catch (const Error& e) {
    std::string what = e.what();
    if (what.rfind("Cad3Data::ReadNewMember: ", 0) == 0) what.erase(0, 25);
    throw Error("Solid::ReadFile: " + what);
  }
  try {
    Def(GetColor(), std::move(mesh), "the model '" + Cad3Data::FindFile(path) + "'");
  } catch (const Error& e) {
    std::string what = e.what();
    if (what.rfind("Solid::Def: ", 0) == 0) what.erase(0, 12);
    throw Error("Solid::ReadFile: " + what);
  }
  return *this;
}

void Solid::WriteFile(const std::string& path) const {
  try {
    WriteMeshFile(Mesh(), path);
  } catch (const Error& e) {
    std::string what = e.what();
    if (what.rfind("WriteMeshFile: ", 0) == 0) what.erase(0, 15);
    throw Error("Solid::WriteFile: " + what);
  }
}

}  // namespace og
