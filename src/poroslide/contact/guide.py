"""The branch guide and ζ∞, computed once at development time and shipped as package data.

The branch is parametrized by q = ln(w / (w∞ − w)), w = √(1 − ζ), w∞ = √(1 − ζ∞):
q → −∞ at the disk (Pe − 1 ≈ 2w, so ln(Pe − 1) ≈ q + const) and q → +∞ at ζ∞
(Pe ∝ (ζ − ζ∞)⁻³, so ln(Pe − 1) ≈ 3q + const). Every q ∈ ℝ is a point of the
branch; the root finds of `branch` work in q, which can neither leave the branch
nor underflow.

`branch_guide.json` holds, at nodes evenly spaced in q over the whole range the
solver supports (Pe − 1 from below 1e-6 to above `branch.PE_MAX`):
x = ln(Pe − 1), y = ln(v̄ − 1), ln ā and ln J, with dx/dq, dy/dq, d ln ā/dq from
4th-order central differences of fine unit solves (not extrapolated). The guide
interpolates q(x), q(y) and x(q), y(q) by cubic Hermite splines (start values and
slopes of the root finds, good to ~1e-8 in q and ~1e-6 in slope); the start is then
polished on a local degree-11 interpolant of the table values (~1e-13 in q up to Pe ~ 3e4,
so one unit solve usually ends the root find). d ln ā/dq is interpolated linearly and
d ln J/dq is the derivative of a cubic spline (error propagation). The interpolants are
numpy only: importing the package does not import scipy.interpolate.

ζ∞ is the root of its defining condition (MODEL §6): ∂P/∂x = 0 at the rear apex
x = −ζ (there P = 0; for ζ > ζ∞ P < 0 just inside the apex, so min P on the
trailing axis is < 0; for ζ < ζ∞ it is > 0). It is stored with the roots found at
three resolutions as its convergence check.

Regenerate with ``python -m poroslide.contact.guide`` (about 10 s);
`tests/test_contact_guide.py` checks the shipped file against fresh solves.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import cached_property, lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

from .lightning import Resolution, fit_harmonic

DATA_FILE = "branch_guide.json"
#: Table values used by the local interpolant that polishes the root finds' start (`Guide.start`).
START_NODES = 12
#: Barycentric weights of the uniform nodes, (−1)^j C(m − 1, j).
_BARY = np.array([(-1.0) ** j * math.comb(START_NODES - 1, j) for j in range(START_NODES)])
#: Resolution of the solves behind the guide, and those of the ζ∞ convergence check.
GUIDE_RESOLUTION = Resolution(40, 40)
ZETA_INF_RESOLUTIONS = (40, 48, 56)
#: Nodes of the guide in q, and the step of the difference stencil.
Q_MIN, Q_MAX, Q_STEP, FD_STEP = -14.5, 10.5, 0.1, 0.01


def _data(z):
    return z.real * np.abs(z) ** 2


def apex_slope(zeta: float, n: int) -> float:
    """∂P/∂x at the rear apex x = −ζ, from a lightning fit of degree = poles = n."""
    fit = fit_harmonic(zeta, _data, Resolution(n, n))
    return float(-3 * zeta * zeta + fit.derivative(np.array([-zeta + 0j]))[0].real)


def zeta_inf_by_condition(n: int, bracket=(0.385, 0.398)) -> float:
    """The root of ∂P/∂x(−ζ) = 0 at resolution n (Brent, to the spacing of doubles)."""
    from scipy.optimize import brentq  # development time only

    return float(brentq(lambda z: apex_slope(z, n), *bracket, xtol=1e-16, rtol=4 * np.finfo(float).eps))


def q_to_w(q, w_inf: float):
    """w = w∞ / (1 + e^−q), without overflow for large |q|."""
    q = np.asarray(q, dtype=float)
    return w_inf * np.where(q >= 0, 1.0 / (1.0 + np.exp(-np.abs(q))), np.exp(-np.abs(q)) / (1.0 + np.exp(-np.abs(q))))


def dlnw_dq(q):
    """d ln w / dq = 1 − w/w∞ = 1/(1 + e^q)."""
    q = np.asarray(q, dtype=float)
    return np.where(q >= 0, np.exp(-np.abs(q)) / (1 + np.exp(-np.abs(q))), 1 / (1 + np.exp(-np.abs(q))))


@dataclass(frozen=True)
class Guide:
    """The shipped table, with its interpolants."""

    zeta_inf: float
    zeta_inf_check: dict
    q: np.ndarray
    x: np.ndarray
    dx_dq: np.ndarray
    y: np.ndarray
    dy_dq: np.ndarray
    lna: np.ndarray
    dlna_dq: np.ndarray
    lnJ: np.ndarray
    c_pe: float
    c_v: float

    @property
    def w_inf(self) -> float:
        return float(np.sqrt(1.0 - self.zeta_inf))

    @cached_property
    def _lnJ_slopes(self) -> np.ndarray:
        """Slopes of the not-a-knot cubic spline through (q, ln J) (scipy's `CubicSpline`, solved
        here with numpy so that importing the package does not import scipy.interpolate)."""
        return _not_a_knot_slopes(self.q, self.lnJ)

    def start(self, value: float, which: int) -> float:
        """q where Pe (which=0) or v̄ (which=1) equals `value` (> 1), from the table."""
        t = np.log(value - 1.0)
        nodes = self.x if which == 0 else self.y
        if t < nodes[0]:  # q − q0 = t − t0 below the table (Pe − 1 ∝ w there)
            return float(self.q[0] + (t - nodes[0]))
        if t > nodes[-1]:  # ln(Pe − 1) ≈ 3q + const beyond it
            slope = (self.dx_dq if which == 0 else self.dy_dq)[-1]
            return float(self.q[-1] + (t - nodes[-1]) / slope)
        # cubic Hermite interpolant of q(ln(value − 1)), then polished
        q0, _ = _hermite(nodes, self.q, 1.0 / (self.dx_dq if which == 0 else self.dy_dq), float(t))
        return self._refine_start(q0, t, nodes)

    def _refine_start(self, q: float, t: float, nodes: np.ndarray) -> float:
        """Polish the cubic Hermite start q of `start` (good to ~1e-8): Newton on the local
        Lagrange interpolant through the START_NODES table values nearest q (degree 11 on the
        uniform q nodes; measured against rtol 1e-13 root finds: |Δq| ≤ 2e-13 up to Pe = 3e4,
        where the table's own solves are that accurate, against ~5e-8 for the cubic). This puts
        the first unit solve of a root find within its tolerance, so most points need one solve."""
        m = START_NODES
        for _ in range(3):
            i = int(np.clip(np.searchsorted(self.q, q) - m // 2, 0, len(self.q) - m))
            qs, xs = self.q[i:i + m], nodes[i:i + m]
            d = q - qs
            if np.any(d == 0.0):  # on a node: the barycentric formula needs q off the nodes
                q += 1e-9
                d = q - qs
            c = _BARY / d
            val = float(c @ xs / c.sum())
            # derivative of the interpolant: p'(q) = Σ c_j (p(q) − x_j)/(q − q_j) / Σ c_j
            der = float((c * (val - xs) / d).sum() / c.sum())
            if not (np.isfinite(val) and np.isfinite(der) and der > 0):
                break
            step = (val - t) / der
            q -= step
            if abs(step) <= 1e-15 * max(1.0, abs(q)):
                break
        return float(q)

    def slope(self, q: float, which: int) -> float:
        """d ln(Pe) / dq (which=0) or d ln(v̄) / dq (which=1) at q: the derivative of the cubic
        Hermite interpolant of ln(value − 1) through the computed values and slopes."""
        qq = float(np.clip(q, self.q[0], self.q[-1]))
        vals, ders = (self.x, self.dx_dq) if which == 0 else (self.y, self.dy_dq)
        t, d = _hermite(self.q, vals, ders, qq)
        if q < self.q[0]:
            d = 1.0
        value = 1.0 + np.exp(t + (q - qq if q < self.q[0] else 0.0))
        return float(d * (value - 1.0) / value)

    def dlna(self, q: float) -> float:
        """d ln ā / dq at q (interpolated between computed nodes; the expansion below them)."""
        return float(np.interp(q, self.q, self.dlna_dq, left=self.dlna_dq[0] * np.exp(2 * (q - self.q[0]))))

    def dlnJ(self, q: float) -> float:
        """d ln J / dq at q (derivative of a spline through the computed ln J)."""
        qq = float(np.clip(q, self.q[0], self.q[-1]))
        return _hermite(self.q, self.lnJ, self._lnJ_slopes, qq)[1]


def _hermite(xn: np.ndarray, yn: np.ndarray, mn: np.ndarray, t: float) -> tuple[float, float]:
    """Value and derivative at t of the cubic Hermite interpolant through (xn, yn) with slopes mn
    (xn increasing; t clipped to the end intervals, as scipy's `CubicHermiteSpline` extrapolates)."""
    i = int(np.clip(np.searchsorted(xn, t) - 1, 0, len(xn) - 2))
    h = float(xn[i + 1] - xn[i])
    u = (t - float(xn[i])) / h
    y0, y1, m0, m1 = float(yn[i]), float(yn[i + 1]), float(mn[i]) * h, float(mn[i + 1]) * h
    val = (2 * u**3 - 3 * u**2 + 1) * y0 + (u**3 - 2 * u**2 + u) * m0 + (-2 * u**3 + 3 * u**2) * y1 + (u**3 - u**2) * m1
    der = ((6 * u**2 - 6 * u) * y0 + (3 * u**2 - 4 * u + 1) * m0 + (6 * u - 6 * u**2) * y1 + (3 * u**2 - 2 * u) * m1) / h
    return float(val), float(der)


def _not_a_knot_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Slopes at the nodes of the not-a-knot cubic spline through (x, y), as scipy's `CubicSpline`
    (the same tridiagonal system and banded solver)."""
    from scipy.linalg import solve_banded  # scipy.linalg is loaded by the solver anyway

    n = len(x)
    dx = np.diff(x)
    sl = np.diff(y) / dx
    A = np.zeros((3, n))  # banded: upper, diagonal, lower
    b = np.zeros(n)
    A[1, 1:-1] = 2.0 * (dx[:-1] + dx[1:])
    A[0, 2:] = dx[:-1]
    A[-1, :-2] = dx[1:]
    b[1:-1] = 3.0 * (dx[1:] * sl[:-1] + dx[:-1] * sl[1:])
    d0, d1 = x[2] - x[0], x[-1] - x[-3]
    A[1, 0], A[0, 1] = dx[1], d0
    b[0] = ((dx[0] + 2 * d0) * dx[1] * sl[0] + dx[0] ** 2 * sl[1]) / d0
    A[1, -1], A[-1, -2] = dx[-2], d1
    b[-1] = (dx[-1] ** 2 * sl[-2] + (2 * d1 + dx[-1]) * dx[-2] * sl[-1]) / d1
    return solve_banded((1, 1), A, b, overwrite_ab=True, overwrite_b=True, check_finite=False)


def _from_dict(d: dict) -> Guide:
    cols = {k: np.asarray(d[k], dtype=float) for k in COLUMNS}
    for v in cols.values():
        v.setflags(write=False)
    return Guide(zeta_inf=float(d["zeta_inf"]), zeta_inf_check=dict(d["zeta_inf_check"]),
                 c_pe=float(d["c_pe"]), c_v=float(d["c_v"]), **cols)


@lru_cache(maxsize=1)
def load() -> Guide:
    """The shipped guide (read once; ~1 ms)."""
    text = resources.files(__package__).joinpath(DATA_FILE).read_text(encoding="utf-8")
    return _from_dict(json.loads(text))


# ---- generation (development time) -----------------------------------------------------

def _node_values(q: float, w_inf: float, resolution: Resolution):
    """(x, y, ln ā) at q from one unit solve."""
    from .unit import branch_values, solve_unit

    w = float(q_to_w(q, w_inf))
    sol = solve_unit(1.0 - w * w, resolution)
    abar, pe, vbar = branch_values(sol)
    return np.array([np.log(pe - 1.0), np.log(vbar - 1.0), np.log(abar)]), sol


COLUMNS = ("q", "x", "dx_dq", "y", "dy_dq", "lna", "dlna_dq", "lnJ")


def node_rows(q_nodes, zeta_inf: float, *, resolution: Resolution = GUIDE_RESOLUTION, with_J: bool = True):
    """Rows (COLUMNS) of the guide at `q_nodes`: values from one solve, slopes from a
    4th-order central difference of four more (step FD_STEP in q)."""
    w_inf = float(np.sqrt(1.0 - zeta_inf))
    h = FD_STEP
    rows = []
    for q in q_nodes:
        v0, sol = _node_values(float(q), w_inf, resolution)
        st = [_node_values(float(q) + k * h, w_inf, resolution)[0] for k in (-2, -1, 1, 2)]
        d = (st[0] - 8 * st[1] + 8 * st[2] - st[3]) / (12 * h)
        # J = ∫∫|p̄ x̄| = v̄ ā⁶ J_unit = V ā⁵ J_unit
        lnJ = float(np.log(sol.V) + 5 * v0[2] + np.log(sol.J)) if with_J else np.nan
        rows.append([float(q), v0[0], d[0], v0[1], d[1], v0[2], d[2], lnJ])
    return np.array(rows)


def expansion_coefficients(resolution: Resolution = GUIDE_RESOLUTION) -> dict:
    """c_pe, c_v of Pe − 1 = 2w + c_pe w² + O(w³), v̄ − 1 = 2w + c_v w² + O(w³).

    Least-squares fit of (value − 1 − 2w)/w² by a quadratic in w over 12 solves with
    w ∈ [2e-3, 4e-2], where the solves are accurate to ~1e-12 (closer to the disk the
    error of V grows like 1/|P_min| ∝ 1/w); c_pe − c_v = 2/(3π) is the check.
    """
    from .unit import branch_values, solve_unit

    ws = np.geomspace(2e-3, 4e-2, 12)
    vals = np.array([branch_values(solve_unit(1.0 - w * w, resolution))[1:] for w in ws])
    fit = lambda y: float(np.polynomial.polynomial.polyfit(ws, (y - 1 - 2 * ws) / ws**2, 2)[0])
    return {"c_pe": fit(vals[:, 0]), "c_v": fit(vals[:, 1])}


def compute(*, resolution: Resolution = GUIDE_RESOLUTION) -> dict:
    """The guide table as a dict (the content of `DATA_FILE`)."""
    checks = {str(n): zeta_inf_by_condition(n) for n in ZETA_INF_RESOLUTIONS}
    zeta_inf = checks[str(ZETA_INF_RESOLUTIONS[1])]
    q_nodes = np.round(np.arange(Q_MIN, Q_MAX + 0.5 * Q_STEP, Q_STEP), 10)
    rows = node_rows(q_nodes, zeta_inf, resolution=resolution)
    out = {"zeta_inf": zeta_inf, "zeta_inf_check": checks,
           "resolution": [resolution.degree, resolution.poles], "fd_step": FD_STEP}
    out.update(expansion_coefficients(resolution))
    out.update({k: [float(v) for v in rows[:, i]] for i, k in enumerate(COLUMNS)})
    return out


def dumps(d: dict) -> str:
    """JSON with one key per line (readable diffs, ~40 kB)."""
    return "{\n" + ",\n".join(f"{json.dumps(k)}: {json.dumps(v)}" for k, v in d.items()) + "\n}\n"


def main(path: str | None = None) -> None:
    """Regenerate the shipped guide (written atomically next to this module)."""
    import os
    import tempfile

    target = Path(path) if path else Path(__file__).with_name(DATA_FILE)
    d = compute()
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=target.name, suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(dumps(d))
        os.chmod(tmp, 0o644)
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


if __name__ == "__main__":
    import sys

    main(sys.argv[1] if len(sys.argv) > 1 else None)
