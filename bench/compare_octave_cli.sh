#!/usr/bin/env bash
# End to end through the CLI against GNU Octave's compute time alone: each quell command is timed
# as a whole process (start, reading the files, computing, writing the results), each Octave
# operation inside one running Octave on data already in memory. Ratio = Octave time / quell
# time (> 1: quell is faster). Same model files on both sides, made by Octave, seeded.
#   sim      lsim of a 60-state, 3-input, 2-output modal model over 10⁶ samples, dt 1e-4, foh
#            (Octave's lsim holds the input first-order); quell: CSV in, CSV out
#   sim-npy  the same with .npy in and out
#   bode     200-state general (dense: the modal model under a random orthogonal similarity) and
#            200-state modal model at 1000 frequencies 1 … 1e5 rad/s (Octave: freqresp, as its
#            bode fails on 200 states); quell writes the Bode CSV
#   hinf     H∞ norm of a 200-state modal model (100 modes, ω log-uniform in 5 … 5000 rad/s,
#            ζ = 5e-5, 3 inputs, 1 output): Octave's norm at its default tol 0.01, on the first
#            seed where it does not fail (the notes list its failures, also at tol 1e-10),
#            quell at its default 1e-10
#   reduce   an 800-state model built the same way, reduced to 10 states by matched DC with the
#            Hankel singular values and the H∞ norm of the error (Octave: hsvd + spamodred + norm
#            of the difference at its default tol; the first seed where Octave gets through; where
#            it fails on all, reduce-no-norm is Octave's hsvd + spamodred alone against quell's
#            whole reduce, H∞ error included)
# Prints one line per operation: name, Octave s, quell s, ratio; Octave's failures as text.
# Usage: bench/compare_octave_cli.sh [BUILD_DIR]   (not part of `make test`; a few minutes)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/release}" && pwd)"
"$root/scripts/install-deps.sh" octave octave-control hyperfine jq
cmake --build "$build" --target quell >/dev/null
quell="$build/apps/quell/quell"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

cat > "$work/compare.m" <<'OCTAVE'
pkg load control
source("octave_common.m");
rand("seed", 1); randn("seed", 1);
sim_sys = mild_model(30, 3, 2);
bode_modal = modal_model(logspace(log10(50), log10(5e4), 100), 5e-5 * ones(1, 100), 1, 1);
[Q, ~] = qr(randn(200));
bode_general = ss(Q' * bode_modal.a * Q, Q' * bode_modal.b, bode_modal.c * Q, bode_modal.d);
save_model("sim.mat", sim_sys); save_model("bode_modal.mat", bode_modal);
save_model("bode_general.mat", bode_general);
N = 1e6; dt = 1e-4; t = (0:N-1)' * dt;
u = [sin(2*pi*1*t), sin(2*pi*2*t), sin(2*pi*3*t)];
w = logspace(0, 5, 1000);
printf("{\"op\": \"sim\", \"seconds\": %.6g}\n", median_time(@() lsim(sim_sys, u, t), 3));
printf("{\"op\": \"bode-general\", \"seconds\": %.6g}\n", median_time(@() freqresp(bode_general, w), 3));
printf("{\"op\": \"bode-modal\", \"seconds\": %.6g}\n", median_time(@() freqresp(bode_modal, w), 3));
% The H-infinity model: the first seed whose model Octave's norm gets through at its default
% tol 0.01 (it fails on some, at 1e-10 on more: the notes say which).
for seed = 1:20
  rand("seed", 100 + seed); randn("seed", 100 + seed);
  hinf_sys = modal_model(log_uniform(100, 5, 5000), 5e-5 * ones(1, 100), 3, 1);
  try
    norm(hinf_sys, inf, 1e-10);
    printf("note: Octave norm(hinf, inf, 1e-10) succeeded (seed %d)\n", 100 + seed);
  catch e
    printf("note: Octave norm(hinf, inf, 1e-10) fails (seed %d): %s\n", 100 + seed, strtrim(e.message));
  end
  try
    t_hinf = median_time(@() norm(hinf_sys, inf), 3);
    save_model("hinf.mat", hinf_sys);
    printf("{\"op\": \"hinf\", \"seconds\": %.6g}\n", t_hinf);
    printf("note: Octave norm(hinf, inf) at its default tol: %.10g (seed %d)\n", norm(hinf_sys, inf), 100 + seed);
    break;
  catch e
    printf("note: Octave norm(hinf, inf) at its default tol fails (seed %d): %s\n", 100 + seed, strtrim(e.message));
  end
end
function n = reduce_and_measure(sys)
  h = hsvd(sys);
  r = spamodred(sys, 10);
  n = norm(sys - r, inf);
