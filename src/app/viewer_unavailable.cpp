// The Viewer of a build without the window (OG_WITH_WINDOW=OFF): asking for it is an error that
// says so; everything headless works as before.
#include "og/app/viewer.h"
#include "og/core/error.h"

namespace og {

struct Viewer::Impl {};

Viewer::Viewer(const SceneInfo&, const SceneLimits&) {
  throw Error("cannot open a window: this opengeom was built without it (OG_WITH_WINDOW=OFF); use --render");
}
Viewer::Viewer(const LoadedSceneFile& file, const SceneLimits& limits) : Viewer(file.info, limits) {}
Viewer::~Viewer() = default;
void Viewer::Run() {}

bool DisplayAvailable() { return true; }  // so that the Viewer's error, not "no display", is the message

}  // namespace og
