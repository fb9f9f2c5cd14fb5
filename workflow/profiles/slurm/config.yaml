# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm).
# Use: snakemake --profile workflow/profiles/slurm [--configfile mine.yaml]
# Adjust the account/partition to your site (or pass --default-resources slurm_account=...).
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
rerun-incomplete: true
printshellcmds: true
default-resources:
  slurm_partition: "standard"
  runtime: 30        # minutes
  mem_mb: 2000
  cpus_per_task: 1
set-resources:
  solve_branch:
    runtime: 60
  run_benchmark:
    runtime: 120
    cpus_per_task: 2
