// ViewerWindow: the GLFW window with its OpenGL 3.3 core context and the Dear ImGui context
// drawn into it (private to the viewer; GLFW and ImGui stay out of the public headers).
#pragma once
#include <functional>
#include <string>
#include <vector>

struct ImGuiIO;

struct GLFWwindow;

namespace og {

// A key going down (or repeating), with the modifiers held at that moment.
struct ViewerKeyPress {
  int key = 0;  // GLFW_KEY_…
  bool ctrl = false, shift = false, alt = false;
};

class ViewerWindow {
 public:
  // Throws og::Error("cannot open a window: <reason>") when GLFW, the context or ImGui fail.
  ViewerWindow(int width, int height, const std::string& title);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  void SetTitle(const std::string& title);
  void SetSize(int width, int height);  // of the whole window, in screen coordinates
  void SetPosition(int x, int y);       // of its upper left corner on the screen
  void Size(int& width, int& height) const;
  bool ShouldClose() const;
  void Close();

  void PollEvents();
  void WaitEvents(double timeout_seconds);
  // From any thread: a WaitEvents that blocks returns now.
  static void Wake();
  double Time() const;  // seconds since GLFW started

  // The key presses since the last call. Dear ImGui 1.86 only sees whether a key is down at the
  // start of a frame, so it misses a press and release that arrive together (a quick tap, or
  // xdotool); the window queues them itself.
  std::vector<ViewerKeyPress> TakeKeyPresses();

  void BeginFrame();  // a new ImGui frame: menus and dialogs may be drawn until EndFrame
  // Clears the window, calls `behind` (which draws what lies under ImGui's windows: the scene's
  // picture, into the window's framebuffer), draws ImGui and shows it.
  void EndFrame(const std::function<void()>& behind = {});

 private:
  void CreateWindow(int width, int height, const std::string& title);
  void InitImGui();
  static void LoadFont(ImGuiIO& io);
  void Shutdown();
  static void OnKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  GLFWwindow* window_ = nullptr;
  std::vector<ViewerKeyPress> key_presses_;
  bool imgui_ = false;
};

}  // namespace og
