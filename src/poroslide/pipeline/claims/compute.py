"""Computations several claims share: cached contact solves, the power-law fit with one slope and an
intercept per load, pressure extremes along the branch, the paper's loads."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from poroslide.pipeline.derived.regimes import shared_fit
from poroslide.pipeline.figures.tables import ft_exponent

from ... import paper
from ...contact import contact_at_peclet, contact_at_velocity
from ...scenes import _min_pressure

#: Viscosity of water [Pa s] (EHL lift).
ETA_WATER = 1.0e-3
#: Points per decade of v/v_c of the pressure sweeps (cavitation, pressure amplitude).
SWEEP_PER_DECADE = 8
#: The paper's loads [mN] (its per-load values, e.g. τ and the friction peaks, are at these loads).
PAPER_LOADS_MN = tuple(1e3 * F for F in paper.LOADS)
min_pressure = _min_pressure


@lru_cache(maxsize=512)
def contact_pe(pe: float):
    """The computed contact at Pe (cached: rebuilding the table solves each contact once)."""
    return contact_at_peclet(float(pe))


@lru_cache(maxsize=512)
def contact_v(vbar: float):
    """The computed contact at v/v_c (cached)."""
    return contact_at_velocity(float(vbar))


def max_pressure(c) -> float:
    """max p̄ on the leading half of the sliding axis."""
    x = np.linspace(0, c.abar, 401)
    return float(np.max(c.pressure(x, 0 * x)))


def vbar_grid(run) -> list[float]:
    """v/v_c from 10⁻³ up to the data's largest (at least 2), `SWEEP_PER_DECADE` per decade."""
    top = int(np.ceil(SWEEP_PER_DECADE * np.log10(max(run.vbar_top, 2.0))))
    return [10 ** (k / SWEEP_PER_DECADE) for k in range(-3, top + 1)]


def branch_zeta_monotone(run) -> bool:
    """Whether ζ never rises along the computed branch."""
    z = run.branch.sort_values("pe").zeta.to_numpy()
    return bool((np.diff(z) <= 1e-12).all())


def noise(run) -> float:
    """The relative noise of Ft the synthetic data were drawn with (0 when not stated)."""
    return float(run.truth.get("noise", {}).get("friction_Ft_rel", 0.0))


def shared_slope(x, y, groups, noise: float = 0.0):
    """`regimes.shared_fit` (k, SE, intercepts, points), NaNs and no intercepts when it cannot be
    fitted (too few points)."""
    try:
        return shared_fit(x, y, groups, noise)
    except ValueError:
        return np.nan, np.nan, {}, len(np.asarray(x))


def regime_exponent(run, regime: str):
    """(exponent, SE, points) of Ft(v) over one regime ('rising': Pe < 1, 'falling': past each load's
    maximum), as the rule `figure_tables` wrote it (results/tables/friction_guides.csv; Fig. 2 quotes
    the same row)."""
    e = ft_exponent(run.guides, regime)
    return e["exponent"], e["se"], e["n"]


def below_pe1_intercepts(run):
    """`shared_slope` of Ft/Fn on Pe over the data at Pe < 1."""
    low = run.pe[run.pe.Pe < 1]
    return shared_slope(low.Pe, low.Ft_over_Fn, low.load_mN, noise(run))


def interpolated_spread(pe, column) -> float:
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
