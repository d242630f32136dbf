/// Cad3Data: polyhedral models read from files — OBJ, STL, PLY, OFF through assimp — as the
/// handbook's Cad3Data reads its .llz files (handbook 3.2). Each file becomes a member, an O3d
/// with its vertices welded where they coincide and its faces as triangles.
#pragma once
#include <string>
#include <vector>

#include "og/geo3d/o3d.h"

namespace og {

enum FaceSelection { ALL_FACES };  // the handbook's Shade( ALL_FACES )
/// One model of a Cad3Data: a polyhedron read from a file.
class Cad3Member : public O3d {
 public:
  // Replaces the geometry; throws og::Error naming `who` for bad indices or coordinates.
  void Set(const char* who, std::vector<P3d> vertices, std::vector<Face> faces) {
    SetGeometry(who, std::move(vertices), std::move(faces));
  }
  const std::string& GetFileName() const { return file_; }
  void SetFileName(std::string file) { file_ = std::move(file); }

 private:
  std::string file_;
};

class Cad3Data {
 public:
  // Room for n members (the handbook's Def( 10 )); members beyond it are still accepted.
  void Def(int n);
  void Delete();  // no members
  // Reads a model and appends it as a member, its coordinates multiplied by `scale`, in the
  // colour of the last SetAllColors (gray). A relative path is looked for in the working
  // directory, then in $OG_DATA_DIR, then in opengeom's data folder (examples/data, installed
  // PREFIX/share/opengeom/examples/data: og/core/installation.h). Throws og::Error (one
  // line naming the file) when the file is missing, unreadable, not a model or without faces,
  // and before reading it when it breaks the limits: a name not ending in .obj, .stl, .ply or
  // .off, over 1 GiB, over 10 million vertices or faces, or a header claiming more of them than
  // the file's bytes can hold.
  void ReadNewMember(const std::string& path, Real scale = 1);

  int NumberOfMembers() const { return static_cast<int>(members_.size()); }
  Cad3Member& operator[](int i);  // from 1; og::Error out of range
  const Cad3Member& operator[](int i) const;
  int NumberOfVertices() const;  // over all members
  int NumberOfFaces() const;
  void GetBoundingBox(P3d& min, P3d& max) const;  // og::Error without vertices

  void SetAllColors(const Color& col);
  Cad3Data& Translate(const V3d& v);
  Cad3Data& Translate(Real dx, Real dy, Real dz) { return Translate(V3d(dx, dy, dz)); }
  Cad3Data& Rotate(const StrL3d& axis, Real degrees);
  Cad3Data& MatrixMult(const RotMatrix& m);

  void Shade(ShadeMode mode = SMOOTH, Reflection reflection = NOT_REFLECTING) const;
  void Shade(FaceSelection) const { Shade(); }
  void Contour(const Color& col, ThinOrThick weight) const;

  // Where a relative model path is found (the rule of ReadNewMember); og::Error when nowhere.
  static std::string FindFile(const std::string& path);

 private:
  std::vector<Cad3Member> members_;
  Color color_ = Gray;
};

}  // namespace og
