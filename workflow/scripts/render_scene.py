"""Rule render_scene: one contact image at a load [mN] and velocity [mm/s] (fitted material), with its truth."""
import sys

import poroslide
from poroslide.pipeline import io
from poroslide.scenes import Camera, measure, render
from poroslide.material import Material

sys.stderr = sys.stdout = open(snakemake.log[0], "w")
p, w = snakemake.params, snakemake.wildcards
fit = io.read_result_json(snakemake.input.material, keys=io.FIT_MATERIAL_KEYS, rule="fit_indentation")
material = Material(p.R_m, p.e0_m, fit["E_tilde_Pa"], fit["kappa_m4_per_N_s"])
Fn, v = float(w.load) * 1e-3, float(w.v) * 1e-3
sc = material.scales(Fn)
contact = poroslide.contact_at_velocity(v / float(sc.v_c), rtol=p.rtol)
camera = Camera(pixel=p.scenes["pixel_um"] * 1e-6)
scene = render(contact, a0=float(sc.a0), R=material.R, p0=float(sc.p0), camera=camera,
               crescent_gap=p.scenes["crescent_gap_nm"] * 1e-9, cavitation_pressure=p.scenes["cavitation_MPa"] * 1e6,
               seed=p.seed)
meas = measure(scene.image, camera.pixel, material.R)
io.write_npz(snakemake.output.scene, image=scene.image, pixel_m=camera.pixel, a_m=scene.a, b_m=scene.b,
             a_measured_m=meas.a, b_measured_m=meas.b, cavity=scene.cavity, pe=contact.pe, zeta=contact.zeta,
             abar=contact.abar, load_mN=float(w.load), v_mm_s=float(w.v), a0_m=float(sc.a0),
             cavitation_MPa=float(p.scenes["cavitation_MPa"]), p0_Pa=float(sc.p0))
print(dict(pe=contact.pe, zeta=contact.zeta, cavity=scene.cavity, a=scene.a, a_measured=meas.a, b=scene.b,
           b_measured=meas.b))
