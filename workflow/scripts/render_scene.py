"""Rule render_scene: the contact image of one figure scene (load, velocity from choose_scenes; the set-up and
the fitted material from material.json), from one solve of its contact."""
import json
from pathlib import Path

import poroslide
from poroslide.incompressible import bound_ratio
from poroslide.material import Material
from poroslide.pipeline.derived.scene_choice import min_pressure
from poroslide.pipeline.workflow import io, joblog
from poroslide.scenes import Camera, measure, render

joblog.to_log(snakemake.log[0])
p = snakemake.params
choices = json.loads(Path(snakemake.input.choice).read_text())
choice = choices[snakemake.wildcards.role]
suction = choices["cavitation_suction"] if snakemake.wildcards.role == "cavitation" else None
material = Material.from_config(io.read_material(snakemake.input.material))
load_mN, v_mm_s = choice["load_mN"], choice["v_mm_s"]
sc = material.scales(load_mN * 1e-3)
contact = poroslide.contact_at_velocity(v_mm_s * 1e-3 / float(sc.v_c), rtol=p.rtol)
camera = Camera(pixel=p.scenes["pixel_um"] * 1e-6)
scene = render(contact, a0=float(sc.a0), R=material.R, p0=float(sc.p0), camera=camera,
               crescent_gap=p.scenes["crescent_gap_nm"] * 1e-9,
               cavitation_pressure=p.scenes["cavitation_MPa"] * 1e6,
               seed=p.seed)
meas = measure(scene.image, camera.pixel, material.R)
min_p = min_pressure(contact, sc.p0)
abar_incompressible = float(bound_ratio(material.R, material.e0, material.E_tilde, load_mN * 1e-3)[0])
io.write_npz(snakemake.output.scene, image=scene.image, pixel_m=camera.pixel, a_m=scene.a, b_m=scene.b,
             a_measured_m=meas.a, b_measured_m=meas.b, crescent_measured=meas.crescent, cavity=scene.cavity,
             pe=contact.pe, zeta=contact.zeta, abar=contact.abar, load_mN=load_mN, v_mm_s=v_mm_s,
             a0_m=float(sc.a0), v_c_mm_s=float(sc.v_c) * 1e3,
             cavitation_MPa=float(p.scenes["cavitation_MPa"]),
             p0_Pa=float(sc.p0), min_pressure_Pa=min_p, abar_incompressible=abar_incompressible,
             chosen=choice["chosen"],
             **({} if suction is None else dict(suction_v_mm_s=suction["v_mm_s"],
                                                suction_min_pressure_Pa=suction["min_pressure_Pa"])))
print(dict(choice, pe=contact.pe, zeta=contact.zeta, cavity=scene.cavity, a=scene.a, a_measured=meas.a,
           b=scene.b,
           b_measured=meas.b, min_pressure_MPa=min_p / 1e6))
