synthetic: false
inputs:
  indentation: inputs
  friction: inputs/friction.csv
material:
  R_m: 25.9e-3
  e0_m: 3.1e-6
