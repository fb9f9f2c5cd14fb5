"""Rule figure_tables: the power laws the figures draw (Fig. 2 guides and peaks, the one v_c of the arrows of
Figs. 2 and 5; Fig. 6 fit below Pe = 1, with whether each peak is inside the data), the incompressible-layer
bound on a/a0 per data load with its range of validity (Figs. 4, 6; the set-up and the fitted Ẽ from
material.json), and the trend of ζ with v (Fig. 5)."""

import pandas as pd

from poroslide import paper
from poroslide.pipeline.derived.analysis import incompressible_validity, interior_peaks, zeta_falls
from poroslide.pipeline.derived.regimes import friction_guides
from poroslide.pipeline.derived.report_tables import (
    friction_power_laws,
    incompressible_bounds,
    peclet_power_law,
    zeta_trend,
)
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
friction = io.read_friction(snakemake.input.friction)
laws = friction_power_laws(friction)
io.write_csv(laws, snakemake.output.friction_power_laws)
peclet = pd.read_csv(snakemake.input.peclet)
# the paper's reading of its Fig. 2
paper_peaks = {round(F * 1e3, 9): v * 1e3 for F, v in zip(paper.LOADS, paper.V_PEAK, strict=True)}
guides = friction_guides(peclet, paper_peaks, snakemake.params.ft_noise)
io.write_csv(guides, snakemake.output.friction_guides)
pe = interior_peaks(peclet_power_law(peclet, noise=snakemake.params.ft_noise), peclet)
fit = io.read_material(snakemake.input.material)
bounds = incompressible_bounds(fit["R_m"], fit["e0_m"], fit["E_tilde_Pa"], sorted(peclet.load_mN.unique()))
bounds = incompressible_validity(bounds, fit["R_m"], fit["e0_m"], fit["E_tilde_Pa"])
io.write_csv(bounds, snakemake.output.incompressible_bounds)
resolution = snakemake.params.radius_resolution_um
trend = zeta_falls(zeta_trend(pd.read_csv(snakemake.input.friction), resolution), friction, resolution)
io.write_csv(trend, snakemake.output.zeta_trend)
io.write_csv(pe, snakemake.output.peclet_power_law)
print(laws.to_string())
print(guides.to_string())
print(pe.to_string())
print(bounds.to_string())
print(trend.to_string())
