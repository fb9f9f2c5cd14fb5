"""Power-law exponents of Ft(v) per regime, each fitted over the points that belong to it.

The paper reads two exponents off Fig. 2: +0.25 below the friction peak and −0.6 above it. A
fit that spans the peak mixes the regimes, so here the rising regime is the points at Pe < 1
(where the model gives Ft ∝ √Pe exactly) and the falling regime the points past each load's
friction maximum (the peak point itself excluded). The exponent is fitted jointly over the loads
(one slope, an intercept per load) by least squares in log–log, with its standard error from the
residual scatter.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class Exponent:
    """Slope of log y on log x shared by the groups, with its standard error and the points used."""

    exponent: float
    se: float
    n_points: int
    n_groups: int


def shared_exponent(x, y, groups) -> Exponent:
    """One slope k and an intercept per group: log y = c_g + k log x; SE from the residuals.

    Raises ValueError when there are not more points than parameters."""
    x, y, groups = np.asarray(x, float), np.asarray(y, float), np.asarray(groups)
    if (x <= 0).any() or (y <= 0).any():
        raise ValueError("power-law fit needs x > 0 and y > 0")
    labels, index = np.unique(groups, return_inverse=True)
    A = np.column_stack([np.log(x), np.eye(len(labels))[index]])
    n, p = A.shape
    if n <= p:
        raise ValueError(f"power-law fit needs more than {p} points, got {n}")
    coef, *_ = np.linalg.lstsq(A, np.log(y), rcond=None)
    resid = np.log(y) - A @ coef
    cov = np.linalg.inv(A.T @ A) * (resid @ resid) / (n - p)
    return Exponent(float(coef[0]), float(np.sqrt(cov[0, 0])), n, len(labels))


def regime_points(peclet: pd.DataFrame) -> pd.DataFrame:
    """Label each friction datum 'rising' (Pe < 1), 'falling' (past its load's Ft maximum) or 'peak'."""
    out = peclet.copy()
    out["regime"] = "peak"
    out.loc[out["Pe"] < 1.0, "regime"] = "rising"
    for load, g in out.groupby("load_mN"):
        v_max = g.loc[g["Ft_mN"].idxmax(), "v_mm_s"]
        past = (out["load_mN"] == load) & (out["v_mm_s"] > v_max) & (out["Pe"] >= 1.0)
        out.loc[past, "regime"] = "falling"
    return out


def regime_exponents(peclet: pd.DataFrame) -> pd.DataFrame:
    """Rows (regime, exponent, se, n_points, n_loads) for the rising and the falling regime."""
    pts = regime_points(peclet)
    rows = []
    for regime in ("rising", "falling"):
        g = pts[pts["regime"] == regime]
        try:
            e = shared_exponent(g["v_mm_s"], g["Ft_mN"], g["load_mN"])
            rows.append(dict(regime=regime, exponent=e.exponent, se=e.se, n_points=e.n_points, n_loads=e.n_groups))
        except ValueError:
            rows.append(dict(regime=regime, exponent=np.nan, se=np.nan, n_points=len(g), n_loads=g["load_mN"].nunique()))
    return pd.DataFrame(rows)
