"""Rule fit_indentation: per-load and joint fits of the indentation curves, with the config's set-up
(params.setup: R_m, e0_m), which material.json carries on to the rules after the fit.

A fit that ran but is not usable (success false: τ outside the sampled times, parameters
not identified, ...) stops the rule with its reason, before anything is written.
"""
import sys
import warnings

from poroslide.pipeline.derived.analysis import fit_indentation_table
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
warnings.simplefilter("always")  # degraded fits: one line each in the log
p = snakemake.params
df = io.read_indentation(snakemake.input.indentation)
per_load, material = fit_indentation_table(df, R=p.setup["R_m"], e0=p.setup["e0_m"], fit_offset=p.fit_offset,
                                             check_plausible=p.check_plausible)
print(per_load.to_string())
print(material)
failed = [f"load_mN={io.fmt(r.load_mN)}: {r.message}" for r in per_load.itertuples() if not r.success]
if not material["success"]:
    failed.append(f"joint fit: {material['message']}")
if failed:
    message = f"{snakemake.input.indentation}: indentation fit failed at {failed[0]}"
    print(message, file=sys.__stderr__)
    sys.exit(message)
# 17 digits: the loads are read back and matched exactly against the friction data's
io.write_csv(per_load, snakemake.output.per_load, float_format="%.17g")
io.write_json(material, snakemake.output.material)
