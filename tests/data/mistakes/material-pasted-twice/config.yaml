synthetic: false
inputs: {indentation: indentation.csv, friction: friction.csv}
material:
  R_m: 12.7e-3
  e0_m: 5.0e-6

# copied from the paper's config
material:                  # R and e0 are always needed; E_tilde and kappa are the synthetic truth
  R_m: 25.9e-3             # sphere radius
  e0_m: 3.1e-6             # swollen film thickness
  E_tilde_Pa: 43.0e+6      # oedometric modulus
  kappa_m4_per_N_s: 5.5e-18  # permeability / viscosity

