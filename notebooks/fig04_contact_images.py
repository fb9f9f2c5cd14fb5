# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% tags=["parameters"]
scene_low_npz = "results/scenes/F600_v0.001.npz"
scene_high_npz = "results/scenes/F600_v1.npz"
png = "results/figures/fig04_contact_images.png"
pdf = "results/figures/fig04_contact_images.pdf"

# %% [markdown]
# # Figure 4: contact images under steady sliding
#
# **What it shows.** Two contact images at one load, at a slow and a fast velocity: above
# v<sub>c</sub> the contact shrinks and loses contact at its trailing edge while the leading edge
# stays circular.
#
# **The paper's caption**, in a sentence: contact images under steady sliding at 600 mN, at 10⁻³ and 1
# mm s⁻¹; at 1 mm s⁻¹ a loss of contact at the trailing edge (white arrow); the rings are fringes of
# equal thickness.
#
# **What differs from the paper:** the images are renderings of the model's contacts, not RICM
# photographs; far above v<sub>c</sub> the model's contact is smaller and more asymmetric than the
# paper measures.

# %%
from IPython.display import Markdown

from poroslide.pipeline.summary import data_note

Markdown(data_note(scene_low_npz=scene_low_npz, scene_high_npz=scene_high_npz))

# %%
import numpy as np
import pandas as pd

from poroslide.pipeline import figures, tables

plt = figures.style()
scenes = [np.load(scene_low_npz), np.load(scene_high_npz)]
HALF = 150               # half-width of the crop [px]
BAR_UM = 100.0           # scale bar [µm]

# %%
fig, axes = plt.subplots(2, 1, figsize=(3.4, 6.9))
for ax, z in zip(axes, scenes):
    image, pixel = z["image"], float(z["pixel_m"])
    figures.show_scene(ax, image, pixel, half=HALF, bar_um=BAR_UM, fontsize=8, arrow=((22, 70), (22, 230)),
                       arrow_lw=1.8)
    ax.set_title(f"$F_n$ = {float(z['load_mN']):g} mN, $v$ = {float(z['v_mm_s']):g} mm s$^{{-1}}$", fontsize=10)
    if float(z["zeta"]) < 1:
        # middle of the crescent on the sliding axis, between the rear contact line and the circle of radius a
        r_mid = HALF - 0.5 * (float(z["a_m"]) + float(z["b_m"])) / pixel
        ax.annotate("", xy=(HALF + 4, r_mid), xytext=(HALF + 75, r_mid - 75),
                    arrowprops=dict(arrowstyle="-|>", color="white", lw=2.2, mutation_scale=16, shrinkB=1))
fig.tight_layout()
figures.save(fig, png, pdf)

# %% [markdown]
# ## Details
#
# Paper's caption: *Contact images under steady state sliding (Fₙ = 600 mN). top:
# v = 10⁻³ mm s⁻¹; bottom: v = 1 mm s⁻¹. The coated glass substrate is moving from
# bottom to top with respect to the fixed glass lens. As indicated by the white arrow, a loss of
# contact at the trailing edge is evidenced for v = 1 mm s⁻¹. Rings are fringes of equal
# thickness in white light.*
#
# The two images are the workflow's contact scenes, rendered from the model by `poroslide.scenes`
# (600 × 600 px, 12 bit; here cropped identically around the contact and shown on the same grey
# scale, 0–4095, with the same scale bar). The white arrow points at the lost-contact crescent:
# the grey band between the computed rear contact line and the circle of the front radius a,
# at the top of the image (the trailing edge). The table gives the true a, b, ζ = b/a of
# each scene and those measured back on the image by `poroslide.scenes.measure`.

# %%
table = pd.DataFrame([{
    "v_mm_s": float(z["v_mm_s"]), "Pe": float(z["pe"]),
    "a_true_um": float(z["a_m"]) * 1e6, "a_measured_um": float(z["a_measured_m"]) * 1e6,
    "b_true_um": float(z["b_m"]) * 1e6, "b_measured_um": float(z["b_measured_m"]) * 1e6,
    "zeta_true": float(z["b_m"]) / float(z["a_m"]),
    "zeta_measured": float(z["b_measured_m"]) / float(z["a_measured_m"]),
} for z in scenes])
tables.auto(table, digits=3)

# %% [markdown]
# Differences from the paper. The paper's images are RICM photographs; these are renderings of this
# project's model. Both show a reduction of the contact size at 1 mm s⁻¹ and a loss of contact
# at the trailing edge, with a circular leading edge. The model's contact at 1 mm s⁻¹
# (Pe ≈ 450, table) is much smaller and more asymmetric than the paper's: here
# a/a₀ ≈ 0.46 and ζ ≈ 0.47, whereas the paper measures ζ no lower than
# about 0.7 and rising again at the highest velocities, and notes that the model overestimates the
# size reduction and cannot capture the return to a circular contact (incompressible layer).
