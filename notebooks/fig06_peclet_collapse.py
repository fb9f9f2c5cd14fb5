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
peclet_csv = "results/peclet.csv"
branch_csv = "results/model/branch.csv"
png = "results/figures/fig06_peclet_collapse.png"
pdf = "results/figures/fig06_peclet_collapse.pdf"

# %% [markdown]
# # Figure 6: contact radius and friction force against the Péclet number
#
# **What it shows.** The contact radius a/a₀ and the friction coefficient Fₜ/Fₙ of all loads against
# the Péclet number Pe = τv/a: both collapse onto single curves, compared with the model (inset: ζ
# against Pe).
#
# **The paper's caption**, in a sentence: normalized contact radius (top) and friction force (bottom)
# against Pe, with the poroelastic model's a/a₀ and the √Pe friction law; inset: ζ against Pe.
#
# **What differs from the paper:** above Pe = 1 the friction curve is this project's extension of the
# model (the paper gives no law there), and the model's ζ keeps falling with Pe where the paper
# measures a minimum and a rise.

# %%
from IPython.display import Markdown

from poroslide.pipeline.summary import data_note

Markdown(data_note(peclet_csv=peclet_csv, branch_csv=branch_csv))

# %%
import numpy as np
import pandas as pd
from matplotlib import ticker

from poroslide.pipeline import figures, tables

plt = figures.style()
df = pd.read_csv(peclet_csv)
branch = pd.read_csv(branch_csv)
branch = branch[branch.success.astype(bool)].sort_values("pe")
pe_min, pe_max = df.Pe.min() / 1.5, df.Pe.max() * 1.5
shown = branch[(branch.pe >= pe_min) & (branch.pe <= pe_max)]
# the friction closure used by the branch: alpha = 2 J (1+zeta)^2 abar^3 / (3 pi) - (Ft/Fn)^2 (MODEL §4)
alpha = 2 * branch.J * (1 + branch.zeta) ** 2 * branch.abar**3 / (3 * np.pi) - branch.Ft_over_Fn**2
alpha_label = r", $\alpha \equiv 0$" if np.abs(alpha).max() < 1e-9 else r", $\alpha(\zeta) \neq 0$"

# %%
fig, (top, bottom) = plt.subplots(2, 1, figsize=(5.0, 7.0), sharex=True)
for load, g in df.groupby("load_mN"):
    g = g.sort_values("Pe")
    colour = figures.load_colour(load)
    top.semilogx(g.Pe, g.a_over_a0, "o", color=colour, ms=5, label=f"$F_n$ = {load:g} mN")
    bottom.loglog(g.Pe, g.Ft_over_Fn, "o", color=colour, ms=5)
top.semilogx(shown.pe, shown.abar, "k-", lw=1.2, label="poroelastic model")
top.set_ylabel("$a/a_0$")
top.set_ylim(0.3, 1.1)
top.legend(loc="upper right", frameon=False)

inset = top.inset_axes([0.11, 0.14, 0.38, 0.38])
for load, g in df.groupby("load_mN"):
    inset.semilogx(g.Pe, g.zeta, "o", color=figures.load_colour(load), ms=3)
inset.semilogx(shown.pe, shown.zeta, "k-", lw=1)
inset.set_xlim(pe_min, pe_max)
inset.set_xlabel("Pe", fontsize=8, labelpad=1)
inset.set_ylabel(r"$\zeta$", fontsize=8, labelpad=1)
inset.set_ylim(0.35, 1.1)
inset.tick_params(labelsize=7)

pe_law = np.geomspace(pe_min, 1.0, 50)
bottom.loglog(pe_law, np.sqrt(2) / 3 * np.sqrt(pe_law), "k-", lw=1.2,
              label=r"$F_t/F_n = (\sqrt{2}/3)\,\mathrm{Pe}^{1/2}$ (paper, Pe ≤ 1)")
above = branch[(branch.pe >= 1.0) & (branch.pe <= pe_max)]
bottom.loglog(above.pe, above.Ft_over_Fn, "k--", lw=1.2,
              label="model, Pe > 1 (this project's extension" + alpha_label + ")")
bottom.set_xlim(pe_min, pe_max)
bottom.set_ylim(0.08, 1.0)
bottom.set_yticks([0.1, 0.2, 0.3, 0.5, 1.0])
bottom.yaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
bottom.yaxis.set_minor_formatter(ticker.NullFormatter())
bottom.set_xlabel("Pe")
bottom.set_ylabel("$F_t/F_n$")
bottom.legend(loc="upper right", frameon=False)
fig.tight_layout()
figures.save(fig, png, pdf)

