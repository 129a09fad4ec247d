// Exact zoh discretization with fractional input/output delays (Franklin, Powell & Workman,
// "Digital Control of Dynamic Systems", 3rd ed., §4.3.4, the modified z-transform, in state
// space), and the Thiran all-pass (Thiran, IEEE Trans. Circuit Theory 18, 1971).
#include "quell/lti/c2d_delay.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/lti/c2d.hpp"
#include "quell/lti/delay.hpp"
#include "quell/lti/sampled_hold.hpp"

namespace quell {
namespace {

// A delay within this (relative) of a whole number of samples is whole: the split interval θ
// would then be a rounding error of T/Ts.
constexpr double kWholeSampleRtol = 1e-9;

struct SplitDelay {
  Eigen::Index whole;  // d
  double fraction;     // θ in (0, Ts), or 0 for a whole number of samples

  // Past samples the channel needs: u[k − 1], …, u[k − d − 1] (θ > 0) or u[k − d] (θ = 0).
  Eigen::Index register_length() const { return whole + (fraction > 0.0 ? 1 : 0); }
};

SplitDelay split_delay(double tau, double Ts, const std::string& name) {
  require(std::isfinite(tau) && tau >= 0.0, "c2d: {} must be finite and >= 0, got {}", name, tau);
  const double samples = tau / Ts;
  const double nearest = std::round(samples);
  if (std::abs(samples - nearest) <= kWholeSampleRtol * std::max(1.0, samples))
    return {Eigen::Index(nearest), 0.0};
  const double d = std::floor(samples);
  return {Eigen::Index(d), tau - d * Ts};
}

// The delay of each of `count` channels: `common` plus the channel's entry of `each` (empty:
// none), split into whole samples and a fraction.
std::vector<SplitDelay> channel_delays(double common, const std::vector<double>& each,
                                       Eigen::Index count, double Ts, const char* side) {
  require(each.empty() || std::ssize(each) == count,
          "c2d: the {} delays must have one entry per {} ({}), got {}", side, side, count,
          each.size());
  std::vector<SplitDelay> delays;
  for (Eigen::Index j = 0; j < count; ++j) {
    const double extra = each.empty() ? 0.0 : each[static_cast<std::size_t>(j)];
    require(std::isfinite(extra) && extra >= 0.0,
            "c2d: the delay of {} {} must be finite and >= 0, got {}", side, j + 1, extra);
    delays.push_back(split_delay(common + extra, Ts, fmt::format("the {} delay", side)));
  }
  return delays;
}

// The continuous model between two samples with every input j delayed by d_j·Ts + θ_j, in terms
// of z = [w; x; u]: the past inputs w (channel by channel, w_{j,i}[k] = u_j[k − i], i = 1..L_j),
// the state x[k] and the input u[k]. On [kTs, kTs + θ_j) the plant sees u_j[k − d_j − 1], on
// [kTs + θ_j, (k + 1)Ts) u_j[k − d_j] (Franklin, Powell & Workman §4.3.4, per channel).
class DelayedInputs {
 public:
  DelayedInputs(const StateSpace& sys, std::vector<SplitDelay> delays)
      : sys_(sys), delays_(std::move(delays)) {
    for (const SplitDelay& delay : delays_) {
      first_.push_back(registers_);
      registers_ += delay.register_length();
    }
  }

  Eigen::Index registers() const { return registers_; }
  Eigen::Index size() const { return registers_ + sys_.nx() + sys_.nu(); }

  // The unit row of z that holds u_j[k − i] (i = 0: the input itself).
  Matrix past_input(Eigen::Index j, Eigen::Index i) const {
    Matrix row = Matrix::Zero(1, size());
    row(0, i == 0 ? registers_ + sys_.nx() + j : first_[static_cast<std::size_t>(j)] + i - 1) = 1.0;
    return row;
  }

