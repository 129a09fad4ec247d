# The simulated lab test of thesis chapter 5 (README.md), as shell functions: sourced by
# generate.sh here (the 2L2JM) and by examples/five_dof_arm/identification/generate.sh (the 5-DOF
# arm). The caller sets $quell (the quell binary), $work (a scratch directory) and $sensor (the
# chain the test varies: examples/sensors/bk4370_arduino.yaml).

# chain RATE NOISE_V OUT: the chain $sensor at another ADC rate and amplifier noise.
chain() {
  sed -e "s/^  sample_rate_hz: .*/  sample_rate_hz: $1/" -e "s/^  noise_v: .*/  noise_v: $2/" \
    "$sensor" > "$3"
}

# record PLANT PSD RATE DURATION NOISE_V SEED OUT COLUMN...: the shaker's drive a (seeded white
# acceleration held at RATE, one-sided PSD in (m/s²)²/Hz), the response of PLANT (a model file:
# base acceleration in, displacements relative to the table out) and the chains' counts of its
# output COLUMNs (noise seeds SEED+1, SEED+2, ... in the order given) on the ADC's samples.
record() {
  plant=$1 psd=$2 rate=$3 duration=$4 noise=$5 seed=$6 out=$7
  shift 7
  chain "$rate" "$noise" "$work/chain.yaml"
  "$quell" excite white --fs "$rate" --duration "$duration" --seed "$seed" --psd "$psd" --name a \
    -o "$work/a.csv"
  "$quell" sim "$plant" --input "$work/a.csv" -o "$work/y.csv"
  cut -d, -f2- "$work/y.csv" | paste -d, "$work/a.csv" - > "$work/counts.csv"
  k=0
  for column in "$@"; do
    k=$((k + 1))
    "$quell" sensor "$work/chain.yaml" --record "$work/counts.csv" --column "$column" \
      --seed $((seed + k)) -o "$work/read.csv"
    mv "$work/read.csv" "$work/counts.csv"
  done
  mv "$work/counts.csv" "$out"
}

# table PLANT PSD ORDER_148 ORDER_5K COLUMN...: for each sample rate (148 Hz at ORDER_148; 5 kHz
# decimated by 10 to 500 Hz at ORDER_5K), record length (30, 120 s) and amplifier noise (2, 20 mV),
# the modes `quell ident --sensor-chain` finds (f [Hz] / damping ratio, 0 < ζ < 0.5), one line each.
table() {
  plant=$1 psd=$2 order_148=$3 order_5k=$4
  shift 4
  outputs=$(echo "$@" | tr ' ' ',')
  echo "rate, length, noise: identified f [Hz] / damping per mode"
  for rate in 148 5000; do
    for duration in 30 120; do
      for noise in 0.002 0.02; do
        record "$plant" "$psd" "$rate" "$duration" "$noise" 1 "$work/lab.csv" "$@"
        decimate=1 order=$order_148
        [ "$rate" = 5000 ] && decimate=10 order=$order_5k
        "$quell" ident "$work/lab.csv" --inputs a --outputs "$outputs" --sensor-chain \
          "$work/chain.yaml" --decimate "$decimate" --detrend mean --order "$order" --json \
          > "$work/ident.json" 2> "$work/warnings.txt"
        printf '%s Hz, %s s, %s V: ' "$rate" "$duration" "$noise"
        jq -r '[.modes[] | select(.damping > 0 and .damping < 0.5)]
          | map("\(.frequency_hz * 1e4 | round / 1e4) / \(.damping * 1e5 | round / 1e5)")
          | join(", ")' "$work/ident.json"
      done
    done
  done
}