# %% [markdown]
# ## Details
#
# Paper's caption: *Normalized contact radius a/a₀ (top) and friction force Fₜ/Fₙ (bottom)
# as a function of Péclet number Pe (a₀ and Fₙ are respectively the equilibrium contact
# radius and the normal force). Inset: changes in the asymmetry parameter ζ as a function of
# Pe. The black line in the top figure corresponds to the prediction of the poroelastic model. In
# the bottom figure, the black line corresponds to a power law with exponent 0.5 as predicted by
# Eq. (friction:force). Red: Fₙ = 50 mN, blue: Fₙ = 200 mN, black: Fₙ = 600 mN.*
#
# Here the points are the workflow's Péclet table (friction data with Pe = τv/a, τ from the
# indentation fit of each load); the black line on top is the model's branch ā(Pe) (inset: ζ(Pe)).
# At the bottom, the black line is the paper's law Fₜ/Fₙ = (√2/3)√Pe for
# Pe ≤ 1, and the dashed line is this project's extension of the friction model above Pe = 1
# (branch column `Ft_over_Fn`; not in the paper).

# %%
rows = []
below = df[df.Pe < 1.0]
for load, g in list(below.groupby("load_mN")) + [("all", below)]:
    k, c = figures.power_law(g.Pe, g.Ft_over_Fn)
    k_se = np.nan
    if len(g) > 3:  # standard error of the slope (needs more points than parameters + 1)
        k_se = np.sqrt(np.polyfit(np.log(g.Pe), np.log(g.Ft_over_Fn), 1, cov=True)[1][0, 0])
    rows.append(dict(load_mN=load, n_points=len(g), exponent=k, exponent_se=k_se, prefactor=c))
fits = pd.DataFrame(rows)
peak = df.loc[df.groupby("load_mN").Ft_over_Fn.idxmax(), ["load_mN", "Pe", "Ft_over_Fn"]]
model_peak = branch.loc[branch.Ft_over_Fn.idxmax(), ["pe", "Ft_over_Fn"]]
tables.auto(fits, digits=3)

# %%
print(f"model's friction peak: Fₜ/Fₙ = {model_peak.Ft_over_Fn:.3g} at Pe = {model_peak.pe:.3g}")
tables.auto(peak.rename(columns={"Pe": "Pe_at_peak", "Ft_over_Fn": "peak_Ft_over_Fn"}).reset_index(drop=True), digits=3)

# %%
at50 = branch.iloc[(branch.pe - 50).abs().argmin()]
high = df[df.Pe > 1]
print(f"model at Pe = {at50.pe:.1f}: a/a0 = {at50.abar:.3f}, zeta = {at50.zeta:.3f} (paper: zeta = 0.56)")
print(f"data, Pe > 1: smallest zeta = {high.zeta.min():.3f} (paper: about 0.7)")
tail = branch[(branch.pe > 10) & (branch.pe < 500)]
print(f"model Ft/Fn exponent for 10 < Pe < 500: {figures.power_law(tail.pe, tail.Ft_over_Fn)[0]:.2f}")
pooled = fits.iloc[-1]
print(f"power law below Pe = 1, all loads: exponent {pooled.exponent:.3f} ± {pooled.exponent_se:.3f}, "
      f"prefactor {pooled.prefactor:.3f} (paper's law: 0.5 and sqrt(2)/3 = {np.sqrt(2) / 3:.3f})")

# %% [markdown]
# **Comparison with the paper.** Both panels collapse onto single curves, as in the paper. The
# fitted exponent of Fₜ/Fₙ below Pe = 1 (table above, all loads pooled: 8 points over
# 0.11 < Pe < 0.8) is 0.46 ± 0.02 (per load 0.43–0.46) with prefactor 0.45, against the paper's
# law 0.5 and √2/3 = 0.47. The synthetic data are drawn from that law (with 3 % log-normal
# noise), so the shortfall is noise over a 0.7-decade span, not a different law; the paper's
# own data give 0.25 in velocity (Fig. 2) and only "reasonably" fit 0.5 in Pe. The friction peak sits at
# Pe ≈ 1.6–2.3 with Fₜ/Fₙ ≈ 0.51–0.54 (model: 0.53 at Pe = 1.74; paper: ≈ 0.5 near Pe = 1).
# Above Pe = 1 the dashed line and the data come from this project's friction extension
# (α ≡ 0), which falls as Pe<sup>−0.32</sup> for 10 < Pe < 500; the paper proposes no law there and
# measures Fₜ ∝ v<sup>−0.6</sup>. In the top panel the synthetic data follow the model by
# construction, whereas the paper finds the model "slightly overestimates" the reduction of a.
# In the inset the model gives ζ = 0.56 at Pe = 50, matching the paper's value, but the
# synthetic ζ keeps falling to 0.47 at Pe ≈ 450, while the paper measures a minimum of about 0.7
# and a rise at the highest velocities, which the foundation model cannot produce.
