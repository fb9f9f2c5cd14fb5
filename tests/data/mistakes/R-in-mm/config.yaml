synthetic: false
inputs:
  indentation: indentation.csv
  friction: friction.csv
material:
  R_m: 12.7
  e0_m: 5.0e-06
