#!/usr/bin/env bash
# Runs every libFuzzer harness of BUILD_DIR (the `fuzz` preset) for SECONDS each and prints one
# line per harness: executions, coverage (libFuzzer's cov: edges, ft: features), corpus size and
# findings. Usage: fuzz/run.sh BUILD_DIR SECONDS [NAME...]
# Limits: 10 s per input (a hang), 2 GiB RSS, 1 GiB for one allocation (a 10-byte file must not
# ask for more); findings (crash-*, timeout-*, oom-*, leak-*) go to BUILD_DIR/findings/NAME/.
set -euo pipefail
build=$1
seconds=$2
shift 2
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$build"/fuzz/fuzz_*; do names+=("$(basename "$f" | sed 's/^fuzz_//')"); done
fi
status=0
printf '%-14s %10s %8s %8s %7s %s\n' harness executions cov ft corpus findings
for name in "${names[@]}"; do
  corpus=$build/corpus/$name findings=$build/findings/$name log=$build/logs/$name.log
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  while read -r seed; do
    [ -z "$seed" ] && continue
    if [ -d "$seed" ]; then find "$seed" -maxdepth 1 -type f -exec cp {} "$corpus"/ \;
    elif [ -f "$seed" ]; then cp "$seed" "$corpus"/; fi
  done < "$build/fuzz/seeds_$name.txt"
  "$build/fuzz/fuzz_$name" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 ||
    status=1
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -ao 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -ao 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-14s %10s %8s %8s %7s %s\n' "$name" "${execs:-?}" "${cov:-?}" "${ft:-?}" \
    "$(find "$corpus" -type f | wc -l)" "$(find "$findings" -type f | wc -l)"
done
exit $status
