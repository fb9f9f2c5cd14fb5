"""The computations behind the claims table (`claims`): each takes the run's inputs and returns numbers.

`run` is `claims._Run` (truth, per-load fits, friction data, Péclet table, regimes, branch). Contact
solves are cached per Pe or v/v_c, so rebuilding the table (the tests do, with perturbed inputs)
solves each contact once.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

from .. import incompressible, paper
from ..contact import contact_at_peclet, contact_at_velocity
from ..indentation import static_scales
from ..scenes import _min_pressure
from ..sliding import friction_ratio_circular

#: Viscosity of water [Pa s] (EHL lift).
ETA_WATER = 1.0e-3
#: Points per decade of v/v_c of the pressure sweep (cavitation, pressure amplitude).
SWEEP_PER_DECADE = 8


@lru_cache(maxsize=512)
def contact_pe(pe: float):
    return contact_at_peclet(float(pe))


@lru_cache(maxsize=512)
def contact_v(vbar: float):
    return contact_at_velocity(float(vbar))


def _scales(run, load_mN):
    return static_scales(run.R, run.e0, run.E, run.kappa, np.asarray(load_mN, float) * 1e-3)


def _max_pressure(c) -> float:
    x = np.linspace(0, c.abar, 401)
    return float(np.max(c.pressure(x, 0 * x)))


# ---- experimental --------------------------------------------------------------------------------------------
def water_content(run):
    """Lowest water volume fraction φ = 1 − (e0/S)/(e0 − δ) per data load (δ = a²/2R of the largest
    measured a) and at the largest cavitation load's static δ∞ (the most compressed film)."""
    S = paper.SWELLING_RATIO
    phi = lambda delta: 1 - (1 / S) / (1 - delta / run.e0)  # noqa: E731
    a_max = run.friction.groupby("load_mN").a_um.max() * 1e-6
    cav = float(static_scales(run.R, run.e0, run.E, run.kappa, max(paper.CAVITATION_LOADS)).delta_inf)
    return phi(a_max**2 / (2 * run.R)), float(phi(cav))


# ---- friction against velocity ---------------------------------------------------------------------------------
def friction_variation(friction) -> pd.Series:
    """max Ft / min Ft per load."""
    g = friction.groupby("load_mN").Ft_mN
    return g.max() / g.min()


def paper_friction_variation():
    """max/min Ft per paper load from the paper's own laws (Fig. 2): FT_EXPONENT_LOW from the slowest velocity
    to its peak, FT_EXPONENT_HIGH from the peak to the fastest velocity."""
    v_lo, v_hi = paper.VELOCITY_RANGE
    out = []
    for vp in paper.V_PEAK:
        low = (v_lo / vp) ** paper.FT_EXPONENT_LOW
        high = (v_hi / vp) ** paper.FT_EXPONENT_HIGH
        out.append(1.0 / min(low, high))
    return np.array(out)


def contact_frequency(run) -> dict:
    """max v/a0 (fitted a0) and max v/a (measured a), with where the latter is and the bound there."""
    pe = run.pe
    f0 = pe.v_mm_s * 1e-3 / (pe.a0_um * 1e-6)
    fa = pe.v_mm_s * 1e-3 / (pe.a_um * 1e-6)
    k0, k = int(np.argmax(f0.to_numpy())), int(np.argmax(fa.to_numpy()))
    r = pe.iloc[k]
    bound = float(incompressible.bound_ratio(run.R, run.e0, run.E, r.load_mN * 1e-3, nu=paper.NU)[0])
    return dict(
        with_a0=float(f0.iloc[k0]),
        a0_um=float(pe.a0_um.iloc[k0]),
        load0=float(pe.load_mN.iloc[k0]),
        with_a=float(fa.iloc[k]),
        load=float(r.load_mN),
        v=float(r.v_mm_s),
        a_over_a0=float(r.a_over_a0),
        bound=bound,
    )


def _vbar_grid(run):
    top = int(np.ceil(SWEEP_PER_DECADE * np.log10(max(run.vbar_top, 2.0))))
    return [10 ** (k / SWEEP_PER_DECADE) for k in range(-3, top + 1)]


