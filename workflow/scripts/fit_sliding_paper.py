"""Rule sliding_paper: the paper's friction peaks read as v_c, the implied κ and its ratio to the
indentation κ."""

from poroslide.pipeline.derived.sliding import paper_table
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
table = paper_table()
io.write_csv(table, snakemake.output.table)
print(table.to_string())
