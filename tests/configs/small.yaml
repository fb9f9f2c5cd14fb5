# The small configuration of the end-to-end workflow tests (tests/test_workflow.py): two loads,
# four velocities, a short branch, coarse field maps, three replicates in two jobs, no benchmarks.
# Merged over workflow/config.yaml by `snakemake --configfile`.
loads_mN: [50, 600]
velocities_mm_s: [0.001, 0.01, 0.1, 1.0]
indentation:
  t_min_s: 0.1
  t_max_s: 3000.0
  n_times: 12
  noise_a_um: 0.5
  loading_offset_s: 0.0
  fit_offset: false
model:
  pe_max: 100.0
  n_branch: 8
  field_pe: [1.0, 30.0]
  field_grid: 21
  rtol: 1.0e-10
benchmarks:
  enabled: false
  quick: true
  full: false
replicates:
  n: 3
  seeds_per_job: 2
  noise_a_um: [0.5]
