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
R_m = 0.02  # sphere radius [m] (the workflow passes the config's)
e0_m = 3e-6  # film thickness [m] (the workflow passes the config's)
png = "results/figures/fig01_setup.png"
pdf = "results/figures/fig01_setup.pdf"
axes_json = "results/figures/fig01_setup.axes.json"

# %% [markdown]
# # Figure 1: schematic of the friction set-up
#
# **What it shows.** A schematic of the friction experiment: a glass probe pressed on the
# hydrogel-coated glass substrate, which slides on a translation stage, with the normal and friction
# forces measured and the contact imaged from below.
#
# **The paper's caption**, in a sentence: the custom friction set-up — substrate on a linear stage (a,
# b), spherical glass probe (c) loaded by a coil actuator (d), friction force from a strain gauge (e),
# and the immersed contact imaged in white light through a zoom lens and camera (f, g), a
# semi-reflecting plate (h), crossed polarizers (i) and a quarter-wave plate (j).
#
# **What differs from the paper:** the paper's figure is a drawing of its apparatus that its source
# does not include; this one is drawn by the project, not to scale, and where the camera sits and the
# order of the optical elements are plausible choices, not the paper's.

# %%
import numpy as np
from matplotlib import patches

from poroslide.pipeline.figures import nbkit

plt, _ = nbkit.start()  # nothing to read: the figure is a drawing

GLASS, METAL, DARK, GEL = "#cfe8f3", "#b8b8b8", "#6f6f6f", "#e8a33d"
WATER, LIGHT = "#9fd3f5", "#f2c200"
X0 = 5.0          # optical axis and contact point (x)
Y_CONTACT = 8.2   # top of the coating


def box(ax, x, y, w, h, fc, ec="0.2", lw=1.0, z=2, **kw):
    ax.add_patch(patches.Rectangle((x, y), w, h, fc=fc, ec=ec, lw=lw, zorder=z, **kw))


def fixed(ax, x0, x1, y, down=False):
    """A fixed support: a line with hatching."""
    ax.plot([x0, x1], [y, y], color="0.2", lw=1.2, zorder=3)
    s = -1 if down else 1
    for x in np.arange(x0, x1 - 0.05, 0.18):
        ax.plot([x, x + 0.15], [y, y + s * 0.15], color="0.2", lw=0.8, zorder=3)


def fixed_v(ax, x, y0, y1):
    ax.plot([x, x], [y0, y1], color="0.2", lw=1.2, zorder=3)
    for y in np.arange(y0, y1 - 0.05, 0.18):
        ax.plot([x, x + 0.15], [y, y + 0.15], color="0.2", lw=0.8, zorder=3)


def label(ax, letter, name, xy, xytext, ha="left"):
    ax.annotate(f"$\\bf{{({letter})}}$ {name}" if letter else name, xy=xy, xytext=xytext, ha=ha,
                va="center", fontsize=8.5, zorder=10,
                arrowprops=dict(arrowstyle="-", color="0.35", lw=0.6, shrinkA=1, shrinkB=1))


# %%
fig, ax = plt.subplots(figsize=(6.6, 7.6))
ax.set_xlim(-0.6, 11.4)
ax.set_ylim(-0.2, 12.4)
ax.set_aspect("equal")
ax.set_axis_off()

# --- light path (drawn first, under the optics): lamp -> polarizer -> plate -> up; contact -> down -> camera
Y_BS = 4.6
ax.add_patch(patches.Circle((0.9, Y_BS), 0.38, fc="#fff6c0", ec="0.2", lw=1, zorder=3))
for k in range(8):
    t = k * np.pi / 4
    ax.plot([0.9 + 0.45 * np.cos(t), 0.9 + 0.62 * np.cos(t)],
            [Y_BS + 0.45 * np.sin(t), Y_BS + 0.62 * np.sin(t)],
            color=LIGHT, lw=1.2, zorder=3)
ax.text(0.9, Y_BS - 0.85, "white light", ha="center", va="top", fontsize=8.5)
ray = dict(arrowstyle="-|>", color=LIGHT, lw=1.8, mutation_scale=11)
ax.annotate("", xy=(X0 - 0.12, Y_BS), xytext=(1.4, Y_BS), arrowprops=ray, zorder=1)
ax.plot([X0 - 0.12, X0 - 0.12], [Y_BS, Y_CONTACT - 0.02], color=LIGHT, lw=1.8, zorder=1)
ax.annotate("", xy=(X0 - 0.12, 5.9), xytext=(X0 - 0.12, 5.3), arrowprops=ray, zorder=1)
ax.plot([X0 + 0.12, X0 + 0.12], [Y_CONTACT - 0.02, 1.55], color=LIGHT, lw=1.8, zorder=1)
ax.annotate("", xy=(X0 + 0.12, 3.75), xytext=(X0 + 0.12, 4.3), arrowprops=ray, zorder=1)
ax.annotate("", xy=(X0 + 0.12, 1.6), xytext=(X0 + 0.12, 1.9), arrowprops=ray, zorder=1)

