#!/usr/bin/env bash
# Side by side: the linear-quadratic regulator in quell (quell::lqr, with its checks) and in GNU
# Octave's control package (lqr, SLICOT SB02OD underneath) on the same model files, in one run:
# the time ratio (Octave / quell; > 1 means quell is faster) and, where Octave fails, its
# message. Each model is solved once (the 800-state case takes tens of seconds on each side).
# Models: thesis-like unscaled modal models, 20, 100, 400 modes, ζ = 5e-5, ω log-spaced 50 .. 5e4
# rad/s, 1 input on the velocity states, 1 output on the positions, seeded, made by Octave;
# weights Q = 1e6·CᵀC (the tip), R = 1. Then the thesis cantilever (examples/cantilever/
# cantilever.json, 40 states) for several tip weights. For a time ratio where Octave succeeds:
# "mild" models, 20, 100 and 400 modes, ζ = 0.02, ω 50 .. 500 rad/s.
# Usage: bench/compare_octave_lqr.sh [BUILD_DIR]   (not part of `make test`)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/release}" && pwd)"
"$root/scripts/install-deps.sh" octave octave-control
cmake --build "$build" --target compare_octave_lqr >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$root/examples/cantilever/cantilever.json" "$work/"

cat > "$work/compare.m" <<'OCTAVE'
pkg load control
function sys = modal_model(modes, zeta, wmax)
  randn("seed", 1);
  w = logspace(log10(50), log10(wmax), modes);
  A = zeros(2 * modes); B = zeros(2 * modes, 1); C = zeros(1, 2 * modes);
  for i = 1:modes
    k = 2 * i - 1;
    A(k:k+1, k:k+1) = [0 1; -w(i)^2, -2 * zeta * w(i)];
    B(k + 1) = randn();
    C(k) = randn();
  end
  sys = ss(A, B, C, 0);
end
function run_lqr(name, sys, q)
  [A, B, C] = ssdata(sys);
  try
    tic; [K, S, P] = lqr(sys, q * (C' * C), 1); t = toc;
    printf("{\"case\": \"%s\", \"q\": %g, \"seconds\": %.6g, \"max_real\": %.6g}\n", name, q, t, max(real(eig(A - B * K))));
  catch e
    printf("{\"case\": \"%s\", \"q\": %g, \"error\": \"%s\"}\n", name, q, strrep(strtrim(e.message), "\n", " "));
  end
end
function save_and_run(file, sys)
  [A, B, C, D] = ssdata(sys);
  save("-mat7-binary", file, "A", "B", "C", "D");
  run_lqr(file, sys, 1e6);
end
for modes = [20 100 400]
  save_and_run(sprintf("modal%d.mat", 2 * modes), modal_model(modes, 5e-5, 5e4));
end
for modes = [20 100 400]
  save_and_run(sprintf("mild%d.mat", 2 * modes), modal_model(modes, 0.02, 500));
end
m = jsondecode(fileread("cantilever.json"));
cantilever = ss(m.A, m.B, m.C, m.D);
for q = [1 1e3 1e6 1e7]
  run_lqr("cantilever.json", cantilever, q);
end
OCTAVE

cd "$work"
echo "compare_octave_lqr: Octave" >&2
octave_out="$(octave --no-gui --norc -q compare.m 2>&1 | grep -E '^\{')"
echo "compare_octave_lqr: quell" >&2
quell_out="$("$build/bench/compare_octave_lqr" modal40.mat modal200.mat modal800.mat mild40.mat \
  mild200.mat mild800.mat cantilever.json)"
echo "octave:"; echo "$octave_out"
echo "quell:"; echo "$quell_out"
field() { sed -nE "s/.*\"$2\": \"?([^,}\"]*)\"?.*/\1/p" <<<"$1"; }
printf "%-16s %6s %12s %12s %8s\n" case q octave_s quell_s ratio
while read -r line; do
  c="$(field "$line" case)"; q="$(field "$line" q)"
  qs="$(field "$line" seconds)"
  o="$(grep "\"case\": \"$c\", \"q\": $q," <<<"$octave_out" || true)"
  if grep -q '"error"' <<<"$o"; then
    printf "%-16s %6s %12s %12.4g %8s  octave: %s\n" "$c" "$q" failed "$qs" - "$(field "$o" error)"
  else
    os="$(field "$o" seconds)"
    awk -v c="$c" -v q="$q" -v o="$os" -v s="$qs" \
      'BEGIN { printf "%-16s %6s %12.4g %12.4g %8.2f\n", c, q, o, s, o / s }'
  fi
done <<<"$quell_out"
