"""Rule report_tables: every table of the report (hard cases, claims, coverage, recovered, Pe check,
speed ratios, closure)."""

import numpy as np
import pandas as pd

from poroslide.pipeline.claims import Run, claims_table
from poroslide.pipeline.derived import report_tables as report
from poroslide.pipeline.report.hardcases import hard_cases
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
i, o = snakemake.input, snakemake.output
# the run's products, each read once (the claims and the tables below share them)
run = Run.from_files(truth=i.truth, per_load=i.per_load, material=i.material, friction=i.friction,
                     peclet=i.peclet,
                     branch=i.branch, sliding_paper=i.sliding_paper, guides=i.guides, pe_law=i.pe_law,
                     contact_bench=i.contact_bench, bounds=i.bounds)
branch = pd.read_csv(i.branch)  # every point: `run.branch` keeps the successful ones, the closure needs all
tables = {
    # the set-up from the fit's material.json; Ẽ and κ the truth; the data's middle load
    "hard_cases": hard_cases(R=run.fit["R_m"], e0=run.fit["e0_m"], E_tilde=run.E, kappa=run.kappa,
                             Fn=float(np.median(run.loads)) * 1e-3),
    "claims": claims_table(run),
    "coverage": report.coverage_summary(pd.read_csv(i.coverage)),
    "recovered": report.recovered_table(run.truth, run.per_load, run.fit),
    "peclet_check": report.peclet_check(run.pe, run.truth),
    "speed_ratios": report.speed_ratios(pd.read_csv(i.baselines)),
    "closure": report.closure_table(branch),
}
for name, table in tables.items():
    io.write_csv(table, getattr(o, name), float_format="%.6g" if name == "hard_cases" else "%.10g")
    print(f"== {name}\n{table.to_string()}")
io.write_json(report.closure_summary(tables["closure"]), o.closure_json)
