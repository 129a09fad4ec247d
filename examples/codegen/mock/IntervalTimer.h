// Host mock of Teensyduino's IntervalTimer: begin() stores the callback and the period;
// quell_mock::fire_timer() plays one interrupt (the state is defined in quell_mock.cpp).
#pragma once

namespace quell_mock {
extern void (*timer_callback)();
extern double timer_period_us;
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
