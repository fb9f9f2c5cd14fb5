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
material_json = "results/fit/material.json"
sliding_csv = "results/fit/sliding.csv"
comparison_csv = "results/fit/sliding_vs_indentation.csv"
png = "results/figures/figK_sliding_kappa.png"
pdf = "results/figures/figK_sliding_kappa.pdf"
axes_json = "results/figures/figK_sliding_kappa.axes.json"

# %% [markdown]
# # Figure K: permeability from sliding against permeability from indentation
#
# **What it shows.** The permeability κ per load measured two ways — from the indentation creep and
# from the steady sliding contact shape — with the joint fits as bands, and the collapse of a/a₀ and ζ
# against v/v<sub>c</sub> on the model's branch.
#
# **The paper's caption**, in a sentence: none: this figure is not in the paper; it tests the paper's
# reading of v<sub>c</sub> = 4Ẽκ/a₀ as a second route to κ.
#
# **What differs from the paper:** the paper measures κ only from indentation; the sliding route is
# this project's.

# %%
import numpy as np

from poroslide.branch_interp import branch
from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(friction_csv=friction_csv, per_load_csv=per_load_csv, material_json=material_json,
                       sliding_csv=sliding_csv, comparison_csv=comparison_csv)
friction = run.friction
indent = run.per_load.set_index("load_mN")
material = run.material
sliding = run.sliding
per_load = sliding[(sliding.fit == "load") & sliding.success.astype(bool)].set_index("load_mN")
joint = sliding[(sliding.fit == "joint") & sliding.success.astype(bool)]
comparison = run.comparison
palette = figures.load_palette(friction.load_mN)

# %%
fig, (ax, bx) = plt.subplots(1, 2, figsize=(9.0, 3.6))
loads = sorted(indent.index)
x = np.arange(len(loads))
ax.errorbar(x - 0.08, indent.loc[loads, "kappa_m4_per_N_s"], indent.loc[loads, "kappa_se_m4_per_N_s"],
            fmt="o",
            color="k", mfc="white", capsize=3, label="indentation (per load)")
got = [load for load in loads if load in per_load.index]
if got:  # only the loads whose sliding fit identified v_c
    ax.errorbar(x[[loads.index(load) for load in got]] + 0.08, per_load.loc[got, "kappa_m4_per_N_s"],
                per_load.loc[got, "kappa_se_m4_per_N_s"], fmt="s", color="tab:blue", capsize=3,
                label="sliding (per load)")
for value, se, colour, label in [(material["kappa_m4_per_N_s"], material["kappa_se_m4_per_N_s"], "0.4",
                                  "indentation, joint"),
                                 *([(joint.kappa_m4_per_N_s.iloc[0], joint.kappa_se_m4_per_N_s.iloc[0],
                                     "tab:blue",
                                     "sliding, joint")] if len(joint) else [])]:
    ax.axhspan(value - se, value + se, color=colour, alpha=0.2, lw=0, label=f"{label} ±1 SE")
ax.set_xticks(x, [f"{load:g}" for load in loads])
ax.set_xlabel("$F_n$ (mN)")
ax.set_ylabel(r"$\kappa$ (m$^4$ N$^{-1}$ s$^{-1}$)")
ax.legend(frameon=False, fontsize=7)

vbar = np.geomspace(0.05, 2e3, 400)
model = branch()(vbar)
bx.semilogx(vbar, model.abar, "k-", lw=1, label=r"model $\bar a$")
bx.semilogx(vbar, model.zeta, "k--", lw=1, label=r"model $\zeta$")
for load, g in friction.groupby("load_mN"):
    if load not in per_load.index:
        continue
    f = per_load.loc[load]
    v = g.v_mm_s * 1e-3 / f.v_c_m_s
    colour = figures.load_colour(load, palette)
    bx.semilogx(v, g.a_um * 1e-6 / f.a0_m, "o", color=colour, ms=4, label=f"$a/a_0$, {load:g} mN")
    bx.semilogx(v, g.b_um / g.a_um, "^", color=colour, mfc="white", ms=4)
if not got:
    bx.text(0.04, 0.06, "no load's sliding fit identifies $v_c$:\nno data to place on this axis",
            # below the model's curves
            transform=bx.transAxes, ha="left", va="bottom", fontsize=8, color="0.3")
bx.set_xlabel(r"$v/v_c$ (sliding fit)")
bx.set_ylabel(r"$a/a_0$ (filled), $\zeta = b/a$ (open)")
bx.legend(frameon=False, fontsize=7)
nbkit.finish(fig, png, pdf, axes_json)
missing = [load for load in loads if load not in got]
if missing:  # why, from the data: the fastest velocity of each such load against its indentation v_c
    fast = friction.groupby("load_mN").v_mm_s.max()
    v_c = 4 * indent.E_tilde_Pa * indent.kappa_m4_per_N_s / indent.a0_m * 1e3  # mm/s
    slow = [load for load in missing if fast[load] <= v_c[load]]
    text = (f"No sliding κ at {tables.join_words([f'{L:g} mN' for L in missing])}: the sliding fit does not "
            "identify v<sub>c</sub> there (results/fit/sliding.csv).")
    if slow:
        def values(x):
            if x[slow].nunique() > 1:
                return tables.join_words([tables.number(x[L], 3) for L in slow])
            return f"{tables.number(x[slow[0]], 3)} at each"

        text += (" " + ("At every such load" if len(slow) == len(missing) else
                        f"At {tables.join_words([f'{L:g}' for L in slow])} mN")
                 + f" the fastest velocity of the data ({values(fast)} mm/s) is at or below the "
                 f"indentation fit's v<sub>c</sub> = 4Ẽκ/a₀ ({values(v_c)} mm/s): the contact stays the "
                 "static disk, whose shape does not depend on v<sub>c</sub>.")
    nbkit.say(text)
# the loads whose sliding fit returned a v_c although every datum is at or below the indentation's v_c
v_c_ind = 4 * indent.E_tilde_Pa * indent.kappa_m4_per_N_s / indent.a0_m * 1e3  # mm/s
fastest = friction.groupby("load_mN").v_mm_s.max()
static = [load for load in got if fastest[load] <= v_c_ind[load]]
if static:
    nbkit.say(f"Caution at {tables.join_words([f'{L:g} mN' for L in static])}: the sliding fit returned a "
              "v<sub>c</sub>, but every velocity of the data is at or below the indentation fit's "
              f"v<sub>c</sub> (fastest {tables.join_words([tables.number(fastest[L], 3) for L in static])} "
              f"mm/s against {tables.join_words([tables.number(v_c_ind[L], 3) for L in static])} mm/s): the "
              "contact should keep its static shape there, so that sliding κ rests on small deviations of "
              "the measured a, b from the disk, not on a shrinking contact, and does not measure κ.")

# %% [markdown]
# ## Details
#
# Not a figure of the paper. Left: κ per load from the indentation creep (Appendix A)
# and from the steady sliding contact shape, a/a0 = ā(v/v_c) and b/a = ζ(v/v_c) with
# v_c = 4Ẽκ/a0, with ±1 SE bars; the bands are the joint fits (Ẽ and κ shared by the loads).
# Right: the collapse of a/a0 and ζ = b/a against v/v_c with each load's sliding v_c and a0,
# on the model's branch.

# %%
if len(comparison):
    tables.auto(comparison, digits=4)
else:
    nbkit.say("No comparison of the two routes: no sliding fit of these data identified v<sub>c</sub>.")
