# The 2L2JM's flexible frequencies of thesis Table 3.3 (FEA-A, ANSYS, 37 elements per link, the
# model whose eigenvectors the thesis uses, section 3.2), modes 3-8 in order; the two rigid-body
# modes (0 Hz) are skipped by pairing by order. Used by `quell update` (README: Model updating).
pairing: order
targets:
  - {frequency: 26.69}
  - {frequency: 46.18}
  - {frequency: 99.28}
  - {frequency: 133.5}
  - {frequency: 217.2}
  - {frequency: 266.6}