end
% The 800-state model: the first seed on which Octave's reduction gets through (its norm of the
% error system fails on some at the default tol).
for seed = 1:5
  rand("seed", 200 + seed); randn("seed", 200 + seed);
  big_sys = modal_model(log_uniform(400, 5, 5000), 5e-5 * ones(1, 400), 3, 1);
  save_model("big.mat", big_sys);
  try
    t_reduce = median_time(@() reduce_and_measure(big_sys), 1);
    printf("{\"op\": \"reduce\", \"seconds\": %.6g}\n", t_reduce);
    printf("note: Octave's H-infinity error of the 800-state reduction: %.6g (seed %d)\n", reduce_and_measure(big_sys), 200 + seed);
    break;
  catch e
    printf("note: Octave's reduction of the 800-state model fails (seed %d): %s\n", 200 + seed, strtrim(e.message));
  end
end
% What Octave gets through on the last of them, without the H-infinity error: a lower bound of
% its reduction time (quell's reduce always includes that error).
printf("{\"op\": \"reduce-no-norm\", \"seconds\": %.6g}\n", median_time(@() {hsvd(big_sys), spamodred(big_sys, 10)}, 3));
OCTAVE

cp "$root/bench/octave_common.m" "$work/"
cd "$work"
echo "compare_octave_cli: Octave (a few minutes: its lsim loops in m-code)" >&2
octave_out="$(octave --no-gui --norc -q compare.m 2>&1 | grep -E '^\{|^note:')"

# The input time series: t, then sin(2π·f·t) for f = 1, 2, 3 Hz, as CSV and .npy (by quell).
awk 'BEGIN { pi = atan2(0, -1); print "t,u1,u2,u3";
  for (k = 0; k < 1000000; k++) { t = k * 1e-4;
    printf "%.17g,%.17g,%.17g,%.17g\n", t, sin(2*pi*t), sin(4*pi*t), sin(6*pi*t) } }' > u.csv
have_npy=0
# The identity filter (b = 1) rewrites the series in the format of the output's extension.
if "$quell" filter u.csv --b 1 -o u.npy >/dev/null 2>&1; then have_npy=1; fi

# Median wall time of REPEATS runs of a command (after one warm-up run), in seconds, by hyperfine
# without a shell (-N): the time of the process alone, where timing it between two `date` calls
# added the start of the second `date` (~1 ms) to every run; "failed" when a run fails.
median_wall() {
  local repeats="$1"; shift
  if ! hyperfine -N --warmup 1 --runs "$repeats" --export-json "$work/timing.json" \
      -- "$*" >/dev/null 2>"$work/stderr"; then echo failed; return; fi
  jq -r '.results[0].median' "$work/timing.json"
}

echo "compare_octave_cli: quell" >&2
declare -A quell_s
quell_s[sim]="$(median_wall 7 "$quell" sim sim.mat --input u.csv --method foh -o y.csv)"
if [ "$have_npy" = 1 ]; then
  quell_s[sim-npy]="$(median_wall 7 "$quell" sim sim.mat --input u.npy --method foh -o y.npy)"
fi
quell_s[bode-general]="$(median_wall 11 "$quell" bode bode_general.mat --wmin 1 --wmax 1e5 --points 1000 -o b.csv)"
quell_s[bode-modal]="$(median_wall 11 "$quell" bode bode_modal.mat --wmin 1 --wmax 1e5 --points 1000 -o b.csv)"
quell_s[hinf]="$(median_wall 31 "$quell" norm hinf.mat --hinf)"
# At Octave's own default tolerance (1 %) as well: quell's default certifies 1e-9.
quell_s[hinf-tol0.01]="$(median_wall 31 "$quell" norm hinf.mat --hinf --tol 0.01)"
quell_s[reduce]="$(median_wall 7 "$quell" reduce big.mat --order 10 --method matchdc --rigid 0 -o r.mat --json)"
quell_s[reduce-no-norm]="${quell_s[reduce]}"
quell_s[start]="$(median_wall 31 "$quell" --version)"

echo "$octave_out" | grep '^note:' || true
echo "quell hinf: $("$quell" norm hinf.mat --hinf 2>&1 | head -1)"
echo "quell reduce: $("$quell" reduce big.mat --order 10 --method matchdc --rigid 0 --json 2>&1 | tr -d '\n' | cut -c1-200)"
printf "%-13s %12s %12s %8s\n" operation octave_s quell_s ratio
octave_seconds() {
  grep -F "\"op\": \"$1\"" <<<"$octave_out" | sed -E 's/.*"seconds": ([^}]*)}.*/\1/' || true
}
for op in sim sim-npy bode-general bode-modal hinf hinf-tol0.01 reduce reduce-no-norm; do
  q="${quell_s[$op]:-}"
  o="$(octave_seconds "$(sed -E 's/-(npy|tol0\.01)$//' <<<"$op")")"
  if [ -z "$q" ] || [ "$q" = failed ] || [ -z "$o" ]; then
    printf "%-13s %12s %12s %8s\n" "$op" "${o:-failed}" "${q:-n/a}" -
    continue
  fi
  awk -v op="$op" -v o="$o" -v q="$q" 'BEGIN { printf "%-13s %12.4g %12.4g %8.1f\n", op, o, q, o / q }'
done
printf "%-13s %12s %12.4g %8s\n" "process-start" - "${quell_s[start]}" -
