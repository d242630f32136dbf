// The POV-Ray exporter behind the Backend interface: "pov" writes the scene file, "pov-png" also
// renders it with povray and writes the picture.
#pragma once
#include <memory>

#include "og/render/backend.h"

namespace og::povray {

std::unique_ptr<Backend> MakeSceneBackend();
std::unique_ptr<Backend> MakePictureBackend();

}  // namespace og::povray
