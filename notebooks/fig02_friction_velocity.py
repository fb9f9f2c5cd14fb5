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
power_laws_csv = "results/tables/friction_power_laws.csv"
png = "results/figures/fig02_friction_velocity.png"
pdf = "results/figures/fig02_friction_velocity.pdf"
axes_json = "results/figures/fig02_friction_velocity.axes.json"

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
laws = pd.read_csv(power_laws_csv).set_index("load_mN")
palette = figures.load_palette(df.load_mN)

# %%
fig, ax = plt.subplots(figsize=(5.0, 3.8))
for load, g in df.groupby("load_mN"):
    colour, law = figures.load_colour(load, palette), laws.loc[load]
    ax.loglog(g.v_mm_s, g.Ft_mN, "o", color=colour, mfc=colour, ms=5, label=f"$F_n$ = {load:g} mN")
    for side in ("below", "above"):
        k, c = law[f"exponent_{side}"], law[f"prefactor_{side}"]
        if np.isfinite(k):
            v = np.geomspace(law[f"v_min_{side}_mm_s"], law[f"v_max_{side}_mm_s"], 20)
            ax.loglog(v, c * v**k, ":", color=colour, lw=1)
            vm = np.sqrt(v[0] * v[-1])
            ax.text(vm, c * vm**k * 0.72, f"{k:+.2f}", color=colour, fontsize=7, ha="center", va="top")
    if law.peak_inside:  # an arrow only where the data show a peak
        ax.annotate("", xy=(law.v_peak_mm_s, law.Ft_peak_mN * 1.25), xytext=(law.v_peak_mm_s, law.Ft_peak_mN * 2.0),
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.5))
ax.set_xlim(figures.limits(df.v_mm_s, log=True))
ax.set_ylim(figures.limits(df.Ft_mN, log=True, include=[0.5 * df.Ft_mN.min(), 3.0 * df.Ft_mN.max()]))
ax.set_xlabel("$v$ (mm s$^{-1}$)")
ax.set_ylabel("$F_t$ (mN)")
ax.legend(loc="lower center", frameon=False)
fig.tight_layout()
figures.save(fig, png, pdf)
figures.write_extent(fig, axes_json)
tables.auto(laws.reset_index()[["load_mN", "v_peak_mm_s", "peak_inside", "Ft_peak_mN", "exponent_below", "n_below",
                                "exponent_above", "n_above"]], digits=3)

# %% [markdown]
# ## Details
#
# Paper's caption: *Friction force Fₜ as a function of sliding velocity v for various applied
# loads. Red: Fₙ = 50 mN, blue: 200 mN, black: 600 mN. The colour arrows indicate the location
# of the critical velocity v<sub>c</sub> at which the friction force is maximum. The dotted lines are guides
# for the eye.* Here the points are the run's friction dataset, one colour per load of the data
# (the paper's colours when the loads are the paper's); the arrows mark each load's friction peak
# and the dotted guides are the power laws fitted below and above it by the workflow
# (rule `figure_tables`), labelled with their exponents (paper: 0.25 ± 0.05 and −0.6 ± 0.05).

# %% [markdown]
# The table gives, per load, the velocity of the friction peak (the arrows) and the fitted
# exponents of the guides, with the number of points of each fit (a guide needs at least two).
# Where every velocity is below v<sub>c</sub> there is no peak inside the data (`peak_inside` false):
# the largest Fₜ is then at the fastest velocity, no arrow is drawn and only the rising guide is.
# The synthetic data follow this project's model, whose law below
# v<sub>c</sub> is Fₜ ∝ √Pe ∝ v<sup>1/2</sup> (paper's Eq. for Fₜ); the paper's
# measurements give 0.25 and −0.6. The report compares both.
