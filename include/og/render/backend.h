/// Backend: one way of turning frames into pictures or files — OpenGL, the CPU rasteriser, the
/// vector writers, the exporters — behind one small interface, and the registry that finds a
/// backend by its name or by the file format it writes.
#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "og/draw/frame.h"
#include "og/render/image.h"

namespace og {

class Backend {
 public:
  virtual ~Backend() = default;

  // Prepares for frames of width × height pixels; throws og::Error (one line) for a size the
  // backend cannot make. Open may be called again with another size.
  virtual void Open(int width, int height) = 0;
  // Renders one frame. A backend may keep a reference to it: the frame must live until the
  // next Render, Finish or Close.
  virtual void Render(const Frame& frame) = 0;
  // The last frame's picture. Backends that make no pixels throw og::Error.
  virtual Image ReadBack();
  // Writes the last frame to `path`, the whole file or none (temporary name, then rename);
  // throws og::Error naming the file.
  virtual void Finish(const std::string& path) = 0;
  // Releases what the backend holds for the frames; Open may follow.
  virtual void Close() {}
};
/// What a backend is called and what it writes.
struct BackendInfo {
  std::string_view name;         // "cpu", "gl", "svg", …: how a user or a test asks for it
  std::string_view format;       // what Finish writes, as `og render --format` names it
  std::string_view extension;    // the file name's extension for that format
  std::string_view description;  // a few words for help texts
  bool pixels = false;           // ReadBack gives the picture
  std::unique_ptr<Backend> (*make)() = nullptr;
};

// Every backend; the first of those writing a format is its default.
const std::vector<BackendInfo>& Backends();
// The backend of this name, or nullptr.
const BackendInfo* FindBackend(std::string_view name);
// The default backend writing this format, or nullptr.
const BackendInfo* FindBackendForFormat(std::string_view format);
// Each format once, in the registry's order.
std::vector<std::string_view> BackendFormats();

}  // namespace og
