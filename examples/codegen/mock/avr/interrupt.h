// Host mock of avr-libc's <avr/interrupt.h>: ISR(vector) defines the handler and makes it the
// mock timer's callback, so quell_mock::fire_timer() plays one Timer1 compare interrupt.
#pragma once

#include "../IntervalTimer.h"

#define ISR(vector)                                               \
  static void vector();                                           \
  __attribute__((unused)) static const bool vector##_registered = \
      (quell_mock::timer_callback = vector, true);                \
  static void vector()
