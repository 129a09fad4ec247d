#!/usr/bin/env bash
# Side by side with GNU Octave's control package (issue 22): subspace identification by N4SID and
# MOESP, both on SLICOT IB01AD/IB01BD (Van Overschee & De Moor 1994; Verhaegen & Dewilde 1992),
# on the same record. The record (made by Octave, seeded): 5 sampled modes (10 states; 8, 14,
# .., 32 Hz, ζ = 0.01) at Ts = 0.002 s, 2 white-noise inputs, 3 outputs, 1e5 samples, output
# noise 1e-3 of each output's RMS (noise-free, Octave's n4sid fails in its Kalman gain, IB01BD info 7);
# order 10 with 20 block rows on both sides. quell is timed as a whole CLI process (`quell ident
# data.csv ... -o m.json`: start, reading the 6 × 1e5 CSV, identifying, writing the model),
# Octave inside one running Octave on data in memory (median of 3; its n4sid/moesp also compute
# the Kalman gain and the initial state, IB01CD, which quell ident does not). The poles: the
# largest distance between Octave's and quell's (matched nearest first) and each side's largest
# distance to the true poles.
# Octave's moesp stops in IB01BD (XERBLA: parameter 30, its workspace) on this record: its line
# then shows "failed" and quell's alone.
# ERA has no counterpart in Octave's control package: the same system's exact impulse response
# (401 Markov parameters h_k = C A^{k-1} B, k >= 1, h_0 = 0; 200 block rows, a 600 × 400 Hankel
# matrix) is realized by `quell era impulse.csv --inputs 2 --order 10 -o era.json` (a whole CLI
# process) and, in Octave, by Juang & Pappa's formulas written out on its svd (median of 3), at
# order 10. Vector fitting is not compared: invfreqs is in Octave's signal package, not installed.
# Prints one line per method: name, Octave s, quell s, ratio (Octave / quell, > 1: quell
# faster), |quell − Octave|, |Octave − true|, |quell − true| (era: Octave's is its SVD).
# Then the record Octave's own documentation uses: the first test of the control package's
# moen4.m (SLICOT's IB01BD example: 1 input, 1 output, order 4, 15 block rows), read from the
# installed package at run time (not copied into quell), with the result that test publishes
# (its Ae to 4 decimals: "true" is eig(Ae) there, so distances below ~1e-4 are agreement); Octave's
# n4sid, moesp and moen4 against quell's n4sid and moesp on it.
# Usage: bench/compare_octave_ident.sh [BUILD_DIR]   (not part of `make test`; ~1 minute)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/release}" && pwd)"
command -v octave >/dev/null || "$root/scripts/install-deps.sh" octave octave-control
quell="$build/apps/quell/quell"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$root/bench/octave_common.m" "$work/"
cd "$work"

cat > make_record.m <<'OCTAVE'
pkg load control
source("octave_common.m");
randn("seed", 22);
Ts = 0.002; modes = 5; A = zeros(2 * modes);
for k = 1:modes
  w = 2 * pi * (8 + 6 * (k - 1)); zeta = 0.01;
  r = exp(-zeta * w * Ts); phi = w * sqrt(1 - zeta^2) * Ts;
  A(2*k-1:2*k, 2*k-1:2*k) = r * [cos(phi), sin(phi); -sin(phi), cos(phi)];
end
sys = ss(A, randn(10, 2), randn(3, 10), zeros(3, 2), Ts);
N = 1e5; t = (0:N-1)' * Ts; u = randn(N, 2);
y = lsim(sys, u, t);
y = y + 1e-3 * std(y) .* randn(N, 3);  % noise-free, Octave's Kalman gain (IB01BD) fails
f = fopen("data.csv", "w"); fprintf(f, "t,u1,u2,y1,y2,y3\n");
fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", [t, u, y]'); fclose(f);
save("-mat7-binary", "record.mat", "u", "y", "Ts", "A");
% The impulse response: row k + 1 is h_k (the 3 outputs for input 1, then for input 2).
M = 401; h = zeros(M, 6); AkB = sys.b;
for k = 2:M
  h(k, :) = reshape(sys.c * AkB, 1, 6); AkB = sys.a * AkB;
