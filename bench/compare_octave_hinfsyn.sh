#!/usr/bin/env bash
# Side by side: H-infinity synthesis in quell (quell::hinfsyn: checks, automatic axis shift,
# balancing, SB10FD per γ, verification on the unshifted plant) and in GNU Octave's control
# package (hinfsyn, SLICOT SB10AD-based γ iteration) on the same generalized plants, in one run:
# the time ratio (Octave / quell; > 1 means quell is faster), both γ, and where Octave fails its
# message. Both with a γ tolerance of 1e-3.
# Plants (all written by `quell ss` + `quell augw`, disturbance form, Ws = makeweight(1e3, 10,
# 0.1) on the tip, Wu = 0.01 per torque, sensor noise 1e-3):
#   fivedof   the thesis 5-DOF arm (examples/five_dof, 60 states, ζ = 5e-5) without mode 1: the
#             free-base translation at 0 rad/s, which the joint torques cannot reach (hinfsyn
#             says so; Octave too, as "not stabilizable"), is removed by Octave's
#             ss(A(3:end, 3:end), ...) before augw: 58 + 1 states;
#   fivedof_scaled  the same plant with Octave's prescale (ssbal-like) applied on the Octave side;
#   twolink   the 2L2JM (40 states, a rigid mode at 0 and the 1 rad/s mode): quell designs on
#             A + εI; Octave gets the raw plant;
#   modes     a regular 4-state two-mode plant (ζ = 0.02), and track, the tracking-form S/KS
#             plant of 10/((s + 1)(s + 5)) — where both succeed, γ must agree.
# Usage: bench/compare_octave_hinfsyn.sh [BUILD_DIR]   (not part of `make test`)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/release}" && pwd)"
"$root/scripts/install-deps.sh" octave octave-control
cmake --build "$build" --target quell compare_octave_hinfsyn >/dev/null
quell="$build/apps/quell/quell"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
weights=(--ws 1000,10,0.1 --wu 0.01 --noise 1e-3)

"$quell" ss "$root/examples/five_dof/fivedof_modes.csv" --inputs d=dof1:disturbance m2=dof6 \
  m3=dof7 --outputs tip=dof3 -o G5full.mat 2>/dev/null
"$quell" ss "$root/examples/two_link/twolink_modes.csv" --inputs tau1=hinge_rot \
  d=L6_disp:disturbance tau2=middle_rot --outputs tip=tip_disp -o G2.mat 2>/dev/null
cat > drop_mode1.m <<'OCTAVE'
s = load("G5full.mat");
A = s.A(3:end, 3:end); B = s.B(3:end, :); C = s.C(:, 3:end); D = s.D;
save("-mat7-binary", "G5.mat", "A", "B", "C", "D");
OCTAVE
octave --no-gui --norc -q drop_mode1.m
"$quell" augw G5.mat --disturbance u1 "${weights[@]}" -o fivedof.mat 2>/dev/null
"$quell" augw G2.mat "${weights[@]}" -o twolink.mat 2>/dev/null
cat > small.json <<'JSON'
{"A": [[0, 1, 0, 0], [-4, -0.08, 0, 0], [0, 0, 0, 1], [0, 0, -100, -0.4]],
 "B": [[0, 0, 0], [1, 0.5, -0.2], [0, 0, 0], [0.3, 1, 0.8]], "C": [[1, 0, 0.5, 0]],
 "D": [[0, 0, 0]]}
JSON
"$quell" augw small.json --disturbance u1 --ws 50,3,0.2 --wu 0.05,50,2 --wt 0.1 --noise 0.01 \
  -o modes.mat 2>/dev/null
echo '{"A": [[-6, -5], [1, 0]], "B": [[1], [0]], "C": [[0, 10]], "D": [[0]]}' > g.json
"$quell" augw g.json --ws 100,1,0.5 --wu 0.1 -o track.mat 2>/dev/null

cat > compare.m <<'OCTAVE'
pkg load control
function run_hinfsyn(name, file, nmeas, ncon, scale)
  s = load(file);
  P = ss(s.A, s.B, s.C, s.D);
  if scale
    P = prescale(P);
  end
  try
    tic; [K, N, gamma] = hinfsyn(P, nmeas, ncon, "tolgam", 1e-3); t = toc;
    printf("{\"case\": \"%s\", \"seconds\": %.6g, \"gamma\": %.8g, \"closed_loop_hinf\": %.8g, \"max_real\": %.6g}\n", name, t, gamma, norm(N, inf), max(real(pole(N))));
  catch e
    printf("{\"case\": \"%s\", \"error\": \"%s\"}\n", name, strrep(strtrim(e.message), "\n", " "));
  end
end
run_hinfsyn("fivedof.mat", "fivedof.mat", 1, 2, false);
run_hinfsyn("fivedof_scaled", "fivedof.mat", 1, 2, true);
run_hinfsyn("twolink.mat", "twolink.mat", 1, 2, false);
run_hinfsyn("modes.mat", "modes.mat", 1, 2, false);
run_hinfsyn("track.mat", "track.mat", 1, 1, false);
OCTAVE

echo "compare_octave_hinfsyn: Octave" >&2
octave_out="$(octave --no-gui --norc -q compare.m 2>&1 | grep -E '^\{')"
echo "compare_octave_hinfsyn: quell" >&2
quell_out="$("$build/bench/compare_octave_hinfsyn" fivedof.mat:1:2 twolink.mat:1:2 modes.mat:1:2 \
  track.mat:1:1)"
echo "octave:"; echo "$octave_out"
echo "quell:"; echo "$quell_out"
field() { sed -nE "s/.*\"$2\": \"?([^,}\"]*)\"?.*/\1/p" <<<"$1"; }
printf "%-16s %12s %12s %8s %14s %14s\n" case octave_s quell_s ratio octave_gamma quell_gamma
while read -r o; do
  c="$(field "$o" case)"
  q="$(grep "\"case\": \"${c%_scaled}" <<<"$quell_out" | head -1 || true)"
  [[ "$c" == fivedof_scaled ]] && q="$(grep '"case": "fivedof.mat"' <<<"$quell_out")"
  qs="$(field "$q" seconds)"; qg="$(field "$q" gamma)"
  if grep -q '"error"' <<<"$o"; then
    printf "%-16s %12s %12.4g %8s %14s %14s  octave: %s\n" "$c" failed "$qs" - - "$qg" \
      "$(field "$o" error)"
  else
    awk -v c="$c" -v o="$(field "$o" seconds)" -v s="$qs" -v og="$(field "$o" gamma)" -v qg="$qg" \
      'BEGIN { printf "%-16s %12.4g %12.4g %8.2f %14.6g %14.6g\n", c, o, s, o / s, og, qg }'
  fi
done <<<"$octave_out"
