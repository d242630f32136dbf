#include "viewer_window.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

#include "og/core/error.h"
#include "third_party/imgui_backends/imgui_impl_glfw.h"
#include "third_party/imgui_backends/imgui_impl_opengl3.h"

namespace og {

namespace {

std::string& LastGlfwError() {
  static std::string message;
  return message;
}

void RememberGlfwError(int, const char* description) { LastGlfwError() = description ? description : "unknown"; }

[[noreturn]] void Fail(const std::string& fallback) {
  const std::string reason = LastGlfwError().empty() ? fallback : LastGlfwError();
  throw Error("cannot open a window: " + reason);
}

}  // namespace

ViewerWindow::ViewerWindow(int width, int height, const std::string& title) {
  LastGlfwError().clear();
  glfwSetErrorCallback(RememberGlfwError);
  if (!glfwInit()) Fail("GLFW cannot start");
  try {
    CreateWindow(width, height, title);
    InitImGui();
  } catch (...) {
    Shutdown();  // the destructor does not run for a constructor that throws
    throw;
  }
}

void ViewerWindow::CreateWindow(int width, int height, const std::string& title) {
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // The scene is antialiased in the canvas's own 4x multisampled framebuffer and ImGui smooths its
  // shapes itself: a multisampled window would only double the cost (2x fps with Mesa llvmpipe).
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);  // the scene has its own depth buffer, ImGui needs none
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) Fail("no OpenGL 3.3 core context");
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);  // at most the display's rate: an animation should not spin the CPU
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, OnKey);  // before ImGui, which then passes every key on to it
}

void ViewerWindow::OnKey(GLFWwindow* window, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE || key == GLFW_KEY_UNKNOWN) return;
  auto* self = static_cast<ViewerWindow*>(glfwGetWindowUserPointer(window));
  self->key_presses_.push_back(
      {key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_ALT) != 0});
}

std::vector<ViewerKeyPress> ViewerWindow::TakeKeyPresses() {
  std::vector<ViewerKeyPress> presses;
  presses.swap(key_presses_);
  return presses;
}

void ViewerWindow::InitImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  imgui_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's folder
  ImGui::StyleColorsLight();
  ImGui::GetStyle().WindowRounding = 0;
  LoadFont(io);
  if (!ImGui_ImplGlfw_InitForOpenGL(window_, true) || !ImGui_ImplOpenGL3_Init("#version 330 core"))
    Fail("Dear ImGui cannot use the OpenGL context");
}

// DejaVu Sans, the font of the pictures, for the menus and bars: ImGui's own font has ASCII only,
// and scene names, messages and the source code shown may hold Greek letters, degrees and arrows.
void ViewerWindow::LoadFont(ImGuiIO& io) {
  static const ImWchar kRanges[] = {
      0x0020, 0x00FF,  // Basic Latin, Latin-1 (°, ±, ×, ·)
      0x0100, 0x017F,  // Latin Extended-A
      0x0370, 0x03FF,  // Greek
      0x2000, 0x206F,  // punctuation (–, —, …)
      0x2190, 0x21FF,  // arrows
      0x2200, 0x22FF,  // mathematical operators
      0,
  };
  if (!io.Fonts->AddFontFromFileTTF(OG_FONT_FILE, 15.0f, nullptr, kRanges)) {
    std::fprintf(stderr, "og: the window uses ImGui's ASCII font: cannot load %s\n", OG_FONT_FILE);
    io.Fonts->AddFontDefault();
  }
}

ViewerWindow::~ViewerWindow() { Shutdown(); }

void ViewerWindow::Shutdown() {
  if (imgui_) {
    if (ImGui::GetIO().BackendRendererUserData) ImGui_ImplOpenGL3_Shutdown();
    if (ImGui::GetIO().BackendPlatformUserData) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    imgui_ = false;
  }
  if (window_) glfwDestroyWindow(window_);
  window_ = nullptr;
  glfwTerminate();
}

void ViewerWindow::SetTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
void ViewerWindow::SetSize(int width, int height) { glfwSetWindowSize(window_, width, height); }
void ViewerWindow::SetPosition(int x, int y) { glfwSetWindowPos(window_, x, y); }
void ViewerWindow::Size(int& width, int& height) const { glfwGetWindowSize(window_, &width, &height); }
bool ViewerWindow::ShouldClose() const { return glfwWindowShouldClose(window_); }
void ViewerWindow::Close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void ViewerWindow::PollEvents() { glfwPollEvents(); }
void ViewerWindow::WaitEvents(double timeout_seconds) { glfwWaitEventsTimeout(timeout_seconds); }
void ViewerWindow::Wake() { glfwPostEmptyEvent(); }
double ViewerWindow::Time() const { return glfwGetTime(); }

void ViewerWindow::BeginFrame() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ViewerWindow::EndFrame(const std::function<void()>& behind) {
  ImGui::Render();
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
  glClearColor(0.85f, 0.85f, 0.85f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);  // ImGui draws without depth
  if (behind) behind();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  glfwSwapBuffers(window_);
}

}  // namespace og