@lru_cache(maxsize=1)
def strongest_suction() -> tuple[float, float]:
    """(v̄*, min p̄ there): where the trailing suction of the branch is strongest, a property of the model
    alone (p̄ is normalized by p0). Grid of SWEEP_PER_DECADE points per decade of v̄, refined by a bounded
    minimization in ln v̄ between the grid neighbours of the grid's minimum."""
    from scipy.optimize import minimize_scalar

    grid = np.array([10 ** (k / SWEEP_PER_DECADE) for k in range(0, 2 * SWEEP_PER_DECADE + 1)])
    p = np.array([_min_pressure(contact_v(vb)) for vb in grid])
    k = int(np.argmin(p))
    if k in (0, len(grid) - 1):
        raise ValueError(f"the strongest suction is at the edge of v̄ = {grid[0]:g}..{grid[-1]:g}")
    res = minimize_scalar(
        lambda u: _min_pressure(contact_v(float(np.exp(u)))),
        method="bounded",
        bounds=(np.log(grid[k - 1]), np.log(grid[k + 1])),
        options=dict(xatol=1e-4),
    )
    return float(np.exp(res.x)), float(res.fun)


def cavitation(run) -> list[dict]:
    """Per cavitation load: the strongest trailing suction over v, where it is, its value at the
    paper's onset velocity, and the lowest v at which the suction is already that strong (log
    interpolation on the rising side of the suction, below v̄*)."""
    vbar_star, pbar_star = strongest_suction()
    rising = np.array([vb for vb in _vbar_grid(run) if vb < vbar_star])
    p_rising = np.array([_min_pressure(contact_v(vb)) for vb in rising])  # decreasing in v̄
    out = []
    for F, v_on in zip(paper.CAVITATION_LOADS, paper.CAVITATION_ONSET_V):
        sc = static_scales(run.R, run.e0, run.E, run.kappa, F)
        pbar_on = _min_pressure(contact_v(v_on / float(sc.v_c)))
        vbar_from = float(np.exp(np.interp(-pbar_on, -p_rising, np.log(rising)))) if len(rising) else np.nan
        out.append(
            dict(
                load=F * 1e3,
                p_min=pbar_star * float(sc.p0),
                v_strongest=vbar_star * float(sc.v_c) * 1e3,
                vbar=vbar_star,
                v_onset=v_on * 1e3,
                p_onset=pbar_on * float(sc.p0),
                v_from=vbar_from * float(sc.v_c) * 1e3,
            )
        )
    return out


# ---- contact shape ---------------------------------------------------------------------------------------------
def disk_and_shrink(run, pe_split: float = 1.2) -> dict:
    """The model just below and above Pe = 1, and the data at Pe < 1 and Pe > pe_split."""
    below, above = contact_pe(0.99), contact_pe(1.1)
    pe = run.pe
    lo, hi = pe[pe.Pe < 1], pe[pe.Pe > pe_split]
    return dict(
        model_disk=below.abar == 1.0 and below.zeta == 1.0,
        model_shrinks=above.abar < 1 and above.zeta < 1,
        abar_above=above.abar,
        zeta_above=above.zeta,
        pe_above=1.1,
        data_disk=float((lo.a_over_a0 - 1).abs().max()),
        data_shrinks=bool((hi.a_over_a0 < 1).all() and (hi.zeta < 1).all()),
        data_max_above=float(hi.a_over_a0.max()),
        data_zeta_above=float(hi.zeta.max()),
        pe_split=pe_split,
    )


def fig4_scene(run) -> dict:
    """The largest load at its slowest and fastest velocity (the paper's Fig. 4)."""
    top = run.pe[run.pe.load_mN == run.pe.load_mN.max()].sort_values("v_mm_s")
    lo, hi = top.iloc[0], top.iloc[-1]
    return dict(
        load=float(lo.load_mN),
        v_low=float(lo.v_mm_s),
        v_high=float(hi.v_mm_s),
        v_c=float(_scales(run, lo.load_mN).v_c) * 1e3,
        a_low=float(lo.a_over_a0),
        zeta_low=float(lo.zeta),
        a_high=float(hi.a_over_a0),
        zeta_high=float(hi.zeta),
    )


