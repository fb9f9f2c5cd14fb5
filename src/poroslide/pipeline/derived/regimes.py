"""Power-law exponents of Ft(v) per regime, each fitted over the points that belong to it.

The paper reads two exponents off Fig. 2: +0.25 below the friction peak and −0.6 above it. A
fit that spans the peak mixes the regimes, so here the rising regime is the points at Pe < 1
(where the model gives Ft ∝ √Pe exactly) and the falling regime the points past each load's
friction maximum (the peak point itself excluded). The exponent is fitted jointly over the loads
(one slope, an intercept per load) by least squares in log–log (`shared_fit`), with its standard
error from the residual scatter or the data's stated noise, whichever is larger.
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


def shared_fit(x, y, groups, noise: float = 0.0):
    """log y = c_g + k log x, one slope k and an intercept c_g per group, by least squares:
    (k, its SE, {group: (c_g, SE of c_g)}, number of points). The SEs use the larger of the
    residual variance and noise² (`noise`: the stated relative noise of y, 0 when not known): with
    few points per group the residuals alone can understate the scatter several-fold.

    The one estimator of the project's power laws (Figs. 2 and 6, the claims). Raises ValueError
    when x or y is not positive or there are not more points than parameters."""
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
    se = np.sqrt(np.diag(np.linalg.inv(A.T @ A) * max((resid @ resid) / (n - p), noise**2)))
    intercepts = {g: (float(coef[1 + i]), float(se[1 + i])) for i, g in enumerate(labels)}
    return float(coef[0]), float(se[0]), intercepts, n


def shared_exponent(x, y, groups, noise: float = 0.0) -> Exponent:
    """`shared_fit`'s slope as an `Exponent`."""
    k, se, intercepts, n = shared_fit(x, y, groups, noise)
    return Exponent(k, se, n, len(intercepts))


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
            rows.append(dict(regime=regime, exponent=e.exponent, se=e.se, n_points=e.n_points,
                             n_loads=e.n_groups))
        except ValueError:
            rows.append(dict(regime=regime, exponent=np.nan, se=np.nan, n_points=len(g),
                             n_loads=g["load_mN"].nunique()))
    return pd.DataFrame(rows)


def shared_power_law(x, y, groups, noise: float = 0.0) -> tuple[Exponent, dict]:
    """`shared_exponent` and each group's prefactor c_g (y = c_g x^k), as {group: c_g}."""
    e = shared_exponent(x, y, groups, noise)
    x, y, groups = np.asarray(x, float), np.asarray(y, float), np.asarray(groups)
    prefactors = {g: float(np.exp(np.mean(np.log(y[groups == g]) - e.exponent * np.log(x[groups == g]))))
                  for g in np.unique(groups)}
    return e, prefactors


def peak_vertex(v, Ft, half_width: int = 2) -> tuple[float, float, str]:
    """The friction peak of one load: the vertex of a parabola in (ln v, ln Ft) through the largest
    Ft and up to `half_width` neighbours on each side, when it has a maximum inside their span
    ("vertex"); otherwise the largest point ("largest point"), or NaN where the largest Ft is at the
    slowest or fastest velocity ("none": no peak inside the data)."""
    order = np.argsort(np.asarray(v, float))
    lv, lF = np.log(np.asarray(v, float)[order]), np.log(np.asarray(Ft, float)[order])
    k = int(np.argmax(lF))
    if k == 0 or k == len(lv) - 1:
        return np.nan, np.nan, "none"
    sl = slice(max(k - half_width, 0), k + half_width + 1)
    c2, c1, c0 = np.polyfit(lv[sl], lF[sl], 2)
    if c2 < 0 and lv[sl][0] < -c1 / (2 * c2) < lv[sl][-1]:
        u = -c1 / (2 * c2)
        return float(np.exp(u)), float(np.exp(c0 + c1 * u + c2 * u * u)), "vertex"
    return float(np.exp(lv[k])), float(np.exp(lF[k])), "largest point"


