"""Rule sliding_image_replicates: the sliding calibration on radii measured on images: `n` friction
datasets whose a and b are measured on contact images rendered with one camera's noise (the set-up
from the config), each fitted per load and jointly with the images' standard errors."""
import numpy as np
import pandas as pd

from poroslide.friction import alpha_linear
from poroslide.material import Material
from poroslide.pipeline.derived.sliding import IMAGE_REPLICATE_COLUMNS, image_replicate_rows
from poroslide.pipeline.workflow import io, joblog
from poroslide.scenes import Camera
from poroslide.synthetic import near_vc_setting

joblog.to_log(snakemake.log[0])
p = snakemake.params
material = Material.from_config(p.material)
camera = Camera(pixel=p.pixel_um * 1e-6, photons_full_scale=float(p.camera["photons_full_scale"]),
                read_noise=float(p.camera["read_noise"]))
images = {}  # each scene's noise-free image, rendered once: the replicates draw the camera's noise only
rows = []
for k in range(p.n):
    rows += image_replicate_rows(material, np.asarray(p.loads_mN, float) * 1e-3,
                                 np.asarray(p.velocities_mm_s, float) * 1e-3, camera=camera,
                                 seed=int(np.random.SeedSequence([int(p.seed), 7, k]).generate_state(1)[0]),
                                 crescent_gap=p.crescent_gap_nm * 1e-9,
                                 noise_Ft_rel=p.noise_Ft_rel, near_vc=near_vc_setting(p.friction),
                                 rtol=p.rtol,
                                 mode=p.mode, alpha=alpha_linear(p.alpha0), images=images)
# no replicate identified v_c (every velocity at or below it): the table has its columns and no rows
rows = pd.DataFrame(rows, columns=IMAGE_REPLICATE_COLUMNS)
io.write_csv(rows, snakemake.output.rows, float_format="%.12g")
print(rows.groupby(["quantity", "load_mN"], dropna=False).size().to_string() if len(rows) else
      "no replicate identified v_c")
