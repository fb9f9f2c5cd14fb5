"""Claims of the paper's Results on the contact's shape (Figs. 4, 5), the EHL lift and the collapse in Pe
(Fig. 6)."""

from __future__ import annotations

import numpy as np

from ... import incompressible, paper
from .compute import (
    ETA_WATER,
    PAPER_LOADS_MN,
    below_pe1_intercepts,
    branch_zeta_monotone,
    contact_pe,
    interpolated_spread,
)
from .registry import claim
from .verdicts import DISK_TOL, extension, fmt, judged


@claim("shape.disk_below_pe1", "Abstract; Results ¶6 (Fig. 5); Results ¶8 (Fig. 6); Discussion ¶1",
       "below Pe = 1 (v < v_c) the contact is the static disk; above, it shrinks and turns asymmetric",
       "a = a0, ζ ≈ 1 for Pe < 1; a and ζ decrease for Pe > 1", needs=('pe_below_1', 'pe_above_1'))
def disk_below_pe1(run, pe_split: float = 1.2):
    """The model just below and above Pe = 1, and the data at Pe < 1 and Pe > pe_split."""
    below, above, pe_above = contact_pe(0.99), contact_pe(1.1), 1.1
    lo, hi = run.pe[run.pe.Pe < 1], run.pe[run.pe.Pe > pe_split]
    data_disk = float((lo.a_over_a0 - 1).abs().max())
    data_shrinks = bool((hi.a_over_a0 < 1).all() and (hi.zeta < 1).all())
    model_ok = below.abar == 1.0 and below.zeta == 1.0 and above.abar < 1 and above.zeta < 1
    return judged(
        model_ok and data_disk < DISK_TOL and data_shrinks,
        f"model: ā = ζ = 1 exactly for Pe ≤ 1, ā = {above.abar:.4f}, ζ = {above.zeta:.4f} at "
        f"Pe = {pe_above:g}; "
        f"data: max |a/a0 − 1| = {data_disk:.2g} at Pe < 1, a/a0 ≤ {float(hi.a_over_a0.max()):.3f} and ζ ≤ "
        f"{float(hi.zeta.max()):.3f} at Pe > {pe_split:g}",
        ("the disk is exact below Pe = 1 and both ā and ζ fall above it",
         "the data or the model leave the disk on the wrong side of Pe = 1"),
        "contact solver at Pe = 0.99 and just above 1; Péclet table of the friction data")


@claim("shape.fig4_contacts", "Results ¶4 (Fig. 4)",
       f"at {max(PAPER_LOADS_MN):g} mN the contact at the slowest velocity is the static "
       "circle, at the fastest it is smaller and lost at the trailing edge",
       "circular at 10⁻³ mm/s < v_c; smaller, trailing edge lost at 1 mm/s > v_c",
       needs=('pe_below_1', 'pe_above_1'))
def fig4_contacts(run):
    """The run's largest load at its slowest and fastest velocity."""
    top = run.pe[run.pe.load_mN == run.pe.load_mN.max()].sort_values("v_mm_s")
    lo, hi, load = top.iloc[0], top.iloc[-1], float(top.load_mN.iloc[0])
    v_c = float(run.scales(np.asarray(load, float) * 1e-3).v_c) * 1e3
    ok = (lo.v_mm_s < v_c < hi.v_mm_s and abs(lo.a_over_a0 - 1) < DISK_TOL and lo.zeta > 1 - DISK_TOL
          and hi.a_over_a0 < 1 - DISK_TOL and hi.zeta < 1 - DISK_TOL)
    at = "" if load == max(PAPER_LOADS_MN) else f"{load:g} mN, "
    return judged(
        ok,
        f"v = {lo.v_mm_s:g} mm/s: a/a0 = {lo.a_over_a0:.3f}, ζ = {lo.zeta:.3f}; v = {hi.v_mm_s:g} mm/s: "
        f"a/a0 = {hi.a_over_a0:.3f}, ζ = {hi.zeta:.3f} ({at}v_c = {v_c:.2g} mm/s)",
        ("the slow contact is the disk within 1 %, the fast one is smaller with a shortened rear (ζ < 1)",
         "the scene does not show the disk and the shrunk, asymmetric contact"),
        "measured a, b of the friction dataset at the largest load's slowest and fastest velocity")


@claim("shape.zeta_minimum_then_rise", "Results ¶6 (Fig. 5)",
       "ζ first decreases, then increases at the highest velocities", "ζ has a minimum, then rises",
       needs=('pe_above_1',))
def zeta_minimum_then_rise(run):
    """Per load, ζ at the highest velocity minus its minimum, against the noise of ζ (its scatter at
    Pe < 1, where it is 1); whether the branch's ζ is monotone."""
    pe = run.pe.sort_values("v_mm_s")
    rises = pe.groupby("load_mN").zeta.agg(lambda z: float(z.iloc[-1] - z.min()))
    noise = float(pe[pe.Pe < 1].zeta.std(ddof=1))
    noise = noise if np.isfinite(noise) else 0.0
    return judged(
        float(rises.max()) > 3 * noise,
        f"data: ζ at the highest velocity minus its minimum {fmt(rises.to_numpy(), digits=2)} per load "
        f"(noise of ζ {noise:.1g}); model: ζ along the branch "
        + ("monotone" if branch_zeta_monotone(run) else "not monotone"),
        ("the data rise past their minimum",
         "the model's ζ falls monotonically toward ζ∞ and the synthetic data never rise; the paper "
         "attributes the rise to physics outside its model (the layer turning incompressible)"),
        "b/a of the friction dataset per load; ζ along the computed branch")