def friction_guides(peclet: pd.DataFrame, paper_peaks: dict | None = None,
                    noise: float = 0.0) -> pd.DataFrame:
    """Per load, the guides of Fig. 2 and its friction peak.

    Guides: Ft = c v^k per regime (`regime_points`: rising Pe < 1, falling past the maximum), the
    slope k shared by the loads with its SE (`shared_exponent`), the prefactor per load. The two
    guides of a load are drawn as one continuous broken line: the rising one from the slowest
    velocity to the corner where the two meet (v_corner), the falling one from there to the fastest
    (a missing regime: the other guide over the load's whole range), and each regime's span of v and
    Pe (`_regime_spans`: where the paper's guide to it can be drawn). Peak: `peak_vertex`, with Pe
    and a there interpolated in ln–ln along the load's points (the one v_c of Figs. 2 and 5);
    `paper_peaks` {load_mN: v_peak_mm_s}, the paper's reading, where the load is one of the paper's;
    `noise` the data's stated relative noise of Ft (`shared_fit`: a floor on the SEs; 0 for the
    user's data)."""
    pts = regime_points(peclet)
    fits: dict[str, tuple[Exponent, dict] | None] = {}
    for regime in ("rising", "falling"):
        g = pts[pts["regime"] == regime]
        try:
            fits[regime] = shared_power_law(g["v_mm_s"], g["Ft_mN"], g["load_mN"], noise)
        except ValueError:
            fits[regime] = None
    rows = []
    for load, g in pts.groupby("load_mN"):
        g = g.sort_values("v_mm_s")
        row = dict(load_mN=float(load))
        for regime, fit in fits.items():
            if fit is not None and load in fit[1]:
                exponent, se, prefactor = fit[0].exponent, fit[0].se, fit[1][load]
            else:
                exponent = se = prefactor = np.nan
            row.update({f"n_{regime}": int((g["regime"] == regime).sum()),
                        f"exponent_{regime}": exponent, f"exponent_{regime}_se": se,
                        f"prefactor_{regime}": prefactor})
        v0, v1 = float(g["v_mm_s"].iloc[0]), float(g["v_mm_s"].iloc[-1])
        kr, cr, kf, cf = (row[k] for k in ("exponent_rising", "prefactor_rising", "exponent_falling",
                                           "prefactor_falling"))
        corner = np.exp(np.log(cf / cr) / (kr - kf)) if np.isfinite([kr, kf]).all() and kr != kf else np.nan
        if not np.isfinite(corner):
            corner = v1 if np.isfinite(kr) else v0
        row.update(v_start_mm_s=v0, v_corner_mm_s=float(np.clip(corner, v0, v1)), v_end_mm_s=v1)
        row.update(_regime_spans(g), **_peak(g),
                   paper_v_peak_mm_s=(paper_peaks or {}).get(float(load), np.nan))
        rows.append(row)
    return pd.DataFrame(rows)


def _along(g: pd.DataFrame, v: float, column: str) -> float:
    """`column` of one load's points (sorted by v) at velocity v, interpolated in ln–ln."""
    return float(np.exp(np.interp(np.log(v), np.log(g["v_mm_s"]), np.log(g[column]))))


def _peak(g: pd.DataFrame) -> dict:
    """One load's friction peak (`peak_vertex`) with Pe and the contact radius a there (interpolated
    in ln–ln along the load's points, as far as the table has them); NaN where there is none."""
    vp, Fp, how = peak_vertex(g["v_mm_s"], g["Ft_mN"])
    at = lambda col: _along(g, vp, col) if np.isfinite(vp) and col in g else np.nan  # noqa: E731
    return dict(v_peak_mm_s=vp, Ft_peak_mN=Fp, peak_located=how, Pe_peak=at("Pe"), a_peak_um=at("a_um"))


def _regime_spans(g: pd.DataFrame) -> dict:
    """The velocity and Pe span of one load's points in each regime (NaN where it has none): where a
    guide to that regime can be drawn over the data."""
    out = {}
    for regime in ("rising", "falling"):
        r = g[g["regime"] == regime]
        for col, name in (("v_mm_s", "v"), ("Pe", "Pe")):
            unit = "_mm_s" if name == "v" else ""
            out[f"{name}_min_{regime}{unit}"] = float(r[col].min()) if len(r) else np.nan
            out[f"{name}_max_{regime}{unit}"] = float(r[col].max()) if len(r) else np.nan
    return out


def peak_inside(x, y) -> bool:
    """Whether the largest y lies strictly inside the span of x: a maximum the data show, not the
    end of their range (where y may keep rising beyond it)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    return bool(len(x) > 2 and x.min() < x[int(np.argmax(y))] < x.max())