def zeta_course(run) -> dict:
    """Per load, ζ at the highest velocity minus its minimum (a rise > 0); the noise of ζ from its
    scatter at Pe < 1 (where it is 1); whether the branch's ζ is monotone."""
    pe = run.pe.sort_values("v_mm_s")
    rises = pe.groupby("load_mN").zeta.agg(lambda z: float(z.iloc[-1] - z.min()))
    noise = float(pe[pe.Pe < 1].zeta.std(ddof=1))
    z = run.branch.sort_values("pe").zeta.to_numpy()
    return dict(
        rises=rises.to_numpy(),
        rise=float(rises.max()),
        noise=noise if np.isfinite(noise) else 0.0,
        branch_monotone=bool((np.diff(z) <= 1e-12).all()),
    )


def concomitant_decrease(run) -> dict:
    """Velocity steps past each load's friction maximum where a, and where Ft, decrease."""
    n = na = nf = 0
    for _, g in run.pe.sort_values("v_mm_s").groupby("load_mN"):
        g = g[g.v_mm_s >= g.loc[g.Ft_mN.idxmax(), "v_mm_s"]]
        n += len(g) - 1
        na += int((np.diff(g.a_um.to_numpy()) < 0).sum())
        nf += int((np.diff(g.Ft_mN.to_numpy()) < 0).sum())
    return dict(n=n, a=na, Ft=nf)


def ehl_lift(run) -> dict:
    """F_l ≈ η²v²/(2μ+λ) e0R²/h0³ at the data's fastest v, with the paper's μ, λ and with μ, λ from Ẽ."""
    v = float(run.friction.v_mm_s.max()) * 1e-3
    geom = ETA_WATER**2 * v**2 * run.e0 * run.R**2 / paper.EHL_GAP**3
    mu = incompressible.shear_modulus(run.E, paper.NU)
    lam = 2 * mu * paper.NU / (1 - 2 * paper.NU)
    lift_paper = geom / (2 * paper.MU_LAMBDA[0] + paper.MU_LAMBDA[1])
    loads = run.friction.load_mN.unique() * 1e-3
    return dict(
        v=v * 1e3,
        lift_paper=lift_paper,
        lift_fixed=geom / (2 * mu + lam),
        orders_below=float(np.log10(loads.min() / lift_paper)),
        orders_max=float(np.log10(loads.max() / lift_paper)),
    )


def _noise(run) -> float:
    """The relative noise of Ft the synthetic data were drawn with (0 when not stated)."""
    return float(run.truth.get("noise", {}).get("friction_Ft_rel", 0.0))


def _intercepts(x, y, groups, noise: float = 0.0):
    """log y = c_g + k log x: k, its SE, per group (c_g, SE of c_g), and the number of points.

    The SEs use the larger of the residual variance and noise² (the stated relative noise of y):
    with few points per load the residuals alone can understate the scatter several-fold."""
    x, y, groups = np.log(np.asarray(x, float)), np.log(np.asarray(y, float)), np.asarray(groups)
    labels, index = np.unique(groups, return_inverse=True)
    A = np.column_stack([x, np.eye(len(labels))[index]])
    n, p = A.shape
    if n <= p:
        raise ValueError(f"shared power law needs more than {p} points, got {n}")
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    resid = y - A @ coef
    cov = np.linalg.inv(A.T @ A) * max((resid @ resid) / (n - p), noise**2)
    se = np.sqrt(np.diag(cov))
    return (
        float(coef[0]),
        float(se[0]),
        {g: (float(coef[1 + i]), float(se[1 + i])) for i, g in enumerate(labels)},
        n,
    )


def _intercepts_or_nan(x, y, groups, noise: float = 0.0):
    """`_intercepts`, or NaNs (and no groups) when the points are too few for the fit."""
    try:
        return _intercepts(x, y, groups, noise)
    except ValueError:
        return np.nan, np.nan, {}, len(np.asarray(x))


def _interpolated_spread(pe, column):
    """Largest |y_i/y_j − 1| between loads at equal Pe (log–log interpolation over their common range)."""
    worst = 0.0
    groups = [g.sort_values("Pe") for _, g in pe.groupby("load_mN")]
    for gi in groups:
        for gj in groups:
            if gi is gj:
                continue
            inside = gi[(gi.Pe >= gj.Pe.min()) & (gi.Pe <= gj.Pe.max())]
            if len(inside):
                yj = np.exp(np.interp(np.log(inside.Pe), np.log(gj.Pe), np.log(gj[column])))
                worst = max(worst, float(np.max(np.abs(inside[column].to_numpy() / yj - 1))))
    return worst


