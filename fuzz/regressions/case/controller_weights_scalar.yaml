model:
  source: fivedof_modes.csv
  inputs: ["d=dof1:disturbance", m2=dof6, m3=dof7]
  outputs: [tip=dof3]
controller:
  type: hinf
  controls: [m2]
  weights: 7
