"""Rule fit_sliding: v_c, a0 per load and Ẽ, κ jointly from the contact shape; comparison with indentation
(the set-up from material.json)."""

from poroslide.friction import alpha_linear
from poroslide.pipeline.derived.sliding import comparison_table, fit_sliding_table
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
p = snakemake.params
friction = io.read_friction(snakemake.input.friction)
per_load, material = io.read_fit(snakemake.input.per_load, snakemake.input.material)
table = fit_sliding_table(friction, R=material["R_m"], e0=material["e0_m"], mode=p.mode,
                          alpha=alpha_linear(p.alpha0))
comparison = comparison_table(table, per_load, material)
io.write_csv(table, snakemake.output.sliding)
io.write_csv(comparison, snakemake.output.comparison)
print(table.to_string())
print(comparison.to_string())
