// The numbers of a disturbance loop that the μ-design tables of docs/robust.md compare (the 2L2JM
// and 5-DOF μ-design tests): the performance output's RMS reduction (closed against open loop)
// and the peaks of it and of two control efforts under the thesis's held uniform disturbance
// (Appendix F, thesis_disturbance.hpp). Header-only: the user links quell::control and
// quell::signal.
#pragma once

#include <cmath>
#include <iostream>

#include "quell/control/loop_analysis.hpp"
#include "quell/signal/rms.hpp"
#include "quell_test/thesis_disturbance.hpp"

namespace quell::testing {

// All zero (stable false) for an unstable loop.
struct LoopNumbers {
  bool stable = false;
  double tip_rms_db = 0.0;  // 20 log10(RMS closed / RMS open) of the first performance output
  double peak_tip = 0.0, peak_torque1 = 0.0, peak_torque2 = 0.0;
};

// The loop of K around `arm` (u = K y) driven by d; the open loop is K = 0.
inline LoopNumbers loop_numbers(const StateSpace& arm, const StateSpace& K,
                                const LoopSignals& signals, const Disturbance& d) {
  const LoopAnalysis a = analyze_loop(arm, K, signals);
  if (!a.stable) return {};
  const LoopResponse closed = simulate_loop(a.disturbance_loop, d.d, d.t);
  const LoopResponse open = simulate_loop(open_disturbance_loop(arm, signals), d.d, d.t);
  return {
      .stable = true,
      .tip_rms_db = 20.0 * std::log10(rms(closed.response.y.col(0)) / rms(open.response.y.col(0))),
      .peak_tip = closed.peak(0),
      .peak_torque1 = closed.peak(1),
      .peak_torque2 = closed.peak(2)};
}

// "name: tip RMS … dB, peak tip … mm, peak torques … / … N m" (or "name: unstable").
inline void print(const char* name, const LoopNumbers& n) {
  if (!n.stable) {
    std::cout << name << ": unstable\n";
    return;
  }
  std::cout << name << ": tip RMS " << n.tip_rms_db << " dB, peak tip " << 1e3 * n.peak_tip
            << " mm, peak torques " << n.peak_torque1 << " / " << n.peak_torque2 << " N m\n";
}

}  // namespace quell::testing
