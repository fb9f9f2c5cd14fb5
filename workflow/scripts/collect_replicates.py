"""Rule collect_replicates: all replicate rows (chunks in seed order) and the coverage table."""
import sys

from poroslide.pipeline.derived.analysis import collect_replicates

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
table = collect_replicates(snakemake.input.rows, snakemake.output.replicates, snakemake.output.coverage)
print(table.to_string())
