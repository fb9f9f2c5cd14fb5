"""Rule generate_synthetic: indentation and friction datasets and the truth."""

import numpy as np

from poroslide import synthetic
from poroslide.friction import alpha_linear
from poroslide.material import Material
from poroslide.pipeline.workflow import io, joblog
from poroslide.scenes import Camera

joblog.to_log(snakemake.log[0])
p = snakemake.params
m = p.material
material = Material.from_config(m)
loads = np.asarray(p.loads_mN, float) * 1e-3
ind = p.indentation
times = np.geomspace(ind["t_min_s"], ind["t_max_s"], ind["n_times"])
indentation = synthetic.indentation_dataset(material, loads, times, noise_a_m=ind["noise_a_um"] * 1e-6,
                                            seed=p.seed, loading_offset_s=ind["loading_offset_s"])
fr = p.friction
friction = synthetic.friction_dataset(material, loads, np.asarray(p.velocities_mm_s, float) * 1e-3,
                                      noise_Ft_rel=fr["noise_Ft_rel"], noise_ab_m=fr["noise_ab_um"] * 1e-6,
                                      seed=p.seed, alpha=alpha_linear(fr["alpha0"]), rtol=p.rtol,
                                      radii=fr["radii"],
                                      camera=Camera(pixel=p.scenes["pixel_um"] * 1e-6),
                                      crescent_gap=p.scenes["crescent_gap_nm"] * 1e-9,
                                      near_vc=synthetic.near_vc_setting(fr))
truth = synthetic.truth(material, loads)
truth.update(seed=p.seed, noise=dict(indentation_a_um=ind["noise_a_um"], friction_Ft_rel=fr["noise_Ft_rel"],
                                     friction_ab_um=fr["noise_ab_um"]), friction_radii=fr["radii"],
             alpha0=fr["alpha0"])
io.write_csv(indentation, snakemake.output.indentation)
io.write_csv(friction, snakemake.output.friction)
io.write_json(truth, snakemake.output.truth)
print(f"wrote {len(indentation)} indentation rows, {len(friction)} friction rows")
