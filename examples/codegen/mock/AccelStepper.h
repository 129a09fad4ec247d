// Host mock of the AccelStepper library (Mike McCauley), only the calls the quell sketch makes.
// It records the last command instead of stepping: the motor stays at rest (speed() = 0), and
// every instance registers itself in quell_mock::steppers (defined in quell_mock.cpp) for the
// test to inspect. C++11 without the standard library, as avr-g++ has it.
#pragma once

#include <stdint.h>

class AccelStepper;

namespace quell_mock {
enum { kMaxSteppers = 8 };
extern AccelStepper* steppers[kMaxSteppers];
extern unsigned stepper_count;  // the first stepper_count entries of steppers
}  // namespace quell_mock

class AccelStepper {
 public:
  enum MotorInterfaceType { DRIVER = 1 };
  AccelStepper(uint8_t interface, uint8_t step_pin, uint8_t dir_pin)
      : interface_(interface), step_pin_(step_pin), dir_pin_(dir_pin) {
    if (quell_mock::stepper_count < quell_mock::kMaxSteppers)
      quell_mock::steppers[quell_mock::stepper_count++] = this;
  }
  void setMaxSpeed(float steps_per_s) { max_speed = steps_per_s; }
  void setAcceleration(float steps_per_s2) { acceleration = steps_per_s2; }
  void moveTo(long absolute) {
    target = absolute;
    last = Command::move;
  }
  void stop() { last = Command::stop; }
  bool run() {
    ++runs;
    return false;
  }
  float speed() { return 0.0f; }
  long currentPosition() { return 0; }

  // The record.
  enum class Command { none, move, stop };
  Command last = Command::none;
  float max_speed = 0.0f, acceleration = 0.0f;
  long target = 0;
  unsigned long runs = 0;
  uint8_t interface_, step_pin_, dir_pin_;
};
