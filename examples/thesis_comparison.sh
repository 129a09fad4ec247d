#!/usr/bin/env bash
# The model comparisons of thesis sections 3.9-3.11 (Tables 3.4-3.6, Figs. 3.8, 3.11, 3.14)
# through quell's CLI, for the cantilever, the 2L2JM and the 5-DOF arm: the full modal model,
# the BMDC model and the modal "Truncated" model, each simulated with the thesis's kind of
# excitation and compared with the Newmark reference (mode superposition, gamma = 0.005), as a
# normalized-RMS table and a tip-response figure (SVG, gnuplot).
# The excitations are those of tests/integration/test_thesis_comparison.cpp, on a grid 20 times
# finer than the thesis's step so that the reference is converged.
# Usage: QUELL=path/to/quell examples/thesis_comparison.sh OUTDIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="${1:?usage: thesis_comparison.sh OUTDIR}"
quell="${QUELL:-quell}"
"$here/../scripts/install-deps.sh" gnuplot-nox
mkdir -p "$out"
# Relative paths (make demo passes build/release/apps/quell/quell and out/demo/comparison) must
# survive the cd into each system's directory below.
out="$(cd "$out" && pwd)"
if [[ "$quell" == */* ]]; then quell="$(cd "$(dirname "$quell")" && pwd)/$(basename "$quell")"; fi

# excitation NAME COLUMNS EXCITED DT DURATION FORMULA: a CSV with t, one column per input, the
# excited one given by an awk expression in t.
excitation() {
  awk -v cols="$2" -v excited="$3" -v dt="$4" -v T="$5" "BEGIN {
    pi = 3.141592653589793; n = split(cols, c, \",\"); printf \"t\";
    for (j = 1; j <= n; ++j) printf \",%s\", c[j]; printf \"\\n\";
    for (k = 0; k * dt <= T + 1e-12; ++k) { t = k * dt; printf \"%.10g\", t;
      for (j = 1; j <= n; ++j) printf \",%.12g\", (c[j] == excited) ? ($6) : 0; printf \"\\n\" } }" \
    > "$out/$1_u.csv"
}

# compare NAME TABLE INPUTS OUTPUT BMDC_ORDER RIGID TRUNCATED_ORDER
compare() {
  local name="$1" table="$here/$2" inputs="$3" output="$4" dir="$out/$1"
  mkdir -p "$dir"
  printf 'thesis_comparison: %s\n' "$name" >&2
  # shellcheck disable=SC2086
  "$quell" ss "$table" --inputs $inputs --outputs "$output" -o "$dir/full.mat" >/dev/null
  "$quell" reduce "$dir/full.mat" --method matchdc --order "$5" --rigid "$6" -o "$dir/bmdc.mat" \
    --json > "$dir/bmdc.json" 2>/dev/null
  "$quell" reduce "$dir/full.mat" --method modal --order "$7" -o "$dir/truncated.mat" \
    --json > "$dir/truncated.json" 2>/dev/null
  # shellcheck disable=SC2086
  "$quell" transient "$table" --inputs $inputs --outputs "$output" --input "$out/${name}_u.csv" \
    -o "$dir/reference.csv"
  for model in full bmdc truncated; do
    "$quell" sim "$dir/$model.mat" --input "$out/${name}_u.csv" --method foh -o "$dir/$model.csv"
  done
  (cd "$dir" && "$quell" compare reference.csv full.mat bmdc.mat truncated.mat \
    --input "$out/${name}_u.csv") > "$dir/table.txt"
  paste -d, "$dir/reference.csv" "$dir/full.csv" "$dir/bmdc.csv" "$dir/truncated.csv" \
    > "$dir/responses.csv"
  gnuplot <<GNUPLOT
set terminal svg size 900,700 dynamic background rgb "white"
set output "$dir/tip.svg"
set datafile separator ","
set multiplot layout 2,1 title "$name: tip response, Newmark reference vs state-space models" noenhanced
set key top left
set ylabel "tip displacement [m]"
plot "$dir/responses.csv" every ::1 using 1:2 with lines lw 3 lc rgb "#d62728" title "Newmark reference", \
     "" every ::1 using 1:4 with lines lw 1.5 lc rgb "#e377c2" title "full", \
     "" every ::1 using 1:6 with lines lw 1.5 lc rgb "black" title "BMDC", \
     "" every ::1 using 1:8 with lines lw 1.5 lc rgb "#1f77b4" title "Truncated"
set xlabel "t [s]"; set ylabel "model - reference [m]"
plot "$dir/responses.csv" every ::1 using 1:(\$4-\$2) with lines lw 1.5 lc rgb "#e377c2" title "full", \
     "" every ::1 using 1:(\$6-\$2) with lines lw 1.5 lc rgb "black" title "BMDC", \
     "" every ::1 using 1:(\$8-\$2) with lines lw 1.5 lc rgb "#1f77b4" title "Truncated"
unset multiplot
GNUPLOT
  rm "$dir/responses.csv"
}

excitation cantilever u u 2.5e-5 0.5 "6*sin(2*pi*5*t) + 4*sin(2*pi*23*t + 1)"
compare cantilever cantilever/cantilever_modes.csv "u=rot_L6" y=tip_disp 4 auto 4

excitation two_link tau1,d,tau2 d 2.5e-5 0.5 \
  "5*sin(2*pi*7*t) + 3*sin(2*pi*31*t + 0.5) + 2*sin(2*pi*47*t + 2)"
compare two_link two_link/twolink_modes.csv "tau1=hinge_rot d=L6_disp:disturbance tau2=middle_rot" \
  tip=tip_disp 8 auto 8

excitation five_dof d,m2,m3 d 5e-5 0.2 "1500*sin(2*pi*25*t) + 500*sin(2*pi*60*t + 1)"
compare five_dof five_dof/fivedof_modes.csv "d=dof1:disturbance m2=dof6 m3=dof7" tip=dof3 10 1,2,4 10

for name in cantilever two_link five_dof; do
  printf '\n### %s\n\n```\n' "$name"; cat "$out/$name/table.txt"
  # Relative to OUTDIR's parent, where demo.sh writes this table (comparison.md next to OUTDIR).
  printf '```\n\nfigure: %s\n' "$(basename "$out")/$name/tip.svg"
done