def collapse(run) -> dict:
    """Spread of Ft/Fn across loads at equal Pe: the shared Pe-law intercepts below Pe = 1 (spread and
    the largest pairwise difference in SE), and interpolated differences of Ft/Fn and a/a0 past the peak."""
    low = run.pe[run.pe.Pe < 1]
    _, _, c, _ = _intercepts_or_nan(low.Pe, low.Ft_over_Fn, low.load_mN, _noise(run))
    if not c:
        return dict(spread_low=np.nan, z_max=np.nan, ft_high=np.nan, a_high=np.nan)
    vals = np.array([v[0] for v in c.values()])
    ses = np.array([v[1] for v in c.values()])
    z = max(
        (
            abs(vals[i] - vals[j]) / max(np.hypot(ses[i], ses[j]), 1e-12)
            for i in range(len(vals))
            for j in range(i)
        ),
        default=0.0,
    )
    high = run.regimes[run.regimes.regime == "falling"]
    return dict(
        spread_low=float(np.exp(vals.max() - vals.min()) - 1),
        z_max=float(z),
        ft_high=_interpolated_spread(high, "Ft_over_Fn"),
        a_high=_interpolated_spread(high, "a_over_a0"),
    )


# ---- model -------------------------------------------------------------------------------------------------------
def static_forms(run) -> float:
    """Largest relative difference between the paper's alternative forms of a0, τ and p0."""
    Fn = run.loads * 1e-3
    R, e0, E, k = run.R, run.e0, run.E, run.kappa
    delta = np.sqrt(Fn * e0 / (np.pi * R * E))
    a0_a = np.sqrt(2 * R * delta)
    a0_b = np.sqrt(2) * (Fn * e0 * R / (np.pi * E)) ** 0.25
    a0_c = (4 * R * e0 * Fn / (np.pi * E)) ** 0.25
    tau_a = 1 / (2 * k) * np.sqrt(R * e0 * Fn / (np.pi * E**3))
    tau_b = a0_c**2 / (4 * k * E)
    p_a, p_b = 2 * Fn / (np.pi * a0_c**2), E * a0_c**2 / (2 * R * e0)
    sc = static_scales(R, e0, E, k, Fn)
    gaps = [
        a0_a / a0_c,
        a0_b / a0_c,
        tau_a / tau_b,
        p_a / p_b,
        np.asarray(sc.a0) / a0_c,
        np.asarray(sc.tau) / tau_b,
    ]
    return float(max(np.max(np.abs(g - 1)) for g in gaps))


def peclet_forms(run) -> dict:
    """τv/a against (v/v_c)(a0/a) on the data (v_c = 4Ẽκ/a0 with the fitted a0 and τ's κẼ), and the
    disk's minimum contact stress σ̄ = (1 − r̄²)(1 + Pe x̄) just below and above Pe = 1."""
    pe = run.pe
    a0 = pe.a0_um.to_numpy() * 1e-6
    kE = a0**2 / (4 * pe.tau_s.to_numpy())  # κẼ of each load's fit
    v_c = 4 * kE / a0
    v, a = pe.v_mm_s.to_numpy() * 1e-3, pe.a_um.to_numpy() * 1e-6
    gap = float(np.max(np.abs(pe.Pe.to_numpy() / ((v / v_c) * (a0 / a)) - 1)))
    r, t = np.meshgrid(np.linspace(0, 1, 201)[:-1], np.linspace(-np.pi, np.pi, 361))
    sig = lambda P: float(np.min((1 - r**2) * (1 + P * r * np.cos(t))))  # noqa: E731
    lo, hi = 0.99, 1.01
    return dict(
        gap=gap,
        pe_below=lo,
        pe_above=hi,
        min_below=sig(lo),
        min_above=sig(hi),
        compressed_below=sig(lo) >= 0,
        compressed_above=sig(hi) >= 0,
    )


