// Generalized plant for mixed-sensitivity H∞ design (MATLAB augw / mixsyn; Skogestad &
// Postlethwaite, "Multivariable Feedback Control", 2nd ed., §3.8 and §9.3), in two forms:
//
// Tracking form (MATLAB augw; G has no disturbance inputs): w = r (ny), u = all inputs of G,
//   e = r − y,   z = [Ws e; Wu u; Wt y],   measured: e.
//   With u = K e, Fl(P, K) = [Ws S; Wu K S; Wt T] (S = (I + G K)⁻¹, T = I − S).
// Disturbance form (G has an input group "disturbance", or AugwOptions names the disturbance
//   inputs): w = d (those inputs), u = the other inputs of G (in G's order),
//   y = G [d; u],   z = [Ws y; Wu u; Wt y],   measured: +y (no sign flip).
//   With u = K y (MATLAB's lft sign: a stabilizing K is usually negative, K = −K₋ in the
//   negative-feedback convention), Fl(P, K) = [Ws; Wu K; Wt] (I − Gu K)⁻¹ Gd.
//
//   const StateSpace P = augw(G, makeweight(100, 10, 0.5), weight_gain(1e-3, 2), std::nullopt);
//   const HinfResult r = hinfsyn(P, /*nmeas=*/G.ny(), /*ncon=*/2);
//
// P has inputs [w; u] and outputs [z; measured] (MATLAB's order, ready for hinfsyn with
// nmeas = ny(G) and ncon = nu of the controls), states [x_G; x_Ws; x_Wu; x_Wt].
#pragma once

#include <optional>
#include <vector>

#include "quell/lti/state_space.hpp"

namespace quell {

// A block-diagonal weight from SISO weights, one per channel (MATLAB append(W1, W2, ...)).
// Throws InvalidArgument if the list is empty, a weight is not SISO, or sample times differ.
StateSpace diagonal_weight(const std::vector<StateSpace>& siso_weights);

struct AugwOptions {
  // Disturbance inputs of G (0-based). Empty: G's input group "disturbance" if it has one,
  // otherwise none (tracking form).
  std::vector<Eigen::Index> disturbance_inputs;
  // > 0: w gains one sensor-noise input per output of G ("n_<output>", appended after the other
  // w), and the measured signal becomes e − sensor_noise·n (tracking) or y + sensor_noise·n
  // (disturbance). The disturbance form has D21 = D_yd, usually 0 for a mechanical plant, and
  // hinfsyn needs D21 of full row rank: a small sensor noise makes the problem regular.
  double sensor_noise = 0.0;
};

// Each weight is optional (std::nullopt = MATLAB's []: no such z); at least one of Ws, Wu, Wt
// must be given. A weight on a signal with k channels is either MIMO with k inputs (any number
// of outputs), or SISO, which is used on each channel (k copies on the diagonal). Ws weighs e
// (tracking) or y (disturbance), Wu the control inputs, Wt y. Weights must be proper (they are
// StateSpace) and have G's sample time (a static gain fits any).
// Names: w = G's disturbance input names (disturbance form) or "r_<output>" (tracking), then the
// noise inputs "n_<output>" if any, u = G's
// control input names, z = "zs1.."/"zu1.."/"zt1..", measured = G's output names (disturbance) or
// "e_<output>" (tracking); input groups "disturbance" or "reference" and "control". States keep
// G's names, weight states are "Ws_x1".. "Wu_x1".. "Wt_x1.." (the default x1.. if that repeats).
// Throws InvalidArgument naming the weight and the expected and found sizes, a disturbance
// index out of range or repeated, or no control input left.
StateSpace augw(const StateSpace& G, const std::optional<StateSpace>& Ws,
                const std::optional<StateSpace>& Wu, const std::optional<StateSpace>& Wt,
                const AugwOptions& options = {});

}  // namespace quell
