// Test tools shared by the scene tests: a runner for a gallery scene, and what its frames show.
#pragma once
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"
#include "og/app/scene_state.h"

namespace og::scene_tools {

// The names of every gallery scene, in the registry's order: the parameters of the tests that
// run over the whole gallery.
inline std::vector<std::string> SceneNames() {
  std::vector<std::string> names;
  for (const auto& s : SceneRegistry::Instance().Sorted()) names.push_back(s.name);
  return names;
}

// A scene's name as a test name may be: letters, digits and '_'.
inline std::string TestName(std::string scene) {
  for (char& c : scene)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return scene;
}

inline SceneRunner Runner(const std::string& name) {
  const SceneInfo* info = SceneRegistry::Instance().Find(name);
  if (!info) throw std::runtime_error("no scene " + name);
  return SceneRunner(*info);
}

// The frame after the key is pressed for one Draw, as the window hands a key to the scene: the
// scene acts on it in that Draw, and the next Draw (without the key) shows the result.
inline Frame DrawWithKey(SceneRunner& runner, int key) {
  CurrentSceneState().key_pressed = key;
  runner.Draw();
  CurrentSceneState().key_pressed = 0;
  return runner.Draw();
}

// Filled discs of a colour and radius: the points a scene marked.
inline std::vector<P2d> Marks(const Frame& frame, const Color& col, Real radius) {
  std::vector<P2d> points;
  for (const auto& item : frame.items)
    if (const auto* a = std::get_if<CircleArc>(&item))
      if (a->filled && a->style.color == col && std::fabs(a->radius - radius) < 1e-12) points.push_back(a->center);
  return points;
}

// Whether the frame holds a text item that reads exactly `text` (a label).
inline bool HasLabel(const Frame& frame, const std::string& text) {
  for (const auto& item : frame.items)
    if (const auto* t = std::get_if<Text>(&item))
      if (t->text == text) return true;
  return false;
}

// The distance of p from the segment ab.
inline Real DistanceToSegment(const P2d& p, const P2d& a, const P2d& b) {
  const V2d ab = b - a;
  const Real l2 = ab.SquaredLength();
  const Real t = l2 > 0 ? std::clamp((p - a) * ab / l2, Real(0), Real(1)) : 0;
  return p.Distance(a + t * ab);
}

// The two-point polylines (segments) of a colour and line weight, in the plane.
inline std::vector<std::pair<P2d, P2d>> Segments(const Frame& frame, const Color& col, float weight) {
  std::vector<std::pair<P2d, P2d>> segments;
  for (const auto& item : frame.items)
    if (const auto* l = std::get_if<Polyline>(&item))
      if (l->style.color == col && l->style.weight == weight && l->points.size() == 2)
        segments.emplace_back(l->points[0].XY(), l->points[1].XY());
  return segments;
}

// The centre of a marked point: the middle of its sphere's bounding box.
inline P3d MarkCentre(const Mesh& m) {
  P3d lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) {
    lo = P3d(std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z));
    hi = P3d(std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z));
  }
  return 0.5 * (lo + hi);
}

}  // namespace og::scene_tools
