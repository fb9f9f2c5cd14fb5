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
scene_low_npz = "results/scenes/contact_low.npz"
scene_high_npz = "results/scenes/contact_high.npz"
e0_m = 3e-6  # film thickness [m] (the workflow passes the fit's, material.json)
png = "results/figures/fig04_contact_images.png"
pdf = "results/figures/fig04_contact_images.pdf"
axes_json = "results/figures/fig04_contact_images.axes.json"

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
# paper measures, and can fall below the incompressible-layer bound (dashed circle, drawn only where
# the contact is wide enough against the film for that bound to hold; the page says).

# %%
import numpy as np
import pandas as pd

from poroslide import incompressible
from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(scene_low_npz=scene_low_npz, scene_high_npz=scene_high_npz)
scenes = [run.scene_low, run.scene_high]
pixel = float(scenes[0]["pixel_m"])
# crop: 1.5 a0
half = int(min(scenes[0]["image"].shape[0] // 2, np.ceil(1.5 * float(scenes[0]["a0_m"]) / pixel)))
bar_um = figures.scale_bar_um(2 * half * pixel)

# %%
fig, axes = plt.subplots(2, 1, figsize=(3.4, 6.9))
for ax, z in zip(axes, scenes, strict=True):
    image, pixel = z["image"], float(z["pixel_m"])
    figures.show_scene(ax, image, pixel, half=half, bar_um=bar_um, fontsize=8, arrow_lw=1.8,
                       arrow=((0.07 * 2 * half, 0.23 * 2 * half), (0.07 * 2 * half, 0.77 * 2 * half)))
    ax.set_title(f"$F_n$ = {float(z['load_mN']):g} mN, "
                 f"$v$ = {tables.number(float(z['v_mm_s']), 3)} mm s$^{{-1}}$", fontsize=10)
    ax.text(half, 10, "trailing edge", color="white", ha="center", va="top", fontsize=7)
    ax.text(half, 2 * half - 10, "leading edge", color="white", ha="center", va="bottom", fontsize=7)
    bound, a0 = float(z["abar_incompressible"]), float(z["a0_m"])
    if incompressible.is_valid(bound * a0, e0_m) and float(z["abar"]) < bound:  # a smaller contact: draw it
        r_bound = bound * a0 / pixel
        ax.add_patch(plt.Circle((half - 0.5, half - 0.5), r_bound, fill=False, ls="--", lw=1.0,
                                color="#ffd24d"))
        ax.text(half - 0.5 + 0.72 * r_bound, half - 0.5 + 0.72 * r_bound,
                f"incompressible\nbound a/a$_0$ = {bound:.2f}",
                color="#ffd24d", fontsize=6.5, ha="left", va="top")
    if float(z["zeta"]) < 1:
        # middle of the crescent on the sliding axis, between the rear contact line and the circle of radius a
        r_mid = half - 0.5 * (float(z["a_m"]) + float(z["b_m"])) / pixel
        ax.annotate("", xy=(half + 4, r_mid), xytext=(half + 0.5 * half, r_mid - 0.5 * half),
                    arrowprops=dict(arrowstyle="-|>", color="white", lw=2.2, mutation_scale=16, shrinkB=1))
nbkit.finish(fig, png, pdf, axes_json)
z = scenes[-1]
bound, a0 = float(z["abar_incompressible"]), float(z["a0_m"])
width = bound * a0 / e0_m
if not incompressible.is_valid(bound * a0, e0_m):
    nbkit.say(f"The incompressible-layer bound is not drawn: at {float(z['load_mN']):g} mN its thin-layer "
              f"contact is only {width:.1f} film thicknesses wide (a/e₀), below the "
              f"{incompressible.VALID_A_OVER_E0:g} where that formula is within "
              f"{100 * incompressible.TOLERANCE:g} % of the finite layer's (`poroslide.incompressible`), so "
              f"its a/a₀ = {bound:.2f} is no bound here.")
elif float(z["abar"]) >= bound:
    nbkit.say(f"The incompressible-layer bound (a/a₀ = {bound:.2f}) is not drawn: the fast contact, "
              f"a/a₀ = {float(z['abar']):.2f}, stays above it.")
else:
    nbkit.say(f"The fast contact, a/a₀ = {float(z['abar']):.2f}, is smaller than the incompressible-layer "
              f"bound a/a₀ = {bound:.2f} (dashed circle; a/e₀ = {width:.1f}, in its range of validity): "
              "this model, which has no incompressible limit, shrinks the contact further than an "
              "undrained film could.")

# %% [markdown]
# ## Details
#
# Paper's caption: *Contact images under steady state sliding (Fₙ = 600 mN). top:
# v = 10⁻³ mm s⁻¹; bottom: v = 1 mm s⁻¹. The coated glass substrate is moving from
# bottom to top with respect to the fixed glass lens. As indicated by the white arrow, a loss of
# contact at the trailing edge is evidenced for v = 1 mm s⁻¹. Rings are fringes of equal
# thickness in white light.*
#
#  The two images are the workflow's contact scenes, rendered from the model with the fitted material
# by `poroslide.scenes` (600 × 600 px, 12 bit; here cropped identically around the contact and shown
# on the same grey scale, 0–4095, with the same scale bar). Their load and velocities (titles) are
# chosen by the rule `choose_scenes`: the largest load of the data at its slowest and fastest
# velocity, unless the config's `scenes.figures` fixes them. The white arrow points at the lost-contact
# crescent: the grey band between the computed rear contact line and the circle of the front radius a, at the
# top of the image (the trailing edge). The table gives the true a, b, ζ = b/a of each scene and those
# measured back on the image by `poroslide.scenes.measure`.
#
# The dashed yellow circle, drawn only where the contact is smaller and the bound valid, is the paper's
# lower bound on the contact: the contact of the same film if it were an incompressible elastic layer
# (no time to drain), a/a₀ from `poroslide.incompressible` (thin bonded layer, no shear at the sphere,
# the paper's ν = 0.45, the fitted Ẽ; table column a_over_a0_incompressible, "—" where the formula does
# not hold). That thin-layer formula
# holds for contacts much wider than the film: measured against both contacts solved for a film of
# finite thickness, it is within 10 % for a/e₀ ≥ 20 and far off below (at a/e₀ < 9.4 it exceeds 1),
# so it is drawn only there (column a incompressible/e0). The paper computes its bound with Perriot's layered
# model and finds that the measured contacts stay above it; this model has no incompressible limit.

# %%
table = pd.DataFrame([{
    "v_mm_s": float(z["v_mm_s"]), "Pe": float(z["pe"]),
    "a_true_um": float(z["a_m"]) * 1e6, "a_measured_um": float(z["a_measured_m"]) * 1e6,
    "b_true_um": float(z["b_m"]) * 1e6, "b_measured_um": float(z["b_measured_m"]) * 1e6,
    "zeta_true": float(z["b_m"]) / float(z["a_m"]),
    "zeta_measured": float(z["b_measured_m"]) / float(z["a_measured_m"]),
    "a_over_a0": float(z["abar"]),
    # the thin-layer bound only where it holds (as the figure draws it); "—" where a/e₀ is too small
    "a_over_a0_incompressible": (float(z["abar_incompressible"]) if incompressible.is_valid(
        float(z["abar_incompressible"]) * float(z["a0_m"]), e0_m) else np.nan),
    "a_incompressible_over_e0": float(z["abar_incompressible"]) * float(z["a0_m"]) / e0_m,
} for z in scenes])
tables.auto(table, digits=3)

# %% [markdown]
# Differences from the paper. The paper's images are RICM photographs; these are renderings of this
# project's model. Where the fast scene is above v<sub>c</sub> (Pe > 1 in the table), both show a smaller
# contact and a loss of contact at the trailing edge, with a circular leading edge; below v<sub>c</sub> the
# contact stays the static disk and no crescent is drawn. Far above v<sub>c</sub> the model's contact is
# smaller and more asymmetric than the paper's: the paper measures ζ no lower than about 0.7
# and rising again at the highest velocities, and notes that the model overestimates the size
# reduction and cannot capture the return to a circular contact (incompressible layer).
