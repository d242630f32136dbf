// Gallery: every registered scene (or those asked for) rendered into one folder as PNG and SVG,
// animated scenes also as a short video loop, 3D scenes also as a glTF model where a backend of
// the registry writes one, with the interactive index.html of GalleryPage.
#pragma once
#include <string>
#include <vector>

#include "og/app/render_job.h"

namespace og {
/// What `og gallery` renders: the picture size, the scenes, the loops.
struct GalleryOptions {
  ImageSize size;                   // the pictures
  std::vector<std::string> scenes;  // the scenes, in this order; empty: every scene, sorted
  int loop_frames = 90;             // the first frames of an animated scene as a loop; 0: no loops
  ImageSize loop_size{480, 270};
};

// Returns the number of scenes written; a scene that fails is reported on stderr and shown on
// the page as failed, the others are still written. Throws og::Error if the folder cannot be
// made or a scene asked for is unknown.
int WriteGallery(const std::string& folder, const GalleryOptions& options, int* failures = nullptr);
int WriteGallery(const std::string& folder, ImageSize size, int* failures = nullptr);

// The registry's format of glTF models ("glb" or "gltf"), or "" when no backend writes one.
std::string GalleryModelFormat();

}  // namespace og
