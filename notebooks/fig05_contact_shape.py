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
guides_csv = "results/tables/friction_guides.csv"
scene_npz = "results/scenes/shape_inset.npz"
zeta_trend_csv = "results/tables/zeta_trend.csv"
synthetic = True  # config synthetic: the data were drawn from this project's model
png = "results/figures/fig05_contact_shape.png"
pdf = "results/figures/fig05_contact_shape.pdf"
axes_json = "results/figures/fig05_contact_shape.axes.json"

# %% [markdown]
# # Figure 5: contact shape against sliding velocity
#
# **What it shows.** The contact radius a (top) and the asymmetry ζ = b/a (bottom) against the sliding
# velocity for each load, with the static radii a₀ and arrows at the friction peaks (where the data have
# one); the inset shows how a and b are measured on an image.
#
# **The paper's caption**, in a sentence: contact radius and asymmetry factor against velocity for
# three loads; arrows at v<sub>c</sub>, open symbols the static radii, dotted lines guides for the
# eye.
#
# **What differs from the paper:** the model's ζ decreases monotonically with velocity, whereas the
# paper's ζ falls to about 0.7 and rises again at the highest velocities (which the paper says its model
# cannot capture); the note in the figure says what these data show.

# %%
import numpy as np

from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(friction_csv=friction_csv, per_load_csv=per_load_csv, guides_csv=guides_csv,
                       scene_npz=scene_npz, zeta_trend_csv=zeta_trend_csv)
df = run.friction.assign(zeta=lambda d: d.b_um / d.a_um)
a0_um = run.per_load.set_index("load_mN").a0_m * 1e6
peaks = run.guides.set_index("load_mN")  # each load's friction peak, as Fig. 2 draws it (the arrows)
trend = run.zeta_trend.set_index("load_mN")
falls, rises = trend.falls.astype(bool), ~trend.monotone.astype(bool)
loads_of = lambda mask: tables.join_words([f"{L:g}" for L in trend.index[mask]])  # noqa: E731
z = run.scene
image, pixel = z["image"], float(z["pixel_m"])
palette = figures.load_palette(df.load_mN)

# %%
x_lim = figures.limits(df.v_mm_s, log=True, pad=0.12)
a_top = 1.2 * max(df.a_um.max(), a0_um.max())
fig, (ax_a, ax_z) = plt.subplots(2, 1, sharex=True, figsize=(5.0, 6.8),
                                 gridspec_kw=dict(hspace=0.08, height_ratios=[1.35, 1.0]))
for load, g in df.groupby("load_mN"):
    g, colour = g.sort_values("v_mm_s"), figures.load_colour(load, palette)
    for ax, col in ((ax_a, "a_um"), (ax_z, "zeta")):
        ax.plot(g.v_mm_s, g[col], ":", color=colour, lw=1)
        ax.plot(g.v_mm_s, g[col], "o", color=colour, mfc=colour, ms=5, label=f"$F_n$ = {load:g} mN")
    ax_a.plot(x_lim[0], a0_um[load], "o", color=colour, mfc="white", mew=1.5, ms=8, clip_on=False, zorder=5)
    v_c, a_c = peaks.loc[load, "v_peak_mm_s"], peaks.loc[load, "a_peak_um"]
    if np.isfinite(v_c) and np.isfinite(a_c):  # an arrow only where the data show a friction peak
        ax_a.annotate("", xy=(v_c, a_c + 0.03 * a_top), xytext=(v_c, a_c + 0.1 * a_top),
                      arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.5))
ax_a.set_xscale("log")
ax_a.set_xlim(x_lim)
ax_a.set_ylim(0, a_top)
ax_a.set_ylabel("$a$ (µm)")
# above the data
ax_a.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=min(3, len(palette)), frameon=False)
ax_z.set_ylim(figures.limits(df.zeta, include=[1.0], min_span=0.3))
ax_z.axhline(1.0, color="0.6", lw=0.6, zorder=0)
ax_z.set_ylabel(r"$\zeta = b/a$")
ax_z.set_xlabel("$v$ (mm s$^{-1}$)")
figures.log_ticks(ax_z.xaxis)  # short spans: 1, 2, 5 per decade, labels that do not overlap
if rises.any():  # said only as the data show it (rule figure_tables: rises and falls beyond the resolution)
    note = f"ζ rises beyond the measurement\nresolution at {loads_of(rises)} mN"
