"""Rule compute_peclet: Pe, a/a0, zeta and Ft/Fn of every friction datum."""
import sys

from poroslide.pipeline.workflow import io
from poroslide.pipeline.derived.analysis import peclet_table

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
per_load, _ = io.read_fit(snakemake.input.per_load, snakemake.input.material)
table = peclet_table(io.read_friction(snakemake.input.friction), per_load)
io.write_csv(table, snakemake.output.peclet)
print(table.to_string())
