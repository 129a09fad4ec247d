#!/usr/bin/env bash
# Side by side: the controllability Gramian, Hankel singular values and reduction to 10 states in
# quell and in GNU Octave's control package (gram; hsvd; spamodred = singular perturbation / matched DC, btamodred = balanced
# truncation; Octave has no balred), on the same model files, in one run: the time ratios
# (Octave / quell; > 1 means quell is faster) and the log-log slope 40 → 800 states of both.
# hsv10 is quell's `hsvd(sys, 10)` (the 10 leading values, O(n²) on a modal model of ≥ 128
# states) against Octave's hsvd, which has no such option and computes all of them.
# Timing models: 20, 100, 400 modes, ζ = 5e-5, ω log-spaced 50 .. 5e4 rad/s (the thesis range),
# 2 inputs on the velocity states, 2 outputs on the positions, seeded, made by Octave.
# Then the hard models on which Octave fails: ω up to 1e6 rad/s, and a rigid mode.
# Usage: bench/compare_octave_reduction.sh [BUILD_DIR]   (not part of `make test`)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/release}" && pwd)"
"$root/scripts/install-deps.sh" octave octave-control
cmake --build "$build" --target compare_octave_reduction quell >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

cat > "$work/compare.m" <<'OCTAVE'
pkg load control
source("octave_common.m");
function sys = modal_model(modes, wmin, wmax)
  randn("seed", 1);
  w = logspace(log10(wmin), log10(wmax), modes);
  A = zeros(2 * modes); B = zeros(2 * modes, 2); C = zeros(2, 2 * modes);
  for i = 1:modes
    k = 2 * i - 1;
    A(k:k+1, k:k+1) = [0 1; -w(i)^2, -2 * 5e-5 * w(i)];
    B(k + 1, :) = randn(1, 2);
    C(:, k) = randn(2, 1);
  end
  sys = ss(A, B, C, zeros(2, 2));
end
for modes = [20 100 400]
  sys = modal_model(modes, 50, 5e4);
  save_model(sprintf("modal%d.mat", 2 * modes), sys);
  t_gram = median_time(@() gram(sys, "c"), 3);
  t_hsvd = median_time(@() hsvd(sys), 3);
  t_spa = median_time(@() spamodred(sys, 10), 3);
  t_bta = median_time(@() btamodred(sys, 10), 3);
  printf("{\"states\": %d, \"gram\": %.6g, \"hsvd\": %.6g, \"spa\": %.6g, \"bta\": %.6g}\n", 2 * modes, t_gram, t_hsvd, t_spa, t_bta);
end
% The hard cases: report what Octave says, and how far its Gramian is from the closed form
% Wc(2k-1, 2k-1) = |b_k|^2 / (4 zeta w_k^3) of mode k (exact up to O(zeta) coupling terms).
hard = modal_model(100, 1, 1e6);
save_model("hard200.mat", hard);
w = logspace(0, 6, 100);
expected = sum(hard.b(2:2:end, :).^2, 2)' ./ (4 * 5e-5 * w.^3);
try
  Wc = gram(hard, "c");
  printf("hard: Octave gram of 200 states, w up to 1e6 rad/s: max relative error of diag(Wc) %.3g\n",
         max(abs(diag(Wc)(1:2:end)' ./ expected - 1)));
catch e
  printf("hard: Octave gram of 200 states, w up to 1e6 rad/s fails: %s\n", strtrim(e.message));
end
try
  h = hsvd(hard); printf("hard: Octave hsvd of the same model: sigma1 = %.6g\n", h(1));
catch e
  printf("hard: Octave hsvd of the same model fails: %s\n", strtrim(e.message));
end
rigid = modal_model(20, 50, 5e4);
a = rigid.a; a(2, 1) = 0; a(2, 2) = 0;
rigid = ss(a, rigid.b, rigid.c, rigid.d);
try
  h = hsvd(rigid); printf("hard: Octave hsvd of 40 states with a rigid mode returns %d values\n", numel(h));
catch e
  printf("hard: Octave hsvd of a 40-state model with one rigid mode fails: %s\n", strtrim(e.message));
end
OCTAVE

cp "$root/bench/octave_common.m" "$work/"
cd "$work"
echo "compare_octave_reduction: Octave" >&2
octave_out="$(octave --no-gui --norc -q compare.m 2>&1 | grep -E '^\{|^hard:')"
echo "compare_octave_reduction: quell" >&2
quell_out="$("$build/bench/compare_octave_reduction" modal40.mat modal200.mat modal800.mat)"
echo "$octave_out" | grep '^hard:'
echo "hard: quell hsv of the same 200-state model: sigma1 = $("$build/apps/quell/quell" hsv hard200.mat --rigid 0 2>/dev/null | head -1)"
field() { sed -E "s/.*\"$2\": ([^,}]*).*/\1/" <<<"$1"; }
printf "%-7s %-6s %12s %12s %10s\n" states op octave_s quell_s ratio
for n in 40 200 800; do
  o="$(grep "\"states\": $n," <<<"$octave_out")"
  q="$(grep "\"states\": $n," <<<"$quell_out")"
  for op in gram hsvd hsv10 spa bta; do
    oop="${op/hsv10/hsvd}"
    awk -v n="$n" -v op="$op" -v o="$(field "$o" "$oop")" -v q="$(field "$q" "$op")" \
      'BEGIN { printf "%-7s %-6s %12.4g %12.4g %10.1f\n", n, op, o, q, o / q }'
  done
done
echo "scaling exponent (log-log slope 40 -> 800 states):"
for op in gram hsvd hsv10 spa bta; do
  o40="$(field "$(grep '"states": 40,' <<<"$octave_out")" "${op/hsv10/hsvd}")"
  o800="$(field "$(grep '"states": 800,' <<<"$octave_out")" "${op/hsv10/hsvd}")"
  q40="$(field "$(grep '"states": 40,' <<<"$quell_out")" "$op")"
  q800="$(field "$(grep '"states": 800,' <<<"$quell_out")" "$op")"
  awk -v op="$op" -v o40="$o40" -v o800="$o800" -v q40="$q40" -v q800="$q800" \
    'BEGIN { printf "%-5s octave %.2f  quell %.2f\n", op, log(o800 / o40) / log(20), log(q800 / q40) / log(20) }'
done
