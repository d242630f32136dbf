/// ViewerFpsCounter: frames per second of the running animation, averaged over half a second.
#pragma once

namespace og {

class ViewerFpsCounter {
 public:
  void Tick() { ++ticks_; }  // one animation frame was shown
  // Called once a loop with the time in seconds; the rate falls to 0 when no frames come.
  void Update(double now);
  double Fps() const { return fps_; }

 private:
  static constexpr double kInterval = 0.5;
  double start_ = -1;
  int ticks_ = 0;
  double fps_ = 0;
};

}  // namespace og
