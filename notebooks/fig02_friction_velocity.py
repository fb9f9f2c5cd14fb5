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
guides_csv = "results/tables/friction_guides.csv"
png = "results/figures/fig02_friction_velocity.png"
pdf = "results/figures/fig02_friction_velocity.pdf"
axes_json = "results/figures/fig02_friction_velocity.axes.json"

# %% [markdown]
# # Figure 2: friction force against sliding velocity
#
# **What it shows.** The steady friction force Fₜ against the sliding velocity v for each normal load
# (log–log), with an arrow at each load's friction peak, the power laws fitted to each regime
# (dotted), and the paper's measured slopes for reference (grey).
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
import numpy as np

from poroslide import paper
from poroslide.pipeline import figures
from poroslide.pipeline.figures import nbkit, tables

plt, run = nbkit.start(friction_csv=friction_csv, guides_csv=guides_csv)
df = run.friction
guides = run.guides.set_index("load_mN")
palette = figures.load_palette(df.load_mN)


def regime_label(regime, text):
    e = tables.ft_exponent(guides, regime)  # the rule's fit, as the claims table quotes it
    k, se = e["exponent"], e["se"]
    return f"{text}: {k:+.2f} ± {se:.2f}".replace("-", "−") if np.isfinite(k) else f"{text}: too few points"


# %%
fig, ax = plt.subplots(figsize=(5.4, 4.2))
for load, g in df.groupby("load_mN"):
    colour, r = figures.load_colour(load, palette), guides.loc[load]
    ax.loglog(g.v_mm_s, g.Ft_mN, "o", color=colour, mfc=colour, ms=4.5, label=f"$F_n$ = {load:g} mN")
    for regime, v0, v1 in (("rising", r.v_start_mm_s, r.v_corner_mm_s), ("falling", r.v_corner_mm_s, r.v_end_mm_s)):
        k, c = r[f"exponent_{regime}"], r[f"prefactor_{regime}"]
        if np.isfinite(k) and v1 > v0:  # one broken line: the two guides meet at the corner
            v = np.geomspace(v0, v1, 20)
            ax.loglog(v, c * v**k, ":", color=colour, lw=1.1)
    if np.isfinite(r.v_peak_mm_s):  # an arrow only where the data show a peak
        ax.annotate("", xy=(r.v_peak_mm_s, r.Ft_peak_mN * 1.3), xytext=(r.v_peak_mm_s, r.Ft_peak_mN * 2.1),
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.5))
# the paper's measured slopes, for reference (grey segments over one decade)
v_lo, v_hi, F_lo, F_hi = df.v_mm_s.min(), df.v_mm_s.max(), df.Ft_mN.min(), df.Ft_mN.max()
for k, v_start, F_start, where in ((paper.FT_EXPONENT_LOW, v_lo * 1.5, F_lo * 0.55, "below"),
                                   (paper.FT_EXPONENT_HIGH, v_hi / 15, F_hi * 1.2, "above")):
    v = np.array([v_start, v_start * 10])
    ax.loglog(v, F_start * (v / v_start) ** k, "-", color="0.55", lw=2.2, solid_capstyle="butt")
    ax.text(v_start * 10**0.5, F_start * 10 ** (0.5 * k) * (0.78 if where == "below" else 1.3),
            f"paper: slope {k:+.2f}".replace("-", "−"), color="0.4", fontsize=7, ha="center" if where == "below" else "left",
            va="top" if where == "below" else "bottom")
ax.text(0.02, 0.98, "fitted slopes (dotted)\n" + regime_label("rising", "Pe < 1") + "\n"
        + regime_label("falling", "past the peak"), transform=ax.transAxes, fontsize=7, va="top", ha="left")
ax.set_xlim(figures.limits(df.v_mm_s, log=True))
ax.set_ylim(figures.limits(df.Ft_mN, log=True, include=[0.35 * F_lo, 4.0 * F_hi]))
ax.set_xlabel("$v$ (mm s$^{-1}$)")
ax.set_ylabel("$F_t$ (mN)")
ax.legend(loc="lower center", frameon=False, fontsize=8)
nbkit.finish(fig, png, pdf, axes_json)
tables.auto(guides.reset_index()[["load_mN", "v_peak_mm_s", "peak_located", "Pe_peak", "paper_v_peak_mm_s",
                                  "Ft_peak_mN", "n_rising", "exponent_rising", "exponent_rising_se", "n_falling",
                                  "exponent_falling", "exponent_falling_se"]], digits=3)

# %% [markdown]
# ## Details
#
# Paper's caption: *Friction force Fₜ as a function of sliding velocity v for various applied
# loads. Red: Fₙ = 50 mN, blue: 200 mN, black: 600 mN. The colour arrows indicate the location
# of the critical velocity v<sub>c</sub> at which the friction force is maximum. The dotted lines are guides
# for the eye.* Here the points are the run's friction dataset, one colour per load of the data
# (the paper's colours when the loads are the paper's). In synthetic mode each load is sampled at
# the configured velocities and at `friction.near_vc` more velocities around its own v<sub>c</sub>,
# so that its peak lies between close points rather than between the grid's decades.
#
# **Peaks (arrows).** Each load's peak is the vertex of a parabola in (ln v, ln Fₜ) through its largest
# Fₜ and two neighbours on each side (`peak_located` = vertex; the largest point where the parabola has
# no maximum among them; none where the largest Fₜ is at an end of the range), computed by the rule
# `figure_tables` (`poroslide.pipeline.derived.regimes.peak_vertex`). The table gives Pe at the peak (with the
# fitted τ and the measured a) and the paper's reading of its Fig. 2 where the load is one of the
# paper's. In this project's model the friction peak lies above v<sub>c</sub>, at the Pe of the table, not at
# Pe = 1, and it rests on this project's extension of the model above Pe = 1.
#
# **Guides (dotted).** The rising regime is the points at Pe < 1, the falling regime the points past each
# load's largest Fₜ (`poroslide.pipeline.derived.regimes`); each regime's slope is fitted over its own points,
# one slope shared by the loads with one prefactor per load, with its standard error (box, top left).
# The two guides of a load are one broken line meeting at the corner where they cross, so that no guide
# starts above or below the other. The points between the two regimes (Pe ≥ 1 up to the largest Fₜ) are in
# neither fit. The paper's measured exponents, 0.25 ± 0.05 and −0.6 ± 0.05, are drawn as grey
# segments over one decade for reference.
#
# The synthetic data follow this project's model, whose law below v<sub>c</sub> is
# Fₜ ∝ √Pe ∝ v<sup>1/2</sup> (paper's Eq. for Fₜ) where the paper measures 0.25; above the peak they
# follow this project's extension (α ≡ 0), not the paper's −0.6. The report compares both.
