synthetic: false
inputs:
  indentation: ~/indentation.csv
  friction: ~/friction.csv
material:
  R_m: 0.0127
  e0_m: 5.0e-06
