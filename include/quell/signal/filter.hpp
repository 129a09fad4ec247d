// Linear filtering with a rational transfer function H(z) = B(z)/A(z) = Σ b(k) z^−k / Σ a(k) z^−k,
// as MATLAB's filter (direct form II transposed) and zero-phase filtfilt.
#pragma once

#include <Eigen/Core>

namespace quell {

struct FilterResult {
  Eigen::VectorXd y;   // the output, as long as x
  Eigen::VectorXd zf;  // the final state (max(len a, len b) − 1), to continue filtering
};

// y = filter(b, a, x, zi) of MATLAB: a(0) y(k) = Σ b(i) x(k − i) − Σ_{i≥1} a(i) y(k − i), computed
// in direct form II transposed (Oppenheim & Schafer, "Discrete-Time Signal Processing", 3rd ed.,
// section 6.5) with the initial state zi (max(len a, len b) − 1 entries, MATLAB's convention for
// b and a normalized by a(0); empty means zero). Throws InvalidArgument for empty b or a,
// a(0) = 0, non-finite coefficients or samples, a zi of the wrong length; NumericalError when
// the output overflows (an unstable 1/A(z)), never an inf or NaN.
FilterResult filter(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                    const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::VectorXd& zi);

// Each column of x filtered from rest (zi = 0).
Eigen::MatrixXd filter(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                       const Eigen::Ref<const Eigen::MatrixXd>& x);

// The state of the filter at rest at the output B(1)/A(1) under a constant unit input: with
// b, a normalized by a(0) and padded to n = max(len a, len b), zi(i) = Σ_{j>i} (b(j) − K a(j)),
// K = Σb/Σa (Likhterov & Kopeika, Opt. Eng. 42(6), 2003; the same steady state as the linear
// system of F. Gustafsson, IEEE Trans. Signal Process. 44(4), 1996, used by MATLAB and
// scipy.signal.lfilter_zi). A filter with Σa = 0 (a pole at z = 1) has no such state: zeros, as
// Octave. Throws as filter.
Eigen::VectorXd filter_steady_state(const Eigen::VectorXd& b, const Eigen::VectorXd& a);

// Zero-phase forward-backward filtering of each column of x, as MATLAB's filtfilt: the signal is
// extended at both ends by the odd reflection of L = 3(n − 1) samples (n = max(len a, len b)),
// 2x(0) − x(L..1) and 2x(N−1) − x(N−2..N−1−L), filtered forward from the steady state scaled by
// the first extended sample, reversed, filtered again from the steady state scaled by the last
// output, reversed, and trimmed. The result has |H(e^{iω})|² and zero phase. Throws
// InvalidArgument as filter, and when x has ≤ L samples.
Eigen::MatrixXd filtfilt(const Eigen::VectorXd& b, const Eigen::VectorXd& a,
                         const Eigen::Ref<const Eigen::MatrixXd>& x);

}  // namespace quell
