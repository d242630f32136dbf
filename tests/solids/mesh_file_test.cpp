// Mesh files: a solid written as STL, OBJ, PLY and OFF and read back keeps its volume and stays
// closed; truncated files, files that lie about their counts, and unwritable places give one-line
// errors naming the file, and leave nothing behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "og/core/error.h"
#include "og/geo3d/surf_of_revol.h"
#include "og/solids/mesh_file.h"
#include "solid_tools.h"

namespace og {
namespace {

using test::ErrorOf;

namespace fs = std::filesystem;

fs::path Folder() {
  static const fs::path folder = [] {
    fs::path f = fs::temp_directory_path() / ("og_mesh_file_test_" + std::to_string(getpid()));
    fs::remove_all(f);
    fs::create_directories(f);
    return f;
  }();
  return folder;
}

Solid Sample() {
  Torus torus;
  torus.Def(Blue, P3d(0.25, 0.5, 0.75), 2, 0.6);
  Solid s;
  s.Def(Blue, torus, MeshTolerance::Length(0.01));
  return s - test::Cube(P3d(0, 0, -1), 3);  // a ring with a notch
}

TEST(MeshFile, RoundTripsKeepVolumeAndClosedness) {
  const Solid s = Sample();
  for (const char* ext : {".stl", ".obj", ".ply", ".off"}) {
    const std::string path = (Folder() / (std::string("ring") + ext)).string();
    s.WriteFile(path);
    Solid back;
    back.ReadFile(path);
    EXPECT_TRUE(back.IsClosed()) << ext;
    EXPECT_EQ(back.Genus(), s.Genus()) << ext;
    // STL stores floats, and assimp reads every format into floats.
    EXPECT_NEAR(back.Volume(), s.Volume(), 1e-6 * s.Volume()) << ext;
    EXPECT_EQ(back.NumberOfTriangles(), s.NumberOfTriangles()) << ext;
    test::ExpectValid(back, ext);
  }
  // Written through a temporary name: no other file in the folder.
  for (const auto& entry : fs::directory_iterator(Folder()))
    EXPECT_EQ(entry.path().filename().string().rfind("ring.", 0), 0u) << entry.path();
}

void Write(const std::string& name, const std::string& text) { std::ofstream(Folder() / name, std::ios::binary) << text; }

TEST(MeshFile, TruncatedOrLyingFilesGiveOneLineNamingTheFile) {
  const Solid s = test::Cube(P3d(0, 0, 0));
  const std::string stl = (Folder() / "cube.stl").string();
  s.WriteFile(stl);
  std::string bytes;
  {
    std::ifstream in(stl, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  Write("short.stl", bytes.substr(0, bytes.size() - 70));
  Solid r;
  std::string e = ErrorOf([&] { r.ReadFile((Folder() / "short.stl").string()); });
  EXPECT_NE(e.find("short.stl' is truncated: its header counts 12 triangles, it holds 10"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_EQ(e.rfind("Solid::ReadFile: ", 0), 0u) << e;
  Write("lying.off", "OFF\n8 12 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  e = ErrorOf([&] { r.ReadFile((Folder() / "lying.off").string()); });
  EXPECT_NE(e.find("lying.off' is truncated: its header counts 8 vertices and 12 faces"), std::string::npos) << e;
  Write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n");
  e = ErrorOf([&] { r.ReadFile((Folder() / "index.obj").string()); });
  EXPECT_NE(e.find("index.obj' has a face that uses vertex 9 of only 3"), std::string::npos) << e;
  Write("short.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n");
  e = ErrorOf([&] { r.ReadFile((Folder() / "short.ply").string()); });
  EXPECT_NE(e.find("short.ply' is truncated"), std::string::npos) << e;
  // An open surface in a correct file: named, with what is wrong.
  Write("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n");
  e = ErrorOf([&] { r.ReadFile((Folder() / "open.obj").string()); });
  EXPECT_NE(e.find("open.obj' is not closed: 3 border edges"), std::string::npos) << e;
  e = ErrorOf([&] { r.ReadFile((Folder() / "missing.stl").string()); });
  EXPECT_NE(e.find("missing.stl"), std::string::npos) << e;
  EXPECT_TRUE(r.IsEmpty());
}

TEST(MeshFile, WritingWhereItCannotLeavesNothing) {
  const Solid s = test::Cube(P3d(0, 0, 0));
  std::string e = ErrorOf([&] { s.WriteFile((Folder() / "cube.xyz").string()); });
  EXPECT_NE(e.find("cube.xyz"), std::string::npos) << e;
  EXPECT_NE(e.find(".stl, .obj, .ply or .off"), std::string::npos) << e;
  e = ErrorOf([&] { s.WriteFile((Folder() / "no" / "such" / "folder.stl").string()); });
  EXPECT_NE(e.find("Solid::WriteFile"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(Folder() / "cube.xyz"));
}

}  // namespace
}  // namespace og
