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
# length and amplifier noise, the modes `quell ident --sensor-chain` finds against the true arm's.
set -eu
quell=${1:-quell}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The true arm as a plant: base acceleration in (m/s²), the displacements of the tip and of
# joint 2 relative to the table out (m): the charge amplifier's high-pass keeps the table's own
# drifting displacement out of the record. Its lowest 10 modes, 1 % damping.
"$quell" ss "$here/rig_true.yaml" --modes 10 --zeta 0.01 --inputs "a=base(uy)" \
  --outputs "tip=tip:uy:disp:rel" "hinge=joint2:uy:disp:rel" -o "$work/true.json"

# chain RATE NOISE_V OUT: the example chain at another ADC rate and amplifier noise.
chain() {
  sed -e "s/^  sample_rate_hz: .*/  sample_rate_hz: $1/" -e "s/^  noise_v: .*/  noise_v: $2/" \
    "$here/../sensors/bk4370_arduino.yaml" > "$3"
}

# record RATE DURATION NOISE_V SEED OUT: the shaker's drive a (seeded white acceleration held at
# RATE, one-sided PSD 1.35e-4 (m/s²)²/Hz: σ = 0.1 m/s² at 148 Hz, a tip displacement of ~1 mm
# RMS, ~3.3 mm peak inside the chain's ±5 mm), the arm's response and the two chains' counts
# (noise seeds SEED+1, SEED+2) on the ADC's samples.
record() {
  chain "$1" "$3" "$work/chain.yaml"
  "$quell" excite white --fs "$1" --duration "$2" --seed "$4" --psd 1.35e-4 --name a -o "$work/a.csv"
  "$quell" sim "$work/true.json" --input "$work/a.csv" -o "$work/y.csv"
  cut -d, -f2- "$work/y.csv" | paste -d, "$work/a.csv" - > "$work/arm.csv"
  "$quell" sensor "$work/chain.yaml" --record "$work/arm.csv" --column tip --seed $(($4 + 1)) \
    -o "$work/tip.csv"
  "$quell" sensor "$work/chain.yaml" --record "$work/tip.csv" --column hinge \
    --seed $(($4 + 2)) -o "$5"
}

record 148 120 0.002 1 "$here/lab_148hz.csv"
chain 148 0.002 "$here/chain_148hz.yaml"

# The true arm's modes (Hz), then the table.
"$quell" modal "$here/rig_true.yaml" --modes 10 --json | jq -c '.frequencies_hz'
echo "rate, length, noise: identified f [Hz] / damping per mode"
for rate in 148 5000; do
  for duration in 30 120; do
    for noise in 0.002 0.02; do
      record "$rate" "$duration" "$noise" 1 "$work/lab.csv"
      # 148 Hz: the 4 modes below 74 Hz; 5 kHz decimated to 500 Hz: the 7 below 250 Hz.
      decimate=1 order=8
      [ "$rate" = 5000 ] && decimate=10 order=14
      "$quell" ident "$work/lab.csv" --inputs a --outputs tip,hinge --sensor-chain \
        "$work/chain.yaml" --decimate "$decimate" --detrend mean --order "$order" --json \
        > "$work/ident.json" 2> "$work/warnings.txt"
      printf '%s Hz, %s s, %s V: ' "$rate" "$duration" "$noise"
      jq -r '[.modes[] | select(.damping > 0 and .damping < 0.5)]
        | map("\(.frequency_hz * 1e4 | round / 1e4) / \(.damping * 1e5 | round / 1e5)")
        | join(", ")' "$work/ident.json"
    done
  done
done
