# MST342C02 stepper motor with an SMD42C2 drive (10 microsteps per full step, 48 V) and a 100:1
# gearbox: joints 2 and 3 of the 5-DOF manipulator (thesis §5.2). Format: docs/hardware.md.
#
# Transcribed from the thesis text (/work/shared/reference/thesis.md), each cell checked twice:
# - Table 5.1: the row label of the OCR'd table is garbled (a rotated "Speed (rev/s)"); the
#   axes are taken from the text: speed 0.5-10 rev/s in steps of 0.5, acceleration 5-35 rev/s²
#   in steps of 5. Every cell was also checked against the table's own structure: along each
#   row the torque falls by 1/6 Nm per 5 rev/s² (e.g. 7.00, 6.83, 6.67, ...), and down the first
#   column by 2/7 Nm per 0.5 rev/s up to 4.0 rev/s. All 140 cells agree with it to the printed
#   rounding (±0.005 Nm), so no cell of Table 5.1 looked doubtful; tests/hardware checks this.
# - Table 5.2: the "Torque/current" row is max torque / current rounded to 0.1 and is not stored
#   (quell computes it). One printed value is doubtful: at 6.0 rev/s 5.7/6.0 = 0.95 is printed
#   0.9 (a tie rounded down); the torque and current cells are kept as printed.
# - Holding torque 9 Nm and the 100:1 gear: thesis §5.2 ("a holding torque of 9 Nm (multiplied
#   by the 100 for the gear ratio)" gives the 900 Nm that holds the 70 kg arm).
name: MST342C02
description: MST342C02 + SMD42C2 (10 microsteps, 48 V), 100:1 gearbox; thesis Tables 5.1, 5.2
gear_ratio: 100
holding_torque_nm: 9.0

# Table 5.1: max torque (Nm) vs motor speed (rows) and acceleration (columns), test 1.
dynamic_torque:
  speed_rev_s: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0,
                5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0]
  accel_rev_s2: [5, 10, 15, 20, 25, 30, 35]
  torque_nm:
    - [7.00, 6.83, 6.67, 6.50, 6.33, 6.17, 6.00]  # 0.5 rev/s
    - [6.71, 6.55, 6.38, 6.21, 6.05, 5.88, 5.71]  # 1.0
    - [6.43, 6.26, 6.10, 5.93, 5.76, 5.60, 5.43]  # 1.5
    - [6.14, 5.98, 5.81, 5.64, 5.48, 5.31, 5.14]  # 2.0
    - [5.86, 5.69, 5.52, 5.36, 5.19, 5.02, 4.86]  # 2.5
    - [5.57, 5.40, 5.24, 5.07, 4.90, 4.74, 4.57]  # 3.0
    - [5.29, 5.12, 4.95, 4.79, 4.62, 4.45, 4.29]  # 3.5
    - [5.00, 4.83, 4.67, 4.50, 4.33, 4.17, 4.00]  # 4.0
    - [4.83, 4.67, 4.50, 4.33, 4.17, 4.00, 3.83]  # 4.5
    - [4.67, 4.50, 4.33, 4.17, 4.00, 3.83, 3.67]  # 5.0
    - [4.50, 4.33, 4.17, 4.00, 3.83, 3.67, 3.50]  # 5.5
    - [4.00, 3.83, 3.67, 3.50, 3.33, 3.17, 3.00]  # 6.0
    - [3.50, 3.33, 3.17, 3.00, 2.83, 2.67, 2.50]  # 6.5
    - [3.25, 3.08, 2.92, 2.75, 2.58, 2.42, 2.25]  # 7.0
    - [3.00, 2.83, 2.67, 2.50, 2.33, 2.17, 2.00]  # 7.5
    - [2.80, 2.63, 2.47, 2.30, 2.13, 1.97, 1.80]  # 8.0
    - [2.60, 2.43, 2.27, 2.10, 1.93, 1.77, 1.60]  # 8.5
    - [2.40, 2.23, 2.07, 1.90, 1.73, 1.57, 1.40]  # 9.0
    - [2.20, 2.03, 1.87, 1.70, 1.53, 1.37, 1.20]  # 9.5
    - [2.00, 1.83, 1.67, 1.50, 1.33, 1.17, 1.00]  # 10.0

# Table 5.2: at constant speed, the brake torque at which the motor stalled and the current
# then drawn, test 2. Printed torque/current (not stored):
#   3.2 2.5 2.1 1.7 1.5 1.4 1.3 1.2 1.2 1.0 | 1.0 0.9 0.8 0.8 0.7 0.7 0.7 0.6 0.6 0.6
stall_torque:
  speed_rev_s:   [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0,
                  5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.5, 9.0, 9.5, 10.0]
  max_torque_nm: [8.0, 8.0, 8.0, 8.0, 8.0, 8.0, 7.8, 7.2, 7.0, 6.2,
                  5.8, 5.7, 5.0, 4.9, 4.3, 4.0, 3.8, 3.5, 3.4, 3.3]
  current_a:     [2.5, 3.2, 3.8, 4.7, 5.2, 5.8, 6.0, 6.0, 6.0, 6.0,
                  5.8, 6.0, 6.0, 6.0, 5.8, 6.0, 5.8, 5.8, 5.9, 5.9]
