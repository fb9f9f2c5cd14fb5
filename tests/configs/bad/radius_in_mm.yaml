# R written in mm in a metres field.
material:
  R_m: 25.9
