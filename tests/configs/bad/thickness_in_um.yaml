material:
  e0_m: 3.1
