"""Rule rule_times: wall time and memory of every rule of this run, from the Snakemake benchmark files."""
import sys

from poroslide.pipeline import io
from poroslide.pipeline.report import rule_times

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
table = rule_times(snakemake.params.directory)
io.write_csv(table, snakemake.output.table)
print(table.to_string())
