"""Rule solve_branch_part: one slice of the computed branch (lift, J, friction per point)."""

from poroslide.friction import alpha_linear
from poroslide.pipeline.derived.analysis import branch_table, write_branch
from poroslide.pipeline.workflow import joblog

joblog.to_log(snakemake.log[0])
p = snakemake.params
part, parts = int(snakemake.wildcards.part), int(snakemake.wildcards.parts)
table = branch_table(pe_max=p.pe_max, n=p.n, alpha=alpha_linear(p.alpha0), rtol=p.rtol, part=part,
                     parts=parts)
write_branch(table, snakemake.output.part)
print(f"part {part} of {parts}: {len(table)} points, Pe {table.pe.min():.6g}..{table.pe.max():.6g}")
