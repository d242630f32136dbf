#include "batched_path.h"

#include <algorithm>

namespace og::vector {

namespace {

bool Empty(const BatchedPath::Box& b) { return !(b.x0 <= b.x1 && b.y0 <= b.y1); }

}  // namespace

bool BatchedPath::CanJoin(const PathPaint& paint, const Box& box) const {
  const bool apart = Empty(box) || Empty(box_) || box.x0 >= box_.x1 || box_.x0 >= box.x1 || box.y0 >= box_.y1 ||
                     box_.y0 >= box.y1;
  return open_ && shapes_ < max_shapes_ && paint == paint_ && paint.color.a >= 1 && paint.op != PathPaint::FillEvenOdd &&
         apart;
}

void BatchedPath::Begin(const PathPaint& paint, const Box& box) {
  if (CanJoin(paint, box)) {
    ++shapes_;
  } else {
    Flush();
    paint_ = paint;
    open_ = true;
    shapes_ = 1;
    box_ = {};
  }
  if (Empty(box)) return;
  if (Empty(box_)) {
    box_ = box;
    return;
  }
  box_ = {std::min(box_.x0, box.x0), std::min(box_.y0, box.y0), std::max(box_.x1, box.x1), std::max(box_.y1, box.y1)};
}

void BatchedPath::Flush() {
  if (!open_) return;
  open_ = false;
  sink_.Paint(paint_);
}

}  // namespace og::vector
