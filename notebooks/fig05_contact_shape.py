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
friction_csv = "data_synthetic/friction.csv"
per_load_csv = "results/fit/per_load.csv"
material_json = "results/fit/material.json"  # not used: the static radii are per load
scene_npz = "results/scenes/F600_v0.1.npz"
png = "results/figures/fig05_contact_shape.png"
pdf = "results/figures/fig05_contact_shape.pdf"

# %% [markdown]
# # Figure 5: contact shape against sliding velocity
#
# **What it shows.** The contact radius a (top) and the asymmetry ζ = b/a (bottom) against the sliding
# velocity for each load, with the static radii a₀ and the friction peaks; the inset shows how a and b
# are measured on an image.
#
# **The paper's caption**, in a sentence: contact radius and asymmetry factor against velocity for
# three loads; arrows at v<sub>c</sub>, open symbols the static radii, dotted lines guides for the
# eye.
#
# **What differs from the paper:** in data drawn from the model ζ decreases monotonically with
# velocity, whereas the paper's ζ falls to about 0.7 and rises again at the highest velocities (which
# the paper says its model cannot capture).

# %%
from IPython.display import Markdown

from poroslide.pipeline.summary import data_note

Markdown(data_note(
    friction_csv=friction_csv,
    per_load_csv=per_load_csv,
    material_json=material_json,
    scene_npz=scene_npz,
))

# %%
import numpy as np
import pandas as pd

from poroslide import scenes
from poroslide.pipeline import figures, tables

plt = figures.style()
R = 25.9e-3  # sphere radius [m]
df = pd.read_csv(friction_csv)
df["zeta"] = df.b_um / df.a_um
static = pd.read_csv(per_load_csv).set_index("load_mN")
z = np.load(scene_npz)
image, pixel = z["image"], float(z["pixel_m"])
m = scenes.measure(image, pixel, R)

# %%
V_LIM = (5e-4, 2.0)
fig, (ax_a, ax_z) = plt.subplots(2, 1, sharex=True, figsize=(5.0, 6.8),
                                    gridspec_kw=dict(hspace=0.08, height_ratios=[1.35, 1.0]))
rows = []
for load, g in df.groupby("load_mN"):
    g = g.sort_values("v_mm_s")
    colour = figures.load_colour(load)
    label = f"$F_n$ = {load:g} mN"
    for ax, col in ((ax_a, "a_um"), (ax_z, "zeta")):
        ax.plot(g.v_mm_s, g[col], ":", color=colour, lw=1)
        ax.plot(g.v_mm_s, g[col], "o", color=colour, mfc=colour, ms=5, label=label)
    a0_um = static.loc[load, "a0_m"] * 1e6
    ax_a.plot(V_LIM[0], a0_um, "o", color=colour, mfc="white", mew=1.5, ms=8, clip_on=False, zorder=5)
    k_peak = int(np.argmax(g.Ft_mN.to_numpy()))
    v_c, a_c = g.v_mm_s.iloc[k_peak], g.a_um.iloc[k_peak]
    ax_a.annotate("", xy=(v_c, a_c + 7), xytext=(v_c, a_c + 30),
                  arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.5))
    rows.append(dict(load_mN=load, v_c_mm_s=v_c, Ft_max_mN=g.Ft_mN.iloc[k_peak], a0_um=a0_um,
                     a_low_um=g.a_um.iloc[0], a_high_um=g.a_um.iloc[-1], zeta_min=g.zeta.min(),
                     v_zeta_min_mm_s=g.v_mm_s.iloc[int(np.argmin(g.zeta.to_numpy()))]))
ax_a.set_xscale("log")
ax_a.set_xlim(*V_LIM)
ax_a.set_ylim(0, 235)
ax_a.set_ylabel("$a$ (µm)")
ax_a.legend(loc="upper right", frameon=False)
ax_z.set_ylim(0.35, 1.1)
ax_z.axhline(1.0, color="0.6", lw=0.6, zorder=0)
ax_z.set_ylabel(r"$\zeta = b/a$")
ax_z.set_xlabel("$v$ (mm s$^{-1}$)")

