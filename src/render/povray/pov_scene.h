// PovScene: a 3D frame as a self-contained POV-Ray 3.7 scene (handbook 4.2) — the frame's camera
// (perspective or orthographic, mapped to POV-Ray's left-handed y-up axes), its parallel light,
// colours, opacity as transmission and REFLECTING as a specular finish; native objects where a
// mesh knows its shape (sphere, cone and cylinder, torus, box, lathe, bicubic_patch), compact
// mesh2 otherwise, declared once and instanced; 3D lines as cones of the drawn width with spheres
// at the joints, points as spheres. Labels and pixel images have no counterpart and are left out
// (the file says how many).
#pragma once
#include <iosfwd>
#include <string>

#include "og/draw/frame.h"

namespace og::povray {

struct PovStats {
  std::size_t meshes = 0, native_objects = 0, mesh2_triangles = 0, mesh2_bytes = 0, lines = 0, left_out = 0;
};

// Throws og::Error for a 2D frame ("POV-Ray export needs a 3D frame; nothing was written") and
// for a camera whose eye equals its target.
PovStats WritePovScene(const Frame& frame, int width, int height, std::ostream& out);

}  // namespace og::povray