@claim("shape.area_and_friction_fall", "Results ¶7",
       "above the threshold velocity both the contact area and Ft decrease",
       "a and Ft fall together above v_c", needs=('peak_inside',))
def area_and_friction_fall(run):
    """Velocity steps past each load's friction maximum where a, and where Ft, decrease."""
    n = na = nf = 0
    for _, g in run.pe.sort_values("v_mm_s").groupby("load_mN"):
        g = g[g.v_mm_s >= g.loc[g.Ft_mN.idxmax(), "v_mm_s"]]
        n += len(g) - 1
        na += int((np.diff(g.a_um.to_numpy()) < 0).sum())
        nf += int((np.diff(g.Ft_mN.to_numpy()) < 0).sum())
    return extension(
        f"past each load's friction maximum: a falls in {na}, Ft in {nf} of {n} velocity steps",
        "the shrinking contact is the model's (no closure); the falling Ft is the extension's, which "
        + ("falls at every step" if nf == n else "does not always fall"),
        "consecutive velocity steps of the friction dataset past each load's maximum")


@claim("shape.ehl_lift", "Results ¶7 (EHL)", f"EHL lift force (h0 = {paper.EHL_GAP * 1e9:g} nm)",
       f"order {paper.EHL_LIFT:.0e} N, {paper.EHL_ORDERS_BELOW_FN} orders below Fn", needs=('paper_setup',))
def ehl_lift(run):
    """F_l ≈ η²v²/(2μ+λ) e0R²/h0³ at the data's fastest v, with the paper's μ, λ and with μ, λ from Ẽ."""
    v = float(run.friction.v_mm_s.max()) * 1e-3
    geom = ETA_WATER**2 * v**2 * run.e0 * run.R**2 / paper.EHL_GAP**3
    mu = incompressible.shear_modulus(run.E, paper.NU)
    lam = 2 * mu * paper.NU / (1 - 2 * paper.NU)
    lift_paper, lift_fixed = geom / (2 * paper.MU_LAMBDA[0] + paper.MU_LAMBDA[1]), geom / (2 * mu + lam)
    loads = run.friction.load_mN.unique() * 1e-3
    below, top = float(np.log10(loads.min() / lift_paper)), float(np.log10(loads.max() / lift_paper))
    ok = abs(np.log10(lift_paper / paper.EHL_LIFT)) <= 0.5 and below >= paper.EHL_ORDERS_BELOW_FN - 0.5
    return judged(
        ok,
        f"{lift_paper:.2g} N with μ = {paper.MU_LAMBDA[0] / 1e6:g}, λ = {paper.MU_LAMBDA[1] / 1e6:g} MPa; "
        f"{lift_fixed:.2g} N with μ, λ from Ẽ; Fn/F_l = 10^{below:.1f}–10^{top:.1f}",
        (f"the lift is within half a decade of {paper.EHL_LIFT:.0e} N and {below:.1f}–{top:.1f} decades "
         "below the loads", "the order of magnitude differs"),
        f"Sekimoto–Leibler/Skotheim–Mahadevan scaling with η = {ETA_WATER * 1e3:g} mPa s at the data's "
        f"fastest v = {v * 1e3:g} mm/s")


def _collapse(run) -> dict:
    """Spread of Ft/Fn across loads at equal Pe: the shared Pe-law intercepts below Pe = 1 (spread and the
    largest pairwise difference in SE), and interpolated differences of Ft/Fn and a/a0 past the peak."""
    _, _, c, _ = below_pe1_intercepts(run)
    if not c:
        return dict(spread_low=np.nan, z_max=np.nan, ft_high=np.nan, a_high=np.nan)
    vals, ses = np.array([v[0] for v in c.values()]), np.array([v[1] for v in c.values()])
    z = max((abs(vals[i] - vals[j]) / max(np.hypot(ses[i], ses[j]), 1e-12)
             for i in range(len(vals)) for j in range(i)), default=0.0)
    high = run.regimes[run.regimes.regime == "falling"]
    return dict(spread_low=float(np.exp(vals.max() - vals.min()) - 1), z_max=float(z),
                ft_high=interpolated_spread(high, "Ft_over_Fn"),
                a_high=interpolated_spread(high, "a_over_a0"))


@claim("shape.master_curves", "Results ¶8 (Fig. 6); Discussion ¶6",
       "a/a0 and Ft/Fn of all loads collapse on master curves in Pe", "one curve for all loads",
       needs=('several_loads',))
def master_curves(run):
    col = _collapse(run)
    return judged(
        col["z_max"] <= 3,
        f"Ft/Fn at equal Pe across loads: intercepts of the shared Pe-law at Pe < 1 spread "
        f"{100 * col['spread_low']:.1f} % (largest difference {col['z_max']:.1f} SE); past the peak, "
        f"interpolated at equal Pe, Ft/Fn differs by ≤ {100 * col['ft_high']:.1f} % and a/a0 by ≤ "
        f"{100 * col['a_high']:.1f} %",
        ("in the model Ft/Fn and a/a0 depend on Pe alone, so the synthetic data collapse by "
         "construction; the spread is the noise", "the loads do not collapse"),
        "log(Ft/Fn) = c_L + k log Pe over Pe < 1 (one slope, an intercept per load); log–log "
        "interpolation between loads over their common Pe range past the peak")
