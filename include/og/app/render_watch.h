// RenderWatch: `og render my.cpp --watch` — a render job done now and again after every save of
// the scene file or of the user's headers it includes (SceneReloader). One line a render on
// stdout: the file written and the seconds from the save to the picture. A compile error (the
// compiler's first, as file:line:column) or a failure of the scene is an `og: error:` line on
// stderr, and the last picture stays; a deleted file is waited for. Ends cleanly on SIGINT or
// SIGTERM.
#pragma once
#include <string>

#include "og/app/render_job.h"

namespace og {

// Renders `job` with its scene compiled from `scene_file` (a .cpp file) until a signal comes;
// returns the status for og (0).
int RenderOnSave(RenderJob job, const std::string& scene_file);

}  // namespace og
