# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm 2.8.0).
# Use: snakemake --profile workflow/profiles/slurm [--configfile mine.yaml]
# The workflow checks before submitting anything that sbatch/squeue/sinfo are here and that the
# partition exists (workflow/rules/cluster.smk). README "On a cluster" says what else to know.
executor: slurm
jobs: 100
latency-wait: 60
retries: 1
rerun-incomplete: true
printshellcmds: true

# Job states from squeue: works with or without SLURM accounting (without it, sacct answers
# "accounting storage is disabled" and a sacct-polling run waits forever). Needs the cluster's
# MinJobAge >= 3 x slurm-init-seconds-before-status-checks (SLURM's default 300 s >= 3 x 40 s).
slurm-status-command: squeue

# YOUR SITE, in this one place: uncomment and set slurm_partition / slurm_account below.
# Unset: the cluster's default partition (the one `sinfo` marks with *) and no account (the plugin
# then logs a harmless "No SLURM account given, trying to guess" warning).
# Don't pass --default-resources on the command line: it replaces this whole list (runtime,
# memory and cpus would be lost); copy this directory and edit the copy instead.
default-resources:
  # slurm_partition: "standard"
  # slurm_account: "myaccount"
  runtime: 30        # minutes
  mem_mb: 2000
  cpus_per_task: 1

# Per-rule resources on top of the defaults above.
set-resources:
  solve_branch_part:
    runtime: 60
  run_benchmark:
    runtime: 120
    cpus_per_task: 2

# SLURM's own job logs (.snakemake/slurm_logs/rule_<rule>/<wildcards>/<jobid>.log) are deleted when a
# job succeeds; to keep them:
# slurm-keep-successful-logs: true
