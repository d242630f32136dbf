// SceneTemplate: the text of a new handbook-style scene file (og new NAME --2d|--3d|--koch|--lsystem).
#pragma once
#include <string>

namespace og {

enum class SceneKind { k2d, k3d, kKoch, kLSystem };

std::string SceneTemplate(const std::string& name, SceneKind kind);

}  // namespace og
