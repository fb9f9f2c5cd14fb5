"""Rule report_tables: the hard-cases table of the report."""
import sys

from poroslide.pipeline import io
from poroslide.pipeline.hardcases import hard_cases

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
m = snakemake.params.material
table = hard_cases(R=m["R_m"], e0=m["e0_m"], E_tilde=m["E_tilde_Pa"], kappa=m["kappa_m4_per_N_s"])
io.write_csv(table, snakemake.output.hard_cases, float_format="%.6g")
print(table.to_string())
