#!/usr/bin/env bash
# Side by side: the same operations on the same models in quell and in GNU Octave's control
# package, in one run, and the ratios (Octave time / quell time; > 1 means quell is faster).
#   lsim of a 60-state, 3-input, 2-output modal model over 10⁶ samples (zoh);
#   bode of a 200-state modal model at 1000 frequencies (Octave: freqresp, since its bode fails);
#   the H∞ norm of a 60-state modal model (both at tol 1e-10), and of a 200-state one with
#   ω log-uniform in 5 … 5000 rad/s, ζ = 5e-5 (Octave at its default tol 0.01, quell at 1e-10).
# Models: lightly damped (ζ = 5e-5 ... 0.02) modes log-spaced from 50 to 5e4 rad/s, seeded, made
# by Octave and saved as .mat so both sides read the same file.
# Usage: bench/compare_octave.sh [BUILD_DIR]   (not part of `make test`)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/release}" && pwd)"
"$root/scripts/install-deps.sh" octave octave-control
cmake --build "$build" --target compare_octave >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

cat > "$work/compare.m" <<'OCTAVE'
pkg load control
source("octave_common.m");
rand("seed", 1); randn("seed", 1);
lsim_sys = mild_model(30, 3, 2); bode_sys = mild_model(100, 1, 1); hinf_sys = mild_model(30, 3, 2);
save_model("lsim.mat", lsim_sys); save_model("bode.mat", bode_sys); save_model("hinf.mat", hinf_sys);
% The 200-state model of bench/compare_octave_cli.sh (seed 101: one Octave's norm gets through).
rand("seed", 101); randn("seed", 101);
hinf200_sys = modal_model(log_uniform(100, 5, 5000), 5e-5 * ones(1, 100), 3, 1);
save_model("hinf200.mat", hinf200_sys);
N = 1e6; dt = 1e-4; t = (0:N-1)' * dt;
u = [sin(2*pi*1*t), sin(2*pi*2*t), sin(2*pi*3*t)];
w = logspace(0, 5, 1000);
t_lsim = median_time(@() lsim(lsim_sys, u, t), 1);
% Octave's bode converts the model to a transfer function (tfdata) to look for poles at the
% origin, which overflows for 200 states ("roots: inputs must not contain Inf or NaN"); its
% freqresp evaluates the state-space model directly, so it stands in for bode here.
t_bode = median_time(@() freqresp(bode_sys, w), 3);
% Octave's norm defaults to tol = 0.01 (1% accuracy); quell's norm_hinf to 1e-10: use 1e-10 here.
t_hinf = median_time(@() norm(hinf_sys, inf, 1e-10), 3);
% On the 200-state model at Octave's default tol (0.01): 1e-10 fails on many such models.
t_hinf200 = median_time(@() norm(hinf200_sys, inf), 3);
printf("{\"lsim\": %.6g, \"bode\": %.6g, \"hinf\": %.6g, \"hinf200\": %.6g}\n", t_lsim, t_bode, t_hinf, t_hinf200);
OCTAVE

cp "$root/bench/octave_common.m" "$work/"
cd "$work"
echo "compare_octave: Octave (this takes a while: its lsim loops in m-code)" >&2
octave_json="$(octave --no-gui --norc -q compare.m 2>/dev/null | tail -1)"
echo "compare_octave: quell" >&2
quell_json="$("$build/bench/compare_octave" lsim.mat bode.mat hinf.mat hinf200.mat)"
echo "octave: $octave_json"
echo "quell:  $quell_json"
for op in lsim bode hinf hinf200; do
  o="$(sed -E "s/.*\"$op\": ([^,}]*).*/\1/" <<<"$octave_json")"
  q="$(sed -E "s/.*\"$op\": ([^,}]*).*/\1/" <<<"$quell_json")"
  awk -v op="$op" -v o="$o" -v q="$q" 'BEGIN { printf "%-5s octave/quell = %.1f\n", op, o / q }'
done
