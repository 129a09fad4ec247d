#!/usr/bin/env bash
# The vibration study of thesis chapter 2 (section 2.2, Figs. 2.5-2.8, Table 2.3) on quell's own
# fixed-base structures, through quell's CLI: the cantilever (examples/cantilever/structure.yaml)
# and the 2L2JM with locked joints (two_link_locked.yaml), each under base motion in uy:
#   - harmonic base motion, 0.1-100 Hz (the transmissibility is independent of the 1 cm amplitude);
#   - random base motion: uniform white noise in [-1, 1] cm (Appendix F) twice — as the thesis ran
#     it (100 Hz samples, 10 s, MATLAB pwelch defaults; here simulated at 200 Hz like its FEA) and
#     well resolved (1000 Hz, 200 s, Hann, 10 s segments) — and an ISO 8608 class C road at
#     10 m/s (1000 Hz, 200 s);
# then a peaks table like Table 2.3 (peaks.md), plot-ready CSVs and SVG figures (gnuplot).
# Usage: QUELL=path/to/quell examples/chapter2/chapter2_study.sh OUTDIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="${1:?usage: chapter2_study.sh OUTDIR}"
quell="${QUELL:-quell}"
"$here/../../scripts/install-deps.sh" gnuplot-nox jq
mkdir -p "$out"

# The excitations (base displacement, m), shared by both structures.
"$quell" excite uniform --fs 100 --duration 10 --amplitude 0.01 --name base -o "$out/uniform_thesis_100hz.csv"
# Appendix F's 100 Hz series on the FEA's 200 Hz grid, linear between its samples (the midpoints
# added), as a transient FEA ramps an enforced displacement.
awk -F, 'NR == 1 { print; next } NR > 2 { printf "%.17g,%.17g\n", (t + $1) / 2, (b + $2) / 2 }
         { t = $1; b = $2; print }' "$out/uniform_thesis_100hz.csv" > "$out/uniform_thesis.csv"
"$quell" excite uniform --fs 1000 --duration 200 --amplitude 0.01 --name base -o "$out/uniform.csv"
"$quell" excite iso8608 --class C --speed 10 --fs 1000 --duration 200 --name base \
  -o "$out/iso8608_C.csv" --json > "$out/iso8608_C.json"

# study NAME STRUCTURE
study() {
  local name="$1" structure="$2" dir="$out/$1"
  mkdir -p "$dir"
  printf 'chapter2: %s\n' "$name" >&2
  "$quell" ss "$structure" --modes 20 --inputs 'ab=base(uy)' --outputs tip:uy \
    -o "$dir/plant.mat" --json > "$dir/plant.json"
  local t=("$quell" transmissibility "$dir/plant.mat" --base-input ab --output tip:uy)
  "${t[@]}" --harmonic --fmin 0.1 --fmax 100 --points 2000 -o "$dir/harmonic.csv" \
    --json > "$dir/harmonic.json"
  "${t[@]}" --random "$out/uniform_thesis.csv" --fmin 0.1 --fmax 100 --min-prominence 6 \
    -o "$dir/random_thesis.csv" --response "$dir/response_thesis.csv" --json > "$dir/random_thesis.json"
  "${t[@]}" --random "$out/uniform.csv" --window hann --nperseg 10000 --fmin 0.1 --fmax 100 \
    --min-prominence 10 -o "$dir/random.csv" --json > "$dir/random.json"
  "${t[@]}" --random "$out/iso8608_C.csv" --window hann --nperseg 10000 --fmin 0.2 --fmax 28 \
    --min-prominence 10 -o "$dir/iso8608.csv" --json > "$dir/iso8608.json"
  gnuplot <<GNUPLOT
set terminal svg size 900,600 dynamic background rgb "white"
set output "$dir/transmissibility.svg"
set datafile separator ","
set title "$name: displacement transmissibility, tip uy / base uy" noenhanced
set logscale x; set xrange [0.1:100]; set grid
set xlabel "frequency [Hz]"; set ylabel "transmissibility [dB]"; set key top left
plot "$dir/harmonic.csv" every ::1 using 1:3 with lines lw 2 lc rgb "black" title "harmonic", \
     "$dir/random.csv" every ::1 using 1:3 with lines lw 1 lc rgb "#d62728" title "random, uniform 1000 Hz, eq. 2-7", \
     "$dir/random_thesis.csv" every ::1 using 1:3 with lines lw 1 lc rgb "#1f77b4" title "random as Appendix F (10 s), eq. 2-7", \
     "$dir/iso8608.csv" every ::1 using 1:5 with lines lw 1 lc rgb "#2ca02c" title "ISO 8608 class C at 10 m/s, H1"
GNUPLOT
  gnuplot <<GNUPLOT
set terminal svg size 900,400 dynamic background rgb "white"
set output "$dir/response_thesis.svg"
set datafile separator ","
set title "$name: base and tip displacement under Appendix F's random base motion (cf. Fig. 2.7)" noenhanced
set xlabel "t [s]"; set ylabel "displacement [m]"; set grid
plot "$dir/response_thesis.csv" every ::1 using 1:3 with lines lw 1 lc rgb "#1f77b4" title "tip", \
     "" every ::1 using 1:2 with lines lw 1.5 lc rgb "#d62728" title "base"
GNUPLOT
}

study cantilever "$here/../cantilever/structure.yaml"
study two_link_locked "$here/two_link_locked.yaml"

# peaks.md: harmonic and random peaks side by side (random: the largest peak within ±5 % of each
# harmonic one), as thesis Table 2.3.
{
  echo "| structure | peak | harmonic Hz | harmonic dB | random (uniform, 1000 Hz) Hz | dB | random (Appendix F) Hz | dB |"
  echo "|---|---|---|---|---|---|---|---|"
  for name in cantilever two_link_locked; do
    jq -r --arg name "$name" \
      --slurpfile r "$out/$name/random.json" --slurpfile rt "$out/$name/random_thesis.json" '
      def near($f; $list): [$list[] | select(.f_hz > 0.95 * $f and .f_hz < 1.05 * $f)]
        | max_by(.db) // {f_hz: null, db: null};
      def fmt($x): if $x == null then "–" else ($x * 100 | round / 100 | tostring) end;
      .peaks | to_entries[] | .key as $k | .value as $h
      | near($h.f_hz; $r[0].peaks) as $a | near($h.f_hz; $rt[0].peaks) as $b
      | "| \($name) | H\($k + 1) | \(fmt($h.f_hz)) | \(fmt($h.db)) | \(fmt($a.f_hz)) | \(fmt($a.db)) | \(fmt($b.f_hz)) | \(fmt($b.db)) |"' \
      "$out/$name/harmonic.json"
  done
} > "$out/peaks.md"
cat "$out/peaks.md"
