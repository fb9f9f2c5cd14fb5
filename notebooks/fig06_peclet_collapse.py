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
guides_csv = "results/tables/friction_guides.csv"
alpha0 = 0.0  # slope of the branch closure alpha, config friction.alpha0
synthetic = True  # config synthetic: the data were drawn from this project's model
png = "results/figures/fig06_peclet_collapse.png"
pdf = "results/figures/fig06_peclet_collapse.pdf"
axes_json = "results/figures/fig06_peclet_collapse.axes.json"

# %% [markdown]
# # Figure 6: contact radius and friction force against the Péclet number
#
# **What it shows.** The contact radius a/a₀ and the friction coefficient Fₜ/Fₙ of all loads against
# the Péclet number Pe = τv/a, compared with the model (inset: ζ against Pe): in the paper both
# collapse onto single curves.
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

from poroslide import incompressible, paper
from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(peclet_csv=peclet_csv, branch_csv=branch_csv, power_law_csv=power_law_csv,
                       bounds_csv=bounds_csv, guides_csv=guides_csv)
df = run.peclet
branch = run.branch[run.branch.success.astype(bool)].sort_values("pe")
fits = run.power_law
bounds = run.bounds.set_index("load_mN")
guides = run.guides.set_index("load_mN")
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
drawn, below_valid = [], []
# the incompressible-layer bound of each load, from where the model crosses it
for load, g in df.groupby("load_mN"):
    bound, valid = bounds.loc[load, "a_over_a0"], bool(bounds.loc[load, "valid"])
    below = shown[shown.abar < bound]
    # in its range, and only where a contact falls below it
    if valid and (len(below) or (g.a_over_a0 < bound).any()):
        pe_from = below.pe.min() if len(below) else g.Pe[g.a_over_a0 < bound].min()
        top.plot([pe_from / 3, pe_lim[1]], [bound, bound],
                 "--", color=figures.load_colour(load, palette), lw=1.0,
                 zorder=1)
        drawn.append(load)
    elif valid:
        below_valid.append(load)
if drawn:
    top.plot([], [], "--", color="0.4", lw=1.0, label="incompressible layer (lower bound)")
