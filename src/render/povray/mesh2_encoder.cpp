#include "mesh2_encoder.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "og/core/finite.h"

namespace og::povray {

namespace {

using Triple = std::array<std::int64_t, 3>;
using Corners = std::array<std::uint32_t, 3>;

struct TripleHash {
  std::size_t operator()(const Triple& t) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::int64_t x : t) h = (h ^ static_cast<std::uint64_t>(x)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

// Indices in order of first use, so that a triangle's corners are near the ones before it.
class Welder {
 public:
  std::uint32_t Index(const Triple& key) {
    const auto [it, added] = index_.try_emplace(key, static_cast<std::uint32_t>(keys_.size()));
    if (added) keys_.push_back(key);
    return it->second;
  }
  const std::vector<Triple>& Keys() const { return keys_; }

 private:
  std::unordered_map<Triple, std::uint32_t, TripleHash> index_;
  std::vector<Triple> keys_;
};

void Append(std::string& out, std::int64_t value) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.append(buffer, end);
}

void AppendVector(std::string& out, const Triple& t) {
  out += '<';
  Append(out, t[0]);
  out += ',';
  Append(out, t[1]);
  out += ',';
  Append(out, t[2]);
  out += '>';
}

void AppendVectors(std::string& out, const char* block, const std::vector<Triple>& items) {
  out += block;
  out += '{';
  Append(out, static_cast<std::int64_t>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i % 64 == 0) out += '\n';
    AppendVector(out, items[i]);
  }
  out += "}\n";
}

std::size_t Digits(std::int64_t v) {
  std::size_t n = v < 0 ? 2 : 1;
  for (std::uint64_t a = v < 0 ? static_cast<std::uint64_t>(-v) : static_cast<std::uint64_t>(v); a >= 10; a /= 10) ++n;
  return n;
}

// The corners of every triangle as differences: the first from the previous triangle's first,
// the others from the first.
std::vector<Triple> Differences(const std::vector<Corners>& triangles) {
  std::vector<Triple> d(triangles.size());
  std::int64_t previous = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const std::int64_t a = triangles[t][0];
    d[t] = {a - previous, triangles[t][1] - a, triangles[t][2] - a};
    previous = a;
  }
  return d;
}

// The index block (face_indices or normal_indices) in the shortest of three forms: written
// out, as a dictionary of differences and one code a triangle, or as three differences a
// triangle; the last two are unpacked by a #for loop as POV-Ray parses the file.
void AppendIndices(std::string& out, const char* block, const std::vector<Corners>& triangles) {
  const std::size_t count = triangles.size();
  const std::vector<Triple> d = Differences(triangles);
  std::size_t plain = 0, differences = 0;
  for (std::size_t t = 0; t < count; ++t) {
    plain += 4 + Digits(triangles[t][0]) + Digits(triangles[t][1]) + Digits(triangles[t][2]);
    differences += 3 + Digits(d[t][0]) + Digits(d[t][1]) + Digits(d[t][2]);
  }
  std::unordered_map<Triple, std::size_t, TripleHash> frequency;
  for (const Triple& x : d) ++frequency[x];
  std::vector<std::pair<Triple, std::size_t>> words(frequency.begin(), frequency.end());
  std::sort(words.begin(), words.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  std::unordered_map<Triple, std::int64_t, TripleHash> code;
  std::size_t dictionary = 0;
  for (std::size_t k = 0; k < words.size(); ++k) {
    code[words[k].first] = static_cast<std::int64_t>(k);
    dictionary += 6 + Digits(words[k].first[0]) + Digits(words[k].first[1]) + Digits(words[k].first[2]) +
                  words[k].second * (1 + Digits(static_cast<std::int64_t>(k)));
  }
  constexpr std::size_t kLoop = 120;  // the unpacking loop's own text
  out += block;
  out += '{';
  Append(out, static_cast<std::int64_t>(count));
  out += '\n';
  if (plain <= std::min(dictionary, differences) + kLoop) {
    for (std::size_t t = 0; t < count; ++t) {
      AppendVector(out, {triangles[t][0], triangles[t][1], triangles[t][2]});
      if (t % 64 == 63) out += '\n';
    }
  } else if (dictionary <= differences) {
    out += "#local ogK=array[";
    Append(out, static_cast<std::int64_t>(words.size()));
    out += "][3]{";
    for (std::size_t k = 0; k < words.size(); ++k) {
      if (k > 0) out += ',';
      out += '{';
      Append(out, words[k].first[0]);
      out += ',';
      Append(out, words[k].first[1]);
      out += ',';
      Append(out, words[k].first[2]);
      out += '}';
    }
    out += "}\n#local ogC=array[";
    Append(out, static_cast<std::int64_t>(count));
    out += "]{";
    for (std::size_t t = 0; t < count; ++t) {
      if (t > 0) out += ',';
      if (t % 128 == 127) out += '\n';
      Append(out, code[d[t]]);
    }
    out += "}\n#local ogA=0;#for(ogI,0,";
    Append(out, static_cast<std::int64_t>(count) - 1);
    out += ")#local ogJ=ogC[ogI];#local ogA=ogA+ogK[ogJ][0];<ogA,ogA+ogK[ogJ][1],ogA+ogK[ogJ][2]>#end\n";
  } else {
    out += "#local ogC=array[";
    Append(out, static_cast<std::int64_t>(3 * count));
    out += "]{";
    for (std::size_t t = 0; t < count; ++t) {
      if (t > 0) out += ',';
      if (t % 64 == 63) out += '\n';
      Append(out, d[t][0]);
      out += ',';
      Append(out, d[t][1]);
      out += ',';
      Append(out, d[t][2]);
    }
    out += "}\n#local ogA=0;#for(ogI,0,";
    Append(out, static_cast<std::int64_t>(count) - 1);
    out += ")#local ogA=ogA+ogC[3*ogI];<ogA,ogA+ogC[3*ogI+1],ogA+ogC[3*ogI+2]>#end\n";
  }
  out += "}\n";
}

// A normal rounded so that its largest component is ±99: POV-Ray normalises it again.
std::optional<Triple> RoundNormal(const V3d& world) {
  const V3d n = ToPov(world);
  const Real m = std::max({std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)});
  if (!(m > 0) || !std::isfinite(m)) return std::nullopt;
  const Real s = 99 / m;
  return Triple{std::llround(n.x * s), std::llround(n.y * s), std::llround(n.z * s)};
}

}  // namespace