def pressure_prefactor(run) -> float:
    """Eq. p_circ over the printed Eq. p_circ:Pe at one point of the middle load's disk, Pe = τv/a0."""
    L = float(np.median(run.loads))
    sc = _scales(run, L)
    a0, tau, Fn = float(sc.a0), float(sc.tau), L * 1e-3
    v = 0.5 * float(sc.v_c)
    r, cos_t = 0.4 * a0, -0.7
    p = v * r * (a0**2 - r**2) * cos_t / (8 * run.R * run.e0 * run.kappa)
    printed = Fn / (2 * np.pi * a0**2) * (1 - r**2 / a0**2) * (tau * v / a0) * r * cos_t / a0
    return float(p / printed)


# ---- discussion: contact -----------------------------------------------------------------------------------------
def lift(run) -> dict:
    """Lift share (∫∫ p̄ dĀ)/(π/2) at the paper's Pe = 1 and 30, and the antisymmetry of p̄ at Pe = 1."""
    c1, c30 = (contact_pe(p) for p in paper.PE_FIG7)
    x = np.linspace(0, 1, 201)
    antisym = float(np.max(np.abs(c1.pressure(x, 0 * x) + c1.pressure(-x, 0 * x))))
    return dict(pe1=float(c1.lift / (np.pi / 2)), pe30=float(c30.lift / (np.pi / 2)), antisym=antisym)


def sweep(run) -> dict:
    """Along v/v_c ≥ 1 up to the data's: Pe, the pressure amplitude max p̄ − min p̄ and the asymmetry max p̄/|min p̄|."""
    cs = [c for c in (contact_v(vb) for vb in _vbar_grid(run) if vb >= 1.0) if c.pe <= max(run.pe_top, 1.0)]
    pmax = np.array([_max_pressure(c) for c in cs])
    pmin = np.array([_min_pressure(c) for c in cs])
    return dict(pe=np.array([c.pe for c in cs]), amplitude=pmax - pmin, asymmetry=pmax / np.abs(pmin))


def highest_velocity_contacts(run) -> dict:
    """Per paper load: the model's ā at the data's fastest velocity of that load, and the measured a/a0."""
    abar, measured = [], []
    for L in run.loads:
        g = run.pe[run.pe.load_mN == L].sort_values("v_mm_s")
        v = float(g.v_mm_s.iloc[-1])
        abar.append(contact_v(v * 1e-3 / float(_scales(run, L).v_c)).abar)
        measured.append(float(g.a_over_a0.iloc[-1]))
    return dict(abar=np.array(abar), measured=np.array(measured))


# ---- discussion: friction ----------------------------------------------------------------------------------------
def dimensions_of_force_over_length():
    """Exponents of (kg, m, s) of Fn/R: N m⁻¹ = kg s⁻²."""
    newton, metre = np.array([1, 1, -2]), np.array([0, 1, 0])
    return tuple(int(d) for d in newton - metre)


def dissipation_above_pe1(run) -> dict:
    """G_poro(Pe)/G_poro(1) = (J/ā)/(π/12) along the branch from Pe = 1 to the data's largest Pe."""
    b = run.branch[(run.branch.pe >= 1) & (run.branch.pe <= max(run.pe_top, 1.0))]
    ratio = (b.J / b.abar) / (np.pi / 12)
    return dict(min=float(ratio.min()), max=float(ratio.max()), pe_max=float(b.pe.max()))


def e_star() -> dict:
    """E*/Ẽ = (1−2ν)/(1−ν)² and, through E = Ẽ(1+ν)(1−2ν)/(1−ν), E/((1−ν²)Ẽ), at the paper's ν and at 0.5."""
    nu = paper.NU
    E_over = (1 + nu) * (1 - 2 * nu) / (1 - nu)
    oedometric = lambda n: (1 - 2 * n) / (1 - n) ** 2  # noqa: E731
    return dict(oedometric=oedometric(nu), plane_strain=E_over / (1 - nu**2), at_half=oedometric(0.5))


