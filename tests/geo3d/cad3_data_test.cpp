// Cad3Data: every format gives the model's vertex and face counts and its bounding box; a
// missing or corrupt file is a one-line error naming it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "og/core/error.h"
#include "og/draw/frame.h"
#include "og/geo3d/cad3_data.h"
#include "polyhedron_volume.h"

namespace og {
namespace {

std::string Data(const std::string& name) { return std::string(OG_SOURCE_DIR) + "/tests/data/" + name; }

using test::Volume;

class EveryFormat : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryFormat, TheBoxHasEightVerticesTwelveTrianglesAndItsExtent) {
  Cad3Data d;
  d.Def(2);
  d.ReadNewMember(Data(GetParam()));
  ASSERT_EQ(d.NumberOfMembers(), 1);
  EXPECT_EQ(d.NumberOfVertices(), 8);
  EXPECT_EQ(d.NumberOfFaces(), 12);
  P3d lo, hi;
  d.GetBoundingBox(lo, hi);
  EXPECT_EQ(lo, P3d(0, 0, 0));
  EXPECT_EQ(hi, P3d(1, 2, 3));
  EXPECT_NEAR(Volume(d[1]), 6, 1e-6);  // faces outward, closed
}

INSTANTIATE_TEST_SUITE_P(Cad3Data, EveryFormat, ::testing::Values("cube.obj", "cube.off", "cube.ply", "cube.stl"));

TEST(Cad3Data, BinaryStlScaledAndMoved) {
  Cad3Data d;
  d.ReadNewMember(Data("tetrahedron_binary.stl"), 2);
  EXPECT_EQ(d.NumberOfVertices(), 4);
  EXPECT_EQ(d.NumberOfFaces(), 4);
  EXPECT_NEAR(Volume(d[1]), 8.0 / 6, 1e-6);
  d.Translate(1, 0, 0);
  d.Rotate(Zaxis, 90);
  P3d lo, hi;
  d.GetBoundingBox(lo, hi);
  EXPECT_NEAR(lo.x, -2, 1e-6);
  EXPECT_NEAR(hi.y, 3, 1e-6);
  EXPECT_NEAR(lo.y, 1, 1e-6);
  EXPECT_NEAR(Volume(d[1]), 8.0 / 6, 1e-6);
}

// The generated rocking horse: counted again from the OBJ text, independently of assimp.
TEST(Cad3Data, RockingHorseAsTheFileSays) {
  const std::string file = std::string(OG_SOURCE_DIR) + "/examples/data/rocking_horse.obj";
  std::ifstream in(file);
  std::set<std::tuple<Real, Real, Real>> positions;
  std::vector<std::tuple<Real, Real, Real>> vertex;
  int triangles = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      Real x, y, z;
      s >> x >> y >> z;
      vertex.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
      positions.insert(vertex.back());
    } else if (tag == "f") {
      // a face of k different corners in a row is k - 2 triangles
      std::vector<std::tuple<Real, Real, Real>> corners;
      for (int index; s >> index;)
        if (corners.empty() || corners.back() != vertex[static_cast<std::size_t>(index - 1)])
          corners.push_back(vertex[static_cast<std::size_t>(index - 1)]);
      while (corners.size() > 1 && corners.back() == corners.front()) corners.pop_back();
      triangles += std::max(static_cast<int>(corners.size()) - 2, 0);
    }
  }
  Cad3Data d;
  d.ReadNewMember("rocking_horse.obj");  // found in examples/data
  EXPECT_EQ(d.NumberOfVertices(), static_cast<int>(positions.size()));
  EXPECT_EQ(d.NumberOfFaces(), triangles);
  P3d lo, hi;
  d.GetBoundingBox(lo, hi);
  EXPECT_NEAR(lo.z, 0, 1e-3);  // the rockers stand on z = 0
  Frame frame;
  ScopedFrame scope(frame);
  d.SetAllColors(Brown);
  d.Shade(ALL_FACES);
  ASSERT_EQ(frame.items.size(), 1u);
  const Mesh& mesh = std::get<Mesh>(frame.items[0]);
  EXPECT_EQ(mesh.indices.size(), 3u * static_cast<std::size_t>(triangles));
  EXPECT_EQ(mesh.style.color, Brown);
}

