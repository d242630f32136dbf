/// ViewerStatus: the window's status line (scene, 2D / Perspective / Ortho3d, frame, frames per
/// second, last message), optionally mirrored into a file so that scripts and tests can read it.
#pragma once
#include <string>

namespace og {
/// What the status line shows.
struct ViewerStatusFields {
  std::string scene;
  std::string view;  // View::Name()
  int frame = 1;
  double fps = 0;
  std::string message;
};

// "circumference | 2D | frame 12 | 58.3 fps | wrote circumference_12.png"
std::string StatusLine(const ViewerStatusFields& fields);

class ViewerStatus {
 public:
  // The file named by the environment variable OG_VIEWER_STATUS_FILE (none when it is unset).
  static ViewerStatus FromEnvironment();
  explicit ViewerStatus(std::string file = "");  // empty: no file

  // Makes this the status line; rewrites the file (atomically) only when the line changed.
  void Publish(const ViewerStatusFields& fields);
  const std::string& Line() const { return line_; }

 private:
  void WriteFile() const;
  std::string file_, line_;
};

}  // namespace og