# (i) polarizer in the illumination arm
box(ax, 2.55, Y_BS - 0.55, 0.12, 1.1, "#7d7da8", z=4)
ax.text(2.61, Y_BS + 0.72, r"$\bf(i)$ polarizer", ha="center", va="bottom", fontsize=8.5)
# (h) semi-reflecting plate at 45 degrees
ax.add_patch(patches.Rectangle((X0 - 0.85, Y_BS - 0.05), 1.7, 0.1, angle=45, rotation_point="center",
                               fc=GLASS, ec="0.2", lw=1, zorder=4))
label(ax, "h", "semi-reflecting plate", (X0 + 0.45, Y_BS + 0.45), (6.7, 5.0))
# (j) quarter-wave plate just under the substrate window
box(ax, X0 - 0.75, 6.25, 1.5, 0.12, "#a6d99b", z=4)
label(ax, "j", "quarter-wave plate", (X0 + 0.75, 6.31), (6.7, 6.05))
# (i) analyzer, crossed with the polarizer
box(ax, X0 - 0.75, 3.35, 1.5, 0.12, "#7d7da8", z=4)
label(ax, "i", "analyzer, crossed with\n      the polarizer (i)", (X0 + 0.75, 3.41), (6.7, 3.55))
# (f) zoom lens: a tube with two lenses
box(ax, X0 - 0.45, 1.95, 0.9, 1.15, "#dedede", z=2)
for y in (2.25, 2.8):
    ax.add_patch(patches.Ellipse((X0, y), 0.8, 0.22, fc=GLASS, ec="0.2", lw=0.8, zorder=3))
label(ax, "f", "zoom lens", (X0 + 0.45, 2.5), (6.7, 2.5))
# (g) CMOS camera
box(ax, X0 - 0.8, 0.3, 1.6, 1.25, "#3d3d3d", z=2)
box(ax, X0 - 0.35, 1.45, 0.7, 0.1, "#1a1a1a", z=3)
ax.text(X0, 0.92, "CMOS", color="white", ha="center", va="center", fontsize=7.5, zorder=4)
label(ax, "g", "CMOS camera", (X0 + 0.8, 0.92), (6.7, 0.92))

# --- stage and substrate
# (b) linear translation stage with a window under the contact, on its rail
box(ax, 1.2, 6.85, X0 - 0.9 - 1.2, 0.75, METAL, z=2)
box(ax, X0 + 0.9, 6.85, 8.8 - X0 - 0.9, 0.75, METAL, z=2)
box(ax, 1.2, 6.6, 7.6, 0.25, DARK, z=2)
ax.annotate("", xy=(3.6, 6.35), xytext=(1.5, 6.35),
            arrowprops=dict(arrowstyle="<|-|>", color="0.1", lw=1.3, mutation_scale=11))
ax.text(2.55, 6.12, "stage motion, $v$", ha="center", va="top", fontsize=8.5)
label(ax, "b", "linear translation stage", (8.8, 7.1), (9.1, 7.1))
# (a) glass substrate with the hydrogel coating
box(ax, 1.2, 7.6, 7.6, 0.5, GLASS, z=3)
box(ax, 1.2, 8.1, 7.6, 0.1, GEL, ec="none", z=3)
label(ax, "a", "coated glass\n      substrate", (8.8, 7.95), (9.1, 7.95))
# water droplet around the contact (its lower half is hidden by the substrate)
t = np.linspace(0, np.pi, 80)
drop = np.column_stack([X0 + 2.0 * np.cos(t), Y_CONTACT + 0.95 * np.sin(t)])
ax.add_patch(patches.Polygon(drop, closed=True, fc=WATER, ec="#4a90c0", lw=0.8, alpha=0.8, zorder=3.5))
label(ax, "", "water droplet", (3.35, 8.5), (1.5, 8.75), ha="center")

