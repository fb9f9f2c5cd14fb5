# tests/test_slurm.py: the replicate study with a few seeds, through the SLURM profile and locally.
replicates:
  n: 4
  noise_a_um: [0.5, 2.0]
  seeds_per_job: 2         # two cluster jobs of two seeds each (one job per chunk)
