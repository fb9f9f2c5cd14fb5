# YAML reads 5e-6 (no dot in the mantissa) as a string.
material:
  e0_m: 5e-6
