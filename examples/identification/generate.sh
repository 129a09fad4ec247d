#!/bin/sh
# The simulated lab test of thesis chapter 5 on the 2L2JM (examples/identification/README.md):
# the "true" arm (rig_true.yaml) on the shaker, driven by seeded white base acceleration held at
# the sample rate, read at the tip and at joint 2 through the B&K 4370 + 2635 chain and the
# Arduino's 10-bit ADC (examples/sensors/bk4370_arduino.yaml) with its seeded amplifier noise.
#
#   sh examples/identification/generate.sh [QUELL]        # QUELL: the quell binary (default quell)
#
# writes lab_148hz.csv (the record case.yaml identifies) and chain_148hz.yaml beside this script,
# then prints the README's table: for each sample rate (148 Hz; 5 kHz decimated by 10), record
# length and amplifier noise, the modes `quell ident --sensor-chain` finds against the true arm's
# (the functions: lab_test.sh).
set -eu
quell=${1:-quell}
here=$(cd "$(dirname "$0")" && pwd)
sensor=$here/../sensors/bk4370_arduino.yaml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/lab_test.sh"

# The true arm as a plant: base acceleration in (m/s²), the displacements of the tip and of
# joint 2 relative to the table out (m): the charge amplifier's high-pass keeps the table's own
# drifting displacement out of the record. Its lowest 10 modes, 1 % damping.
"$quell" ss "$here/rig_true.yaml" --modes 10 --zeta 0.01 --inputs "a=base(uy)" \
  --outputs "tip=tip:uy:disp:rel" "hinge=joint2:uy:disp:rel" -o "$work/true.json"

# PSD 1.35e-4 (m/s²)²/Hz: σ = 0.1 m/s² at 148 Hz, a tip displacement of ~1 mm RMS, ~3.3 mm peak
# inside the chain's ±5 mm.
record "$work/true.json" 1.35e-4 148 120 0.002 1 "$here/lab_148hz.csv" tip hinge
chain 148 0.002 "$here/chain_148hz.yaml"

# The true arm's modes (Hz), then the table: 148 Hz at order 8 (the 4 modes below 74 Hz), 5 kHz
# decimated to 500 Hz at order 14 (the 7 below 250 Hz).
"$quell" modal "$here/rig_true.yaml" --modes 10 --json | jq -c '.frequencies_hz'
table "$work/true.json" 1.35e-4 8 14 tip hinge