  // The inputs the plant sees at kTs + s, 0 ≤ s < Ts: m rows of z.
  Matrix seen_inputs(double s) const {
    Matrix rows(sys_.nu(), size());
    for (Eigen::Index j = 0; j < sys_.nu(); ++j) {
      const SplitDelay& delay = delays_[static_cast<std::size_t>(j)];
      rows.row(j) = past_input(j, s < delay.fraction ? delay.whole + 1 : delay.whole);
    }
    return rows;
  }

  // x(kTs + s) for 0 ≤ s ≤ Ts: n rows of z. Each input's contribution is e^{A(s − θ)}Γ(θ) b_j of
  // the older sample and Γ(s − θ) b_j of the newer one, θ = min(θ_j, s).
  Matrix state_at(double s) const {
    const Eigen::Index n = sys_.nx();
    const SampledHold& whole = hold_over(s);
    Matrix rows = Matrix::Zero(n, size());
    rows.middleCols(registers_, n) = whole.Phi;
    for (Eigen::Index j = 0; j < sys_.nu(); ++j) {
      const SplitDelay& delay = delays_[static_cast<std::size_t>(j)];
      const double theta = std::min(delay.fraction, s);
      const SampledHold& late = hold_over(s - theta);
      if (theta > 0.0)
        rows += late.Phi * hold_over(theta).Gamma0.col(j) * past_input(j, delay.whole + 1);
      rows += late.Gamma0.col(j) * past_input(j, delay.whole);
    }
    return rows;
  }

  // y(kTs + s) = C x(kTs + s) + D u_seen(kTs + s): p rows of z.
  Matrix output_at(double s) const { return sys_.C() * state_at(s) + sys_.D() * seen_inputs(s); }

  // [w; x][k + 1] as rows of z: the registers shifted, x(kTs + Ts).
  Matrix next_state(double Ts) const {
    Matrix rows(registers_ + sys_.nx(), size());
    for (Eigen::Index j = 0; j < sys_.nu(); ++j)
      for (Eigen::Index i = 1; i <= delays_[static_cast<std::size_t>(j)].register_length(); ++i)
        rows.row(first_[static_cast<std::size_t>(j)] + i - 1) = past_input(j, i - 1);
    rows.bottomRows(sys_.nx()) = state_at(Ts);
    return rows;
  }

 private:
  // e^{A s} and ∫₀ˢ e^{A r} dr B for 0 ≤ s ≤ Ts (s = 0: I and 0), each time computed once:
  // channels with the same fraction share their exponentials.
  const SampledHold& hold_over(double s) const {
    for (const auto& [time, hold] : holds_)
      if (time == s) return hold;
    holds_.emplace_back(s, s == 0.0 ? SampledHold{Matrix::Identity(sys_.nx(), sys_.nx()),
                                                  Matrix::Zero(sys_.nx(), sys_.nu()), Matrix()}
                                    : sampled_hold(sys_.A(), sys_.B(), s, Discretization::zoh));
    return holds_.back().second;
  }

