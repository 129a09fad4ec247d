// Host harness for the generated Teensy sketch (built by test_teensy_sketch.cpp with the mocks
// of examples/codegen/mock and their state, quell_mock.cpp): plays the ADC counts given on the
// command line, one timer tick and one loop() each, and prints per tick what each stepper was told:
//   tick K reads R motor I move|stop|none ACCELERATION TARGET
#include <AccelStepper.h>
#include <Arduino.h>
#include <IntervalTimer.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

void setup();
void loop();

namespace {
std::vector<int> counts;
std::size_t next_count = 0;
int play(uint8_t /*pin*/) { return counts[next_count++ % counts.size()]; }
}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) counts.push_back(std::atoi(argv[i]));
  if (counts.empty()) return 2;
  quell_mock::adc_source = play;
  setup();
  std::printf("period_us %.9g bits %u\n", quell_mock::timer_period_us, quell_mock::adc_bits);
  for (std::size_t k = 0; k < counts.size(); ++k) {
    for (std::size_t i = 0; i < quell_mock::stepper_count; ++i)
      quell_mock::steppers[i]->last = AccelStepper::Command::none;
    quell_mock::fire_timer();
    loop();
    for (std::size_t i = 0; i < quell_mock::stepper_count; ++i) {
      const AccelStepper& s = *quell_mock::steppers[i];
      const char* what = s.last == AccelStepper::Command::move   ? "move"
                         : s.last == AccelStepper::Command::stop ? "stop"
                                                                 : "none";
      std::printf("tick %zu reads %lu motor %zu %s %.9g %ld\n", k, quell_mock::adc_reads, i, what,
                  double(s.acceleration), s.target);
    }
  }
  return quell_mock::interrupt_depth == 0 ? 0 : 3;
}
