#include "og/geo3d/cad3_data.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "cad3_data_limits.h"
#include "og/core/error.h"
#include "og/core/installation.h"


// assimp's consistency checks (ai_assert, compiled into Debian's libassimp 5.2) call this on a
// damaged file, and assimp's own version aborts the program. This definition takes its place (the
// program's symbol comes before the library's, as newer assimp offers through setAiAssertHandler)
// and throws instead: ReadFile then reports the model as unreadable, and the scene gets a
// one-line error.
namespace Assimp {
void aiAssertViolation(const char* expression, const char* file, int line) {
  throw og::Error(std::string("its check ") + expression + " failed (" +
                  std::filesystem::path(file).filename().string() + ":" + std::to_string(line) + ")");
}
}  // namespace Assimp

namespace og {

namespace {

constexpr const char* kWho = "Cad3Data::ReadNewMember";

// assimp's messages may run over several lines; the error stays one line.
std::string OneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

// Lets the reader open the model file and nothing else: an OBJ file's "mtllib /dev/zero" or
// "mtllib ../../secret" reads nothing (the materials are not used: SetAllColors colours members).
class OnlyTheModelFile : public Assimp::DefaultIOSystem {
 public:
  explicit OnlyTheModelFile(std::string file) : file_(std::move(file)) {}
  bool Exists(const char* path) const override { return path == file_ && DefaultIOSystem::Exists(path); }
  Assimp::IOStream* Open(const char* path, const char* mode) override {
    return path == file_ ? DefaultIOSystem::Open(path, mode) : nullptr;
  }

 private:
  std::string file_;
};

// Collects every mesh of the node tree in world coordinates, scaled, welding equal positions.
// Meshes named twice by the node tree are collected twice, as the file says; the counts stay
// within the limits all the same.
struct Collector {
  const aiScene* scene;
  Real scale;
  std::string file;
  std::vector<P3d> vertices;
  std::vector<O3d::Face> faces;
  std::map<std::tuple<Real, Real, Real>, std::uint32_t> index_of;
  std::uint64_t corners = 0;

  void Refuse(const std::string& why) const { throw Error(std::string(kWho) + ": '" + file + "' " + why); }

  void Node(const aiNode* node, const aiMatrix4x4& parent, int depth) {
    if (depth > 256) Refuse("nests its parts more than 256 deep");
    const aiMatrix4x4 m = parent * node->mTransformation;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      if (node->mMeshes[k] >= scene->mNumMeshes) Refuse("names a mesh it does not have");
      Mesh(scene->mMeshes[node->mMeshes[k]], m);
    }
    for (unsigned k = 0; k < node->mNumChildren; ++k) Node(node->mChildren[k], m, depth + 1);
  }
  void Mesh(const aiMesh* mesh, const aiMatrix4x4& m) {
    if (mesh->mNumVertices > cad3_limits::kMaxElements - std::min<std::uint64_t>(vertices.size(), cad3_limits::kMaxElements) ||
        mesh->mNumFaces > cad3_limits::kMaxElements - std::min<std::uint64_t>(faces.size(), cad3_limits::kMaxElements))
      Refuse("has more than " + std::to_string(cad3_limits::kMaxElements) + " vertices or faces");
    std::vector<std::uint32_t> local(mesh->mNumVertices);
    for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
      const aiVector3D p = m * mesh->mVertices[i];
      const auto key = std::make_tuple(scale * p.x, scale * p.y, scale * p.z);
      auto [it, fresh] = index_of.try_emplace(key, static_cast<std::uint32_t>(vertices.size()));
      if (fresh) vertices.emplace_back(std::get<0>(key), std::get<1>(key), std::get<2>(key));
      local[i] = it->second;
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) continue;  // points and lines of the file are not faces
      corners += face.mNumIndices;
      if (corners > 4 * cad3_limits::kMaxElements) Refuse("has faces of more than " + std::to_string(4 * cad3_limits::kMaxElements) + " corners in all");
      O3d::Face out;
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        if (face.mIndices[k] >= mesh->mNumVertices) Refuse("has a face with a vertex it does not have");
        const std::uint32_t i = local[face.mIndices[k]];
        if (out.empty() || (out.back() != i && out.front() != i)) out.push_back(i);
      }
      if (out.size() >= 3) faces.push_back(std::move(out));
    }
  }
};

// The first bytes of the file (the header that the limits check) and its size.
std::string Head(const std::string& file, std::uint64_t& size) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(std::string(kWho) + ": cannot open '" + file + "'");
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  if (end < 0) throw Error(std::string(kWho) + ": cannot read '" + file + "'");
  size = static_cast<std::uint64_t>(end);
  in.seekg(0);
  std::string head(static_cast<std::size_t>(std::min<std::uint64_t>(size, cad3_limits::kMaxHeaderBytes)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (!in) throw Error(std::string(kWho) + ": cannot read '" + file + "'");
  return head;
}

}  // namespace

