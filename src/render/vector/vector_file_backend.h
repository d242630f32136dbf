// The vector writers (SVG, PDF, EPS) behind the Backend interface: Render keeps the frame,
// Finish paints it into the file.
#pragma once
#include <memory>

#include "og/render/backend.h"
#include "og/render/vector_writer.h"

namespace og::vector {

std::unique_ptr<Backend> MakeBackend(VectorFormat format);

}  // namespace og::vector
