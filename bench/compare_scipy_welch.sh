#!/usr/bin/env bash
# Side by side: the Welch PSD of the same 10⁷ seeded Gaussian samples (written by quell as raw
# doubles) in quell and in scipy.signal.welch, in one run, with SciPy's defaults for
# nperseg = 1024 (periodic Hann, noverlap 512, nfft 1024, detrend 'constant', one-sided density).
# Each side is timed as the best of 3 runs of the PSD alone (no file reading). Prints both times,
# the ratio SciPy time / quell time (> 1: quell is faster) and the largest relative difference
# between the two PSDs.
# Usage: bench/compare_scipy_welch.sh [BUILD_DIR] [N]   (not part of `make test`)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build/release}"
n="${2:-10000000}"
build="$(cd "$build" && pwd)"
"$root/scripts/install-deps.sh" python3-scipy
cmake --build "$build" --target compare_scipy_welch >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python=/usr/bin/python3  # Debian's interpreter: python3-scipy belongs to it

echo "compare_scipy_welch: $n samples, quell" >&2
quell_json="$("$build/bench/compare_scipy_welch" "$n" "$work")"
echo "compare_scipy_welch: $n samples, SciPy" >&2
scipy_json="$("$python" - "$work" <<'PY'
import json, sys, time
import numpy as np
import scipy.signal
d = sys.argv[1]
x = np.fromfile(d + "/x.f64", dtype="<f8")
best = float("inf")
for _ in range(3):
    start = time.perf_counter()
    f, p = scipy.signal.welch(x, fs=1000.0, window="hann", nperseg=1024, noverlap=512, nfft=1024,
                              detrend="constant", return_onesided=True, scaling="density")
    best = min(best, time.perf_counter() - start)
q = np.fromfile(d + "/psd.f64", dtype="<f8")
diff = float(np.max(np.abs(q - p) / np.abs(p))) if q.shape == p.shape else float("nan")
print(json.dumps({"seconds": best, "bins": int(p.size), "max_relative_difference": diff}))
PY
)"
echo "$n samples  quell: $quell_json"
echo "$n samples  scipy: $scipy_json"
q="$(sed -E 's/.*"seconds": ([^,}]*).*/\1/' <<<"$quell_json")"
s="$(sed -E 's/.*"seconds": ([^,}]*).*/\1/' <<<"$scipy_json")"
awk -v n="$n" -v q="$q" -v s="$s" 'BEGIN { printf "%d samples  scipy/quell = %.2f\n", n, s / q }'
