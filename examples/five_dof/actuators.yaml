# The 5-DOF arm's joints 2 and 3, each driven by an MST342C02 stepper motor through a 100:1
# gearbox (thesis chapter 5, examples/motors/mst342c02.yaml), for `quell loop --actuators` and
# `quell design-feasible` (docs/hardware.md). The torque available at each sample follows the
# motor's Table 5.1 at the joint's current rate and acceleration, read from the plant outputs
# named here: build the plant with them, e.g.
#   --outputs tip=dof3 m2_rate=dof6:vel m2_acc=dof6:acc m3_rate=dof7:vel m3_acc=dof7:acc
# (dof6 and dof7 are the joint rotations of Appendix M).
name: 5-DOF joints 2 and 3, MST342C02 + 100:1
actuators:
  - control: m2
    motor: ../motors/mst342c02.yaml
    rate_output: m2_rate
    accel_output: m2_acc
  - control: m3
    motor: ../motors/mst342c02.yaml
    rate_output: m3_rate
    accel_output: m3_acc
