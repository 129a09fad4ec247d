// A loop delay as multiplicative input uncertainty in the LFT (Skogestad & Postlethwaite,
// "Multivariable Feedback Control", 2nd ed. 2005, §7.4 and §8.2.1, the multiplicative input
// form u_plant = (I + W_I Δ_I) u pulled out as a channel; Zhou, Doyle & Glover 1996, §10.1).
// With P = [A, [B_w B_u]; [C; ·], D] and E the columns of the delayed inputs, each channel j
// gets W's state x_j driven by its input (ẋ_j = a_W x_j + b_W (Eᵀu)_j) and the plant sees
// u + E w_d:
//   A' = [A, 0; 0, a_W I],  B' = [B_w, B_u E, B_u; 0, 0, b_W Eᵀ],
//   the old outputs read u + E w_d through D_u, and z_d = c_W x + d_W Eᵀ u.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/robust/delay_cover.hpp"
#include "quell/robust/uncertain_model.hpp"

namespace quell {
namespace {

void check_delay(const UncertainModel& model, const LoopDelay& delay, Eigen::Index plant_inputs) {
  require(!delay.name.empty(), "add_loop_delay: the delay has no name");
  for (const UncertainParameter& p : model.parameters)
    require(p.name != delay.name, "add_loop_delay: '{}' already names a parameter", delay.name);
  for (const LoopDelay& d : model.delays)
    require(d.name != delay.name, "add_loop_delay: '{}' already names a delay", delay.name);
  require(std::isfinite(delay.max_delay) && delay.max_delay > 0.0,
          "add_loop_delay: delay '{}': the maximum delay is {} s (expected a finite delay > 0)",
          delay.name, delay.max_delay);
  require(!delay.inputs.empty(), "add_loop_delay: delay '{}' has no inputs", delay.name);
  for (std::size_t k = 0; k < delay.inputs.size(); ++k) {
    const Eigen::Index i = delay.inputs[k];
    require(i >= 0 && i < plant_inputs,
            "add_loop_delay: delay '{}': input {} is not a plant input (expected 0..{})",
            delay.name, i, plant_inputs - 1);
    require(std::find(delay.inputs.begin(), delay.inputs.begin() + Eigen::Index(k), i) ==
                delay.inputs.begin() + Eigen::Index(k),
            "add_loop_delay: delay '{}': input {} is named twice", delay.name, i);
  }
}

// `names` with "{channel}1" … "{channel}c" inserted after the first R.
std::vector<std::string> inserted(const std::vector<std::string>& names, Eigen::Index R,
                                  const std::string& channel, Eigen::Index c) {
  std::vector<std::string> out(names.begin(), names.begin() + R);
  for (Eigen::Index j = 1; j <= c; ++j) out.push_back(fmt::format("{}{}", channel, j));
  out.insert(out.end(), names.begin() + R, names.end());
  return out;
}

// `out` with the names of P's signals, when P has its own (not the default u1…, y1…), and the
// delay's c channels after P's R named "{delay}:w{j}" and "{delay}:z{j}"; a side with default
// names keeps out's defaults.
StateSpace with_channel_names(StateSpace out, const StateSpace& P, const std::string& delay,
                              Eigen::Index R, Eigen::Index c) {
  if (P.input_names() != numbered_names("u", P.nu()))
    out = std::move(out).with_input_names(inserted(P.input_names(), R, delay + ":w", c));
  if (P.output_names() != numbered_names("y", P.ny()))
    out = std::move(out).with_output_names(inserted(P.output_names(), R, delay + ":z", c));
  return out;
}

}  // namespace

UncertainModel add_loop_delay(const UncertainModel& model, LoopDelay delay) {
  const Eigen::Index R = model.perturbation_size();
  const Eigen::Index nu = model.P.nu() - R, ny = model.P.ny() - R, n = model.P.nx();
  check_delay(model, delay, nu);
  const StateSpace W = delay_cover(delay.max_delay);
  const double aW = W.A()(0, 0), bW = W.B()(0, 0), cW = W.C()(0, 0), dW = W.D()(0, 0);
  const Eigen::Index c = Eigen::Index(delay.inputs.size());
  Matrix E = Matrix::Zero(nu, c);
  for (Eigen::Index j = 0; j < c; ++j) E(delay.inputs[std::size_t(j)], j) = 1.0;
  const Matrix Bu = model.P.B().rightCols(nu), Du = model.P.D().rightCols(nu);
  const Eigen::Index no = model.P.ny();

  Matrix A = Matrix::Zero(n + c, n + c), B = Matrix::Zero(n + c, R + c + nu);
  A.topLeftCorner(n, n) = model.P.A();
  A.bottomRightCorner(c, c) = aW * Matrix::Identity(c, c);
  B.topLeftCorner(n, R) = model.P.B().leftCols(R);
  B.block(0, R, n, c) = Bu * E;
  B.topRightCorner(n, nu) = Bu;
  B.bottomRightCorner(c, nu) = bW * E.transpose();
  // P's output rows, with the new z_d rows inserted after P's R channels.
  Matrix C = Matrix::Zero(no + c, n + c), D = Matrix::Zero(no + c, R + c + nu);
  C.topLeftCorner(R, n) = model.P.C().topRows(R);
  C.bottomLeftCorner(ny, n) = model.P.C().bottomRows(ny);
  C.block(R, n, c, c) = cW * Matrix::Identity(c, c);
  Matrix Dold(no, R + c + nu);
  Dold << model.P.D().leftCols(R), Du * E, Du;
  D.topRows(R) = Dold.topRows(R);
  D.bottomRows(ny) = Dold.bottomRows(ny);
  D.block(R, R + c, c, nu) = dW * E.transpose();

  UncertainModel out = model;
  out.P = with_channel_names(StateSpace(A, B, C, D, model.P.Ts()), model.P, delay.name, R, c);
  out.delays.push_back(std::move(delay));
  return out;
}

}  // namespace quell
