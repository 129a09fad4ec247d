// The state of the host mocks (Arduino.h, IntervalTimer.h, AccelStepper.h, avr/io.h), defined
// once: linked with the sketch and its harness (C++11: avr-gcc 5.4 has no inline variables).
#include "AccelStepper.h"
#include "Arduino.h"
#include "IntervalTimer.h"
#include "avr/io.h"

namespace quell_mock {
int (*adc_source)(uint8_t pin) = nullptr;
unsigned adc_bits = 10;
unsigned long adc_reads = 0;
int interrupt_depth = 0;
void (*timer_callback)() = nullptr;
double timer_period_us = 0.0;
AccelStepper* steppers[kMaxSteppers] = {};
unsigned stepper_count = 0;
uint8_t tccr1a = 0, tccr1b = 0, timsk1 = 0;
CompareRegister ocr1a;
}  // namespace quell_mock
