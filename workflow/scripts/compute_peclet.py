"""Rule compute_peclet: Pe, a/a0, zeta and Ft/Fn of every friction datum.

Friction data whose contact shape cannot be at the velocities the indentation fit gives them (a
round contact far above v_c, a crescent far below: a unit mistake in v or t) stop the rule with the
likely mistake, before anything is written, unless the config's check_plausibility is false (then
a warning).
"""
import sys
import warnings

from poroslide.pipeline.derived.analysis import peclet_mismatch, peclet_table
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
per_load, _ = io.read_fit(snakemake.input.per_load, snakemake.input.material)
table = peclet_table(io.read_friction(snakemake.input.friction), per_load)
why = peclet_mismatch(table, snakemake.input.friction)
if why and snakemake.params.plausible:
    message = f"input error: {why}; if this range is intended, set check_plausibility: false"
    print(message, file=sys.__stderr__)
    sys.exit(message)
if why:
    warnings.warn(why, io.DataWarning, stacklevel=1)  # the script's top level: the warning points here
io.write_csv(table, snakemake.output.peclet)
print(table.to_string())
