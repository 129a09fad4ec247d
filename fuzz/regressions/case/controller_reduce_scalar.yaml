model:
  source: fivedof_modes.csv
  inputs: ["d=dof1:disturbance", m2=dof6, m3=dof7]
  outputs: [tip=dof3]
controller:
  type: lqg
  control_input: m2
  reduce: 7
