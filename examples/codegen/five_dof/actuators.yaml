# Ideal ±700 N·m at joints 2 and 3: the MST342C02's 7 Nm (Table 5.1's largest cell) through the
# 100:1 gear, as a plain saturation (the plant here has no joint-rate outputs for the full
# torque envelope of examples/five_dof/actuators.yaml). Format: docs/hardware.md.
name: 5-DOF joints 2 and 3, ideal 700 N m
actuators:
  - {control: m2, limit: 700}
  - {control: m3, limit: 700}
