// Host mock of the Arduino/Teensyduino core, only what the quell sketch uses (analogRead,
// analogReadResolution, A0..A17, noInterrupts/interrupts), so the generated .ino compiles and
// runs on the host (g++ -x c++) and compiles with avr-g++ -std=gnu++11 (avr-gcc 5.4: no inline
// variables, no C++ standard library). The ADC reads from quell_mock::adc_source; the state is
// defined once, in quell_mock.cpp.
#pragma once

#include <stdint.h>

enum : uint8_t {
  A0 = 14,
  A1,
  A2,
  A3,
  A4,
  A5,
  A6,
  A7,
  A8,
  A9,
  A10,
  A11,
  A12,
  A13,
  A14,
  A15,
  A16,
  A17
};

namespace quell_mock {
extern int (*adc_source)(uint8_t pin);  // set by the test; 0 counts when null
extern unsigned adc_bits;               // 10 until analogReadResolution
extern unsigned long adc_reads;
extern int interrupt_depth;  // > 0 between noInterrupts() and interrupts()
}  // namespace quell_mock

inline int analogRead(uint8_t pin) {
  ++quell_mock::adc_reads;
  return quell_mock::adc_source ? quell_mock::adc_source(pin) : 0;
}
inline void analogReadResolution(unsigned bits) { quell_mock::adc_bits = bits; }
inline void noInterrupts() { ++quell_mock::interrupt_depth; }
inline void interrupts() { --quell_mock::interrupt_depth; }
