"""Rule collect_replicates: all replicate rows and the coverage table."""
import sys

import pandas as pd

from poroslide.pipeline import io
from poroslide.pipeline.analysis import coverage_table

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
rows = pd.concat([io.read_result_csv(f, columns=io.REPLICATE_COLUMNS, rule="fit_replicate") for f in snakemake.input.rows],
                 ignore_index=True)
io.write_csv(rows, snakemake.output.replicates, float_format="%.12g")
table = coverage_table(rows)
io.write_csv(table, snakemake.output.coverage)
print(table.to_string())
