#include "og/render/headless_gl.h"

#include <memory>

#include <epoxy/gl.h>

#include "egl_context.h"
#include "offscreen_target.h"

namespace og {

namespace {

void RequireValidSize(int width, int height) { RequireImageSize("HeadlessGl: ", width, height); }

}  // namespace

struct HeadlessGl::Impl {
  Impl(int w, int h, int s) : width(w), height(h), samples(s) {
    target = std::make_unique<gl::OffscreenTarget>(width, height, samples);
    renderer = std::make_unique<GlRenderer>();
  }
  ~Impl() { context.MakeCurrent(); }  // GL objects below are deleted in this context

  gl::EglContext context;  // declared first: destroyed last
  int width, height, samples;
  std::unique_ptr<gl::OffscreenTarget> target;
  std::unique_ptr<GlRenderer> renderer;
};

HeadlessGl::HeadlessGl(int width, int height, int samples) {
  RequireValidSize(width, height);
  impl_ = std::make_unique<Impl>(width, height, samples);
}

HeadlessGl::~HeadlessGl() = default;

void HeadlessGl::Resize(int width, int height) {
  RequireValidSize(width, height);
  if (width == impl_->width && height == impl_->height) return;
  impl_->context.MakeCurrent();
  auto resized = std::make_unique<gl::OffscreenTarget>(width, height, impl_->samples);  // may throw: keep the old
  impl_->target = std::move(resized);
  impl_->width = width;
  impl_->height = height;
}

int HeadlessGl::Width() const { return impl_->width; }
int HeadlessGl::Height() const { return impl_->height; }

void HeadlessGl::Draw(const Frame& frame) {
  impl_->context.MakeCurrent();
  impl_->target->BindForDrawing();
  impl_->renderer->Draw(frame, impl_->width, impl_->height);
}

void HeadlessGl::Finish() {
  impl_->context.MakeCurrent();
  glFinish();
}

Image HeadlessGl::ReadBack() {
  impl_->context.MakeCurrent();
  return impl_->target->Read();
}

const GlStats& HeadlessGl::LastStats() const { return impl_->renderer->LastStats(); }

}  // namespace og
