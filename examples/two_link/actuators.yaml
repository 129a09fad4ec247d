# The 2L2JM's joint actuators as the thesis sizes them (section 4.4: "torques within ±2 Nm"):
# ideal torque sources saturating at ±2 N·m, for `quell loop --actuators` and
# `quell design-feasible` (docs/hardware.md). The controls are the plant's inputs tau1
# (joint 1, hinge_rot) and tau2 (joint 2, middle_rot) of examples/two_link/README.md.
name: 2L2JM joint torques, ideal +-2 N m
actuators:
  - {control: tau1, limit: 2}
  - {control: tau2, limit: 2}
