# Real-data mode on the small dataset in tests/configs/realdata/ (the test copies it to inputs/).
synthetic: false
inputs:
  indentation: inputs/indentation.csv
  friction: inputs/friction.csv
material:
  R_m: 25.9e-3
  e0_m: 3.1e-6
