"""Rule fit_indentation: per-load and joint fits of the indentation curves."""
import sys

from poroslide.pipeline import io
from poroslide.pipeline.analysis import fit_indentation_table

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
p = snakemake.params
df = io.read_indentation(snakemake.input.indentation)
per_load, material = fit_indentation_table(df, R=p.R_m, e0=p.e0_m, fit_offset=p.fit_offset)
io.write_csv(per_load, snakemake.output.per_load)
io.write_json(material, snakemake.output.material)
print(per_load.to_string())
print(material)
