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
synthetic = True  # config synthetic: the data were drawn from this project's model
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
# **What differs from the paper:** the model's friction rises as v<sup>1/2</sup> below v<sub>c</sub>
# (the paper's friction law) where the paper measures v<sup>0.25</sup>, and above v<sub>c</sub> it
# follows this project's extension of the model, not the paper's measured v<sup>−0.6</sup>; the
# fitted slopes below say which regimes these data reach.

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
    return f"{text}: {tables.with_se(e['exponent'], e['se'], signed=True)}" if np.isfinite(e["exponent"]) \
        else f"{text}: too few points"


def regime_points(regime):
    """The data points of one regime, per load within the span the rule found it in (friction_guides)."""
    span = guides[[f"v_min_{regime}_mm_s", f"v_max_{regime}_mm_s"]].dropna()
    lo, hi = df.load_mN.map(span.iloc[:, 0]), df.load_mN.map(span.iloc[:, 1])
    return df[(df.v_mm_s >= lo) & (df.v_mm_s <= hi)]


# the paper's measured slopes, each over the data of its regime (rising: Pe < 1; falling: past the peak)
PAPER_GUIDES = {"rising": paper.FT_EXPONENT_LOW, "falling": paper.FT_EXPONENT_HIGH}
paper_guides = {}
for regime, k in PAPER_GUIDES.items():
    pts = regime_points(regime)
    if pts.v_mm_s.nunique() >= 2:  # a guide needs a span of velocities; it runs 1.3 times above every point
        v = np.geomspace(pts.v_mm_s.min(), pts.v_mm_s.max(), 2)
        paper_guides[regime] = (v, 1.3 * (pts.Ft_mN / pts.v_mm_s**k).max() * v**k, k)

# %%
fig, ax = plt.subplots(figsize=(5.4, 4.2))
for load, g in df.groupby("load_mN"):
    colour, r = figures.load_colour(load, palette), guides.loc[load]
    ax.loglog(g.v_mm_s, g.Ft_mN, "o", color=colour, mfc=colour, ms=4.5, label=f"$F_n$ = {load:g} mN")
    for regime, v0, v1 in (("rising", r.v_start_mm_s, r.v_corner_mm_s),
                           ("falling", r.v_corner_mm_s, r.v_end_mm_s)):
        k, c = r[f"exponent_{regime}"], r[f"prefactor_{regime}"]
        if np.isfinite(k) and v1 > v0:  # one broken line: the two guides meet at the corner
            v = np.geomspace(v0, v1, 20)
            ax.loglog(v, c * v**k, ":", color=colour, lw=1.1)
    if np.isfinite(r.v_peak_mm_s):  # an arrow only where the data show a peak
        ax.annotate("", xy=(r.v_peak_mm_s, r.Ft_peak_mN * 1.3), xytext=(r.v_peak_mm_s, r.Ft_peak_mN * 2.1),
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.5))
for v, F, k in paper_guides.values():  # grey, above the data of their regime
    ax.loglog(v, F, "-", color="0.55", lw=2.2, solid_capstyle="butt")
    # the label above a rising line, right of a falling one
    mid = (np.sqrt(v[0] * v[1]), np.sqrt(F[0] * F[1]))
    ax.text(mid[0] * (1.15 if k < 0 else 1.0), mid[1] * (1.0 if k < 0 else 1.25),
            f"paper: slope {k:+.2f}".replace(
        "-", "−"), color="0.4", fontsize=7, ha="left" if k < 0 else "center", va="bottom")
ax.text(0.02, 0.98, "fitted slopes (dotted)\n" + regime_label("rising", "Pe < 1") + "\n"
        + regime_label("falling", "past the peak"), transform=ax.transAxes, fontsize=7, va="top", ha="left")
guide_F = np.concatenate([F for _, F, _ in paper_guides.values()] or [np.empty(0)])
ax.set_xlim(figures.limits(df.v_mm_s, log=True))
ax.set_ylim(figures.limits(df.Ft_mN, log=True,
                           include=[0.35 * df.Ft_mN.min(), 4.0 * df.Ft_mN.max(), *(2 * guide_F)]))
