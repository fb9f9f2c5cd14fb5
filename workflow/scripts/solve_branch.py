"""Rule solve_branch: the computed contact branch and friction prediction over Pe, from its parts."""

from poroslide.pipeline.derived.analysis import merge_branch_parts
from poroslide.pipeline.workflow import joblog

joblog.to_log(snakemake.log[0])
table = merge_branch_parts(snakemake.input.parts, snakemake.output.branch)
if not table["success"].all():
    raise RuntimeError(f"{(~table['success']).sum()} branch points did not reach "
                       f"rtol={snakemake.params.rtol}")
print(table.describe().to_string())