# inset: how a and b are measured on an image (a across the sliding direction, b along it, rearward)
ins = ax_a.inset_axes([0.012, 0.02, 0.30, 0.365])  # below the lowest data (a < 90 µm) at v < 0.01
n = image.shape[0]
c0 = (n - 1) / 2          # the front arc's centre: the scene's sphere apex, at the image centre
half = int(round(1.3 * m.a / pixel))
lo = int(round(c0)) - half
ins.imshow(image[lo:lo + 2 * half, lo:lo + 2 * half], cmap="gray", vmin=0, vmax=4095)
cc = c0 - lo
a_px, b_px = m.a / pixel, m.b / pixel
seg = dict(color="white", lw=1.4, solid_capstyle="butt")
ins.plot([cc, cc + a_px], [cc, cc], **seg)
ins.plot([cc, cc], [cc, cc - b_px], **seg)
ins.plot(cc, cc, "o", color="white", ms=2.5)
for xs, ys in (([cc + a_px] * 2, [cc - 5, cc + 5]), ([cc - 5, cc + 5], [cc - b_px] * 2)):
    ins.plot(xs, ys, **seg)
ins.text(cc + a_px / 2, cc + 4, "$a$", color="white", ha="center", va="top", fontsize=9)
ins.text(cc - 4, cc - b_px / 2, "$b$", color="white", ha="right", va="center", fontsize=9)
ins.annotate("", xy=(8, 0.25 * half), xytext=(8, 1.0 * half),
             arrowprops=dict(arrowstyle="-|>", color="white", lw=1.0, mutation_scale=8))
ins.set_xticks([])
ins.set_yticks([])
for s in ins.spines.values():
    s.set_color("0.3")

fig.align_ylabels([ax_a, ax_z])
figures.save(fig, png, pdf)
summary = pd.DataFrame(rows)
tables.auto(summary, digits=4)

# %% [markdown]
# ## Details
#
# Paper's caption: *Contact shape as a function of sliding velocity. Top: contact radius a;
# bottom: asymmetry factor ζ = b/a. Red: Fₙ = 50 mN, blue: Fₙ = 200 mN, black:
# Fₙ = 600 mN. The colour arrows correspond to the characteristic velocity v<sub>c</sub> defined from
# the peak in friction force (see Figure 2). In the top figure, open symbols on the left axis
# indicates the equilibrium contact radius measured under a static indentation load. Dotted lines
# are guides for the eye.* The text adds that the inset shows how a (across the sliding
# direction) and b (along it) are measured on a contact image.
#
# Here a and b come from the workflow's friction dataset (measured on rendered contact
# images); the open symbols are the static radii a₀ fitted to the indentation curves
# (`per_load_csv`); each arrow is at the velocity of the largest friction force Fₜ of its load
# (as in Fig. 2); the dotted lines join the points. The inset is the rendered contact image at
# Fₙ = 600 mN, v = 0.1 mm s⁻¹, with a and b measured on it by
# `poroslide.scenes.measure` (R = 25.9 mm) drawn from the front arc's centre.

# %%
print(f"inset scene: Fn = {float(z['load_mN']):g} mN, v = {float(z['v_mm_s']):g} mm/s, Pe = {float(z['pe']):.3g}")
print(f"measured a = {m.a * 1e6:.1f} µm, b = {m.b * 1e6:.1f} µm, zeta = {m.zeta:.3f} "
      f"(true {float(z['a_m']) * 1e6:.1f}, {float(z['b_m']) * 1e6:.1f} µm, {float(z['zeta']):.3f}); "
      f"crescent seen: {m.crescent}")

# %% [markdown]
# Differences from the paper. As in the paper, a stays at its static value a₀ (open symbols)
# and ζ ≈ 1 below v<sub>c</sub>, and a decreases above it. In the synthetic data, which follow
# this project's model, ζ decreases monotonically up to 1 mm s⁻¹ (to about 0.47,
# table above: `zeta_min`, reached at the largest velocity), whereas the paper's ζ first
# decreases to about 0.7 and then increases at the highest velocities, which the paper itself says
# its foundation model cannot capture (the layer becomes incompressible). The friction peaks here
# are at v<sub>c</sub> = 0.02, 0.01 and 0.01 mm s⁻¹ for 50, 200 and 600 mN (table), against the
# paper's 0.04, 0.03 and 0.015 mm s⁻¹; the velocity grid (1, 2, 5 per decade) limits their
# resolution. In the inset the segments start at the image centre, where the scene puts the
# sphere's apex; `measure`'s fitted front-arc centre coincides with it to well under a pixel.