# --- probe, loading and force measurement
# (c) spherical glass probe: a spherical cap touching the coating at the contact point
Rcap, hcap = 1.7, 0.8
yc = Y_CONTACT + Rcap
half = np.sqrt(Rcap**2 - (Rcap - hcap) ** 2)
t = np.linspace(-np.arcsin(half / Rcap), np.arcsin(half / Rcap), 60)
cap = np.column_stack([X0 + Rcap * np.sin(t), yc - Rcap * np.cos(t)])
ax.add_patch(patches.Polygon(cap, closed=True, fc=GLASS, ec="0.2", lw=1, zorder=4))
label(ax, "c", "spherical glass probe", (X0 - 0.9, Y_CONTACT + 0.7), (1.5, 9.7), ha="center")
# probe holder
Y_H = Y_CONTACT + hcap
box(ax, X0 - 1.0, Y_H, 2.0, 0.5, METAL, z=4)
# steel strips to the (e) strain gauge transducer, fixed to the frame
for y in (Y_H + 0.12, Y_H + 0.38):
    ax.plot([X0 + 1.0, 7.6], [y, y], color="0.25", lw=1.6, solid_capstyle="butt", zorder=3)
ax.text(6.8, Y_H + 0.55, "steel strips", ha="center", va="bottom", fontsize=8)
box(ax, 7.6, Y_H - 0.25, 1.0, 1.0, "#f0f0f0", z=4)
zz = np.array([[0.0, 0.0], [0.1, 0.2], [0.2, -0.2], [0.3, 0.2], [0.4, -0.2], [0.5, 0.2], [0.6, 0.0]])
ax.plot(7.8 + zz[:, 0], Y_H + 0.25 + zz[:, 1], color="#c0392b", lw=1.0, zorder=5)
fixed_v(ax, 8.6, Y_H - 0.35, Y_H + 0.85)
label(ax, "e", "strain gauge\n      transducer", (8.75, Y_H + 0.25), (9.1, Y_H + 0.25))
# (d) linear coil actuator (closed loop) pushing the holder down
ax.plot([X0, X0], [Y_H + 0.5, 10.6], color="0.25", lw=2.5, zorder=3)
box(ax, X0 - 0.9, 10.6, 1.8, 1.0, "#d9c7a7", z=4)
for x in np.linspace(X0 - 0.7, X0 + 0.7, 8):
    ax.plot([x, x], [10.7, 11.5], color="#8a5a1f", lw=1.0, zorder=5)
fixed(ax, X0 - 1.1, X0 + 1.1, 11.6)
label(ax, "d", "linear coil actuator\n      (closed loop)", (X0 + 0.9, 11.1), (6.7, 11.1))
ax.annotate("", xy=(X0 - 0.35, Y_H + 0.6), xytext=(X0 - 0.35, 10.45),
            arrowprops=dict(arrowstyle="-|>", color="#c0392b", lw=2, mutation_scale=14), zorder=6)
ax.text(X0 - 0.5, 10.0, "$F_n$", color="#c0392b", ha="right", va="center", fontsize=11)

nbkit.finish(fig, png, pdf, axes_json)
print(f"Not to scale: in this run the film is {e0_m * 1e6:g} µm thick and the probe's radius is "
      f"{R_m * 1e3:g} mm.")

# %% [markdown]
# ## Details
#
# Paper's caption: *Schematic of the custom friction set-up. The coated glass substrate (a) fixed on
# a linear translation stage (b) is contacting a spherical glass probe (c) under an imposed normal
# force applied by a linear coil actuator (d) operated in closed-loop control. The friction force
# is measured along the contact plane using a strain gauge transducer (e) linked to the glass probe
# by steel strips. Images of the contact fully immersed in a droplet of water are recorded under
# white light illumination using a zoom lens (f), a CMOS camera (g) and an optical set-up
# consisting of a semi-reflecting plate (h), two crossed-polarizers (i) and a quarter-wave plate
# (j).*
#
# Nothing is computed: the schematic is drawn with matplotlib patches. The paper gives no drawing
# details, so the layout is this project's: the probe is loaded from above, the substrate slides
# on the stage (which has a window under the contact), and the contact is imaged in reflection
# from below, through the substrate. White light passes a polarizer (i), is sent up by the
# semi-reflecting plate (h) and through the quarter-wave plate (j) to the contact; the reflected
# light goes back down through (j), (h), the crossed analyzer (i) and the zoom lens (f) to the
# camera (g). Light reflected before the quarter-wave plate keeps its polarization and is blocked
# by the analyzer, which is what lets the weak reflections of the immersed contact be seen.

# %% [markdown]
# The schematic is not to scale (the printed line above gives this run's film thickness and probe
# radius). The paper's figure is a drawing of its apparatus that the LaTeX source does not include, so where
# the camera sits (here below the substrate) and the order of the optical elements are this
# project's plausible choices for reflection microscopy of the contact, not the paper's.
