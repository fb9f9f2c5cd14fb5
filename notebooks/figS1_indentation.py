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
indentation_csv = "data_synthetic/indentation.csv"
per_load_csv = "results/fit/per_load.csv"
material_json = "results/fit/material.json"
R_m = 0.02  # sphere radius [m] (the workflow passes the config's material.R_m)
png = "results/figures/figS1_indentation.png"
pdf = "results/figures/figS1_indentation.pdf"
axes_json = "results/figures/figS1_indentation.axes.json"

# %% [markdown]
# # Figure S1: normalized indentation depth against time
#
# **What it shows.** The normalized indentation depth δ/δ∞ against time for each load (log–log), with
# the fitted poroelastic creep law.
#
# **The paper's caption**, in a sentence: the measured normalized indentation depth against time at
# 50, 200 and 600 mN, with fits of the creep law (Eq. SI1.1).
#
# **What differs from the paper:** for one material the creep time τ grows as Fₙ<sup>1/2</sup>; the
# paper's three fitted τ do not follow that law (see the report's claims).

# %%
import numpy as np
import pandas as pd
from matplotlib import ticker

from poroslide import indentation, paper
from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(indentation_csv=indentation_csv, per_load_csv=per_load_csv,
                       material_json=material_json)
data = run.indentation
fits = run.per_load.set_index("load_mN")
material = run.material
palette = figures.load_palette(data.load_mN, caption=figures.INDENTATION_CAPTION_COLOURS)
data["u"] = (data.a_um * 1e-6) ** 2 / (2 * R_m) / data.load_mN.map(fits.delta_inf_m)  # δ/δ∞

# %%
fig, ax = plt.subplots(figsize=(5.0, 3.8))
for load, g in data.groupby("load_mN"):
    g, fit = g.sort_values("t_s"), fits.loc[load]
    ax.loglog(g.t_s, g.u, "o", color=figures.load_colour(load, palette), ms=4, label=f"$F_n$ = {load:g} mN")
    t = np.geomspace(g.t_s.min(), g.t_s.max(), 300)
    t = t[t > fit.t0_s]
    ax.loglog(t, indentation.depth_fraction((t - fit.t0_s) / fit.tau_s), "k-", lw=1, zorder=3)
ax.plot([], [], "k-", lw=1, label="fit, Eq. (SI1.1)")
ax.set_xlim(figures.limits(data.t_s, log=True))
y_lim = figures.limits(data.u, log=True, include=[1.0])
ax.set_ylim(y_lim)
ax.set_yticks([t for t in (0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0) if y_lim[0] <= t <= y_lim[1]])
ax.set_xlabel("$t$ (s)")
ax.set_ylabel(r"$\delta/\delta_\infty$")
ax.yaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
ax.yaxis.set_minor_formatter(ticker.NullFormatter())
ax.legend(loc="lower right", frameon=False)
nbkit.finish(fig, png, pdf, axes_json)

# %% [markdown]
# ## Details
#
# Paper's caption: *Log-log plot of the measured normalized indentation depth δ/δ∞
# versus time for three applied normal loads. Red: Fₙ = 50 mN; green: Fₙ = 200 mN; blue:
# Fₙ = 600 mN. Black solid lines correspond to fits of the experimental data to Eq. (SI1.1).*
#
# Here the points are the run's indentation dataset, converted to depth with δ = a²/2R
# (R: the config's `material.R_m`, a papermill parameter) and normalized by each load's fitted
# δ∞, one colour per load of the data (the paper's colours when the loads are the
# paper's); the black lines are the fitted creep law
# t/τ = artanh(δ/δ∞) − δ/δ∞ with the per-load τ and
# loading offset t₀.

# %%
paper_tau_s = dict(zip((round(1e3 * F, 9) for F in paper.LOADS), paper.TAU, strict=True))
joint = pd.DataFrame(material["per_load"]).set_index("load_mN")
table = fits[["tau_s", "tau_se_s", "t0_s", "delta_inf_m", "rms_a_m"]].join(
    joint[["tau_s", "tau_se_s"]].add_suffix("_joint"))
table["paper_tau_s"] = [paper_tau_s.get(round(L, 9), np.nan) for L in table.index]
tables.auto(table.reset_index(), digits=4, missing={"paper_tau_s": "— (not a paper load)"})

# %%
print(f"joint fit: E_tilde = {tables.with_se(material['E_tilde_Pa'] / 1e6, material['E_tilde_se_Pa'] / 1e6)} "
      f"MPa, kappa = {tables.with_se(material['kappa_m4_per_N_s'], material['kappa_se_m4_per_N_s'])} m^4 "
      f"N^-1 s^-1 (paper: {paper.E_TILDE / 1e6:g} ± {paper.E_TILDE_SE / 1e6:g} MPa, "
      f"{paper.KAPPA_RANGE[0]:.0e} to {paper.KAPPA_RANGE[1]:.0e})")
taus = fits.tau_s.to_numpy()
print("tau ratios to the smallest load: " + ", ".join(f"{r:.2f}" for r in taus / taus[0])
      + "; one material predicts (Fn/Fn_min)^(1/2) = "
      + ", ".join(f"{r:.2f}" for r in np.sqrt(fits.index.to_numpy() / fits.index[0])))

# %% [markdown]
# **Comparison with the paper.** The curves have the paper's shape: δ/δ∞ ∝ t<sup>1/3</sup>
# at t ≪ τ (creep law, u ≈ (3t/τ)<sup>1/3</sup>) and a plateau at 1 for t ≳ 10 τ,
# with later saturation at larger loads. The table gives the fitted τ per load (separately and in
# the joint fit) beside the paper's τ where the load is one of the paper's. For one material
# τ = a0²/(4κẼ) ∝ Fₙ<sup>1/2</sup> (printed above against the fitted ratios); the paper's three τ do not
# follow that law (its smallest-load τ is about 20 % below it), which the report's claims table
# discusses. The joint fit's Ẽ and κ are printed above beside the paper's.
