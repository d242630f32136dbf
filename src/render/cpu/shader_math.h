// The GL shaders' small helper functions, as the CPU stages evaluate them.
#pragma once
#include <cstdint>

#include "og/core/v3d.h"

namespace og::cpu {

// The shaders' LayerDepth: an item's place in the frame, or true depth squeezed into [0, 1].
inline double LayerDepth(double ndc_z, double layer) { return layer > 1.5 ? 0.5 * (ndc_z + 1.0) : layer; }

// The clip-space z the vertex shaders write: LayerDepth( z / w, layer ) · w, without dividing.
inline double LayerClipZ(double z, double w, float layer) { return layer > 1.5f ? 0.5 * (z + w) : layer * w; }

inline V3d ToV3d(const float (&f)[3]) { return V3d(f[0], f[1], f[2]); }

// Colour bytes as the shaders see them.
inline float Unorm(std::uint8_t c) { return static_cast<float>(c) / 255.0f; }

}  // namespace og::cpu
