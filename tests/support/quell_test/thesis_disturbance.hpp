// The seeded disturbance and the loop printout shared by the thesis H∞ design tests
// (tests/control/test_two_link_hinf.cpp, test_five_dof_hinf.cpp, tests/hardware, the designs of
// thesis_designs.hpp): thesis Appendix F's held uniform force.
#pragma once

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "quell/control/loop_analysis.hpp"

namespace quell::testing {

struct Disturbance {
  Vector t;
  Matrix d;  // one column
};

// Uniform in [−amplitude, amplitude], each value held for `hold` s (100 Hz as Appendix F), on a
// grid of `step` s over `duration` s (a hold shorter than a step holds each sample); seed 2026.
inline Disturbance held_uniform_disturbance(double amplitude, double hold, double step,
                                            double duration) {
  std::mt19937 generator(2026);
  std::uniform_real_distribution<double> force(-amplitude, amplitude);
  const auto samples = static_cast<Eigen::Index>(std::lround(duration / step)) + 1;
  const auto held = std::max<Eigen::Index>(1, std::lround(hold / step));
  Disturbance r{Vector::LinSpaced(samples, 0.0, step * double(samples - 1)),
                Matrix::Zero(samples, 1)};
  double value = 0.0;
  for (Eigen::Index k = 0; k < samples; ++k) {
    if (k % held == 0) value = force(generator);
    r.d(k, 0) = value;
  }
  return r;
}

// One line per loop: stability, worst pole, tip H∞, peak tip (mm) and the two peak efforts.
inline void print_loop(const char* name, const LoopCase& c, const char* efforts) {
  std::cout << name << ": " << (c.analysis.stable ? "stable" : "UNSTABLE") << ", worst pole "
            << c.analysis.worst_pole << ", H-inf tip " << c.analysis.hinf_db[0] << " dB, peak tip "
            << c.response.peak(0) * 1e3 << " mm, peak " << efforts << " " << c.response.peak(1)
            << ", " << c.response.peak(2) << " N m\n";
}

}  // namespace quell::testing
