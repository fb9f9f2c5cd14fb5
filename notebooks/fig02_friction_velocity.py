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
png = "results/figures/fig02_friction_velocity.png"
pdf = "results/figures/fig02_friction_velocity.pdf"

# %% [markdown]
# # Figure 2: friction force against sliding velocity
#
# **What it shows.** The steady friction force Fₜ against the sliding velocity v for each normal load
# (log–log), with an arrow at each load's friction peak and power laws fitted below and above it.
#
# **The paper's caption**, in a sentence: friction force against sliding velocity at 50, 200 and 600
# mN; the arrows mark the critical velocity v<sub>c</sub> of maximum friction and dotted lines are
# guides for the eye.
#
# **What differs from the paper:** data drawn from this project's model rise as v<sup>1/2</sup> below
# v<sub>c</sub> (the paper's friction law) where the paper measures v<sup>0.25</sup>, and above
# v<sub>c</sub> they follow this project's extension of the model, not the paper's measured
# v<sup>−0.6</sup>.

# %%
from IPython.display import Markdown

from poroslide.pipeline.summary import data_note

Markdown(data_note(friction_csv=friction_csv))

# %%
import numpy as np
import pandas as pd

from poroslide.pipeline import figures, tables

plt = figures.style()
df = pd.read_csv(friction_csv)

# %%
fig, ax = plt.subplots(figsize=(5.0, 3.8))
rows = []
for load, g in df.groupby("load_mN"):
    g = g.sort_values("v_mm_s")
    colour = figures.load_colour(load)
    ax.loglog(g.v_mm_s, g.Ft_mN, "o", color=colour, mfc=colour, ms=5, label=f"$F_n$ = {load:g} mN")
    k_peak = int(np.argmax(g.Ft_mN.to_numpy()))
    v_peak, F_peak = g.v_mm_s.iloc[k_peak], g.Ft_mN.iloc[k_peak]
    below, above = g.iloc[: k_peak + 1], g.iloc[k_peak:]
    row = dict(load_mN=load, v_peak_mm_s=v_peak)
    for name, part in (("below", below), ("above", above)):
        if len(part) >= 2:
            k, c = figures.power_law(part.v_mm_s, part.Ft_mN)
            v = np.geomspace(part.v_mm_s.min(), part.v_mm_s.max(), 20)
            ax.loglog(v, c * v**k, ":", color=colour, lw=1)
            vm = np.sqrt(v[0] * v[-1])
            ax.text(vm, c * vm**k * 0.72, f"{k:+.2f}", color=colour, fontsize=7, ha="center", va="top")
            row[f"exponent_{name}"] = k
    rows.append(row)
    ax.annotate("", xy=(v_peak, F_peak * 1.25), xytext=(v_peak, F_peak * 2.0),
                arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.5))
ax.set_ylim(0.5 * df.Ft_mN.min(), 3.0 * df.Ft_mN.max())
ax.set_xlabel("$v$ (mm s$^{-1}$)")
ax.set_ylabel("$F_t$ (mN)")
ax.legend(loc="lower center", frameon=False)
fig.tight_layout()
figures.save(fig, png, pdf)
exponents = pd.DataFrame(rows)
tables.auto(exponents, digits=3)

# %% [markdown]
# ## Details
#
# Paper's caption: *Friction force Fₜ as a function of sliding velocity v for various applied
# loads. Red: Fₙ = 50 mN, blue: 200 mN, black: 600 mN. The colour arrows indicate the location
# of the critical velocity v<sub>c</sub> at which the friction force is maximum. The dotted lines are guides
# for the eye.* Here the data are the workflow's friction dataset; the guides are power laws fitted
# below and above each load's friction peak, with their exponents (paper: 0.25 ± 0.05 and
# −0.6 ± 0.05).

# %% [markdown]
# The table gives, per load, the velocity of the friction peak (the arrows) and the fitted
# exponents of the guides. The synthetic data follow this project's model, whose law below
# v<sub>c</sub> is Fₜ ∝ √Pe ∝ v<sup>1/2</sup> (paper's Eq. for Fₜ); the paper's
# measurements give 0.25 and −0.6. The report compares both.
