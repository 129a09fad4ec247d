#!/usr/bin/env bash
# Writes bench/RESULTS.md from one run of every side-by-side comparison (quell against GNU
# Octave's control package, SciPy) and of the FE assembly benchmark, with the machine, the date
# and the commit, so that the next change can be compared ratio by ratio. A comparison that fails
# is recorded with its last lines instead of stopping the run. Takes about half an hour (Octave's
# lsim and lqr at 800 states dominate); not part of `make test`.
# Usage: bench/results.sh [BUILD_DIR]
#        RESULTS_ONLY='TITLE' bench/results.sh [BUILD_DIR]   # that one section, replaced in (or
#        appended to) the RESULTS.md there is, with its own date and commit
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/release}" && pwd)"
out="$root/bench/RESULTS.md"
tmp="$(mktemp)"
trap 'rm -f "$tmp" "$tmp.section"' EXIT

"$root/scripts/install-deps.sh" octave octave-control
if [ -n "${RESULTS_ONLY:-}" ]; then
  cmake --build "$build" --target quell >/dev/null
else
  cmake --build "$build" --target benchmarks quell >/dev/null
fi

cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
memory="$(free -g | awk '/^Mem:/ { print $2 " GiB" }')"
octave_version="$(octave --version 2>/dev/null | head -1)"
{
  echo "# Benchmark results"
  echo
  echo "Written by \`bench/results.sh\` from one run; ratios are other tool's time / quell's time"
  echo "(> 1: quell is faster). Absolute times vary with the machine's load; compare ratios."
  echo
  echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "- commit: $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ' (with uncommitted changes)')"
  echo "- machine: $(nproc) cores, $cpu, $memory"
  echo "- $octave_version; OPENBLAS_NUM_THREADS=1 for every comparison"
  echo
} >"$tmp"

# section TITLE COMMAND...: the command's standard output in a code block, or its failure.
section() {
  local title="$1"; shift
  [ -z "${RESULTS_ONLY:-}" ] || [ "$title" = "$RESULTS_ONLY" ] || return 0
  echo "results: $title" >&2
  {
    echo "## $title"
    echo
    echo "\`$*\`"
    echo
    [ -z "${RESULTS_ONLY:-}" ] || { echo "(run alone: $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo ' with uncommitted changes'))"; echo; }
    echo '```'
  } >>"$tmp"
  if OPENBLAS_NUM_THREADS=1 "$@" >"$tmp.section" 2>&1; then
    grep -v '^compare_' "$tmp.section" >>"$tmp" || true
  else
    echo "FAILED (exit $?); its last lines:" >>"$tmp"
    tail -5 "$tmp.section" >>"$tmp"
  fi
  printf '```\n\n' >>"$tmp"
}

section "End to end through the CLI against Octave's compute time" \
  "$root/bench/compare_octave_cli.sh" "$build"
section "Library calls against Octave (lsim, bode, H-infinity norm)" \
  "$root/bench/compare_octave.sh" "$build"
section "Model reduction against Octave" "$root/bench/compare_octave_reduction.sh" "$build"
section "LQR against Octave" "$root/bench/compare_octave_lqr.sh" "$build"
section "H-infinity synthesis against Octave" "$root/bench/compare_octave_hinfsyn.sh" "$build"
section "FE assembly (Google Benchmark)" \
  "$build/bench/bench_fem" --benchmark_filter=Assembl --benchmark_min_time=0.5
section "Welch PSD against SciPy" "$root/bench/compare_scipy_welch.sh" "$build"
section "Identification against Octave (n4sid, moesp; ERA against an SVD in Octave)" \
  "$root/bench/compare_octave_ident.sh" "$build"

if [ -n "${RESULTS_ONLY:-}" ]; then
  # The file there is, without its old section of that title, then the new one.
  awk -v title="## $RESULTS_ONLY" '/^## / { skip = ($0 == title) } !skip' "$out" >"$tmp.section"
  sed -n "/^## /,\$p" "$tmp" >>"$tmp.section"
  mv "$tmp.section" "$tmp"
fi
mv "$tmp" "$out"
echo "results: wrote $out" >&2
