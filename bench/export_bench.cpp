// Export of a large mesh to other programs' formats — binary glTF and binary STL — with assimp's
// exporter writing the same triangles in the same run (bench/README.md). The mesh: a smooth torus
// of 363 × 363 grid points, 262,088 triangles with a normal a vertex.
#include <assimp/scene.h>
#include <benchmark/benchmark.h>

#include <assimp/Exporter.hpp>
#include <cmath>
#include <filesystem>

#include "og/render/backend.h"

namespace og {
namespace {

constexpr int kGrid = 363;

Frame TorusFrame() {
  Frame frame;
  frame.view.kind = View::ThreeD;
  Mesh m;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const Real u = 2 * PI * i / (kGrid - 1), v = 2 * PI * j / (kGrid - 1), d = 8 + 3 * std::cos(v);
      m.vertices.emplace_back(d * std::cos(u), d * std::sin(u), 3 * std::sin(v));
      m.normals.emplace_back(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    }
  for (int i = 0; i + 1 < kGrid; ++i)
    for (int j = 0; j + 1 < kGrid; ++j) {
      const auto a = static_cast<std::uint32_t>(i * kGrid + j), b = a + kGrid;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  m.style.color = Orange;
  frame.Add(std::move(m));
  return frame;
}

const Frame& Torus() {
  static const Frame frame = TorusFrame();
  return frame;
}

std::string TempPath(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

void BM_OgExport(benchmark::State& state, const char* format, const char* file) {
  const Frame& frame = Torus();
  auto backend = FindBackendForFormat(format)->make();
  backend->Open(1280, 720);
  const std::string path = TempPath(file);
  for (auto _ : state) {
    backend->Render(frame);
    backend->Finish(path);
  }
  const auto triangles = static_cast<double>(std::get<Mesh>(frame.items[0]).indices.size() / 3);
  state.counters["triangles/s"] = benchmark::Counter(triangles * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_OgExport, glb, "glb", "og_bench.glb")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OgExport, stl, "stl", "og_bench.stl")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OgExport, ply, "ply", "og_bench.ply")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OgExport, obj, "obj", "og_bench.obj")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_OgExport, pov, "pov", "og_bench.pov")->Unit(benchmark::kMillisecond)->UseRealTime();

// The same mesh as an assimp scene: positions, normals, triangles, one material.
struct AssimpTorus {
  aiScene scene;
  AssimpTorus() {
    const Mesh& m = std::get<Mesh>(Torus().items[0]);
    scene.mRootNode = new aiNode();
    scene.mRootNode->mNumMeshes = 1;
    scene.mRootNode->mMeshes = new unsigned[1]{0};
    scene.mNumMaterials = 1;
    scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
    scene.mNumMeshes = 1;
    aiMesh* mesh = new aiMesh();
    scene.mMeshes = new aiMesh*[1]{mesh};
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = static_cast<unsigned>(m.vertices.size());
    mesh->mVertices = new aiVector3D[m.vertices.size()];
    mesh->mNormals = new aiVector3D[m.vertices.size()];
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      mesh->mVertices[i] = aiVector3D(static_cast<float>(m.vertices[i].x), static_cast<float>(m.vertices[i].y),
                                      static_cast<float>(m.vertices[i].z));
      mesh->mNormals[i] = aiVector3D(static_cast<float>(m.normals[i].x), static_cast<float>(m.normals[i].y),
                                     static_cast<float>(m.normals[i].z));
    }
    mesh->mNumFaces = static_cast<unsigned>(m.indices.size() / 3);
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      mesh->mFaces[f].mNumIndices = 3;
      mesh->mFaces[f].mIndices = new unsigned[3]{m.indices[3 * f], m.indices[3 * f + 1], m.indices[3 * f + 2]};
    }
  }
};

void BM_AssimpExport(benchmark::State& state, const char* format, const char* file) {
  static AssimpTorus torus;
  Assimp::Exporter exporter;
  const std::string path = TempPath(file);
  for (auto _ : state)
    if (exporter.Export(&torus.scene, format, path) != AI_SUCCESS) state.SkipWithError(exporter.GetErrorString());
  state.counters["triangles/s"] =
      benchmark::Counter(static_cast<double>(torus.scene.mMeshes[0]->mNumFaces) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_AssimpExport, glb, "glb2", "assimp_bench.glb")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_AssimpExport, stl, "stlb", "assimp_bench.stl")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_AssimpExport, ply, "plyb", "assimp_bench.ply")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_AssimpExport, obj, "obj", "assimp_bench.obj")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace og
