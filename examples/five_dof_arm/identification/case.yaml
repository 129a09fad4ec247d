# quell run examples/five_dof_arm/identification/case.yaml -o out/arm_identification
# Thesis chapter 5's lab test on quell's 5-DOF arm (README.md): the arm at the pose of Table 2.2
# on a vertical shaker, read at the end effector and at the middle of the outer upper arm through
# the B&K 4370 + 2635 chain and the Arduino's 10-bit ADC at 148 Hz (lab_148hz.csv: counts, from
# generate.sh), identified by N4SID and compared with the nominal FE model (../arm.yaml) at the
# two sensors; out/update_targets.yaml hands the identified frequencies to `quell update`.
title: 5-DOF arm on the shaker, identified from the 148 Hz Arduino record (thesis chapter 5)
model:
  source: ../arm.yaml
  modes: 20
  zeta: 0.01
  inputs: [a=base(uz)]
  outputs: [tip=ee:uz:rel, mid=mid_arm:uz:rel]
identify:
  data: lab_148hz.csv
  inputs: [a]
  outputs: [tip, mid]
  sensor: ../../sensors/bk4370_arduino.yaml
  detrend: mean
  method: n4sid
  order: 10
  orders: [2, 24]
