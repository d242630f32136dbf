// TranslucentDepth: the nearest depth of the frame's depth-tested translucent surfaces at every
// pixel's centre (a single-sample depth texture, 1 where none lies), drawn before the frame and
// read by the line shader, which draws the parts of 3D lines in front of those surfaces after them.
#pragma once
#include "texture_target.h"

namespace og::gl {

class TranslucentDepth : public TextureTarget {
 public:
  // Makes the texture's framebuffer current (width × height, cleared to depth 1, depth test
  // GL_LESS with depth writes), remembering the framebuffer and viewport it replaces; throws
  // og::Error when GL refuses.
  void Begin(int width, int height);
};

}  // namespace og::gl
