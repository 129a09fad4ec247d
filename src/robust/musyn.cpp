// μ-synthesis by D–K iteration (Doyle, "Structured uncertainty in control system design", CDC
// 1985; Skogestad & Postlethwaite, "Multivariable Feedback Control", 2nd ed., 2005, §8.12;
// Zhou, Doyle & Glover, "Robust and Optimal Control", 1996, §11.4): with K fixed, μ's upper bound
// inf_D σ̄(D N(jω) D⁻¹) of the loop N = Fl(P, K) gives the scales D(ω) (SLICOT AB13MD, or quell's
// D/G minimization for repeated scalars); with D fitted by stable minimum-phase d(s) (SLICOT
// SB10YD, Balas et al., μ-Analysis and Synthesis Toolbox, 1998), hinfsyn on
// diag(D, I) P diag(D⁻¹, I) minimizes ‖D N D⁻¹‖∞ ≥ sup_ω μ(N(jω)) over K.
#include "quell/robust/musyn.hpp"

#include <algorithm>
#include <cmath>

#include "quell/analysis/freqresp.hpp"
#include "quell/base/error.hpp"
#include "quell/linalg/eigenvalues.hpp"
#include "quell/linalg/minimum_phase_fit.hpp"
#include "quell/lti/interconnect.hpp"
#include "robust/mu_bounds.hpp"

