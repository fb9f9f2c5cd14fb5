"""Rule report_tables: every table of the report (hard cases, claims, coverage, recovered, Pe check, speed ratios, closure)."""
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from poroslide.pipeline.workflow import io

from poroslide.pipeline.derived import report_tables as report
from poroslide.pipeline.claims import claims_from_files
from poroslide.pipeline.report.hardcases import hard_cases

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
i, o, m = snakemake.input, snakemake.output, snakemake.params.material
truth = json.loads(Path(i.truth).read_text())
fit = json.loads(Path(i.material).read_text())
per_load, friction = pd.read_csv(i.per_load), io.read_friction(i.friction)
branch, peclet = pd.read_csv(i.branch), pd.read_csv(i.peclet)
middle_load_N = float(np.median(snakemake.params.loads_mN)) * 1e-3
tables = {
    # the set-up from the fit's material.json; Ẽ and κ the truth (params.material)
    "hard_cases": hard_cases(R=fit["R_m"], e0=fit["e0_m"], E_tilde=m["E_tilde_Pa"], kappa=m["kappa_m4_per_N_s"],
                             Fn=middle_load_N),
    "claims": claims_from_files(truth=i.truth, per_load=i.per_load, material=i.material, friction=i.friction,
                                peclet=i.peclet, branch=i.branch, sliding_paper=i.sliding_paper,
                                guides=i.guides, pe_law=i.pe_law, contact_bench=i.contact_bench),
    "coverage": report.coverage_summary(pd.read_csv(i.coverage)),
    "recovered": report.recovered_table(truth, per_load, fit),
    "peclet_check": report.peclet_check(peclet, truth),
    "speed_ratios": report.speed_ratios(pd.read_csv(i.baselines)),
    "closure": report.closure_table(branch),
}
for name, table in tables.items():
    io.write_csv(table, getattr(o, name), float_format="%.6g" if name == "hard_cases" else "%.10g")
    print(f"== {name}\n{table.to_string()}")
io.write_json(report.closure_summary(tables["closure"]), o.closure_json)
