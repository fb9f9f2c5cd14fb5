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
scene_npz = "results/scenes/F1000_v0.05.npz"
png = "results/figures/fig03_cavitation.png"
pdf = "results/figures/fig03_cavitation.pdf"

# %% [markdown]
# # Figure 3: cavitation at the trailing edge
#
# **What it shows.** A contact image at a load and velocity where the pore pressure at the rear of the
# contact falls below the cavitation threshold, with the cavity drawn at the trailing edge.
#
# **The paper's caption**, in a sentence: a contact image showing cavitation at the trailing edge at 1
# N and 0.05 mm s⁻¹, the substrate moving from bottom to top.
#
# **What differs from the paper:** the image is a rendering of the model's contact, not a photograph,
# and the cavity is drawn where the computed pore pressure is below a threshold; in the model the most
# negative pressure occurs near v<sub>c</sub>, so cavitation appears below rather than above a
# velocity.

# %%
from IPython.display import Markdown

from poroslide.pipeline.summary import data_note

Markdown(data_note(scene_npz=scene_npz))

# %%
import numpy as np

import poroslide
from poroslide.pipeline import figures

plt = figures.style()
z = np.load(scene_npz)
image = z["image"]
pixel = float(z["pixel_m"])
load_mN, v_mm_s = float(z["load_mN"]), float(z["v_mm_s"])
CAVITATION_MPA = float(z["cavitation_MPa"])  # the threshold the scene was rendered with (config scenes.cavitation_MPa)
HALF = 160               # half-width of the crop [px]
BAR_UM = 100.0           # scale bar [µm]

# %%
n = image.shape[0]
c = n // 2
fig, ax = plt.subplots(figsize=(4.2, 4.2))
crop = figures.show_scene(ax, image, pixel, half=HALF, bar_um=BAR_UM)
# the cavity: the saturated spot inside the contact (brighter than any Newton ring)
cav = np.argwhere(crop > 3600)
cav_row, cav_col = cav.mean(axis=0) if len(cav) else (np.nan, np.nan)
if len(cav):
    ax.annotate("cavity", xy=(cav_col + 6, cav_row - 4), xytext=(cav_col + 95, cav_row - 85),
                color="white", fontsize=9, ha="center",
                arrowprops=dict(arrowstyle="-|>", color="white", lw=1.5, shrinkA=2, shrinkB=2))
ax.text(HALF, 12, "trailing edge", color="white", ha="center", va="top", fontsize=8)
ax.text(HALF, 2 * HALF - 12, "leading edge", color="white", ha="center", va="bottom", fontsize=8)
ax.set_title(f"$F_n$ = {load_mN / 1000:g} N, $v$ = {v_mm_s:g} mm s$^{{-1}}$", fontsize=10)
fig.tight_layout()
figures.save(fig, png, pdf)

# %% [markdown]
# ## Details
#
# Paper's caption: *Contact image showing cavitation at the trailing edge (Fₙ = 1 N,
# v = 0.05 mm s⁻¹). The coated glass substrate is moving from bottom to top with respect to
# the fixed glass lens.*
#
# The image is not a photograph: it is the workflow's contact scene, rendered from the model by
# `poroslide.scenes` (600 × 600 px, 12 bit, white-light Newton rings outside the contact, the
# lost-contact crescent at the trailing edge, camera noise). A cavity (bright vapour pocket) is
# drawn where the pore pressure of the computed steady contact falls below the cavitation
# threshold, p < −6 MPa by default (the workflow's config key `scenes.cavitation_MPa`). Here the
# image is shown in grey levels 0–4095, cropped around the contact, with a scale bar; the arrow on
# the left gives the substrate's motion (bottom to top), so the trailing edge is at the top.

# %% [markdown]
# Check of the cavitation criterion: the pore pressure of the steady contact at this scene's Péclet
# number along the trailing half of the sliding axis (y = 0), in MPa, with
# p = p̄ · 2Fₙ/(π a₀²), against the threshold.

# %%
contact = poroslide.contact_at_peclet(float(z["pe"]))
a0 = float(z["a0_m"])
p0 = 2 * load_mN * 1e-3 / (np.pi * a0**2)
x = np.linspace(-contact.zeta * contact.abar, 0.0, 401)
p = contact.pressure(x, 0 * x) * p0
k = int(np.argmin(p))
print(f"Pe = {float(z['pe']):.3g}, a/a0 = {contact.abar:.3f}, zeta = {contact.zeta:.3f}")
print(f"min p = {p[k] / 1e6:.2f} MPa at x/a = {x[k] / contact.abar:.2f} (threshold -{CAVITATION_MPA:g} MPa); "
      f"cavity in the scene: {bool(z['cavity'])}")
print(f"cavity seen at {(c - HALF + cav_row - (n - 1) / 2) * pixel * 1e6:.0f} µm from the centre along the "
      f"sliding axis (image up = trailing side); rear edge of the contact at {-float(z['b_m']) * 1e6:.0f} µm")
print(f"true a, b = {float(z['a_m']) * 1e6:.1f}, {float(z['b_m']) * 1e6:.1f} µm; measured on the image "
      f"a, b = {float(z['a_measured_m']) * 1e6:.1f}, {float(z['b_measured_m']) * 1e6:.1f} µm")

# %% [markdown]
# Differences from the paper. The paper sees cavitation only for Fₙ ≥ 700 mN, above about
# 0.1 mm s⁻¹ at 700 mN and 0.05 mm s⁻¹ at 1 N; the threshold of 6 MPa was chosen so that
# this model reproduces the 1 N onset at 0.05 mm s⁻¹ and never cavitates at 600 mN (the
# printed minimum pressure is only slightly below −6 MPa, so the cavity is small). The cavity's
# shape is a rendering choice (a bright region where p < −6 MPa), not a model of bubble
# growth. Where the cavity sits on the sliding axis, `poroslide.scenes.measure` takes its bright
# edge as the rear contact edge, so the *measured* b of this image (printed above) is shorter
# than the true rear semi-axis; the cavitating scenes are not used for the friction dataset.