  const StateSpace& sys_;
  std::vector<SplitDelay> delays_;
  std::vector<Eigen::Index> first_;  // the position in z of w_{j,1}
  Eigen::Index registers_ = 0;
  mutable std::deque<std::pair<double, SampledHold>> holds_;  // stable references on growth
};

// The sampled model with z = [w; x; u] mapped to [ξ[k + 1]; y[k]], ξ = [w; x], with each output
// i delayed by d_i·Ts + θ_i: its value θ_i before a sample, y(kTs + Ts − θ_i), taken at k and
// held for d_i + 1 samples in a register v_i of its own (θ_i = 0: y(kTs) for d_i samples).
StateSpace delayed_outputs(const DelayedInputs& inputs, const StateSpace& sys, double Ts,
                           const std::vector<SplitDelay>& delays) {
  const Eigen::Index nxi = inputs.registers() + sys.nx(), m = sys.nu(), p = sys.ny();
  Eigen::Index nv = 0;
  for (const SplitDelay& delay : delays) nv += delay.register_length();
  const Matrix next = inputs.next_state(Ts);
  Matrix A = Matrix::Zero(nxi + nv, nxi + nv), B = Matrix::Zero(nxi + nv, m);
  Matrix C = Matrix::Zero(p, nxi + nv), D = Matrix::Zero(p, m);
  A.topLeftCorner(nxi, nxi) = next.leftCols(nxi);
  B.topRows(nxi) = next.rightCols(m);
  Eigen::Index v = nxi;  // the first state of output i's register
  for (Eigen::Index i = 0; i < p; ++i) {
    const SplitDelay& delay = delays[static_cast<std::size_t>(i)];
    const Matrix taken = inputs.output_at(delay.fraction > 0.0 ? Ts - delay.fraction : 0.0).row(i);
    const Eigen::Index length = delay.register_length();
    if (length == 0) {
      C.row(i).head(nxi) = taken.leftCols(nxi);
      D.row(i) = taken.rightCols(m);
      continue;
    }
    A.block(v, 0, 1, nxi) = taken.leftCols(nxi);  // v_{i,1}[k + 1] = y_i taken at k
    B.row(v) = taken.rightCols(m);
    for (Eigen::Index l = 1; l < length; ++l) A(v + l, v + l - 1) = 1.0;
    C(i, v + length - 1) = 1.0;
    v += length;
  }
  return StateSpace(A, B, C, D, Ts);
}

}  // namespace

StateSpace c2d_delayed(const StateSpace& sys, double Ts, const SystemDelays& delays) {
  require(!sys.is_discrete(), "c2d: the model is already discrete (Ts = {}), expected continuous",
          sys.Ts());
  require(std::isfinite(Ts) && Ts > 0.0, "c2d: sample time must be finite and positive, got {}",
          Ts);
  std::vector<SplitDelay> in =
      channel_delays(delays.input_delay, delays.input_delays, sys.nu(), Ts, "input");
  const std::vector<SplitDelay> out =
      channel_delays(delays.output_delay, delays.output_delays, sys.ny(), Ts, "output");
  const auto none = [](const SplitDelay& d) { return d.register_length() == 0; };
  if (std::all_of(in.begin(), in.end(), none) && std::all_of(out.begin(), out.end(), none))
    return c2d(sys, Ts);
  const DelayedInputs inputs(sys, std::move(in));
  return delayed_outputs(inputs, sys, Ts, out)
      .with_input_names(sys.input_names())
      .with_output_names(sys.output_names());
}

StateSpace thiran(double tau, double Ts) {
  require(std::isfinite(Ts) && Ts > 0.0, "thiran: sample time must be finite and positive, got {}",
          Ts);
  require(std::isfinite(tau) && tau >= 0.0, "thiran: the delay must be finite and >= 0, got {}",
          tau);
  const double D = tau / Ts;
  require(D <= 100.0, "thiran: the delay is {} samples, expected at most 100", D);
  const double nearest = std::round(D);
  if (std::abs(D - nearest) <= kWholeSampleRtol * std::max(1.0, D))
    return discrete_delay(Eigen::Index(nearest), Ts);
  const int N = int(std::ceil(D));
  Vector a(N + 1);  // a_0 = 1
  for (int k = 0; k <= N; ++k) {
    double binomial = 1.0;
    for (int j = 1; j <= k; ++j) binomial *= double(N - k + j) / j;
    double product = 1.0;
    for (int i = 0; i <= N; ++i) product *= (D - N + i) / (D - N + k + i);
    a[k] = (k % 2 ? -1.0 : 1.0) * binomial * product;
  }
  // H(z) = (a_N z^N + … + a_0)/(a_0 z^N + … + a_N): numerator b_k = a_{N−k}, monic denominator.
  Matrix A = Matrix::Zero(N, N), B = Matrix::Zero(N, 1), C(1, N);
  for (int i = 0; i + 1 < N; ++i) A(i, i + 1) = 1.0;
  for (int j = 0; j < N; ++j) A(N - 1, j) = -a[N - j];
  B(N - 1, 0) = 1.0;
  const double b0 = a[N];
  for (int j = 0; j < N; ++j) C(0, j) = a[N - (N - j)] - b0 * a[N - j];
  return StateSpace(A, B, C, Matrix::Constant(1, 1, b0), Ts);
}

}  // namespace quell