void Cad3Data::Def(int n) {
  if (n < 0) throw Error("Cad3Data::Def: the number of members must not be negative");
  members_.reserve(static_cast<std::size_t>(n));
}

void Cad3Data::Delete() { members_.clear(); }

std::string Cad3Data::FindFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::vector<fs::path> tried{fs::path(path)};
  if (fs::path(path).is_relative()) {
    if (const char* dir = std::getenv("OG_DATA_DIR"); dir && *dir) tried.push_back(fs::path(dir) / path);
    tried.push_back(fs::path(Installation::Current().data_dir) / path);
  }
  std::error_code ec;
  for (const fs::path& p : tried)
    if (fs::is_regular_file(p, ec)) return p.string();
  throw Error(std::string(kWho) + ": cannot find the model file '" + path + "'");
}

void Cad3Data::ReadNewMember(const std::string& path, Real scale) {
  if (!(scale != 0) || !std::isfinite(scale)) throw Error(std::string(kWho) + ": the scale must be finite and not zero");
  const std::string file = FindFile(path);
  const std::string format = cad3_limits::ModelFormat(kWho, file);
  std::uint64_t size = 0;
  const std::string head = Head(file, size);
  cad3_limits::CheckCounts(kWho, file, format, head, size);
  Assimp::Importer importer;
  importer.SetIOHandler(new OnlyTheModelFile(file));  // the importer owns it
  // Triangulated, without points and lines; positions only: normals come from the faces. The
  // validation step refuses indices out of range and other inconsistencies of a damaged file.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = nullptr;
  std::string failed;
  try {
    scene = importer.ReadFile(file, aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_SortByPType);
  } catch (const std::exception& e) {  // what assimp lets through: its checks above, std::bad_alloc
    failed = e.what();
  }
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw Error(std::string(kWho) + ": '" + file + "' is not a readable model (" +
                OneLine(failed.empty() ? importer.GetErrorString() : failed) + ")");
  Collector collect{scene, scale, file, {}, {}, {}};
  collect.Node(scene->mRootNode, aiMatrix4x4(), 0);
  if (collect.faces.empty()) throw Error(std::string(kWho) + ": '" + file + "' holds no faces");
  Cad3Member member;
  member.Set(kWho, std::move(collect.vertices), std::move(collect.faces));
  member.SetColor(color_);
  member.SetFileName(file);
  members_.push_back(std::move(member));
}

Cad3Member& Cad3Data::operator[](int i) {
  if (i < 1 || i > NumberOfMembers())
    throw Error("Cad3Data: member " + std::to_string(i) + " is out of range 1.." + std::to_string(NumberOfMembers()));
  return members_[static_cast<std::size_t>(i - 1)];
}

const Cad3Member& Cad3Data::operator[](int i) const { return const_cast<Cad3Data&>(*this)[i]; }

int Cad3Data::NumberOfVertices() const {
  int n = 0;
  for (const auto& m : members_) n += m.NumberOfVertices();
  return n;
}

int Cad3Data::NumberOfFaces() const {
  int n = 0;
  for (const auto& m : members_) n += m.NumberOfFaces();
  return n;
}

void Cad3Data::GetBoundingBox(P3d& min, P3d& max) const {
  if (members_.empty()) throw Error("Cad3Data::GetBoundingBox: no members");
  members_.front().GetBoundingBox(min, max);
  for (const auto& m : members_) {
    P3d a, b;
    m.GetBoundingBox(a, b);
    min = P3d(std::min(min.x, a.x), std::min(min.y, a.y), std::min(min.z, a.z));
    max = P3d(std::max(max.x, b.x), std::max(max.y, b.y), std::max(max.z, b.z));
  }
}

void Cad3Data::SetAllColors(const Color& col) {
  color_ = col;
  for (auto& m : members_) m.SetColor(col);
}

Cad3Data& Cad3Data::Translate(const V3d& v) {
  for (auto& m : members_) m.Translate(v);
  return *this;
}

Cad3Data& Cad3Data::Rotate(const StrL3d& axis, Real degrees) {
  for (auto& m : members_) m.Rotate(axis, degrees);
  return *this;
}

Cad3Data& Cad3Data::MatrixMult(const RotMatrix& m) {
  for (auto& member : members_) member.MatrixMult(m);
  return *this;
}

void Cad3Data::Shade(ShadeMode mode, Reflection reflection) const {
  for (const auto& m : members_) m.Shade(mode, reflection);
}

void Cad3Data::Contour(const Color& col, ThinOrThick weight) const {
  for (const auto& m : members_) m.Contour(col, weight);
}

}  // namespace og
