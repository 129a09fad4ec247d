#!/usr/bin/env bash
# The demo of the foundation: the thesis's cantilever (Appendix K, 20 modes, 40 states, input
# moment at L/6, output tip displacement) through quell's CLI: model summary, poles, H-infinity
# and H2 norms, Bode data, impulse response, a zoh discretization, and a short report; then the
# model comparisons of thesis Tables 3.4-3.6 on all three thesis data sets
# (examples/thesis_comparison.sh: BMDC and Truncated models against the Newmark reference).
# Usage: QUELL=path/to/quell examples/cantilever/demo.sh OUTDIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="${1:?usage: demo.sh OUTDIR}"
quell="${QUELL:-quell}"
model="$here/cantilever.json"
mkdir -p "$out"

step() { printf 'demo: %s\n' "$*" >&2; }

step "model summary"
"$quell" info "$model" > "$out/info.txt"
step "poles"
"$quell" poles "$model" --json > "$out/poles.json"
step "H-infinity and H2 norms"
hinf_json="$("$quell" norm "$model" --hinf --json)"
h2_json="$("$quell" norm "$model" --h2 --json)"
step "Bode data, 1 to 1e5 rad/s"
"$quell" bode "$model" --wmin 1 --wmax 1e5 --points 2000 -o "$out/bode.csv"
step "impulse response, 0.5 s at 10 µs"
"$quell" impulse "$model" --tfinal 0.5 --dt 1e-5 -o "$out/impulse.csv"
step "zoh discretization at 10 kHz"
"$quell" c2d "$model" --ts 1e-4 --method zoh -o "$out/cantilever_d.mat"
"$quell" norm "$out/cantilever_d.mat" --hinf --json > "$out/hinf_discrete.json"

{
  echo "# quell demo: thesis cantilever (Appendix K)"
  echo
  echo '```'
  cat "$out/info.txt" | head -6
  echo '```'
  echo
  echo "- H-infinity norm (continuous): \`$hinf_json\`"
  echo "- H2 norm (continuous): \`$h2_json\`"
  echo "- H-infinity norm of the zoh model at Ts = 1e-4 s: \`$(cat "$out/hinf_discrete.json")\`"
  echo "- Bode data: bode.csv ($(($(wc -l < "$out/bode.csv") - 1)) frequencies)"
  echo "- impulse response: impulse.csv ($(($(wc -l < "$out/impulse.csv") - 1)) samples)"
  echo "- discrete model: cantilever_d.mat (load in MATLAB/Octave with \`load cantilever_d.mat\`)"
} > "$out/report.md"
step "model comparisons of thesis Tables 3.4-3.6"
QUELL="$quell" "$here/../thesis_comparison.sh" "$out/comparison" > "$out/comparison.md"
{
  echo
  echo "## Model comparisons (thesis Tables 3.4-3.6)"
  cat "$out/comparison.md"
} >> "$out/report.md"
step "report written to $out/report.md"
cat "$out/report.md"
