# The run-size settings of the one small build of the end-to-end tests (tests/conftest.py
# `small_build`, built once per session and read by tests/test_workflow.py, test_html.py,
# test_browser.py, test_explorer.py, test_claims.py and test_setups.py): a short branch, coarse field
# maps, six replicates in three jobs, the sliding calibrations on two images per camera and the quick
# benchmark set. conftest merges them over the set-up `synthetic-across-3loads` of tests/setups.py
# (another sphere, film and gel and three other loads than the paper's, velocities across the peak);
# the result is merged over workflow/config.yaml by `snakemake --configfile`.
model:
  pe_max: 100.0
  n_branch: 16
  field_pe: [1.0, 30.0]
  field_grid: 25
  rtol: 1.0e-10
benchmarks:
  run: true
  quick: true
  full: false
replicates:
  n: 6
  seeds_per_job: 2
  noise_a_um: [0.5]
sliding:
  friction: none
  noise_ab_um: [0.5]
  images: {n: 2, cameras: [{photons_full_scale: 2.0e+4, read_noise: 4.0}]}
