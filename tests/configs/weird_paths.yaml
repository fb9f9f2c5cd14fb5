# Real-data mode with input file names that a shell would mangle: spaces, quotes, $(...), ;, ( and
# non-ASCII. The test copies tests/configs/realdata/*.csv to these names; no QA_INJECTED file may appear.
synthetic: false
inputs:
  indentation: "inputs/my data 'v1' \"final\"; (copy) $(touch QA_INJECTED) ü.csv"
  friction: "inputs/fric tion `touch QA_INJECTED2` & ; ( é.csv"
material:
  R_m: 25.9e-3
  e0_m: 3.1e-6
