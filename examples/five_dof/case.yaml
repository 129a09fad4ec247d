# quell run examples/five_dof/case.yaml -o out/five_dof
# The thesis's 5-DOF arm (Appendix M, 30 modes): base force (disturbance) and the joint-2 and
# joint-3 torques, end-effector displacement; the thesis's BMDC (modes 1, 2, 4 kept as rigid, two
# balanced modes: 10 states) and the modal "Truncated" model of 10 states compared with the
# Newmark reference (thesis Table 3.6).
title: 5-DOF manipulator (thesis Appendix M, Table 3.6)
model:
  source: fivedof_modes.csv
  zeta: 5.0e-5
  inputs: ["d=dof1:disturbance", m2=dof6, m3=dof7]
  outputs: [tip=dof3]
reduction:
  method: matchdc
  order: 10
  rigid: [1, 2, 4]
  truncated_order: 10
excitation:
  input: d
  dt: 5.0e-5
  duration: 0.2
  sines: [[1500, 25, 0], [500, 60, 1]]
# H∞ mixed sensitivity with the joint-2 and joint-3 moments (thesis section 4.5; weights and
# discussion in docs/hinf-designs.md). The absolute tip cannot be controlled from the joints
# (mode 1, the free-base translation, is exactly unreachable from them), so the controller
# measures and weighs the tip relative to the base, dof3 − dof1, in which mode 1 is exactly 0 and
# is removed (58 states); designed on its 10-state BMDC model, verified on the 58 states under a
# seeded uniform [−2, 2] kN base force held at 100 Hz, 2 s on the 0.5 ms grid.
controller:
  type: hinf
  controls: [m2, m3]
  relative_to: dof1
  design_order: 10
  disturbance_scale: 2000        # w = 1 is the largest force, 2 kN
  weights:
    performance: 2.0e4           # Ws = 2·10⁴ /m, flat: 0.1 mm of relative tip per 2 kN
    effort: {dc: 0.01, crossover: 70, hf: 1000, order: 2, magnitude: geometric}
    noise: {dc: 1.0e-5, crossover: 150, hf: 1, magnitude: geometric}
disturbance:
  input: d
  signal: uniform
  amplitude: 2000
  hold: 0.01
  dt: 5.0e-4
  duration: 2
  seed: 2026
vibration:
  fmin: 0.1
  fmax: 300
# The sampled loop with the hardware (docs/hardware.md, thesis chapter 5): the controller
# sampled at 0.5 ms (tustin), joints 2 and 3 driven by MST342C02 steppers through 100:1 gears
# (the torque available at each sample follows Table 5.1 at the joint's rate and acceleration,
# read from the outputs below), one sample of loop delay; no sensor chain (the B&K chain's ±5 mm
# range is far below this arm's relative tip motion).
hardware:
  actuators: actuators.yaml
  delay: 5.0e-4
  outputs: [m2_rate=dof6:vel, m2_acc=dof6:acc, m3_rate=dof7:vel, m3_acc=dof7:acc]
