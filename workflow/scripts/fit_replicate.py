"""Rule fit_replicate: one seed of the calibration study, at every noise level."""
import sys

import numpy as np
import pandas as pd

from poroslide.pipeline import io
from poroslide.pipeline.analysis import replicate_fits
from poroslide.material import Material

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
p = snakemake.params
m = p.material
material = Material.from_config(m)
ind = p.indentation
times = np.geomspace(ind["t_min_s"], ind["t_max_s"], ind["n_times"])
seed = int(snakemake.wildcards.seed)
rows = []
for k, noise in enumerate(p.noise_a_um):
    rows += replicate_fits(material, np.asarray(p.loads_mN, float) * 1e-3, times, seed=seed * 1000 + k,
                           noise_a_m=noise * 1e-6, fit_offset=ind["fit_offset"])
io.write_csv(pd.DataFrame(rows), snakemake.output.rows, float_format="%.12g")
