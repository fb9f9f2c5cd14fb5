"""Rule choose_scenes: the load and velocity of each figure scene (Figs. 3, 4, 5 inset), from the data
and fits (the set-up and the fitted material from material.json)."""
import json

from poroslide.material import Material
from poroslide.pipeline.derived.scene_choice import choose_scenes
from poroslide.pipeline.workflow import io, joblog

joblog.to_log(snakemake.log[0])
p = snakemake.params
material = Material.from_config(io.read_material(snakemake.input.material))
choice = choose_scenes(io.read_friction(snakemake.input.friction), material, settings=p.figures,
                       cavitation_loads_mN=p.cavitation_loads_mN, cavitation_Pa=p.cavitation_MPa * 1e6,
                       rtol=p.rtol)
io.write_json(choice, snakemake.output.choice)
print(json.dumps(choice, indent=2))
