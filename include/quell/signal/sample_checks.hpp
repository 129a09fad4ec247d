// Checks of measured samples before they are used: clipping (a sensor or ADC held at its rail)
// and outliers (isolated spikes), so the CLI can warn that a model identified from them is
// suspect.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace quell {

// The longest run a quantized sine of amplitude A (in quantization steps) sampled n times a period
// spends at its peak code is about n·√(2/A)/π samples: 2.7 for A = 500 and n = 148 (the Arduino's
// 10-bit ADC at 148 Hz and a 1 Hz sine); a run of 5 at the extreme is clipping.
inline constexpr Eigen::Index kClippingRun = 5;

struct ClippedSamples {
  Eigen::Index column = 0;
  double level = 0.0;                 // the rail: the column's largest or smallest value
  std::vector<Eigen::Index> samples;  // ascending sample indices at the rail, in runs ≥ min_run
};

// For each column of x (samples × channels) and each of its two extremes, the samples equal to
// the extreme in runs of at least min_run consecutive samples; an extreme reached in shorter runs
// only is not reported, nor a constant column, nor one of two levels only (a binary input). Ordered
// by column, then the largest value before the smallest. Throws InvalidArgument for min_run < 2 or
// a non-finite x.
std::vector<ClippedSamples> find_clipping(const Eigen::Ref<const Eigen::MatrixXd>& x,
                                          Eigen::Index min_run = kClippingRun);

// The defaults keep false alarms on Gaussian noise rare: the MAD of 101 samples is within ±11 %
// (one deviation) of its mean, so a clean sample exceeds 6 scales with probability ~1e-7.
struct HampelOptions {
  Eigen::Index half_window = 50;  // k: windows of 2k + 1 samples
  double threshold = 6.0;         // t: scales from the window's median (Pearson uses 3; 6 warns)
};

struct Outliers {
  Eigen::Index column = 0;
  std::vector<Eigen::Index> samples;  // ascending
};

// The Hampel identifier (Pearson, "Outliers in process modeling and identification", IEEE Trans.
// Control Syst. Technol. 10(1), 2002, §IV) on consecutive windows: the column is cut into blocks
// of 2k + 1 samples (a remainder of at most k joins the last block), and x_i is an outlier when
// |x_i − m| > t · max(1.4826 · MAD, q), m and MAD the median and median absolute deviation of
// its block, q the column's smallest positive difference between two values (its quantization
// step, so one step in a flat block is not an outlier). A block is as long as Pearson's moving
// window, but each sample is not at its centre: a signal that changes much over 2k + 1 samples
// widens the MAD (fewer outliers found, none invented).
// Columns without outliers are left out. Throws InvalidArgument for half_window < 1,
// threshold ≤ 0 or a non-finite x.
std::vector<Outliers> find_outliers(const Eigen::Ref<const Eigen::MatrixXd>& x,
                                    const HampelOptions& options = {});

}  // namespace quell
