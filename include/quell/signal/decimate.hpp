// Decimation with an anti-aliasing filter, as MATLAB decimate(x, r, 'fir') (the lowpass
// fir1(30, 1/r), a Hamming window) but applied forward and backward (filtfilt), as MATLAB's
// default IIR path is, so the kept samples have zero phase: a sine below the new Nyquist
// frequency keeps its phase and is scaled by |H(e^{jω})|².
#pragma once

#include <Eigen/Core>

namespace quell {

struct DecimateOptions {
  Eigen::Index filter_order = 30;  // MATLAB decimate's FIR order
};

// Each column of x (samples × channels) lowpass filtered by filtfilt(fir1(n, 1/r), 1, x) and
// then every r-th sample from the first kept: y(k) = x̃(k·r), k = 0..⌈N/r⌉ − 1 (the times of the
// kept samples are t(k·r)). r = 1 returns x. Throws InvalidArgument for r < 1, for a filter
// order < 1, and as filtfilt (x needs more than 3n samples).
Eigen::MatrixXd decimate(const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Index factor,
                         const DecimateOptions& options = {});

}  // namespace quell
