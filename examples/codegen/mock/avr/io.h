// Host mock of avr-libc's <avr/io.h>, only the Timer1 registers the MEGA 2560 sketch writes.
// Writing OCR1A records the timer's period from the prescaler already in TCCR1B, as
// IntervalTimer::begin does for the Teensy sketch: quell_mock::timer_period_us.
#pragma once

#include <stdint.h>

#include "../IntervalTimer.h"

enum : uint8_t { CS10 = 0, CS11 = 1, CS12 = 2, WGM12 = 3, OCIE1A = 1 };

namespace quell_mock {
extern uint8_t tccr1a, tccr1b, timsk1;  // defined in quell_mock.cpp
struct CompareRegister {
  CompareRegister& operator=(unsigned top) {
    constexpr double kPrescaler[8] = {0.0, 1.0, 8.0, 64.0, 256.0, 1024.0, 0.0, 0.0};
    timer_period_us = (top + 1.0) * kPrescaler[tccr1b & 7u] / 16.0;  // 16 MHz
    return *this;
  }
};
extern CompareRegister ocr1a;
}  // namespace quell_mock

#define TCCR1A quell_mock::tccr1a
#define TCCR1B quell_mock::tccr1b
#define TIMSK1 quell_mock::timsk1
#define OCR1A quell_mock::ocr1a
