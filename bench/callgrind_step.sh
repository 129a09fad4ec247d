#!/bin/sh
# Instructions per step of a generated controller, measured with valgrind's callgrind on the
# host (issue 8): a driver calls PREFIX_step N1 and N2 times; (Ir(N2) − Ir(N1)) / (N2 − N1) is
# the cost of one step without start-up, next to the multiply-adds the header reports
# (PREFIX_MULTIPLY_ADDS) and the dense count n² + n(p+m) + pm. Not run by `make test`.
#
#   quell codegen K.mat --ts 1e-3 --target c99 --prefix k -o gen/
#   bench/callgrind_step.sh gen/ k
set -eu
dir=${1:?usage: callgrind_step.sh DIR PREFIX}
prefix=${2:?usage: callgrind_step.sh DIR PREFIX}
cc=${CC:-cc}
command -v valgrind >/dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
[ -f "$dir/$prefix.c" ] || { echo "$dir/$prefix.c not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
upper=$(printf '%s' "$prefix" | tr '[:lower:]' '[:upper:]')
cat >"$work/driver.c" <<C
#include <stdlib.h>
#include "$prefix.h"
int main(int argc, char** argv) {
  ${prefix}_state s;
  float y[${upper}_NY] = {0}, u[${upper}_NU];
  long k, n = atol(argv[1]);
  float acc = 0.0f;
  ${prefix}_init(&s);
  for (k = 0; k < n; ++k) {
    y[0] = (float)(k % 17) * 0.01f - 0.08f;
    ${prefix}_step(&s, y, u);
    acc += u[0];
  }
  return acc == 12345.0f;
}
C
"$cc" -std=c99 -O2 -I"$dir" "$work/driver.c" "$dir/$prefix.c" -o "$work/driver" -lm
instructions() {
  valgrind --tool=callgrind --callgrind-out-file="$work/out.$1" "$work/driver" "$1" \
    2>"$work/log.$1" >/dev/null
  sed -n 's/^summary: *//p' "$work/out.$1"
}
n1=10000 n2=20000
i1=$(instructions $n1) i2=$(instructions $n2)
per_step=$(( (i2 - i1) / (n2 - n1) ))
madds=$(sed -n "s/^#define ${upper}_MULTIPLY_ADDS \([0-9]*\).*needs \([0-9]*\).*/\1 \2/p" "$dir/$prefix.h")
set -- $madds
echo "{\"instructions_per_step\": $per_step, \"multiply_adds_per_step\": $1, \"multiply_adds_needed\": $2}"
