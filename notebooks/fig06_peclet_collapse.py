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
power_law_csv = "results/tables/peclet_power_law.csv"
bounds_csv = "results/tables/incompressible_bounds.csv"
alpha0 = 0.0  # slope of the branch closure alpha, config friction.alpha0
synthetic = True  # config synthetic: the data were drawn from this project's model
png = "results/figures/fig06_peclet_collapse.png"
pdf = "results/figures/fig06_peclet_collapse.pdf"
axes_json = "results/figures/fig06_peclet_collapse.axes.json"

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
import numpy as np
from matplotlib import ticker

from poroslide import paper
from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(peclet_csv=peclet_csv, branch_csv=branch_csv, power_law_csv=power_law_csv,
                       bounds_csv=bounds_csv)
df = run.peclet
branch = run.branch[run.branch.success.astype(bool)].sort_values("pe")
fits = run.power_law
bounds = run.bounds.set_index("load_mN")
palette = figures.load_palette(df.load_mN)
pe_lim = figures.limits(df.Pe, log=True, pad=0.1)
shown = branch[(branch.pe >= pe_lim[0]) & (branch.pe <= pe_lim[1])]

# %%
fig, (top, bottom) = plt.subplots(2, 1, figsize=(5.0, 7.0), sharex=True)
inset = top.inset_axes([0.11, 0.14, 0.38, 0.38])
for load, g in df.groupby("load_mN"):
    colour = figures.load_colour(load, palette)
    top.semilogx(g.Pe, g.a_over_a0, "o", color=colour, ms=5, label=f"$F_n$ = {load:g} mN")
    bottom.loglog(g.Pe, g.Ft_over_Fn, "o", color=colour, ms=5)
    inset.semilogx(g.Pe, g.zeta, "o", color=colour, ms=3)
top.semilogx(shown.pe, shown.abar, "k-", lw=1.2, label="poroelastic model")
drawn = []
for load, g in df.groupby("load_mN"):  # the incompressible-layer bound of each load, from where the model crosses it
    bound = bounds.loc[load, "a_over_a0"]
    below = shown[shown.abar < bound]
    if len(below) or (g.a_over_a0 < bound).any():  # only where a contact falls below it
        pe_from = below.pe.min() if len(below) else g.Pe[g.a_over_a0 < bound].min()
        top.plot([pe_from / 3, pe_lim[1]], [bound, bound], "--", color=figures.load_colour(load, palette), lw=1.0,
                 zorder=1)
        drawn.append(bound)
if drawn:
    top.plot([], [], "--", color="0.4", lw=1.0, label="incompressible layer (lower bound)")
top.set_ylabel("$a/a_0$")
top.set_ylim(min(df.a_over_a0.min(), *drawn, 0.9) - 0.08,
             max(1.1, 1.05 * df.a_over_a0.max()))  # room for the inset below 1
top.legend(loc="upper right", frameon=False)
inset.semilogx(shown.pe, shown.zeta, "k-", lw=1)
inset.set_xlim(pe_lim)
inset.set_ylim(figures.limits(df.zeta, include=[1.0], min_span=0.3))
inset.set_xlabel("Pe", fontsize=8, labelpad=1)
inset.set_ylabel(r"$\zeta$", fontsize=8, labelpad=1)
inset.tick_params(labelsize=7)
pe_law = np.geomspace(pe_lim[0], min(1.0, pe_lim[1]), 50)
bottom.loglog(pe_law, np.sqrt(2) / 3 * np.sqrt(pe_law), "k-", lw=1.2,
              label=r"$F_t/F_n = (\sqrt{2}/3)\,\mathrm{Pe}^{1/2}$ (paper, Pe ≤ 1)")
above = shown[shown.pe >= 1.0]
if len(above):
    alpha_label = r"$\alpha \equiv 0$" if alpha0 == 0 else rf"$\alpha = {alpha0:g}(1-\zeta)$"
    bottom.loglog(above.pe, above.Ft_over_Fn, "k--", lw=1.2, label=f"model, Pe > 1 (this project's extension, {alpha_label})")
# the paper's measured slope above the peak, -0.6 (Fig. 2, Ft against v), for reference: a grey segment over half a
# decade of Pe, above the model's curve
pe_ref = np.array([pe_lim[1] / 100, pe_lim[1] / 100 * 10**0.5])
ft_ref = 1.8 * (np.interp(np.log(pe_ref[0]), np.log(shown.pe), shown.Ft_over_Fn) if len(shown) else df.Ft_over_Fn.max())
bottom.loglog(pe_ref, ft_ref * (pe_ref / pe_ref[0]) ** paper.FT_EXPONENT_HIGH, "-", color="0.55", lw=2.2)
bottom.text(pe_ref[1] * 1.1, ft_ref * (pe_ref[1] / pe_ref[0]) ** paper.FT_EXPONENT_HIGH,
            f"paper: slope {paper.FT_EXPONENT_HIGH:+.1f}".replace("-", "−"), color="0.4", fontsize=7, ha="left",
            va="center")
