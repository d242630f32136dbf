// CpuBackend: the CPU rasteriser behind the Backend interface; Finish writes a PNG file.
#pragma once
#include <memory>

#include "og/render/backend.h"

namespace og::cpu {

std::unique_ptr<Backend> MakeBackend();

}  // namespace og::cpu
