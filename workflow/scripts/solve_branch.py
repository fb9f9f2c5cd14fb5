"""Rule solve_branch: the computed contact branch and friction prediction over Pe."""
import sys

from poroslide.pipeline import io
from poroslide.pipeline.analysis import branch_table
from poroslide.friction import alpha_linear

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
p = snakemake.params
table = branch_table(pe_max=p.pe_max, n=p.n, alpha=alpha_linear(p.alpha0), rtol=p.rtol)
if not table["success"].all():
    raise RuntimeError(f"{(~table['success']).sum()} branch points did not reach rtol={p.rtol}")
io.write_csv(table, snakemake.output.branch, float_format="%.15g")
print(table.describe().to_string())
