#!/usr/bin/env bash
# Side by side: the lowest 30 modes of the 3D benchmark grillage (bench/grillage.hpp) of about
# 1e4, 1e5 (and, with --big, 1e6) DOFs in quell and in SciPy's eigsh with shift-invert on exactly
# the same K and M (Matrix Market files written by quell), in one run; --lattice takes the lattice
# frame of bench/grillage.hpp instead. Prints the ratio SciPy time / quell time (> 1: quell is
# faster), both lowest frequencies, and both sides' peak memory (RSS; SciPy's includes reading the
# Matrix Market files).
# Usage: bench/compare_scipy.sh [BUILD_DIR] [--big] [--lattice]   (not part of `make test`)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build/release"
sizes=(10000 100000)
frame=()
for arg in "$@"; do
  case "$arg" in
    --big) sizes+=(1000000) ;;
    --lattice) frame=(--lattice) ;;
    *) build="$arg" ;;
  esac
done
build="$(cd "$build" && pwd)"
"$root/scripts/install-deps.sh" python3-scipy time
cmake --build "$build" --target compare_scipy >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python=/usr/bin/python3  # Debian's interpreter: python3-scipy belongs to it

for n in "${sizes[@]}"; do
  echo "compare_scipy: ~$n DOFs, quell" >&2
  quell_json="$(/usr/bin/time -f '%M' -o "$work/rss" "$build/bench/compare_scipy" "$n" "$work" \
    "${frame[@]}")"
  echo "compare_scipy: ~$n DOFs, SciPy eigsh" >&2
  scipy_json="$(/usr/bin/time -f '%M' -o "$work/scipy_rss" "$python" - "$work" <<'PY'
import json, sys, time
import numpy as np
import scipy.io, scipy.sparse.linalg
d = sys.argv[1]
K = scipy.io.mmread(d + "/K.mtx").tocsc()
M = scipy.io.mmread(d + "/M.mtx").tocsc()
start = time.perf_counter()
vals = scipy.sparse.linalg.eigsh(K, k=30, M=M, sigma=-1.0, which="LM", return_eigenvectors=True)[0]
seconds = time.perf_counter() - start
w = np.sqrt(np.clip(np.sort(vals), 0, None))
print(json.dumps({"seconds": seconds, "omega_1": w[0], "omega_30": w[-1]}))
PY
)"
  echo "~$n DOFs  quell: $quell_json (peak RSS $(( $(cat "$work/rss") / 1024 )) MiB)"
  echo "~$n DOFs  scipy: $scipy_json (peak RSS $(( $(cat "$work/scipy_rss") / 1024 )) MiB)"
  q="$(sed -E 's/.*"seconds": ([^,}]*).*/\1/' <<<"$quell_json")"
  s="$(sed -E 's/.*"seconds": ([^,}]*).*/\1/' <<<"$scipy_json")"
  awk -v n="$n" -v q="$q" -v s="$s" 'BEGIN { printf "~%d DOFs  scipy/quell = %.2f\n", n, s / q }'
done
