# tests/test_slurm.py: the replicate study with a few seeds, through the SLURM profile and locally.
replicates:
  n: 4
  noise_a_um: [0.5, 2.0]
