#include "polygon_tessellator.h"

#include <GL/glu.h>

#include <cmath>
#include <new>

namespace og::frontend {

namespace {

using Callback = void (*)();  // GLU's type-erased callback signature

bool IsFiniteLoop(const std::vector<P3d>& loop) {
  for (const P3d& p : loop)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
  return true;
}

}  // namespace

struct PolygonTessellator::Callbacks {
  static PolygonTessellator& Self(void* data) { return *static_cast<PolygonTessellator*>(data); }

  static void Begin(GLenum, void* data) {
    if (auto* outline = Self(data).outline_) {
      outline->emplace_back();
      Self(data).out_ = &outline->back();
    }
  }
  static void EdgeFlag(GLboolean, void*) {}
  static void Vertex(void* vertex, void* data) {
    const auto& v = *static_cast<const std::array<double, 3>*>(vertex);
    Self(data).out_->emplace_back(v[0], v[1], v[2]);
  }
  static void Combine(GLdouble coords[3], void*[4], GLfloat[4], void** out, void* data) {
    auto& vertices = Self(data).vertices_;
    vertices.push_back({coords[0], coords[1], coords[2]});
    *out = &vertices.back();
  }
  static void Failed(GLenum, void* data) { Self(data).failed_ = true; }
};

PolygonTessellator::PolygonTessellator() : tess_(gluNewTess()) {
  if (!tess_) throw std::bad_alloc();
  gluTessProperty(tess_, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  gluTessCallback(tess_, GLU_TESS_BEGIN_DATA, reinterpret_cast<Callback>(&Callbacks::Begin));
  gluTessCallback(tess_, GLU_TESS_VERTEX_DATA, reinterpret_cast<Callback>(&Callbacks::Vertex));
  gluTessCallback(tess_, GLU_TESS_COMBINE_DATA, reinterpret_cast<Callback>(&Callbacks::Combine));
  gluTessCallback(tess_, GLU_TESS_ERROR_DATA, reinterpret_cast<Callback>(&Callbacks::Failed));
  // With an edge-flag callback GLU emits plain triangles only (no fans or strips to unfold).
  gluTessCallback(tess_, GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<Callback>(&Callbacks::EdgeFlag));
}

PolygonTessellator::~PolygonTessellator() { gluDeleteTess(tess_); }

// One polygon of the finite loops of at least three points, through GLU's callbacks.
void PolygonTessellator::TessellateLoops(const std::vector<std::vector<P3d>>& loops, const V3d& normal) {
  vertices_.clear();
  failed_ = false;
  gluTessNormal(tess_, normal.x, normal.y, normal.z);
  gluTessBeginPolygon(tess_, this);
  for (const auto& loop : loops) {
    if (loop.size() < 3 || !IsFiniteLoop(loop)) continue;
    gluTessBeginContour(tess_);
    for (const P3d& p : loop) {
      vertices_.push_back({p.x, p.y, p.z});
      gluTessVertex(tess_, vertices_.back().data(), &vertices_.back());
    }
    gluTessEndContour(tess_);
  }
  gluTessEndPolygon(tess_);
}

void PolygonTessellator::Triangulate(const std::vector<std::vector<P3d>>& loops, const V3d& normal,
                                     std::vector<P3d>& triangles) {
  triangles.clear();
  out_ = &triangles;
  TessellateLoops(loops, normal);
  if (failed_ || triangles.size() % 3 != 0) triangles.clear();
  out_ = nullptr;
}

void PolygonTessellator::Outline(const std::vector<std::vector<P3d>>& loops, const V3d& normal, int at_least,
                                 std::vector<std::vector<P3d>>& outline) {
  outline.clear();
  outline_ = &outline;
  gluTessProperty(tess_, GLU_TESS_WINDING_RULE, at_least >= 2 ? GLU_TESS_WINDING_ABS_GEQ_TWO : GLU_TESS_WINDING_POSITIVE);
  gluTessProperty(tess_, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
  TessellateLoops(loops, normal);
  // Back to what Triangulate expects.
  gluTessProperty(tess_, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
  gluTessProperty(tess_, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  if (failed_) outline.clear();
  outline_ = nullptr;
  out_ = nullptr;
}

}  // namespace og::frontend