elif falls.all():
    note = ("ζ falls monotonically with v at\nevery load of these data; the paper's\nminimum and rise at the "
            "highest v\nare not in the model")
elif falls.any():
    note = (f"ζ falls monotonically at {loads_of(falls)} mN;\n"
            "at the other loads it stays at 1\nwithin the resolution")
else:
    note = ("ζ stays at 1 within the resolution\nat every velocity of these data:\n"
            "no contact loses its symmetry")
ax_z.text(0.98, 0.86, note, transform=ax_z.transAxes, fontsize=7, ha="right", va="top")

# inset at the lower left, below the data there: how a (across the sliding direction) and b (along it,
# rearward) are measured
left = np.log(df.v_mm_s / x_lim[0]) / np.log(x_lim[1] / x_lim[0]) < 0.33
height = float(np.clip(0.9 * df.a_um[left].min() / a_top - 0.03, 0.12, 0.4))
ins = ax_a.inset_axes([0.012, 0.02, 0.30 * height / 0.365, height])
# the scene's centre: the apex
c0, half = (image.shape[0] - 1) / 2, int(round(1.3 * float(z["a_measured_m"]) / pixel))
lo = int(round(c0)) - half
ins.imshow(image[lo:lo + 2 * half, lo:lo + 2 * half], cmap="gray", vmin=0, vmax=4095)
cc, a_px, b_px = c0 - lo, float(z["a_measured_m"]) / pixel, float(z["b_measured_m"]) / pixel
seg = dict(color="white", lw=1.4, solid_capstyle="butt")
for xs, ys in (([cc, cc + a_px], [cc, cc]), ([cc, cc], [cc, cc - b_px]), ([cc + a_px] * 2, [cc - 5, cc + 5]),
               ([cc - 5, cc + 5], [cc - b_px] * 2)):
    ins.plot(xs, ys, **seg)
ins.text(cc + a_px / 2, cc + 4, "$a$", color="white", ha="center", va="top", fontsize=9)
ins.text(cc - 4, cc - b_px / 2, "$b$", color="white", ha="right", va="center", fontsize=9)
ins.annotate("", xy=(8, 0.25 * half), xytext=(8, 1.0 * half),
             arrowprops=dict(arrowstyle="-|>", color="white", lw=1.0, mutation_scale=8))
ins.set_xticks([])
ins.set_yticks([])
fig.align_ylabels([ax_a, ax_z])
nbkit.finish(fig, png, pdf, axes_json, layout=None)  # laid out by its gridspec
print(f"inset scene: Fn = {float(z['load_mN']):g} mN, v = {tables.number(float(z['v_mm_s']), 3)} mm/s, "
      f"Pe = {tables.number(float(z['pe']), 3)}; measured a = {a_px * pixel * 1e6:.1f} µm, "
      f"b = {b_px * pixel * 1e6:.1f} µm (true {float(z['a_m']) * 1e6:.1f}, {float(z['b_m']) * 1e6:.1f} µm); "
      f"crescent seen: {bool(z['crescent_measured'])}")
shape = df.groupby("load_mN").agg(a_min_um=("a_um", "min"), a_max_um=("a_um", "max"),
                                  zeta_min=("zeta", "min"), v_max_mm_s=("v_mm_s", "max"))
shape = shape.join(a0_um.rename("a0_um")).join(peaks.v_peak_mm_s)
shape["v_peak"] = [tables.number(v, 4) if np.isfinite(v) else
                   f"none: largest Fₜ at the end of the data ({tables.number(vm, 3)})"
                   for v, vm in zip(shape.v_peak_mm_s, shape.v_max_mm_s, strict=True)]
