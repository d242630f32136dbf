// glTF and mesh files, read back by other programs' readers: assimp for GLB, OBJ, STL and PLY,
// tinygltf for the glTF structure (normals, materials, lines, camera), and Khronos's
// gltf-validator where node has it.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "og/core/error.h"
#include "og/render/backend.h"
#include "vector_tools.h"

namespace og {
namespace {

using namespace vector_tools;
namespace fs = std::filesystem;

// An icosahedron subdivided once: 80 triangles, closed, vertices shared (42).
Mesh ClosedMesh(const P3d& centre, Real radius) {
  const Real t = (1 + std::sqrt(5.0)) / 2;
  std::vector<V3d> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::uint32_t, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                                 {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                 {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                                 {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
  const auto mid = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    const auto [it, added] = middle.try_emplace(key, static_cast<std::uint32_t>(v.size()));
    if (added) v.push_back(0.5 * (v[a] + v[b]));
    return it->second;
  };
  Mesh m;
  for (const auto& [a, b, c] : f) {
    const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    m.indices.insert(m.indices.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
  }
  for (const V3d& p : v) {
    m.vertices.push_back(centre + radius * p.Normalized());
    m.normals.push_back(p.Normalized());
  }
  m.style.color = Color(0.2f, 0.5f, 0.9f);
  return m;
}

Frame MeshFrame() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  frame.Add(ClosedMesh(P3d(0, 0, 0), 2));
  Mesh flat = ClosedMesh(P3d(5, 0, 0), 1);
  flat.normals.clear();
  flat.style.color = Color(0.9f, 0.3f, 0.1f, 0.5f);
  flat.reflecting = true;
  frame.Add(flat);
  Style line;
  line.color = Black;
  frame.AddPolyline({{0, 0, 3}, {1, 0, 3}, {1, 1, 3}}, false, line);
  return frame;
}

fs::path Write(const Frame& frame, const std::string& format) {
  const fs::path path = Folder() / ("meshes." + format);
  auto backend = FindBackendForFormat(format)->make();
  backend->Open(640, 480);
  backend->Render(frame);
  backend->Finish(path.string());
  return path;
}

// A mesh's triangles over its distinct positions (STL repeats every corner, with the face's
// normal, so assimp's own welding, which compares normals too, would not join them).
struct Welded {
  std::size_t positions = 0;
  std::vector<std::array<std::size_t, 3>> triangles;
};
Welded Weld(const aiMesh* mesh) {
  std::map<std::array<float, 3>, std::size_t> index;
  Welded w;
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    std::array<std::size_t, 3> t{};
    for (unsigned k = 0; k < 3; ++k) {
      const aiVector3D& p = mesh->mVertices[mesh->mFaces[f].mIndices[k]];
      t[k] = index.try_emplace({p.x, p.y, p.z}, index.size()).first->second;
    }
    w.triangles.push_back(t);
  }
  w.positions = index.size();
  return w;
}

// Edges used by other than two triangles.
std::size_t OpenEdges(const Welded& w) {
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for (const auto& t : w.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  std::size_t open = 0;
  for (const auto& [edge, n] : uses) open += n != 2;
  return open;
}

class MeshFiles : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshFiles, AssimpReadsTheSameTrianglesAndClosedMeshesStayClosed) {
  const fs::path path = Write(MeshFrame(), GetParam());
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_SortByPType);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  std::size_t triangles = 0, positions = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;  // the line of the glTF file
    const Welded w = Weld(m);
    triangles += w.triangles.size();
    positions += w.positions;
    EXPECT_EQ(OpenEdges(w), 0u) << GetParam() << ": a closed mesh came back open";
  }
  EXPECT_EQ(triangles, 160u);
  EXPECT_EQ(positions, 84u);  // two meshes of 42 vertices
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshFiles, ::testing::Values("glb", "obj", "stl", "ply"));

TEST(MeshFiles, ObjAndPlyKeepColoursAndNormals) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(Write(MeshFrame(), "ply").string(), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const aiMesh* m = scene->mMeshes[0];
  ASSERT_TRUE(m->HasNormals());
  ASSERT_TRUE(m->HasVertexColors(0));
  EXPECT_NEAR(m->mColors[0][0].b, 0.9, 0.01);  // the first mesh's blue
  EXPECT_NEAR(m->mNormals[0].Length(), 1, 1e-5);
  const aiScene* obj = importer.ReadFile(Write(MeshFrame(), "obj").string(), 0);
  ASSERT_NE(obj, nullptr) << importer.GetErrorString();
  EXPECT_TRUE(obj->mMeshes[0]->HasNormals());
}

TEST(Glb, NormalsMaterialsLinesAndCameraAsTinyGltfReadsThem) {
  Frame frame = MeshFrame();
  frame.view.camera.eye = P3d(10, 0, 0);
  const fs::path path = Write(frame, "glb");
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &error, &warning, path.string())) << error;
  EXPECT_TRUE(warning.empty()) << warning;
  ASSERT_EQ(model.meshes.size(), 3u);
  EXPECT_EQ(model.meshes[0].primitives[0].attributes.count("NORMAL"), 1u);  // smooth
  EXPECT_EQ(model.meshes[1].primitives[0].attributes.count("NORMAL"), 0u);  // flat: the viewer's normals
  EXPECT_EQ(model.meshes[2].primitives[0].mode, TINYGLTF_MODE_LINE);
  EXPECT_EQ(model.accessors[model.meshes[2].primitives[0].indices].count, 4u);  // two segments
  const tinygltf::Material& translucent = model.materials[static_cast<std::size_t>(model.meshes[1].primitives[0].material)];
  EXPECT_EQ(translucent.alphaMode, "BLEND");
  EXPECT_NEAR(translucent.pbrMetallicRoughness.baseColorFactor[3], 0.5, 1e-6);
  EXPECT_NEAR(translucent.pbrMetallicRoughness.baseColorFactor[0], std::pow((0.9 + 0.055) / 1.055, 2.4), 1e-6);  // linear
  ASSERT_EQ(model.cameras.size(), 1u);
  EXPECT_EQ(model.cameras[0].type, "perspective");
  EXPECT_NEAR(model.cameras[0].perspective.yfov, Arc(frame.view.camera.fov_degrees), 1e-6);
  EXPECT_NEAR(model.cameras[0].perspective.aspectRatio, 640.0 / 480, 1e-6);
  // The camera node sits at the eye in glTF's y-up axes: world (10, 0, 0) stays (10, 0, 0).
  const tinygltf::Node& node = model.nodes.back();
  ASSERT_EQ(node.matrix.size(), 16u);
  EXPECT_NEAR(node.matrix[12], 10, 1e-6);
  EXPECT_NEAR(node.matrix[13], 0, 1e-6);
  // It looks along its −z: toward the origin, glTF's −x.
  EXPECT_NEAR(node.matrix[8], 1, 1e-6);
}

