"""Rule collect_replicates: all replicate rows (chunks in seed order) and the coverage table."""

from poroslide.pipeline.derived.analysis import collect_replicates
from poroslide.pipeline.workflow import joblog

joblog.to_log(snakemake.log[0])
table = collect_replicates(snakemake.input.rows, snakemake.output.replicates, snakemake.output.coverage)
print(table.to_string())
