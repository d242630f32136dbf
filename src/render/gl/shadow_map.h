// ShadowMap: the light's depth picture of the frame (an R32F texture of linear depths with a depth
// buffer of its own), drawn before the frame and read by the triangle shader.
#pragma once
#include "texture_target.h"

namespace og::gl {

class ShadowMap : public TextureTarget {
 public:
  // Makes the map's framebuffer current (size × size, cleared to depth 1, "nothing here"),
  // remembering the framebuffer and viewport it replaces; throws og::Error when GL refuses.
  void Begin(int size);
};

}  // namespace og::gl
