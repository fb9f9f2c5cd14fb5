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
scene_npz = "results/scenes/cavitation.npz"
friction_csv = "data_synthetic/friction.csv"
png = "results/figures/fig03_cavitation.png"
pdf = "results/figures/fig03_cavitation.pdf"
axes_json = "results/figures/fig03_cavitation.axes.json"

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
# at a load the run chooses (the page says whether the data have it), and the cavity is drawn where the
# computed pore pressure is below a threshold. The model's suction weakens at fast sliding, so it does
# not give the paper's onset velocity (numbers at the end).

# %%
import numpy as np

from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(scene_npz=scene_npz, friction_csv=friction_csv)
z = run.scene
data_loads = sorted(run.friction.load_mN.unique())
image, pixel = z["image"], float(z["pixel_m"])
load_mN, v_mm_s = float(z["load_mN"]), float(z["v_mm_s"])
threshold_MPa, min_p_MPa = float(z["cavitation_MPa"]), float(z["min_pressure_Pa"]) / 1e6
# crop: 1.6 a0 around the centre
half = int(min(image.shape[0] // 2, np.ceil(1.6 * float(z["a0_m"]) / pixel)))

# %%
fig, ax = plt.subplots(figsize=(4.2, 4.2))
crop = figures.show_scene(ax, image, pixel, half=half, bar_um=float(figures.scale_bar_um(2 * half * pixel)),
                          arrow=((0.09 * 2 * half, 0.22 * 2 * half), (0.09 * 2 * half, 0.78 * 2 * half)))
# the saturated spot inside the contact
cav = np.argwhere(crop > 3600) if bool(z["cavity"]) else np.empty((0, 2))
if len(cav):
    cav_row, cav_col = cav.mean(axis=0)
    ax.annotate("cavity", xy=(cav_col + 6, cav_row - 4), xytext=(cav_col + 0.3 * half, cav_row - 0.5 * half),
                color="white", fontsize=9, ha="center",
                arrowprops=dict(arrowstyle="-|>", color="white", lw=1.5, shrinkA=2, shrinkB=2))
ax.text(half, 12, "trailing edge", color="white", ha="center", va="top", fontsize=8)
ax.text(half, 2 * half - 12, "leading edge", color="white", ha="center", va="bottom", fontsize=8)
ax.set_title(f"$F_n$ = {load_mN:g} mN, $v$ = {tables.number(v_mm_s, 3)} mm s$^{{-1}}$"
             + ("" if len(cav) else " (no cavity)"), fontsize=10)
nbkit.finish(fig, png, pdf, axes_json)  # (no data points: the extent record is empty)
in_data = any(abs(load_mN - L) <= 1e-9 * L for L in data_loads)
nbkit.say(f"The scene's load, {load_mN:g} mN, "
          + ("is one of the data's loads" if in_data else "is **not** one of the data's loads")
          + f" ({tables.join_words([f'{L:g}' for L in data_loads])} mN): "
          + ("the model's contact there is the one the friction data were measured on." if in_data else
             "the scene extrapolates the fitted material to a load the data do not have."))

# %% [markdown]
# ## Details
#
# Paper's caption: *Contact image showing cavitation at the trailing edge (Fₙ = 1 N,
# v = 0.05 mm s⁻¹). The coated glass substrate is moving from bottom to top with respect to
# the fixed glass lens.*
#
# The image is not a photograph: it is the workflow's contact scene, rendered from the model with
# the fitted material by `poroslide.scenes` (600 × 600 px, 12 bit, white-light Newton rings outside
# the contact, the lost-contact crescent at the trailing edge, camera noise). Its load and velocity
# (title) are chosen by the rule `choose_scenes` from the run (the largest of
# `cavitation_loads_mN`, or the data's largest load when that list is empty, at the fastest data
# velocity whose trailing pore pressure is below the cavitation threshold `scenes.cavitation_MPa`),
# unless the config's `scenes.figures.cavitation` fixes them; the line under the figure says whether
# that load is one of the data's. A cavity (bright vapour pocket) is drawn where the pore pressure of the
# computed steady contact is below minus that threshold. Grey levels 0–4095, cropped, with a scale bar; the
# arrow gives the substrate's motion (bottom to top), so the trailing edge is at the top.

# %% [markdown]
# The cavitation criterion, from the scene's rule output: the lowest pore pressure of the steady
# contact on the trailing axis (p = p̄ · 2Fₙ/(π a₀²)) against the threshold, and the
# radii of the scene (true, and measured back on the image by `poroslide.scenes.measure`).

# %%
print(f"scene: {z['chosen']}")
print(f"Pe = {tables.number(float(z['pe']), 3)} (v/v_c = {tables.number(v_mm_s / float(z['v_c_mm_s']), 3)}), "
      f"a/a0 = {float(z['abar']):.3f}, "
      f"zeta = {float(z['zeta']):.3f}")
print(f"min p = {min_p_MPa:.2f} MPa on the trailing axis, threshold -{threshold_MPa:g} MPa: "
      f"cavity {'drawn' if bool(z['cavity']) else 'not drawn'}")
print(f"true a, b = {float(z['a_m']) * 1e6:.1f}, {float(z['b_m']) * 1e6:.1f} µm; measured on the image "
      f"a, b = {float(z['a_measured_m']) * 1e6:.1f}, {float(z['b_measured_m']) * 1e6:.1f} µm")
off_px = abs(float(z["b_measured_m"]) - float(z["b_m"])) / pixel
if bool(z["cavity"]) and off_px > 1:
    print(f"the rear radius measured on this image is {off_px:.0f} px off: the measurement takes the bright "
          "cavity for the end of the dark contact, so b cannot be read on a cavitating image (the friction "
          "data's images have no cavity)")

# %% [markdown]
# Differences from the paper. The paper sees cavitation only for Fₙ ≥ 700 mN, and only *above* a
# velocity: about 0.1 mm s⁻¹ at 700 mN and 0.05 mm s⁻¹ at 1 N. This model does not reproduce that
# onset. Its suction at the trailing edge is strongest near v<sub>c</sub> and weakens at higher velocity,
# so a pressure threshold gives cavitation *below* a velocity, not above it. The scene's rule
# output gives the trailing pore pressure at the scene's load over the data velocities:

# %%
if "suction_v_mm_s" in z.files:
    v_s, p_s = np.asarray(z["suction_v_mm_s"]), np.asarray(z["suction_min_pressure_Pa"]) / 1e6
    v_c = float(z["v_c_mm_s"])
    k = int(np.argmin(p_s))
    below = v_s[p_s < -threshold_MPa]
    num = lambda v: tables.number(v, 3)  # noqa: E731
    print(f"at {load_mN:g} mN (v_c = {num(v_c)} mm/s): lowest trailing pore pressure {p_s[k]:.2f} MPa, "
          f"at v = {num(v_s[k])} mm/s (v/v_c = {num(v_s[k] / v_c)})")
    print(f"it is {p_s[-1]:.2f} MPa at the fastest data velocity, {num(v_s[-1])} mm/s")
    if len(below) > 1:
        print(f"below the threshold (-{threshold_MPa:g} MPa) at {len(below)} data velocities, from "
              f"{num(below.min())} to {num(below.max())} mm/s (v/v_c = {num(below.min() / v_c)} to "
              f"{num(below.max() / v_c)})")
    elif len(below) == 1:
        print(f"below the threshold (-{threshold_MPa:g} MPa) at one data velocity only, {num(below[0])} mm/s "
              f"(v/v_c = {num(below[0] / v_c)})")
    else:
        print(f"never below the threshold (-{threshold_MPa:g} MPa) at the data velocities: no cavity "
              "in the model")
    if len(below):
        faster = v_s > below.max()
        nbkit.say("The model cavitates at " + ("these velocities" if len(below) > 1 else "this velocity")
                  + (", and not at the faster data velocities, where its suction has weakened above the "
                     "threshold: cavitation *below* a velocity, where the paper sees it only *above* an "
                     "onset velocity."
                     if faster.any() else ", up to the fastest data velocity: the data do not reach the "
                     "velocity where the model's suction weakens above the threshold."))
    else:
        nbkit.say("The model's suction stays above the threshold at every data velocity of this load: no "
                  "cavity, where the paper sees one at 700 mN and 1 N above an onset velocity.")

# %% [markdown]
# The default threshold (`scenes.cavitation_MPa`) was chosen so that the paper's 1 N,
# 0.05 mm s⁻¹ scene cavitates and its 600 mN scenes never do. In the model the suction at the trailing
# edge is strongest near its lowest pressure (printed above) and weakens at faster sliding, so a
# pressure threshold gives cavitation over a band of velocities, not above an onset as in the paper.
# The scene drawn is the fastest cavitating data velocity, not an onset; where the pressure stays
# above the threshold the title says "no cavity". The cavity's shape is a rendering choice (a bright
# region below the threshold, its edge anti-aliased like the crescent's), not a model of bubble
# growth. Where the cavity sits on the sliding axis, `measure` takes its bright edge as the rear
# contact edge, so the *measured* b of a cavitating image is shorter than the true one; cavitating
# scenes are not used for the friction dataset.
