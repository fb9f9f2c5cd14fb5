"""Rule fit_replicate: one chunk of seeds of the calibration study, at every noise level."""

import numpy as np

from poroslide.material import Material
from poroslide.pipeline.derived.analysis import replicate_chunk, write_replicate_rows
from poroslide.pipeline.workflow import joblog

joblog.to_log(snakemake.log[0])
p = snakemake.params
material = Material.from_config(p.material)
ind = p.indentation
times = np.geomspace(ind["t_min_s"], ind["t_max_s"], ind["n_times"])
seeds = range(int(snakemake.wildcards.first), int(snakemake.wildcards.last) + 1)
rows = replicate_chunk(material, np.asarray(p.loads_mN, float) * 1e-3, times, seeds=seeds,
                       noise_levels_m=[noise * 1e-6 for noise in p.noise_a_um], fit_offset=ind["fit_offset"])
write_replicate_rows(rows, snakemake.output.rows)
print(f"seeds {seeds.start}..{seeds.stop - 1}: {len(rows)} rows")
