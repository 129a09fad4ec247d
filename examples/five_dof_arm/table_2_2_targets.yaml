# Thesis Table 2.2: the 5-DOF arm with fixed base and fixed joints (ANSYS, section 2.1), its ten
# lowest natural frequencies in order; the kinds (lateral L, vertical V, ball screw B) as the
# table gives them, paired by kind (the j-th target of a kind with the j-th mode of that kind).
# Used by `quell update` (README.md: Calibration).
pairing: kind
targets:
  - {frequency: 8.312, kind: lateral}
  - {frequency: 9.797, kind: vertical}
  - {frequency: 22.02, kind: lateral}
  - {frequency: 27.11, kind: vertical}
  - {frequency: 35.96, kind: vertical}
  - {frequency: 47.68, kind: lateral}
  - {frequency: 51.31, kind: vertical}
  - {frequency: 60.11, kind: ball_screw}  # vertical
  - {frequency: 62.36, kind: ball_screw}  # lateral
  - {frequency: 64.95, kind: lateral}