namespace quell {
namespace {

using Index = Eigen::Index;

// A scale's magnitude relative to the last one is kept within [1e-8, 1e8]: where a block's rows
// and columns of N vanish, AB13MD's D for it is arbitrary (0 or huge), and SB10YD needs finite
// positive data; beyond this range the scaled plant would lose ~8 digits in hinfsyn anyway.
constexpr double kScaleLimit = 1e8;

// The structure with every real block taken as a complex one of the same size: the D step's
// scales are those of the complex bound, which hinfsyn's σ̄(D N D⁻¹) can follow (Doyle 1985).
BlockStructure complexified(const BlockStructure& blocks) {
  BlockStructure out = blocks;
  for (UncertaintyBlock& block : out)
    if (block.kind == BlockKind::repeated_real) block.kind = BlockKind::repeated_complex;
  return out;
}

// The scales: one per full block, one per copy of a repeated scalar (the diagonal of its D), the
// last one 1. channel_of_rows[k] is the scale on Δ's row k (P's input w_k), channel_of_cols[k]
// that on its column k (P's output z_k).
struct ScaleChannels {
  std::vector<Index> of_rows, of_cols;
  Index count = 0;  // the last, count − 1, is the fixed one
};

ScaleChannels scale_channels(const BlockStructure& blocks) {
  ScaleChannels c;
  for (const UncertaintyBlock& block : blocks) {
    if (block.kind == BlockKind::full_complex) {
      c.of_rows.insert(c.of_rows.end(), block.rows, c.count);
      c.of_cols.insert(c.of_cols.end(), block.cols, c.count);
      ++c.count;
      continue;
    }
    for (int k = 0; k < block.rows; ++k, ++c.count) {
      c.of_rows.push_back(c.count);
      c.of_cols.push_back(c.count);
    }
  }
  return c;
}

// |D| of each scale channel (the diagonal of each D_i) relative to the last one.
Vector scale_magnitudes(const MussvResult& bound, Index count) {
  Vector d(count);
  Index at = 0;
  for (const ComplexMatrix& Di : bound.D)
    for (Index k = 0; k < Di.rows(); ++k) d(at++) = std::abs(Di(k, k));
  d /= d(count - 1);
  for (double& x : d) x = std::isfinite(x) ? std::clamp(x, 1.0 / kScaleLimit, kScaleLimit) : 1.0;
  return d;
}

// μ of the loop over the grid: the upper bound for the whole structure, and the complex bound's
// scale magnitudes (channels × frequencies) for the next D step.
struct LoopMu {
  Vector upper;
  Matrix scales;
  double peak = 0.0, peak_frequency = 0.0;
};

LoopMu loop_mu(const StateSpace& N, const BlockStructure& blocks, const Vector& w, Index channels) {
  const BlockStructure complex_blocks = complexified(blocks);
  const bool real = has_real_blocks(blocks);
  const FrequencyResponse response = freqresp(N, w);
  LoopMu mu{.upper = Vector(w.size()), .scales = Matrix(channels, w.size())};
  for (Index k = 0; k < w.size(); ++k) {
    const ComplexMatrix& Nk = response.response[static_cast<std::size_t>(k)];
    const MussvResult bound = robust_detail::mu_upper_bound_scalings(Nk, complex_blocks);
    mu.upper(k) = real ? robust_detail::mu_upper_bound(Nk, blocks) : bound.upper;
    mu.scales.col(k) = scale_magnitudes(bound, channels);
  }
  Index top = 0;
  mu.peak = mu.upper.maxCoeff(&top);
  mu.peak_frequency = w(top);
  return mu;
}

// d(s) of a fit and its inverse d(s)⁻¹ = (A − B Cᵀ/D, B/D, −Cᵀ/D, 1/D), both stable.
struct Scale {
  StateSpace d, inverse;
};

// A fitted scale's poles and zeros must decay at least as fast as a tenth of the grid's lowest
// positive frequency (the default grid starts a decade below the plant's slowest flexible mode):
// slower ones are not in the data, and one near the origin (a scale rising like 1/ω toward DC, as a
// rigid mode's channel gives) becomes unstable, hence unstabilizable from u, under hinfsyn's
// shift of the axis (measured on the 2L2JM, bench_robust.cpp: a pole at ~0 and the shift 2e-5).
// Such a fit is repeated with the order lowered, down to a constant.
constexpr double kSlowestScaleDecay = 0.1;

bool decays_fast_enough(const Matrix& A, double rate) {
  return A.size() == 0 || (-eigenvalues(A).real().array()).minCoeff() >= rate;
}

Scale fitted_scale(const Vector& w, const Vector& magnitude, int order) {
  const double rate = kSlowestScaleDecay * (w(0) > 0.0 ? w(0) : w(1));
  for (int n = order;; --n) {
    const MinimumPhaseFit f = fit_minimum_phase(w, magnitude, n);
    require<NumericalError>(f.D != 0.0 && std::isfinite(f.D),
                            "musyn: the fitted D scale has a zero feedthrough (not invertible)");
    const Matrix B = f.B, C = f.C.transpose(), Az = f.A - B * C / f.D;
    if (n > 0 && !(decays_fast_enough(f.A, rate) && decays_fast_enough(Az, rate))) continue;
    return {.d = StateSpace(f.A, B, C, Matrix::Constant(1, 1, f.D)),
            .inverse = StateSpace(Az, B / f.D, -C / f.D, Matrix::Constant(1, 1, 1.0 / f.D))};
  }
}

// diag(s[channel[0]], s[channel[1]], …, I_extra).
StateSpace diagonal(const std::vector<StateSpace>& scales, const std::vector<Index>& channel,
                    Index extra) {
  StateSpace out = StateSpace::gain(Matrix::Identity(extra, extra));
  for (auto k = channel.rbegin(); k != channel.rend(); ++k)
    out = append(scales[static_cast<std::size_t>(*k)], out);
  return out;
}

// diag(D, I) P diag(D⁻¹, I) with each channel's fitted scale (the last channel's is 1).
StateSpace scaled_plant(const StateSpace& P, const ScaleChannels& channels, const LoopMu& mu,
                        const Vector& w, int order, Index nmeas, Index ncon) {
  std::vector<StateSpace> d, inverse;
  for (Index c = 0; c + 1 < channels.count; ++c) {
    Scale s = fitted_scale(w, mu.scales.row(c).transpose(), order);
    d.push_back(std::move(s.d));
    inverse.push_back(std::move(s.inverse));
  }
  d.push_back(StateSpace::gain(Matrix::Identity(1, 1)));
  inverse.push_back(d.back());
  return series(series(diagonal(inverse, channels.of_rows, ncon), P),
                diagonal(d, channels.of_cols, nmeas));
}

void require_inputs(const StateSpace& P, const BlockStructure& blocks, Index nmeas, Index ncon,
                    const MusynOptions& o) {
  require(P.Ts() == 0.0, "musyn: P is discrete (Ts = {}), expected a continuous plant", P.Ts());
  require(ncon >= 1 && ncon < P.nu(), "musyn: ncon is {} (expected 1..{} for P's {} inputs)", ncon,
          P.nu() - 1, P.nu());
  require(nmeas >= 1 && nmeas < P.ny(), "musyn: nmeas is {} (expected 1..{} for P's {} outputs)",
          nmeas, P.ny() - 1, P.ny());
  check_block_structure(blocks, P.ny() - nmeas, P.nu() - ncon,
                        "musyn: P without its measurements and controls");
  require(o.order >= 0, "musyn: order is {} (expected ≥ 0)", o.order);
  require(o.max_iterations >= 1, "musyn: max_iterations is {} (expected ≥ 1)", o.max_iterations);
  require(o.tolerance >= 0.0 && o.tolerance < 1.0, "musyn: tolerance is {} (expected in [0, 1))",
          o.tolerance);
  require(o.frequencies.size() == 0 || o.frequencies.size() > o.order,
          "musyn: {} frequencies for D scales of order {} (expected at least {})",
          o.frequencies.size(), o.order, o.order + 1);
}

// One K step and the μ of its loop.
struct Design {
  HinfResult hinf;
  LoopMu mu;
};

Design design(const StateSpace& P, const StateSpace& scaled, const BlockStructure& blocks,
              const Vector& w, Index channels, Index nmeas, Index ncon, const HinfOptions& o) {
  HinfResult hinf = hinfsyn(scaled, nmeas, ncon, o);
  LoopMu mu = loop_mu(lft(P, hinf.K), blocks, w, channels);  // u = K y: lft's sign
  return {.hinf = std::move(hinf), .mu = std::move(mu)};
}

// The D step from the last loop's μ and the K step on the scaled plant. A K step that fails on
// scales of the chosen order is repeated with lower orders, down to constant scales (measured on
// the 2L2JM: order-2 scales with a pole at −8.8e-4 rad/s, next to the rigid mode, left
// hinfsyn's PBH test of that mode at 5e-11, below its 1e-10); the last failure is thrown.
Design scaled_design(const StateSpace& P, const BlockStructure& blocks, const ScaleChannels& c,
                     const LoopMu& mu, const Vector& w, Index nmeas, Index ncon,
                     const MusynOptions& o) {
  for (int order = o.order;; --order) {
    try {
      const StateSpace scaled = scaled_plant(P, c, mu, w, order, nmeas, ncon);
      return design(P, scaled, blocks, w, c.count, nmeas, ncon, o.hinf);
    } catch (const Error&) {
      if (order == 0) throw;
    }
  }
}

MusynIteration iteration(const Design& d) {
  return {.gamma = d.hinf.gamma,
          .peak_mu = d.mu.peak,
          .peak_frequency = d.mu.peak_frequency,
          .controller_states = d.hinf.K.nx()};
}

}  // namespace

MusynResult musyn(const StateSpace& P, const BlockStructure& blocks, Index nmeas, Index ncon,
                  const MusynOptions& options) {
  require_inputs(P, blocks, nmeas, ncon, options);
  const Vector w = options.frequencies.size() > 0 ? options.frequencies : musyn_frequencies(P);
  const ScaleChannels channels = scale_channels(blocks);
  Design best = design(P, P, blocks, w, channels.count, nmeas, ncon, options.hinf);
  std::vector<MusynIteration> history = {iteration(best)};
  std::size_t best_index = 0;
  MusynStop stop = channels.count == 1 ? MusynStop::no_scales : MusynStop::max_iterations;
  std::string message;
  for (int k = 1; k < options.max_iterations && stop == MusynStop::max_iterations; ++k) {
    try {
      Design next = scaled_design(P, blocks, channels, best.mu, w, nmeas, ncon, options);
      history.push_back(iteration(next));
      // Stalled: the peak fell by less than the tolerance (that iterate is kept if it fell).
      if (next.mu.peak >= (1.0 - options.tolerance) * best.mu.peak) stop = MusynStop::stalled;
      if (next.mu.peak < best.mu.peak) {
        best = std::move(next);
        best_index = history.size() - 1;
      }
    } catch (const Error& e) {
      stop = MusynStop::failed;
      message = e.what();
    }
  }
  return {.K = best.hinf.K,
          .gamma = best.hinf.gamma,
          .peak_mu = best.mu.peak,
          .best = best_index,
          .history = std::move(history),
          .stop = stop,
          .stop_message = std::move(message),
          .frequency = w,
          .mu_upper = best.mu.upper};
}

const char* to_string(MusynStop stop) {
  switch (stop) {
    case MusynStop::no_scales:
      return "no_scales";
    case MusynStop::stalled:
      return "stalled";
    case MusynStop::max_iterations:
      return "max_iterations";
    case MusynStop::failed:
      return "failed";
  }
  return "";
}

}  // namespace quell
