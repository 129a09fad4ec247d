// FIR design by frequency sampling, as Octave signal 1.4.3's fir2.m (called by its fir1.m with
// grid_n = [] and ramp_n = 2): the desired response is sampled on grid_n + 1 points of [0, 1],
// each band edge replaced by a linear ramp over two grid steps, and the even, real spectrum is
// inverse-transformed, centred and truncated to n + 1 taps (Oppenheim & Schafer, "Discrete-Time
// Signal Processing", 3rd ed., section 7.6 on frequency sampling).
#include <algorithm>
#include <complex>
#include <vector>

#include "fft_plan.hpp"
#include "fir_bands.hpp"

namespace quell::detail {
namespace {

using Eigen::Index;

Index grid_size(Index order) {
  Index grid = order + 1 < 1024 ? 512 : order + 1;
  Index power = 1;
  while (power < grid) power *= 2;  // Octave: 2^nextpow2(grid_n)
  return power;
}

// The desired gain at q, right-continuous at the edges (Octave's interp1 at a repeated
// breakpoint takes the right-hand value).
double desired_gain(const FirBands& bands, double q) {
  const Index m = bands.edges.size() - 2;
  Index band = 0;
  while (band < m && bands.edges(band + 1) <= q) ++band;
  return bands.gains(band);
}

// The ramped breakpoints: 0, 1 and every edge w with w ± ramp/2, clipped to [0, 1], unique.
std::vector<double> breakpoints(const FirBands& bands, double half_ramp) {
  std::vector<double> points{0.0, 1.0};
  for (Index j = 1; j + 1 < bands.edges.size(); ++j)
    for (const double p : {bands.edges(j) - half_ramp, bands.edges(j), bands.edges(j) + half_ramp})
      points.push_back(std::clamp(p, 0.0, 1.0));
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

// interp1(points, gains, k/grid), k = 0..grid: linear between the ramped breakpoints.
Eigen::VectorXd sampled_response(const FirBands& bands, Index grid) {
  const std::vector<double> x = breakpoints(bands, 1.0 / static_cast<double>(grid));
  std::vector<double> y;
  for (const double p : x) y.push_back(desired_gain(bands, p));
  Eigen::VectorXd response(grid + 1);
  std::size_t i = 0;
  for (Index k = 0; k <= grid; ++k) {
    const double q = static_cast<double>(k) / static_cast<double>(grid);
    while (i + 2 < x.size() && x[i + 1] <= q) ++i;
    response(k) = y[i] + (q - x[i]) * ((y[i + 1] - y[i]) / (x[i + 1] - x[i]));
  }
  return response;
}

// Real part of the inverse DFT of the even spectrum [G(0..grid); zeros(padding); G(grid−1..1)].
Eigen::VectorXd even_inverse_dft(const Eigen::VectorXd& response, Index padding) {
  const Index grid = response.size() - 1, length = 2 * grid + padding;
  ComplexFftPlan plan(length, false);
  auto in = plan.input();
  in.setZero();
  in.head(grid + 1) = response.cast<std::complex<double>>();
  in.tail(grid - 1) = response.segment(1, grid - 1).reverse().cast<std::complex<double>>();
  plan.execute();
  return plan.output().real() / static_cast<double>(length);
}

}  // namespace

Eigen::VectorXd octave_frequency_sampling(Index order, const FirBands& bands,
                                          const Eigen::VectorXd& window) {
  const Index grid = grid_size(order);
  const Eigen::VectorXd response = sampled_response(bands, grid);
  Eigen::VectorXd b(order + 1);
  if (order % 2 == 0) {
    // Centre the length-2·grid response about n/2: its last n/2 samples, then the first n/2 + 1.
    const Eigen::VectorXd h = even_inverse_dft(response, 0);
    b << h.tail(order / 2), h.head(order / 2 + 1);
  } else {
    // Interpolated by 2 (2·grid zeros in the middle of the spectrum), the odd samples taken.
    const Eigen::VectorXd h = even_inverse_dft(response, 2 * grid);
    const Index half = (order + 1) / 2, length = h.size();
    for (Index k = 0; k < half; ++k) {
      b(k) = 2.0 * h(length - order + 2 * k);
      b(half + k) = 2.0 * h(1 + 2 * k);
    }
  }
  return b.cwiseProduct(window);
}

}  // namespace quell::detail