tables.for_people(shape.reset_index(), {"load_mN": "load (mN)", "a0_um": "a₀ (µm)", "a_min_um": "a min (µm)",
                                        "a_max_um": "a max (µm)", "zeta_min": "ζ min",
                                        "v_peak": "friction peak v (mm s⁻¹)"}, digits=4)

# %% [markdown]
# ## Details
#
# Paper's caption: *Contact shape as a function of sliding velocity. Top: contact radius a;
# bottom: asymmetry factor ζ = b/a. Red: Fₙ = 50 mN, blue: Fₙ = 200 mN, black:
# Fₙ = 600 mN. The colour arrows correspond to the characteristic velocity v<sub>c</sub> defined from
# the peak in friction force (see Figure 2). In the top figure, open symbols on the left axis
# indicates the equilibrium contact radius measured under a static indentation load. Dotted lines
# are guides for the eye.*
#
# The text adds that the inset shows how a (across the sliding
# direction) and b (along it) are measured on a contact image.
#
# Here a and b come from the run's friction dataset, one colour per load of the data; the open
# symbols are the static radii a₀ fitted to the indentation curves (`per_load_csv`); each arrow
# is at the velocity of its load's friction peak (`guides_csv`: the same peaks as Fig. 2's arrows, the
# vertex of a parabola through the largest Fₜ, with a interpolated there; none where the largest force
# is at an end of the velocity range); the
# dotted lines join the points. The inset is the scene chosen by the rule `choose_scenes` (largest
# data load, the data velocity nearest 20 v<sub>c</sub>, unless the config fixes it), with a and b as
# the scene rule measured them on the image (`poroslide.scenes.measure`), drawn from its centre.

# %% [markdown]
# Differences from the paper. In this project's model a stays at its static value a₀ and ζ = 1 below
# v<sub>c</sub>, and both decrease above it, ζ monotonically (its branch ζ(Pe) is monotone, a tested
# property), whereas the paper's ζ first decreases to about 0.7 and then increases at the highest
# velocities, which the paper itself says its foundation model cannot capture (the layer becomes
# incompressible). The figure's note says what these data show, from the table below (rule
# `figure_tables`): per load, the largest rise and the largest fall of ζ between velocities against the
# resolution of ζ there ((1 + ζ) times the radius resolution over a: the image pixel, or 3σ of the
# synthetic noise on a and b). In the inset the segments start at the image centre, where the scene puts
# the sphere's apex.

# %%
with_peak = [L for L in shape.index if np.isfinite(shape.loc[L, "v_peak_mm_s"])]
if with_peak:
    nbkit.say(f"The arrows sit at the friction peaks Fig. 2 locates between the points, at "
              f"{tables.join_words([f'{L:g}' for L in with_peak])} mN"
              + ("." if len(with_peak) == len(shape) else
                 f"; at {tables.join_words([f'{L:g}' for L in shape.index if L not in with_peak])} mN the "
                 "largest Fₜ is at an end of the velocities: no peak, no arrow."))
else:
    nbkit.say("No arrow: at no load has Fₜ a maximum inside the velocities of the data (the largest force is "
              "at an end of the range), so the data locate no friction peak.")
if rises.any():
    nbkit.say(f"In these data ζ rises beyond the resolution at {loads_of(rises)} mN, which the model cannot "
              "do: the data are not the model's here.")
elif falls.any():
    nbkit.say(f"In these data ζ falls with v at {loads_of(falls)} mN and never rises beyond the "
              "resolution, as the model's does; the paper's minimum (about 0.7) and rise at the highest "
              "velocities are not in them"
              + (" (they are drawn from the model)." if synthetic else "."))
else:
    nbkit.say("In these data ζ stays at 1 within the resolution at every load and velocity: no contact is "
              "far enough above v<sub>c</sub> to lose its symmetry, so they cannot show the paper's minimum "
              "of ζ or its rise.")
tables.auto(trend.reset_index(), digits=3)