ax.set_xlabel("$v$ (mm s$^{-1}$)")
figures.log_ticks(ax.xaxis)  # short spans: 1, 2, 5 per decade, labels that do not overlap
figures.log_ticks(ax.yaxis)
ax.set_ylabel("$F_t$ (mN)")
ax.legend(loc="lower right", frameon=False, fontsize=8)
nbkit.finish(fig, png, pdf, axes_json)
WHY_NOT = {"rising": "no two velocities of these data are below Pe = 1",
           "falling": "no load of these data has two velocities past its largest Fₜ"}
for regime in (r for r in PAPER_GUIDES if r not in paper_guides):
    k = f"{PAPER_GUIDES[regime]:+.2f}".replace("-", "−")
    nbkit.say(f"The paper's slope {k} ({regime} regime) is not drawn: {WHY_NOT[regime]}.")
peaks = guides[np.isfinite(guides.v_peak_mm_s)]
nbkit.say(f"Arrows at the friction peak of {tables.join_words([f'{L:g} mN' for L in peaks.index])}."
          if len(peaks) else "No arrow: at every load the largest Fₜ is at the slowest or the fastest "
          "velocity, so these data show no friction peak (v<sub>c</sub> is outside their range).")
tables.auto(guides.reset_index()[["load_mN", "v_peak_mm_s", "peak_located", "Pe_peak", "paper_v_peak_mm_s",
                                  "Ft_peak_mN", "n_rising", "exponent_rising", "exponent_rising_se",
                                  "n_falling",
                                  "exponent_falling", "exponent_falling_se"]], digits=3)

# %% [markdown]
# ## Details
#
# Paper's caption: *Friction force Fₜ as a function of sliding velocity v for various applied
# loads. Red: Fₙ = 50 mN, blue: 200 mN, black: 600 mN. The colour arrows indicate the location
# of the critical velocity v<sub>c</sub> at which the friction force is maximum. The dotted lines are guides
# for the eye.* Here the points are the run's friction dataset, one colour per load of the data
# (the paper's colours when the loads are the paper's).
#
# **Peaks (arrows).** Each load's peak is the vertex of a parabola in (ln v, ln Fₜ) through its largest
# Fₜ and two neighbours on each side (`peak_located` = vertex; the largest point where the parabola has
# no maximum among them; none where the largest Fₜ is at an end of the range), computed by the rule
# `figure_tables` (`poroslide.pipeline.derived.regimes.peak_vertex`); Fig. 5's arrows are at the same
# velocities. The table gives Pe at the peak (with the fitted τ and the measured a) and the paper's
# reading of its Fig. 2 where the load is one of the paper's. In this project's model the friction peak
# lies above v<sub>c</sub>, not at Pe = 1, and it rests on this project's extension of the model above
# Pe = 1.
#
# **Guides (dotted).** The rising regime is the points at Pe < 1, the falling regime the points past each
# load's largest Fₜ (`poroslide.pipeline.derived.regimes`); each regime's slope is fitted over its own points,
# one slope shared by the loads with one prefactor per load, with its standard error (box, top left).
# The two guides of a load are one broken line meeting at the corner where they cross, so that no guide
# starts above or below the other. The points between the two regimes (Pe ≥ 1 up to the largest Fₜ) are in
# neither fit. The paper's measured exponents, 0.25 ± 0.05 below v<sub>c</sub> and −0.6 ± 0.05 above,
# are drawn as grey segments over the velocities of the data in that regime (the rule's spans), just
# above every point there (1.3 times at the closest), and only where the data reach that regime.

# %%
if synthetic:
    falling = len(regime_points("falling")) > 0  # data past a friction peak
    nbkit.say("These data are synthetic: drawn from this project's model at the configured velocities (and, "
              "with `friction.near_vc`, at more velocities around each load's v<sub>c</sub>). Below "
              "v<sub>c</sub> the model's law is Fₜ ∝ √Pe ∝ v<sup>1/2</sup> (paper's Eq. for Fₜ) where the "
              "paper measures 0.25"
              + ("; past the peak the data follow this project's extension (α ≡ 0), not the paper's −0.6. "
                 if falling else "; no datum lies past a friction peak here, so the Pe > 1 law "
                                 "is not shown. ")
              + "The report compares both.")
else:
    nbkit.say("These are the user's data: the fitted slopes (box) are theirs, to compare with the model's "
              "1/2 below v<sub>c</sub> and the paper's measured 0.25 and −0.6.")
