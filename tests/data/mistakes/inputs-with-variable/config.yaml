synthetic: false
inputs:
  indentation: $DATA/indentation.csv
  friction: $DATA/friction.csv
material:
  R_m: 0.0127
  e0_m: 5.0e-06
