"""Rule sliding_replicates: coverage of the sliding fit's v_c and κ over noisy copies of one clean
dataset (radii = model + noise), and over the replicates whose radii were measured on images (rule
sliding_image_replicates)."""

import numpy as np
import pandas as pd

from poroslide.friction import alpha_linear
from poroslide.material import Material
from poroslide.pipeline.derived.sliding import coverage, replicate_rows
from poroslide.pipeline.workflow import io, joblog
from poroslide.synthetic import friction_dataset, near_vc_setting

joblog.to_log(snakemake.log[0])
p = snakemake.params
material = Material.from_config(p.material)
alpha = alpha_linear(p.alpha0)
clean = pd.DataFrame(friction_dataset(material, np.asarray(p.loads_mN, float) * 1e-3,
                                      np.asarray(p.velocities_mm_s, float) * 1e-3, noise_Ft_rel=0.0,
                                      radii="noise",
                                      noise_ab_m=0.0, seed=0, alpha=alpha, rtol=p.rtol,
                                      near_vc=near_vc_setting(p.friction)))
rows = []
for k, noise in enumerate(p.noise_ab_um):
    for seed in range(p.n):
        rows += replicate_rows(clean, material, seed=seed * 1000 + k, noise_ab_m=noise * 1e-6,
                               noise_Ft_rel=p.noise_Ft_rel, mode=p.mode, alpha=alpha)
rows = pd.concat([pd.DataFrame(rows)] + [pd.read_csv(f) for f in snakemake.input.images], ignore_index=True)
table = coverage(rows)
io.write_csv(rows, snakemake.output.replicates, float_format="%.12g")
io.write_csv(table, snakemake.output.coverage)
print(table.to_string())
