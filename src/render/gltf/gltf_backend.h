// Binary glTF behind the Backend interface: Render keeps the frame, Finish writes the .glb file.
#pragma once
#include <memory>

#include "og/render/backend.h"

namespace og::gltf {

std::unique_ptr<Backend> MakeBackend();

}  // namespace og::gltf
