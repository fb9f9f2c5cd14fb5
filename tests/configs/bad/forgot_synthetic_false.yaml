# Inputs given but `synthetic: false` forgotten: the default (true) would analyse synthetic data.
inputs:
  indentation: inputs/indentation.csv
  friction: inputs/friction.csv
material:
  R_m: 25.9e-3
  e0_m: 3.1e-6
