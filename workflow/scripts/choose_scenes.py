"""Rule choose_scenes: the load and velocity of each figure scene (Figs. 3, 4, 5 inset), from the data and fits."""
import json
import sys

from poroslide.material import Material
from poroslide.pipeline import io
from poroslide.pipeline.scene_choice import choose_scenes

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
p = snakemake.params
fit = io.read_result_json(snakemake.input.material, keys=io.FIT_MATERIAL_KEYS, rule="fit_indentation")
material = Material.from_config(dict(R_m=p.R_m, e0_m=p.e0_m, **fit))
choice = choose_scenes(io.read_friction(snakemake.input.friction), material, settings=p.figures or {},
                       cavitation_loads_mN=p.cavitation_loads_mN, cavitation_Pa=p.cavitation_MPa * 1e6, rtol=p.rtol)
io.write_json(choice, snakemake.output.choice)
print(json.dumps(choice, indent=2))
