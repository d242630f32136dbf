/// SceneRegistry: every scene of the program (the gallery), in registration order.
#pragma once
#include <string>
#include <vector>

#include "og/app/scene_info.h"

namespace og {

class SceneRegistry {
 public:
  static SceneRegistry& Instance();
  void Add(const SceneInfo& info);  // a later scene of the same name replaces the earlier one
  const SceneInfo* Find(const std::string& name) const;
  // Scenes sorted by module, then name.
  std::vector<SceneInfo> Sorted() const;

 private:
  std::vector<SceneInfo> scenes_;
};

/// Registers a scene at static-initialisation time (used by the generated scene wrappers).
struct SceneRegistration {
  explicit SceneRegistration(const SceneInfo& info) { SceneRegistry::Instance().Add(info); }
};

}  // namespace og
