"""Rule run_warnings: every warning of a real-data run (the input checks, run again on the user's files,
and the Python warnings in the jobs' logs) as results/report/warnings.csv, for the report."""
from poroslide.pipeline.report.data import run_warnings
from poroslide.pipeline.workflow.io import read_material, write_csv

setup = read_material(snakemake.input.material)
table = run_warnings(snakemake.input.indentation, snakemake.input.friction, snakemake.params.logs,
                     R=setup["R_m"], e0=setup["e0_m"], plausible=snakemake.params.plausible)
write_csv(table, snakemake.output.table)