// Khronos's validator (npm gltf-validator) finds no error and no warning.
TEST(Glb, GltfValidatorFindsNothing) {
  // npm's global packages, where node's require finds them.
  const std::string node = "NODE_PATH=\"$(npm root -g 2>/dev/null)\" node";
  if (!HasTool("node") || std::system((node + " -e \"require('gltf-validator')\" > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "node with the npm package gltf-validator is not installed";
  const fs::path path = Write(MeshFrame(), "glb");
  const fs::path report = Folder() / "validator.txt";
  const std::string script =
      "const v=require('gltf-validator'),fs=require('fs');"
      "v.validateBytes(new Uint8Array(fs.readFileSync(process.argv[1]))).then(r=>{"
      "console.log(r.issues.numErrors+' '+r.issues.numWarnings);"
      "for(const m of r.issues.messages)if(m.severity<2)console.log(m.code+' '+m.message+' '+(m.pointer||''));})";
  ASSERT_EQ(std::system((node + " -e \"" + script + "\" " + Quote(path) + " > " + Quote(report)).c_str()), 0);
  const std::string text = Slurp(report);
  EXPECT_EQ(text.substr(0, 4), "0 0\n") << text;
}

TEST(MeshFiles, TwoDimensionalFramesAndFramesWithoutMeshesAreOneLineErrors) {
  Frame flat;  // 2D
  Frame empty;
  empty.view.kind = View::ThreeD;
  for (const std::string format : {"glb", "obj", "stl", "ply"}) {
    for (const Frame* frame : {&flat, &empty}) {
      const fs::path path = Folder() / ("nothing." + format);
      try {
        Write(*frame, format);
        ADD_FAILURE() << format << ": wrote a file";
      } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
      }
      EXPECT_FALSE(fs::exists(path)) << path;
    }
  }
}

}  // namespace
}  // namespace og