std::string ErrorOf(const std::string& path) {
  try {
    Cad3Data d;
    d.ReadNewMember(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Cad3Data, MissingOrCorruptFilesAreOneLineErrors) {
  for (const std::string& path : {std::string("no/such/model.obj"), Data("corrupt.ply"), Data("corrupt.obj"), Data("cube.stl") + ".x"}) {
    const std::string message = ErrorOf(path);
    EXPECT_NE(message, "") << path;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.rfind("Cad3Data::ReadNewMember: ", 0), 0u) << message;
    const std::string name = path.substr(path.rfind('/') + 1);
    EXPECT_NE(message.find(name), std::string::npos) << message;
  }
  EXPECT_NE(ErrorOf("no/such/model.obj").find("cannot find"), std::string::npos);
  Cad3Data d;
  EXPECT_THROW(d.ReadNewMember(Data("cube.obj"), 0), Error);
  EXPECT_THROW(d[1], Error);
  EXPECT_THROW(d.Def(-1), Error);
}

// A model file of the given bytes in the test's own folder.
std::string ModelFile(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + "og_cad3_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// A binary PLY file of the four corners of a tetrahedron and the faces given (as uchar counts and
// int indices; a face's first number is its count, an int where `int_counts`), little or big endian.
std::string BinaryPly(bool big_endian, const std::vector<std::vector<int>>& faces, bool int_counts = false) {
  std::string out = std::string("ply\nformat binary_") + (big_endian ? "big" : "little") +
                    "_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(faces.size()) + "\nproperty list " + (int_counts ? "int" : "uchar") +
                    " int vertex_indices\nend_header\n";
  const auto put = [&](auto value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);
    if (big_endian) std::reverse(bytes, bytes + sizeof value);
    out.append(bytes, sizeof value);
  };
  for (const float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) put(v);
  for (const std::vector<int>& face : faces) {
    if (int_counts)
      put(static_cast<std::int32_t>(face[0]));
    else
      out += static_cast<char>(face[0]);
    for (std::size_t i = 1; i < face.size(); ++i) put(static_cast<std::int32_t>(face[i]));
  }
  return out;
}

void ExpectRefused(const std::string& name, const std::string& bytes, const std::string& needle) {
  SCOPED_TRACE(name);
  const std::string message = ErrorOf(ModelFile(name, bytes));
  EXPECT_EQ(message.rfind("Cad3Data::ReadNewMember: '", 0), 0u) << message;
  EXPECT_NE(message.find(name), std::string::npos) << message;
  EXPECT_NE(message.find(needle), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// Headers that claim more than their files hold are refused before anything is allocated for
// them (assimp would allocate what they claim: 15 GB for the first).
TEST(Cad3Data, LyingCountsAreRefusedBeforeReading) {
  const std::string off = "OFF\n999999999 1 0\n0 0 0\n3 0 0 0\n";
  EXPECT_LE(off.size(), 32u);
  ExpectRefused("lies.off", off, "claims 999999999 vertices, more than the 10000000 a model may have");
  ExpectRefused("lies_less.off", "OFF\n5000000 1 0\n0 0 0\n3 0 0 0\n",
                "claims 5000000 vertices but its remaining 17 bytes hold at most 3: the file lies about its counts");
  ExpectRefused("faces.off", "OFF 3 4000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "claims 4000000 faces");
  // Without the keyword, the reader takes a first '4' for "homogeneous" and the next number for the vertices.
  ExpectRefused("no_keyword.off", "4 9000000 0\n0 0 0\n", "claims 9000000 vertices");
  ExpectRefused("dimension.off", "nOFF 2 9000000 1 0\n0 0\n", "claims 9000000 vertices");
  ExpectRefused("lies.ply",
                "ply\nformat ascii 1.0\nelement vertex 8000000\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n",
                "claims 8000000 vertex elements");
  ExpectRefused("lies_binary.ply",
                "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                "element face 2000000\nproperty list uchar int vertex_indices\nend_header\n" + std::string(36, '\0'),
                "claims 2000000 face elements");
  ExpectRefused("count.ply", "ply\nformat ascii 1.0\nelement vertex many\nend_header\n", "a PLY element line without a count");
  ExpectRefused("endless.ply", "ply\nformat ascii 1.0\n" + std::string(70000, ' '), "has no PLY end_header");
  // assimp's reader never returns from a header whose last line only contains "end_header".
  ExpectRefused("end.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nend_hend_header\n0  0\n",
                "has a PLY header line that is not one of ply, format, comment, obj_info, element, property or end_header: "
                "'end_hend_header'");
  ExpectRefused("typo.ply", "ply\nformat ascii 1.0\nelemenroperty list uchar int vertex_indices\nend_header\n",
                "header line that is not one of");
  ExpectRefused("late.ply", "format ascii 1.0\nply\nend_header\n", "header line that is not one of");
  // assimp's reader crashes (SIGBUS) on a word among a face's indices followed by more lines.
  const std::string cube_head =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 6\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 2 0\n1 2 0\n0 0 3\n1 0 3\n0 2 3\n1 2 3\n";
  ExpectRefused("word.ply", cube_head + "4 x\ny\n0 0 0\n1 0 0\n0 2 0\n1 2 0\n 1 3 7 5\n",
                "has a PLY value that is not a number in face element 1: 'x'");
  ExpectRefused("count.ply", cube_head + "4.5 0 1 2 3\n", "a PLY list count that is not a whole number up to 1000 in face element 1");
  ExpectRefused("short.ply", cube_head + "4 0 1 2 3\n" + std::string(20, ' '), "fewer values in PLY face element 2");
  ExpectRefused("ends.ply", cube_head + "4 0 1 2 3\n4 0 1 2 3\n", "ends in face element 3 of the 6 its PLY header declares");
  // ... and on a face whose line holds the values of several, or indices beyond the vertices.
  ExpectRefused("long.ply", cube_head + "4 0 2 3 1 5\n" + std::string(20, ' '), "more values in PLY face element 1 than its header declares");
  ExpectRefused("index.ply", cube_head + "4 0 2 3 8\n" + std::string(20, ' '), "a vertex index in PLY face element 1 that is not one of its 8 vertices: '8'");
  // Binary PLY is walked the same way: list counts, indices, and the data the header declares.
  ExpectRefused("index_binary.ply", BinaryPly(false, {{3, 0, 1, 8}}), "a vertex index in PLY face element 1 that is not one of its 4 vertices");
  ExpectRefused("count_binary.ply", BinaryPly(true, {{3, 0, 1, 2}, {5000, 0, 1, 2}}, true),
                "a list count that is not a whole number up to 1000 in PLY face element 2");
  ExpectRefused("ends_binary.ply", BinaryPly(false, {{3, 0, 1, 2}, {90, 0, 1, 2}}),
                "ends in PLY face element 2 of the binary data its PLY header declares");
  std::string vertices_short = BinaryPly(false, {});
  vertices_short.resize(vertices_short.size() - 5);
  ExpectRefused("vertices_binary.ply", vertices_short + std::string(3, '\0'), "the file lies about its counts");
  ExpectRefused("type.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty flaot x\nend_header\n1234",
                "has a PLY property of a type that is not one of PLY's");
  ExpectRefused("format.ply", "ply\nformat binary_middle_endian 1.0\nelement vertex 1\nproperty float x\nend_header\n1234",
                "has a PLY format that is not ascii, binary_little_endian or binary_big_endian: 'binary_middle_endian'");
  // 84 + 50 · (2^31 + 1) is 134 in 32 bits: the reader would take these 134 bytes for 2^31 + 1 triangles.
  std::string stl(134, '\0');
  stl[80] = 1, stl[83] = static_cast<char>(0x80);
  ExpectRefused("wraps.stl", stl, "claims 2147483649 triangles in 134 bytes: the file lies about its counts");
  ExpectRefused("model.3ds", "whatever", "is not a model file that opengeom reads (.obj, .stl, .ply or .off)");
  ExpectRefused("no_extension", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "is not a model file");
}

TEST(Cad3Data, TheLimitsKeepHonestFiles) {
  Cad3Data d;
  d.ReadNewMember(ModelFile("upper.OFF", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2"));  // no line end at the end
  d.ReadNewMember(ModelFile("comments.off", "# a triangle\nOFF # the keyword\n# counts next\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  const std::vector<std::vector<int>> tetrahedron = {{3, 0, 2, 1}, {3, 0, 1, 3}, {3, 1, 2, 3}, {3, 0, 3, 2}};
  d.ReadNewMember(ModelFile("little.ply", BinaryPly(false, tetrahedron)));
  d.ReadNewMember(ModelFile("big.ply", BinaryPly(true, tetrahedron)));
  EXPECT_EQ(d.NumberOfMembers(), 4);
  EXPECT_EQ(d.NumberOfFaces(), 10);
}

// The reader opens the model file and nothing else: a material library it names is not read.
TEST(Cad3Data, AnObjReadsNoOtherFile) {
  Cad3Data d;
  d.ReadNewMember(ModelFile("materials.obj", "mtllib /dev/zero\nmtllib ../../../../etc/shadow\nusemtl x\n"
                                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_EQ(d.NumberOfFaces(), 1);
}

TEST(Cad3Data, IndicesBeyondTheVerticesAndHugeScalesAreErrors) {
  EXPECT_NE(ErrorOf(ModelFile("beyond.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")), "");
  Cad3Data d;
  try {
    d.ReadNewMember(Data("cube.obj"), 1e308);  // 3e308 is infinite
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite coordinate"), std::string::npos) << e.what();
  }
  EXPECT_EQ(d.NumberOfMembers(), 0);
}

}  // namespace
}  // namespace og
