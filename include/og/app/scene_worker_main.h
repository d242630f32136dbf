// The scene worker process: `og scene-worker`, started by SceneWorker, loads one user's scene and
// runs it on request (src/app/worker_protocol.h), so that what the scene does cannot take og down.
#pragma once

namespace og {

// The worker's loop over the socket on descriptor 3 and the shared memory on 4; returns the
// process's exit status when og quits or goes away.
int SceneWorkerMain();

}  // namespace og
