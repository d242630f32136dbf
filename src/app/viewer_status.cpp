#include "og/app/viewer_status.h"

#include <cstdio>
#include <cstdlib>
#include <utility>

#include "og/core/atomic_file.h"
#include "og/core/error.h"

namespace og {

std::string StatusLine(const ViewerStatusFields& f) {
  char numbers[64];
  std::snprintf(numbers, sizeof numbers, " | frame %d | %.1f fps", f.frame, f.fps);
  std::string line = f.scene + " | " + f.view + numbers;
  if (!f.message.empty()) line += " | " + f.message;
  return line;
}

ViewerStatus ViewerStatus::FromEnvironment() {
  const char* file = std::getenv("OG_VIEWER_STATUS_FILE");
  return ViewerStatus(file ? file : "");
}

ViewerStatus::ViewerStatus(std::string file) : file_(std::move(file)) {}

void ViewerStatus::Publish(const ViewerStatusFields& fields) {
  std::string line = StatusLine(fields);
  if (line == line_) return;
  line_ = std::move(line);
  if (!file_.empty()) WriteFile();
}

void ViewerStatus::WriteFile() const {
  // Readers poll the file: they must see the old line or the new one, never half of it.
  try {
    AtomicFile::WriteText(file_, line_ + '\n');
  } catch (const Error&) {
    // The mirror is a convenience: a folder that cannot be written must not stop the window.
  }
}

}  // namespace og
