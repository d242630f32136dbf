// Cad3Data: every format gives the model's vertex and face counts and its bounding box; a
// missing or corrupt file is a one-line error naming it.
#include <gtest/gtest.h>

#include <algorithm>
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

}  // namespace
}  // namespace og
