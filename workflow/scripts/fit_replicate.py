"""Rule fit_replicate: one seed of the calibration study, at every noise level."""
import sys

import numpy as np
import pandas as pd

from poroslide import io
from poroslide.analysis import replicate_fits
from poroslide.synthetic import Material

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
p = snakemake.params
m = p.material
material = Material(m["R_m"], m["e0_m"], m["E_tilde_Pa"], m["kappa_m4_per_N_s"])
ind = p.indentation
times = np.geomspace(ind["t_min_s"], ind["t_max_s"], ind["n_times"])
seed = int(snakemake.wildcards.seed)
rows = []
for k, noise in enumerate(p.noise_a_um):
    rows += replicate_fits(material, np.asarray(p.loads_mN, float) * 1e-3, times, seed=seed * 1000 + k,
                           noise_a_m=noise * 1e-6, fit_offset=ind["fit_offset"])
io.write_csv(pd.DataFrame(rows), snakemake.output.rows, float_format="%.12g")
