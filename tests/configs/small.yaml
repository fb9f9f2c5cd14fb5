# The one small build of the end-to-end tests (tests/conftest.py `small_build`, built once per
# session and read by tests/test_workflow.py, test_html.py and test_browser.py): every product,
# every notebook and the report, on three loads, four velocities, a short branch, coarse field maps,
# six replicates in three jobs and the quick benchmark set. Merged over workflow/config.yaml by
# `snakemake --configfile`.
loads_mN: [50, 200, 600]
velocities_mm_s: [0.001, 0.01, 0.1, 1.0]
indentation:
  t_min_s: 0.1
  t_max_s: 3000.0
  n_times: 20
  noise_a_um: 0.5
  loading_offset_s: 0.0
  fit_offset: false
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