end
f = fopen("impulse.csv", "w"); fprintf(f, "t,y1_u1,y2_u1,y3_u1,y1_u2,y2_u2,y3_u2\n");
fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", [(0:M-1)' * Ts, h]'); fclose(f);
save("-mat7-binary", "impulse.mat", "h");
OCTAVE

cat > identify.m <<'OCTAVE'
pkg load control
source("octave_common.m");
load record.mat
dat = iddata(y, u, Ts);
truth = eig(A);
for method = {"n4sid", "moesp"}
  f = str2func(method{1});
  try
    t = median_time(@() f(dat, 10, "s", 20), 3);
    identified = f(dat, 10, "s", 20);
    p = eig(identified.a);
    printf("%s %.6g", method{1}, t); printf(" %.17g %.17g", [real(p), imag(p)]'); printf("\n");
  catch failure
    fprintf(stderr, "octave %s failed: %s\n", method{1}, failure.message);
  end
end
printf("true"); printf(" %.17g %.17g", [real(truth), imag(truth)]'); printf("\n");
OCTAVE

cat > realize.m <<'OCTAVE'
source("octave_common.m");
load impulse.mat
% Juang & Pappa 1985: H0 = [h_{i+j+1}], H1 = [h_{i+j+2}] (r block rows, s block columns), H0 =
% U S V' (economy size, as quell's), A = S^-1/2 U' H1 V S^-1/2 at order n (B and C do not change
% the poles).
function A = era_svd(h, r, n)
  M = rows(h); s = M - 1 - r; H0 = zeros(3 * r, 2 * s); H1 = H0;
  for i = 1:r  % block row i: [h_i, ..., h_{i+s-1}] (row i + 1 of h is h_i)
    H0(3*i-2:3*i, :) = reshape(h(i + 1:i + s, :)', 3, 2 * s);
    H1(3*i-2:3*i, :) = reshape(h(i + 2:i + s + 1, :)', 3, 2 * s);
  end
  [U, S, V] = svd(H0, "econ");
  root = sqrt(diag(S)(1:n));
  A = diag(1 ./ root) * U(:, 1:n)' * H1 * V(:, 1:n) * diag(1 ./ root);
end
t = median_time(@() era_svd(h, 200, 10), 3);
p = eig(era_svd(h, 200, 10));
printf("era %.6g", t); printf(" %.17g %.17g", [real(p), imag(p)]'); printf("\n");
OCTAVE

octave --no-gui --quiet make_record.m
octave --no-gui --quiet identify.m > octave.txt
octave --no-gui --quiet realize.m >> octave.txt
for method in n4sid moesp; do
  start=$(date +%s.%N)
  "$quell" ident data.csv --inputs u1,u2 --outputs y1,y2,y3 --order 10 --block-rows 20 \
    --method "$method" -o "$method.json" >/dev/null
  end=$(date +%s.%N)
  echo "$method $(echo "$end - $start" | bc -l) $("$quell" poles "$method.json" --json)" >> quell.txt
done
start=$(date +%s.%N)
"$quell" era impulse.csv --inputs 2 --order 10 -o era.json >/dev/null
end=$(date +%s.%N)
echo "era $(echo "$end - $start" | bc -l) $("$quell" poles era.json --json)" >> quell.txt

python3 - <<'PYTHON'
import json
octave = {line.split()[0]: line.split()[1:] for line in open("octave.txt")}
def poles(numbers):
    values = [float(x) for x in numbers]
    return [complex(values[i], values[i + 1]) for i in range(0, len(values), 2)]
def distance(a, b):  # the largest distance of a pole of a to its nearest unmatched pole of b
    b = list(b); worst = 0.0
    for p in a:
        q = min(b, key=lambda q: abs(p - q)); b.remove(q); worst = max(worst, abs(p - q))
    return worst
truth = poles(octave["true"])
print(f"{'method':8} {'octave s':>9} {'quell s':>9} {'ratio':>7} {'|q-o|':>9} {'|o-true|':>9} {'|q-true|':>9}")
for line in open("quell.txt"):
    method, seconds, rest = line.split(" ", 2)
    q = [complex(re, im) for re, im in json.loads(rest)["poles"]]
    if method not in octave:
        print(f"{method:8} {'failed':>9} {float(seconds):9.4f} {'':>7} {'':>9} {'':>9} "
              f"{distance(q, truth):9.2e}")
        continue
    o_seconds, o = float(octave[method][0]), poles(octave[method][1:])
    print(f"{method:8} {o_seconds:9.4f} {float(seconds):9.4f} {o_seconds / float(seconds):7.2f} "
          f"{distance(q, o):9.2e} {distance(o, truth):9.2e} {distance(q, truth):9.2e}")
PYTHON

# Octave's documented record (moen4.m's first %!shared block up to its first %!assert).
cat > documented.m <<'OCTAVE'
pkg load control
source("octave_common.m");
text = fileread(file_in_loadpath("moen4.m"));
lines = strsplit(text, "\n");
first = find(strncmp(lines, "%!shared", 8), 1);
last = first + find(strncmp(lines(first + 1:end), "%!assert", 8), 1) - 1;
body = regexprep(lines(first + 1:last), "^%!", "");
eval(strjoin(body(!strncmp(body, " [SYS", 5)), "\n"));  % Y, U, DAT, Ae ... (not moen4's call)
N = rows(Y);
f = fopen("documented.csv", "w"); fprintf(f, "t,u1,y1\n");
fprintf(f, "%d,%.17g,%.17g\n", [(0:N-1)', U, Y]'); fclose(f);
for method = {"n4sid", "moesp", "moen4"}
  g = str2func(method{1});
  call = @() g(DAT, 4, "s", 15, "rcond", 0.0, "tol", -1.0, "confirm", false);
  try
    t = median_time(call, 3); identified = call(); p = eig(identified.a);
    printf("%s %.6g", method{1}, t); printf(" %.17g %.17g", [real(p), imag(p)]'); printf("\n");
  catch failure
    fprintf(stderr, "octave %s failed on the documented record: %s\n", method{1}, failure.message);
  end
end
p = eig(Ae); printf("true"); printf(" %.17g %.17g", [real(p), imag(p)]'); printf("\n");
OCTAVE
octave --no-gui --quiet documented.m > documented_octave.txt
rm -f documented_quell.txt
for method in n4sid moesp; do
  start=$(date +%s.%N)
  "$quell" ident documented.csv --inputs u1 --outputs y1 --order 4 --block-rows 15 \
    --method "$method" -o "documented_$method.json" >/dev/null
  end=$(date +%s.%N)
  echo "$method $(echo "$end - $start" | bc -l) $("$quell" poles "documented_$method.json" --json)" \
    >> documented_quell.txt
done
python3 - <<'PYTHON'
import json
octave = {line.split()[0]: line.split()[1:] for line in open("documented_octave.txt")}
def poles(numbers):
    values = [float(x) for x in numbers]
    return [complex(values[i], values[i + 1]) for i in range(0, len(values), 2)]
def distance(a, b):
    b = list(b); worst = 0.0
    for p in a:
        q = min(b, key=lambda q: abs(p - q)); b.remove(q); worst = max(worst, abs(p - q))
    return worst
published = poles(octave["true"])
print()
print("Octave's documented record (moen4.m's first test, SLICOT's IB01BD example); 'true' = eig of its")
print("published Ae (4 decimals). moen4 is Octave's alone (MOESP's A, C with N4SID's B, D).")
print(f"{'method':8} {'octave s':>9} {'quell s':>9} {'ratio':>7} {'|q-o|':>9} {'|o-publ|':>9} {'|q-publ|':>9}")
quell = {}
for line in open("documented_quell.txt"):
    method, seconds, rest = line.split(" ", 2)
    quell[method] = (float(seconds), [complex(re, im) for re, im in json.loads(rest)["poles"]])
for method in ("n4sid", "moesp", "moen4"):
    o = (float(octave[method][0]), poles(octave[method][1:])) if method in octave else None
    q = quell.get(method)
    o_s = f"{o[0]:9.4f}" if o else f"{'failed':>9}"
    q_s = f"{q[0]:9.4f}" if q else f"{'—':>9}"
    ratio = f"{o[0] / q[0]:7.2f}" if o and q else f"{'':>7}"
    qo = f"{distance(q[1], o[1]):9.2e}" if o and q else f"{'':>9}"
    op = f"{distance(o[1], published):9.2e}" if o else f"{'':>9}"
    qp = f"{distance(q[1], published):9.2e}" if q else f"{'':>9}"
    print(f"{method:8} {o_s} {q_s} {ratio} {qo} {op} {qp}")
PYTHON
