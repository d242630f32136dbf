// The gallery scene a benchmark draws, found by name in the registry. A name the registry does
// not know (a scene renamed since) stops og_bench with an error naming it, where an unchecked
// lookup would dereference a null pointer.
#pragma once

#include <stdexcept>
#include <string>

#include "og/app/scene_registry.h"

namespace og::bench {

inline const SceneInfo& GalleryScene(const std::string& name) {
  const SceneInfo* info = SceneRegistry::Instance().Find(name);
  if (!info) throw std::runtime_error("og_bench: the gallery has no scene named " + name);
  return *info;
}

}  // namespace og::bench
