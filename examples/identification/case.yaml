# quell run examples/identification/case.yaml -o out/identification
# Thesis chapter 5 as a simulated lab test (README.md): the 2L2JM clamped on a shaker, read at the
# tip and at joint 2 through the B&K 4370 + 2635 chain and the Arduino's 10-bit ADC at 148 Hz
# (lab_148hz.csv: counts, from generate.sh), identified by N4SID and compared with the nominal FE
# model (rig.yaml) at the two sensors; out/update_targets.yaml hands the identified frequencies
# to `quell update` (README: Updating the model).
title: 2L2JM on the shaker, identified from the 148 Hz Arduino record (thesis chapter 5)
model:
  source: rig.yaml
  modes: 10
  zeta: 0.01
  inputs: [a=base(uy)]
  outputs: [tip=tip:uy:disp:rel, hinge=joint2:uy:disp:rel]
identify:
  data: lab_148hz.csv
  inputs: [a]
  outputs: [tip, hinge]
  sensor: chain_148hz.yaml
  detrend: mean
  method: n4sid
  order: 8
  orders: [2, 24]