std::optional<Mesh2> EncodeMesh2(const Mesh& mesh) {
  const std::size_t vertex_count = mesh.vertices.size();
  const bool smooth = !mesh.normals.empty() && mesh.normals.size() == vertex_count;
  // The triangles that can be drawn, and the frame of the integers around their corners.
  std::vector<Corners> used;
  used.reserve(mesh.indices.size() / 3);
  P3d low(HUGE_VAL, HUGE_VAL, HUGE_VAL), high(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const Corners c = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
    if (std::max({c[0], c[1], c[2]}) >= vertex_count) continue;
    if (!Finite(mesh.vertices[c[0]]) || !Finite(mesh.vertices[c[1]]) || !Finite(mesh.vertices[c[2]])) continue;
    used.push_back(c);
    for (const std::uint32_t k : c) {
      const P3d p = ToPov(mesh.vertices[k]);
      low = P3d(std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z));
      high = P3d(std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z));
    }
  }
  if (used.empty()) return std::nullopt;
  const Real extent = std::max({high.x - low.x, high.y - low.y, high.z - low.z});
  if (!(extent > 0) || !std::isfinite(extent)) return std::nullopt;
  // Steps of 1/10⁴ of the mesh's size (1/10⁵ beyond 10⁵ vertices): finer than a pixel unless
  // the mesh fills thousands of them, and a few dozen steps across the mesh's cells.
  const Real steps = vertex_count > 100000 ? 99999 : 9999;
  const Real unit = extent / steps;
  const auto round_position = [&](const P3d& world) {
    const P3d p = ToPov(world);
    return Triple{std::llround((p.x - low.x) / unit), std::llround((p.y - low.y) / unit), std::llround((p.z - low.z) / unit)};
  };

  Welder positions, normals;
  std::vector<Corners> faces, normal_faces;
  faces.reserve(used.size());
  for (const Corners& c : used) {
    Corners f, n{};
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      f[k] = positions.Index(round_position(mesh.vertices[c[k]]));
      if (smooth) {
        const auto rounded = RoundNormal(mesh.normals[c[k]]);
        if (!rounded) ok = false;
        else n[k] = normals.Index(*rounded);
      }
    }
    if (!ok || f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) continue;  // a sliver rounded to a line
    // Start at the smallest index (a rotation keeps the orientation), so differences are positive.
    const int first = f[0] < f[1] ? (f[0] < f[2] ? 0 : 2) : (f[1] < f[2] ? 1 : 2);
    std::rotate(f.begin(), f.begin() + first, f.end());
    std::rotate(n.begin(), n.begin() + first, n.end());
    faces.push_back(f);
    if (smooth) normal_faces.push_back(n);
  }
  if (faces.empty()) return std::nullopt;

  Mesh2 result;
  result.origin = low;
  result.unit = unit;
  result.triangles = faces.size();
  std::string& out = result.body;
  out.reserve(faces.size() * 16);
  out += "mesh2{\n";
  AppendVectors(out, "vertex_vectors", positions.Keys());
  if (smooth) {
    // One normal a position: normals in the positions' order, indexed by face_indices.
    std::vector<std::int64_t> normal_of(positions.Keys().size(), -1);
    bool one_each = true;
    for (std::size_t t = 0; t < faces.size() && one_each; ++t)
      for (int k = 0; k < 3; ++k) {
        std::int64_t& n = normal_of[faces[t][k]];
        if (n >= 0 && n != normal_faces[t][k]) one_each = false;
        n = normal_faces[t][k];
      }
    if (one_each) {
      std::vector<Triple> ordered(positions.Keys().size());
      for (std::size_t i = 0; i < ordered.size(); ++i) ordered[i] = normals.Keys()[static_cast<std::size_t>(normal_of[i])];
      AppendVectors(out, "normal_vectors", ordered);
      AppendIndices(out, "face_indices", faces);
    } else {
      AppendVectors(out, "normal_vectors", normals.Keys());
      AppendIndices(out, "face_indices", faces);
      AppendIndices(out, "normal_indices", normal_faces);
    }
  } else {
    AppendIndices(out, "face_indices", faces);
  }
  out += "}";
  return result;
}

}  // namespace og::povray