if synthetic:
    bottom.text(0.02, 0.86, "synthetic data, drawn from the model\nat each Pe: the collapse holds\nby construction",
                transform=bottom.transAxes, fontsize=7, ha="left", va="top", color="0.25")
bottom.set_xlim(pe_lim)
bottom.set_ylim(figures.limits(df.Ft_over_Fn, log=True, include=[1.6 * df.Ft_over_Fn.max()]))
bottom.yaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))  # 1, 2, 5 per decade, labelled
bottom.yaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
bottom.yaxis.set_minor_formatter(ticker.NullFormatter())
bottom.set_xlabel("Pe")
bottom.set_ylabel("$F_t/F_n$")
bottom.legend(loc="upper left", frameon=False, fontsize=7)
nbkit.finish(fig, png, pdf, axes_json)
tables.auto(fits, digits=3)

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
# indentation fit of each load), one colour per load of the data; the black line on top is the
# model's branch ā(Pe) (inset: ζ(Pe)) over the Pe range of the data. At the bottom, the black line
# is the paper's law Fₜ/Fₙ = (√2/3)√Pe for Pe ≤ 1, and the dashed line is
# this project's extension of the friction model above Pe = 1 (branch column `Ft_over_Fn`, with
# the closure of the config's `friction.alpha0`; not in the paper), drawn where the data reach Pe > 1.
#
# The dashed lines on top, one per load in its colour, are the paper's lower bound on a/a₀: the contact
# of the film if it were an incompressible elastic layer (thin bonded layer, no shear at the sphere, the
# paper's ν = 0.45 and the fitted Ẽ; `poroslide.incompressible`, rule `figure_tables`, table below),
# drawn from where the model's branch crosses it. The paper computes it with Perriot's layered model and
# its contacts stay above it; the model has no incompressible limit and its contacts fall below it. At the
# bottom, the grey segment is the paper's measured slope above the friction peak, −0.6 (Fig. 2, measured
# against v; at fixed a it is the same against Pe), for reference.
#
# On synthetic data the collapse holds by construction: each datum is drawn from the model's steady
# contact at its Pe (v/v<sub>c</sub> alone fixes ā, ζ and Fₜ/Fₙ), so only the noise and the fitted τ
# could break it. The collapse tests the model only on measured data.

# %%
at50 = branch.iloc[(branch.pe - 50).abs().argmin()]
print(f"model at Pe = {at50.pe:.1f}: a/a0 = {at50.abar:.3f}, zeta = {at50.zeta:.3f} (paper: zeta = {paper.ZETA_AT_PE50})")
print(f"data: Pe from {df.Pe.min():.3g} to {df.Pe.max():.3g}; smallest zeta = {df.zeta.min():.3f}")
pooled = fits[fits.load_mN == "all"].iloc[0]
print(f"power law below Pe = 1, all loads: exponent {pooled.exponent:.3f} ± {pooled.exponent_se:.3f}, prefactor "
      f"{pooled.prefactor:.3f} over {pooled.n_points:.0f} points (paper's law: {paper.FRICTION_PE_EXPONENT} and "
      f"sqrt(2)/3 = {np.sqrt(2) / 3:.3f})")
tables.auto(bounds.reset_index().merge(df.groupby("load_mN").a_over_a0.min().rename("a_over_a0_smallest_in_data"),
                                       on="load_mN"), digits=3)

# %% [markdown]
# **Comparison with the paper.** The first table gives the fits of Fₜ/Fₙ = c Pe<sup>k</sup> below Pe = 1
# per load and pooled, and each load's friction peak. Both panels collapse onto single curves, as
# in the paper. Data drawn from this project's model follow the paper's law k = 0.5,
# c = √2/3 below Pe = 1 up to their noise; the paper's own data give 0.25 in velocity (Fig. 2)
# and only "reasonably" fit 0.5 in Pe. Above Pe = 1 the dashed line and such data come from this
# project's friction extension; the paper proposes no law there and measures Fₜ ∝ v<sup>−0.6</sup>.
# The model gives the paper's ζ at Pe = 50 (printed above), but its ζ keeps falling with Pe, while
# the paper measures a minimum of about 0.7 and a rise at the highest velocities, which the
# foundation model cannot produce.