def friction_chain(run, pe: float = 0.5) -> float:
    """Largest relative mismatch of G_app = G_poro (E* = Ẽ/3), Eq. shear_stress_Pe and Ft = σf π a0² = (√2/3)Fn√Pe."""
    Fn = run.loads * 1e-3
    a0 = np.asarray(_scales(run, run.loads).a0)
    G_poro = Fn * pe / (6 * np.pi * run.R)
    sigma_f = np.sqrt(run.E * Fn / (18 * np.pi * run.R * run.e0)) * np.sqrt(pe)
    G_app = sigma_f**2 * run.e0 / (run.E * paper.E_STAR_OVER_E_TILDE)
    Ft = sigma_f * np.pi * a0**2
    gaps = [G_app / G_poro, Ft / (np.sqrt(2) / 3 * Fn * np.sqrt(pe)), Ft / (Fn * friction_ratio_circular(pe))]
    return float(max(np.max(np.abs(g - 1)) for g in gaps))


def peclet_exponent(run) -> dict:
    low = run.pe[run.pe.Pe < 1]
    k, se, _, n = _intercepts_or_nan(low.Pe, low.Ft_over_Fn, low.load_mN, _noise(run))
    return dict(exponent=k, se=se, n=n)


def regime_exponent(run, regime: str) -> dict:
    """Exponent of Ft(v) over the points of one regime of `regimes.regime_points` ('rising': Pe < 1,
    'falling': past each load's maximum), one slope and an intercept per load, SE with the noise floor."""
    g = run.regimes[run.regimes.regime == regime]
    k, se, _, n = _intercepts_or_nan(g.v_mm_s, g.Ft_mN, g.load_mN, _noise(run))
    return dict(exponent=k, se=se, n=n)


def exponent_consistency(run) -> dict:
    """At Pe < 1: d log Pe/d log v, and the exponents of Ft(v) and Ft/Fn(Pe) (one slope, an intercept per load)."""
    low = run.pe[run.pe.Pe < 1]
    pv, pv_se, _, _ = _intercepts_or_nan(low.v_mm_s, low.Pe, low.load_mN)
    fv = _intercepts_or_nan(low.v_mm_s, low.Ft_mN, low.load_mN)[0]
    fp = _intercepts_or_nan(low.Pe, low.Ft_over_Fn, low.load_mN)[0]
    return dict(pe_vs_v=pv, pe_vs_v_se=pv_se, ft_vs_v=fv, ft_vs_pe=fp)


def peclet_span(run) -> dict:
    """Decades of Pe of the data (all, and at Pe < 1), and the least span the paper's τ, a0 and velocity
    range allow (τ v/a0 at the ends; a ≤ a0 can only raise the top)."""
    pe = run.pe.Pe
    below = pe[pe < 1]
    v_lo, v_hi = paper.VELOCITY_RANGE
    a0 = np.asarray(static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, np.asarray(paper.LOADS)).a0)
    pe_paper = np.asarray(paper.TAU) / a0
    return dict(
        data=float(np.log10(pe.max() / pe.min())),
        pe_min=float(pe.min()),
        pe_max=float(pe.max()),
        below=float(np.log10(below.max() / below.min())) if len(below) > 1 else 0.0,
        paper_min=float(np.log10(pe_paper.max() * v_hi / (pe_paper.min() * v_lo))),
    )


def low_load_discrepancy(run) -> dict:
    """The lowest load's intercept of the shared Pe-law (Pe < 1) against the mean of the others', in SE."""
    low = run.pe[run.pe.Pe < 1]
    _, _, c, _ = _intercepts_or_nan(low.Pe, low.Ft_over_Fn, low.load_mN, _noise(run))
    if len(c) < 2:
        return dict(load=float(run.pe.load_mN.min()), rel=np.nan, z=np.nan)
    L = min(c)
    others = [c[g] for g in c if g != L]
    mean = np.mean([o[0] for o in others])
    se = np.hypot(c[L][1], np.sqrt(np.sum([o[1] ** 2 for o in others])) / len(others))
    return dict(load=float(L), rel=float(np.exp(c[L][0] - mean) - 1), z=float((c[L][0] - mean) / se))


def data_peak_pe(run):
    return np.array([float(g.loc[g.Ft_mN.idxmax(), "Pe"]) for _, g in run.pe.groupby("load_mN")])