top.set_ylabel("$a/a_0$")
top.set_ylim(min(df.a_over_a0.min(), *bounds.a_over_a0[drawn], 0.9) - 0.08,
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
    bottom.loglog(above.pe, above.Ft_over_Fn, "k--", lw=1.2, label="model, Pe > 1 (this project's extension, "
                                                                   f"{alpha_label})")
# the paper's measured slope above the peak, -0.6 (Fig. 2, Ft against v), for reference: a grey segment
# over the Pe of the data past their friction peak (the rule's spans), above them; only where the data
# have that regime
falling = df[(df.Pe >= df.load_mN.map(guides.Pe_min_falling))
             & (df.Pe <= df.load_mN.map(guides.Pe_max_falling))]
if falling.Pe.nunique() >= 2:
    k = paper.FT_EXPONENT_HIGH
    pe_ref = np.geomspace(falling.Pe.min(), falling.Pe.max(), 2)
    ft_ref = 1.3 * (falling.Ft_over_Fn / falling.Pe**k).max() * pe_ref**k  # just above every point
    bottom.loglog(pe_ref, ft_ref, "-", color="0.55", lw=2.2)
    # right of a falling line
    bottom.text(1.15 * np.sqrt(pe_ref[0] * pe_ref[1]), np.sqrt(ft_ref[0] * ft_ref[1]),
                f"paper: slope {k:+.1f}".replace("-", "−"), color="0.4", fontsize=7, ha="left", va="bottom")
bottom.set_xlim(pe_lim)
bottom.set_ylim(figures.limits(df.Ft_over_Fn, log=True,
                               include=[1.6 * df.Ft_over_Fn.max(),
                                        *(2 * ft_ref if falling.Pe.nunique() >= 2 else [])]))
bottom.yaxis.set_major_locator(ticker.LogLocator(subs=(1.0, 2.0, 5.0)))  # 1, 2, 5 per decade, labelled
bottom.yaxis.set_major_formatter(ticker.FormatStrFormatter("%g"))
bottom.yaxis.set_minor_formatter(ticker.NullFormatter())
bottom.set_xlabel("Pe")
figures.log_ticks(bottom.xaxis)  # short spans: 1, 2, 5 per decade, labels that do not overlap
bottom.set_ylabel("$F_t/F_n$")
bottom.legend(loc="upper left", frameon=False, fontsize=7)
nbkit.finish(fig, png, pdf, axes_json)
fits_shown = fits.assign(peak=[f"Pe = {tables.number(p, 3)}" if inside else
                               f"none: largest at the end of the data (Pe = {tables.number(p, 3)})"
                               for p, inside in zip(fits.Pe_at_peak, fits.peak_inside.astype(bool),
                                                    strict=True)])
tables.for_people(fits_shown, {"load_mN": "load (mN)", "n_points": "points below Pe = 1", "Pe_min": "Pe min",
                               "Pe_max": "Pe max", "exponent": "exponent k", "exponent_se": "k SE",
                               "prefactor": "prefactor c", "peak": "friction peak",
                               "peak_Ft_over_Fn": "largest Fₜ/Fₙ"},
                  digits={"exponent_se": 2, "n_points": "int"}, missing={"exponent": "— (too few points)"})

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
# The dashed lines on top, where drawn (one per load in its colour), are the paper's lower bound on
# a/a₀: the contact of the film if it were an incompressible elastic layer (thin bonded layer, no shear
# at the sphere, the paper's ν = 0.45 and the fitted Ẽ; `poroslide.incompressible`, rule
# `figure_tables`, table below), drawn from where the model's branch crosses it, and only for a load
# whose thin-layer contact is at least 20 film thicknesses wide (a/e₀ ≥ 20): measured against both
# contacts solved for a film of finite thickness, the thin-layer a/a₀ is high by about 2/(a/e₀), 10 % at
# a/e₀ = 20, and above 1 below a/e₀ ≈ 9.4 (table: a_over_a0_finite, thin_error). The paper computes its
# bound with Perriot's layered model and its contacts stay above it; the model has no incompressible
# limit. At the bottom, the grey segment, where drawn, is the paper's measured slope above the friction
# peak, −0.6 (Fig. 2, measured against v; at fixed a it is the same against Pe), over the Pe of the data
# past their peak, just above every one of them.

# %%
if drawn:
    nbkit.say("Dashed on top: the incompressible-layer bound of "
              f"{tables.join_words([f'{L:g} mN' for L in drawn])}, where a contact falls below it.")
invalid = bounds[~bounds.valid.astype(bool)]
if len(invalid):
    nbkit.say(f"Not drawn: the bound of {tables.join_words([f'{L:g} mN' for L in invalid.index])}, whose "
              f"thin-layer contact is only {tables.join_words([f'{x:.1f}' for x in invalid.a_over_e0])} film "
              f"thicknesses wide (a/e₀ below {incompressible.VALID_A_OVER_E0:g}): there the thin-layer a/a₀ "
              f"({tables.join_words([f'{x:.2f}' for x in invalid.a_over_a0])}) is "
              f"{tables.join_words([f'{100 * x:.0f} %' for x in invalid.thin_error])} above the finite "
              f"layer's ({tables.join_words([f'{x:.2f}' for x in invalid.a_over_a0_finite])}), no bound.")
if below_valid:
    nbkit.say(f"Not drawn either: the bound of {tables.join_words([f'{L:g} mN' for L in below_valid])}, "
              "which no contact of the data or the model over their Pe falls below.")
if synthetic:
    nbkit.say("On these synthetic data the collapse holds by construction: each datum is drawn from the "
              "model's steady contact at its Pe (v/v<sub>c</sub> alone fixes ā, ζ and Fₜ/Fₙ), so only the "
              "noise and the fitted τ could break it. The collapse tests the model only on measured data.")
at50 = branch.iloc[(branch.pe - 50).abs().argmin()]
print(f"model at Pe = {at50.pe:.1f}: a/a0 = {at50.abar:.3f}, zeta = {at50.zeta:.3f} (paper: zeta = "
      f"{paper.ZETA_AT_PE50})")
print(f"data: Pe from {tables.number(df.Pe.min(), 3)} to {tables.number(df.Pe.max(), 3)}; "
      f"smallest zeta = {df.zeta.min():.3f}")
pooled = fits[fits.load_mN == "all"].iloc[0]
if np.isfinite(pooled.exponent):
    print("power law below Pe = 1, all loads: exponent "
          f"{tables.with_se(pooled.exponent, pooled.exponent_se)}, prefactor {pooled.prefactor:.3f} over "
          f"{pooled.n_points:.0f} points (paper's law: {paper.FRICTION_PE_EXPONENT} and sqrt(2)/3 = "
          f"{np.sqrt(2) / 3:.3f})")
else:
    print(f"power law below Pe = 1: too few points ({pooled.n_points:.0f}) for a fit")
tables.auto(bounds.reset_index().merge(df.groupby("load_mN").a_over_a0.min().rename("a_over_a0_smallest_in_data"),
                                       on="load_mN"), digits=3)

# %% [markdown]
# **Comparison with the paper.** The first table gives the fits of Fₜ/Fₙ = c Pe<sup>k</sup> below Pe = 1
# per load and pooled, and each load's friction peak where the data have one inside their range. The
# paper's data collapse onto single curves in both panels; its own data give 0.25 in velocity (Fig. 2)
# and only "reasonably" fit 0.5 in Pe. Above Pe = 1 the dashed line is this project's friction extension;
# the paper proposes no law there and measures Fₜ ∝ v<sup>−0.6</sup>. The model gives the paper's ζ at
# Pe = 50 (printed above), but its ζ keeps falling with Pe, while the paper measures a minimum of about
# 0.7 and a rise at the highest velocities, which the foundation model cannot produce.

# %%
if np.isfinite(pooled.exponent):
    k, se = pooled.exponent, pooled.exponent_se
    near = abs(k - paper.FRICTION_PE_EXPONENT) <= 2 * se
    nbkit.say(f"Below Pe = 1 these data give k = {tables.with_se(k, se)}: "
              + (f"the paper's law k = {paper.FRICTION_PE_EXPONENT:g} within 2 SE" if near else
                 f"not the paper's law k = {paper.FRICTION_PE_EXPONENT:g} (beyond 2 SE)")
              + (", as data drawn from the model must." if synthetic else "."))
