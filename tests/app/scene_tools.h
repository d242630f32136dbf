// Test tools shared by the scene tests: a runner for a gallery scene, and what its frames show.
#pragma once
#include <cmath>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "og/app/scene_registry.h"
#include "og/app/scene_runner.h"

namespace og::scene_tools {

inline SceneRunner Runner(const std::string& name) {
  const SceneInfo* info = SceneRegistry::Instance().Find(name);
  if (!info) throw std::runtime_error("no scene " + name);
  return SceneRunner(*info);
}

// Filled discs of a colour and radius: the points a scene marked.
inline std::vector<P2d> Marks(const Frame& frame, const Color& col, Real radius) {
  std::vector<P2d> points;
  for (const auto& item : frame.items)
    if (const auto* a = std::get_if<CircleArc>(&item))
      if (a->filled && a->style.color == col && std::fabs(a->radius - radius) < 1e-12) points.push_back(a->center);
  return points;
}

}  // namespace og::scene_tools
