"""Rule rule_times: every job of the DAG with its time and memory from the Snakemake benchmark
files, and the critical path through it (`poroslide.pipeline.workflow.jobs`). The jobs this
rule does not wait for (the report's own) have no time in it."""
from pathlib import Path

from poroslide.pipeline.workflow import io, joblog
from poroslide.pipeline.workflow.jobs import dry_run_jobs, job_times, path_text

joblog.to_log(snakemake.log[0])
p = snakemake.params
jobs = job_times(dry_run_jobs(Path.cwd(), snakefile=p.snakefile, configfiles=p.configfiles,
                              config=p.overrides),
                 Path.cwd(), measured=snakemake.input.upstream)
io.write_csv(jobs, snakemake.output.jobs)
print(jobs.to_string())
print("critical path:", path_text(jobs))
