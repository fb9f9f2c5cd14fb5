# Real-data mode without the user's own R and e0: the defaults are the paper's set-up.
synthetic: false
inputs:
  indentation: inputs/indentation.csv
  friction: inputs/friction.csv