def closure_shape(closure: pd.DataFrame) -> dict:
    """Sign, zero, maximum, end and monotonicity in ζ of the α(ζ) of `report.closure_table`."""
    a, z = closure.alpha.to_numpy(), closure.zeta.to_numpy()
    k = int(np.nanargmax(a))
    order = np.argsort(-z)  # ζ decreasing: α should rise monotonically if it is a decreasing function of ζ
    return dict(
        min=float(np.nanmin(a)),
        zeta_zero=float(z[0]),
        max=float(a[k]),
        zeta_max=float(z[k]),
        end=float(a[-1]),
        zeta_end=float(z[-1]),
        monotone=bool((np.diff(a[order]) >= -1e-12).all()),
    )


def stress_ratio(run) -> dict:
    """σn/σf = Fn/Ft over the data, at Pe > 1, and at Pe = 1 from Eq. friction:force."""
    r = 1 / run.pe.Ft_over_Fn
    above = r[run.pe.Pe > 1]
    peaks = [float(1 / g.Ft_over_Fn.max()) for _, g in run.pe.groupby("load_mN")]
    return dict(
        min=float(r.min()),
        max=float(r.max()),
        min_above=float(above.min()),
        max_above=float(above.max()),
        at_pe1=float(1 / friction_ratio_circular(1.0)),
        at_peaks=np.array(peaks),
    )


def friction_stress_trend(run) -> dict:
    """Exponent of σf = Ft/A (A = πa(a + b)/2) on v over the falling regime."""
    g = run.regimes[run.regimes.regime == "falling"]
    area = np.pi * g.a_um * (g.a_um + g.b_um) / 2 * 1e-12
    k, se, _, n = _intercepts_or_nan(g.v_mm_s, g.Ft_mN * 1e-3 / area, g.load_mN, _noise(run))
    return dict(exponent=k, se=se, n=n)


# ---- appendices ----------------------------------------------------------------------------------------------------
def boundary_equation(vbar: float = 1.05) -> float:
    """Eq. contactstress_adim with ᾱ1 = 1 (others 0), ā = 1, against 0 = r̄cosθ(1 − r̄²v̄) + (1 − r̄²)."""
    r, t = np.meshgrid(np.linspace(0, 1.2, 61), np.linspace(-np.pi, np.pi, 73))
    sigma = (1 - r**2) - r**3 * vbar * np.cos(t) + r * np.cos(t)
    printed = r * np.cos(t) * (1 - r**2 * vbar) + (1 - r**2)
    return float(np.max(np.abs(sigma - printed)))


def network_stress_gap() -> float:
    """max |σ̄ − (ā² − r̄²)| on the sliding axis at Pe = 30: the pore pressure the printed 'network stress' omits."""
    c = contact_pe(paper.PE_FIG7[1])
    x = np.linspace(-c.zeta * c.abar, c.abar, 801)[1:-1]
    return float(np.max(np.abs(c.stress(x, 0 * x) - c.network_stress(x, 0 * x))))


def dissipation_integral(run) -> dict:
    """(1/R)∫∫|p x| dA (p of Eq. p_circ:Pe, corrected) and the printed first line of Eq. Ft, each over a0FnPe/(6R),
    at the middle load and Pe = 1/2 (polar Gauss quadrature)."""
    L = float(np.median(run.loads))
    a0, Fn, pe, R = float(_scales(run, L).a0), L * 1e-3, 0.5, run.R
    xr, wr = np.polynomial.legendre.leggauss(40)
    r, wr = a0 * (xr + 1) / 2, wr * a0 / 2
    t = np.linspace(0, 2 * np.pi, 257)[:-1]
    rr, tt = np.meshgrid(r, t)
    w = np.outer(np.full(t.size, 2 * np.pi / t.size), wr) * rr
    x = rr * np.cos(tt)
    p = 2 * Fn / (np.pi * a0**2) * (1 - rr**2 / a0**2) * pe * x / a0
    correct = np.sum(np.abs(p * x) * w) / R
    printed = Fn / (2 * np.pi * a0**2) * pe * np.sum(np.abs(x**2 * (1 - rr**2 / a0**2)) * w)
    ref = a0 * Fn * pe / (6 * R)
    return dict(correct=float(correct / ref), printed=float(printed / ref))
