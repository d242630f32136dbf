// GlBackend: OpenGL on Mesa's surfaceless EGL (HeadlessGl) behind the Backend interface; Finish
// writes a PNG file.
#pragma once
#include <memory>

#include "og/render/backend.h"

namespace og::gl {

std::unique_ptr<Backend> MakeBackend();

}  // namespace og::gl
