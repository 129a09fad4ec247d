// Host mock of Teensyduino's IntervalTimer: begin() stores the callback and the period;
// quell_mock::fire_timer() plays one interrupt.
#pragma once

namespace quell_mock {
inline void (*timer_callback)() = nullptr;
inline double timer_period_us = 0.0;
inline void fire_timer() {
  if (timer_callback) timer_callback();
}
}  // namespace quell_mock

class IntervalTimer {
 public:
  bool begin(void (*callback)(), double microseconds) {
    quell_mock::timer_callback = callback;
    quell_mock::timer_period_us = microseconds;
    return true;
  }
  void end() { quell_mock::timer_callback = nullptr; }
};
