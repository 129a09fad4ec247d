# quell run examples/cantilever/case.yaml -o out/cantilever
# The thesis's cantilever (Appendix K): 20 modes, moment input at the L/6 rotation, tip
# displacement; BMDC (matched DC) to 4 states and the modal "Truncated" model of 4 states compared
# with the Newmark reference (thesis Table 3.4); an LQG controller designed on the BMDC model at
# the same input, verified on the full 40-state model (thesis section 4.2, here with output
# feedback: only the tip is measured); the disturbance-to-tip gain and PSD open vs closed.
# Damping ζ = 0.02 as the thesis's section 4.2 (at ζ = 5e-5 the LQG designed on the 4-state model
# destabilizes the full model through the neglected modes: quell reports "stable_on_full": false).
title: Cantilever beam (thesis Appendix K, Table 3.4, section 4.2)
model:
  source: ../cantilever/cantilever_modes.csv
  zeta: 0.02
  inputs: [u=rot_L6]
  outputs: [y=tip_disp]
reduction:
  method: matchdc
  order: 4
  rigid: auto
  truncated_order: 4
excitation:
  input: u
  dt: 2.5e-5
  duration: 0.5
  sines: [[6, 5, 0], [4, 23, 1]]
controller:
  type: lqg
  control_input: u
  q_output: 1.0e7
  r: 1
  qn: 1
  rn: 1.0e-10
# The closed-loop runs (thesis section 4.2, Fig. 4.3): an arbitrary moment in [−10, 10] N·m on
# the control channel (the thesis's SISO setup: the disturbance enters with the control), seeded
# uniform noise held at 100 Hz, 2 s on the thesis's 0.5 ms step.
disturbance:
  input: u
  signal: uniform
  amplitude: 10
  hold: 0.01
  dt: 5.0e-4
  duration: 2
  seed: 2026
vibration:
  fmin: 1
  fmax: 1000
