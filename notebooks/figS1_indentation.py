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
png = "results/figures/figS1_indentation.png"
pdf = "results/figures/figS1_indentation.pdf"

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
from IPython.display import Markdown

from poroslide.pipeline.summary import data_note

Markdown(data_note(
    indentation_csv=indentation_csv,
    per_load_csv=per_load_csv,
    material_json=material_json,
))

# %%
import json

import numpy as np
import pandas as pd
from matplotlib import ticker

from poroslide import indentation
from poroslide.pipeline import figures, tables

R_m = 25.9e-3  # sphere radius (paper)
plt = figures.style()
data = pd.read_csv(indentation_csv)
fits = pd.read_csv(per_load_csv).set_index("load_mN")
with open(material_json) as f:
    material = json.load(f)

# %%
fig, ax = plt.subplots(figsize=(5.0, 3.8))
for load, g in data.groupby("load_mN"):
    g = g.sort_values("t_s")
    fit = fits.loc[load]
    colour = figures.load_colour(load, figures.INDENTATION_COLOURS)
    delta = (g.a_um * 1e-6) ** 2 / (2 * R_m)
    ax.loglog(g.t_s, delta / fit.delta_inf_m, "o", color=colour, ms=4, label=f"$F_n$ = {load:g} mN")
    t = np.geomspace(g.t_s.min(), g.t_s.max(), 300)
    t = t[t > fit.t0_s]
    ax.loglog(t, indentation.depth_fraction((t - fit.t0_s) / fit.tau_s), "k-", lw=1, zorder=3)
ax.plot([], [], "k-", lw=1, label="fit, Eq. (SI1.1)")
ax.set_xlabel("$t$ (s)")
ax.set_ylabel(r"$\delta/\delta_\infty$")
ax.set_yticks([0.2, 0.3, 0.5, 0.7, 1.0])
ax.yaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
ax.yaxis.set_minor_formatter(ticker.NullFormatter())
ax.legend(loc="lower right", frameon=False)
fig.tight_layout()
figures.save(fig, png, pdf)

# %% [markdown]
# ## Details
#
# Paper's caption: *Log-log plot of the measured normalized indentation depth δ/δ∞
# versus time for three applied normal loads. Red: Fₙ = 50 mN; green: Fₙ = 200 mN; blue:
# Fₙ = 600 mN. Black solid lines correspond to fits of the experimental data to Eq. (SI1.1).*
#
# Here the points are the workflow's indentation dataset, converted to depth with
# δ = a²/2R (R = 25.9 mm) and normalized by each load's fitted δ∞; the black
# lines are the fitted creep law t/τ = artanh(δ/δ∞) − δ/δ∞
# with the per-load τ and loading offset t₀.

# %%
paper_tau_s = {50.0: 9.1, 200.0: 25.3, 600.0: 39.8}
joint = {float(row["load_mN"]): row for row in material["per_load"]}
table = pd.DataFrame([
    dict(load_mN=load, tau_s=fit.tau_s, tau_se_s=fit.tau_se_s,
         tau_joint_s=joint[float(load)]["tau_s"], tau_joint_se_s=joint[float(load)]["tau_se_s"],
         paper_tau_s=paper_tau_s.get(float(load), np.nan), t0_s=fit.t0_s,
         delta_inf_um=fit.delta_inf_m * 1e6, rms_a_um=fit.rms_a_m * 1e6)
    for load, fit in fits.iterrows()
])
tables.auto(table, digits=4, missing={"paper_tau_s": "— (not a paper load)"})

# %%
print(f"joint fit: E_tilde = {material['E_tilde_Pa'] / 1e6:.2f} ± {material['E_tilde_se_Pa'] / 1e6:.2f} MPa, "
      f"kappa = {material['kappa_m4_per_N_s']:.3e} ± {material['kappa_se_m4_per_N_s']:.1e} m^4 N^-1 s^-1 "
      "(paper: 43 ± 4 MPa, 5-6e-18)")

# %% [markdown]
# **Comparison with the paper.** The curves have the paper's shape: δ/δ∞ ∝ t<sup>1/3</sup>
# at t ≪ τ (creep law, u ≈ (3t/τ)<sup>1/3</sup>) and a plateau at 1 for t ≳ 10 τ,
# with later saturation at larger loads. The fitted τ are 11.50 ± 0.12, 23.13 ± 0.22 and
# 39.90 ± 0.24 s for 50, 200 and 600 mN (table above; the joint fit gives 11.52, 23.05, 39.92 s),
# against the paper's 9.1, 25.3 and 39.8 s. The synthetic data are drawn from a single material
# (Ẽ = 43 MPa, κ = 5.5e-18 m⁴ N⁻¹ s⁻¹, workflow config), for which τ = a0²/(4κẼ) ∝ Fₙ<sup>1/2</sup>,
# so τ(200)/τ(50) = 2 and τ(600)/τ(50) = 3.46. The paper's values give 2.78 and 4.37, so its
# 50 mN τ is about 20 % below what one material predicts; its 200 and 600 mN values lie within
# 10 % of ours. The joint fit recovers Ẽ = 43.05 ± 0.06 MPa and κ = (5.49 ± 0.02)e-18 (paper:
# 43 ± 4 MPa and 5–6e-18).
