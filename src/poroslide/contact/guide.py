"""The branch guide and ζ∞, computed once at development time and shipped as package data.

The branch is parametrized by q = ln(w / (w∞ − w)), w = √(1 − ζ), w∞ = √(1 − ζ∞):
q → −∞ at the disk (Pe − 1 ≈ 2w, so ln(Pe − 1) ≈ q + const) and q → +∞ at ζ∞
(Pe ∝ (ζ − ζ∞)⁻³, so ln(Pe − 1) ≈ 3q + const). Every q ∈ ℝ is a point of the
branch; the root finds of `branch` work in q, which can neither leave the branch
nor underflow.

`branch_guide.json` holds, at nodes evenly spaced in q over the whole range the
solver supports (Pe − 1 from below 1e-6 to above `branch.PE_MAX`):
x = ln(Pe − 1), y = ln(v̄ − 1), ln ā and ln J, with dx/dq, dy/dq, d ln ā/dq from
4th-order differences of fine unit solves (not extrapolated), each node at its nominal q
(`exact_q`: ζ = 1 − w² rounds to a double, which next to the disk moves q by up to 4e-4), and
the error bound of every value and slope (`ERROR_COLUMNS`: ≤ 5e-9 in x and 7e-7 in dx/dq next to
the disk, ≤ 3e-14 and 4e-12 mid-branch, 7e-6 and 1e-3 at the last node, Pe ≈ 2e12). The guide
interpolates q(x), q(y) and x(q), y(q) by cubic Hermite splines (start values and slopes of the
root finds: measured against rtol 1e-13 root finds, |Δq| ≤ 3e-9 below Pe = 1.05 and ≤ 4e-8
above); the start is then polished on a local degree-11 interpolant of the table values
(|Δq| ≤ 5e-14 from Pe − 1 = 1e-6 to 1e9), so that one unit solve ends the root find up to
Pe ≈ 3e3 at the default rtol (two above). d ln ā/dq is interpolated linearly and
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
from typing import Any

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


def apex_slope(zeta: float, n: int) -> float:
    """∂P/∂x at the rear apex x = −ζ, from a lightning fit of degree = poles = n
    (P = x(1 − |s|²) + g, `unit.boundary_data`)."""
    from .unit import boundary_data

    fit = fit_harmonic(zeta, boundary_data(zeta), Resolution(n, n))
    return float(1.0 - 3 * zeta * zeta + fit.derivative(np.array([-zeta + 0j]))[0].real)


def zeta_inf_by_condition(n: int, bracket=(0.385, 0.398)) -> float:
    """The root of ∂P/∂x(−ζ) = 0 at resolution n (Brent, to the spacing of doubles)."""
    from scipy.optimize import brentq  # development time only

    return float(brentq(lambda z: apex_slope(z, n), *bracket, xtol=1e-16, rtol=4 * np.finfo(float).eps))


def q_to_w(q, w_inf: float):
    """w = w∞ / (1 + e^−q), without overflow for large |q|."""
    q = np.asarray(q, dtype=float)
    return w_inf * np.where(q >= 0, 1.0 / (1.0 + np.exp(-np.abs(q))),
                            np.exp(-np.abs(q)) / (1.0 + np.exp(-np.abs(q))))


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
    #: higher terms of the expansion about the disk (`expansion_coefficients`)
    c_pe3: float
    c_v3: float
    J_eps: float
    J_eps2: float
    IP_eps2: float
    #: error bounds of x, dx/dq, y, dy/dq, ln ā and ln J at the nodes (`ERROR_COLUMNS`, absolute)
    x_err: np.ndarray
    dx_dq_err: np.ndarray
    y_err: np.ndarray
    dy_dq_err: np.ndarray
    lna_err: np.ndarray
    lnJ_err: np.ndarray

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
        uniform q nodes; measured against rtol 1e-13 root finds: |Δq| ≤ 5e-14 from Pe − 1 = 1e-6
        to Pe = 1e9, against ≤ 4e-8 for the cubic). This puts the first unit solve of a root find
        within its tolerance up to Pe ≈ 3e3 at the default rtol; above, the tolerance in q
        shrinks with d ln ā/dq and a second solve is usual."""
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
    val = ((2 * u**3 - 3 * u**2 + 1) * y0 + (u**3 - 2 * u**2 + u) * m0
           + (-2 * u**3 + 3 * u**2) * y1 + (u**3 - u**2) * m1)
    der = ((6 * u**2 - 6 * u) * y0 + (3 * u**2 - 4 * u + 1) * m0
           + (6 * u - 6 * u**2) * y1 + (3 * u**2 - 2 * u) * m1) / h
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
    # Any: the two dicts together are Guide's fields, arrays and floats (mypy cannot match ** by key)
    cols: dict[str, Any] = {k: np.asarray(d[k], dtype=float) for k in COLUMNS + ERROR_COLUMNS}
    for v in cols.values():
        v.setflags(write=False)
    coefs: dict[str, Any] = {k: float(d[k]) for k in EXPANSION_KEYS}
    return Guide(zeta_inf=float(d["zeta_inf"]), zeta_inf_check=dict(d["zeta_inf_check"]), **coefs, **cols)


@lru_cache(maxsize=1)
def load() -> Guide:
    """The shipped guide (read once; ~1 ms)."""
    text = resources.files(__package__).joinpath(DATA_FILE).read_text(encoding="utf-8")
    return _from_dict(json.loads(text))


# ---- generation (development time) -----------------------------------------------------

def exact_q(zeta: float, w_inf: float) -> float:
    """The q of the domain that is solved for ζ: from w = √(1 − ζ) (1 − ζ exact), not the q asked.

    ζ = 1 − w² rounds to a double; next to the disk (1 − ζ ~ 1e-13) that moves w, hence q, by up
    to 1e-16/(2(1 − ζ)) ≈ 4e-4 relative, while ln(Pe − 1) ≈ q + const follows the solved domain.
    For q ≥ 0 (ζ ≤ 1 − w∞²/4) the shift is below 1e-12 and w∞ − w would lose more than that to
    cancellation: the q asked is kept."""
    w = math.sqrt(1.0 - zeta)
    if w >= 0.5 * w_inf:
        return float("nan")
    return math.log(w / (w_inf - w))


def _node_values(q: float, w_inf: float, resolution: Resolution):
    """(x, y, ln ā) from one unit solve at q, the exact q of that solve (`exact_q`; q itself for
    q ≥ 0), and the solution."""
    from .unit import branch_values, solve_unit

    w = float(q_to_w(q, w_inf))
    zeta = 1.0 - w * w
    sol = solve_unit(zeta, resolution)
    abar, pe, vbar = branch_values(sol)
    qa = exact_q(zeta, w_inf)
    return np.array([np.log(pe - 1.0), np.log(vbar - 1.0), np.log(abar)]), (q if np.isnan(qa) else qa), sol


COLUMNS = ("q", "x", "dx_dq", "y", "dy_dq", "lna", "dlna_dq", "lnJ")
#: Error bounds stored with the table (absolute): x, y and ln ā from the middle solve's bounds
#: (`unit.relative_errors`: |Δx| ≤ e_Pe Pe/(Pe − 1), |Δy| ≤ e_v̄ v̄/(v̄ − 1), |Δ ln ā| ≤ e_ā), the
#: slopes from the stencil's (the derivative weights sum to 1.5/FD_STEP in absolute value), ln J
#: from err_J/J_unit + e_V + 5 e_ā.
ERROR_COLUMNS = ("x_err", "dx_dq_err", "y_err", "dy_dq_err", "lna_err", "lnJ_err")
#: The expansion about the disk stored with the table (`expansion_coefficients`).
EXPANSION_KEYS = ("c_pe", "c_v", "c_pe3", "c_v3", "J_eps", "J_eps2", "IP_eps2")


def _value_errors(sol) -> np.ndarray:
    """Absolute error bounds of (x, y, ln ā) of one unit solve."""
    from .unit import branch_values, relative_errors

    _, pe, vbar = branch_values(sol)
    _, da, dpe, dv = relative_errors(sol)
    return np.array([dpe * pe / (pe - 1.0), dv * vbar / (vbar - 1.0), da])


def node_rows(q_nodes, zeta_inf: float, *, resolution: Resolution = GUIDE_RESOLUTION, with_J: bool = True,
              errors: bool = False):
    """Rows (COLUMNS) of the guide at `q_nodes` (and, with `errors`, the rows of ERROR_COLUMNS
    as a second array): values and slopes at each node's q from the
    degree-4 interpolant through five solves at q + k·FD_STEP, k = −2…2, each placed at its exact
    q (`exact_q`; on the uniform stencil it is the 4th-order central difference). ln J is from
    the middle solve (error propagation only: next to the disk its q is off by ≤ 4e-5 where
    d ln J/dq ≈ 2w ≲ 1e-6, so ln J by ≲ 4e-11)."""
    from .unit import relative_errors

    w_inf = float(np.sqrt(1.0 - zeta_inf))
    h = FD_STEP
    rows, errs = [], []
    for q in q_nodes:
        q = float(q)
        st = [_node_values(q + k * h, w_inf, resolution) for k in (-2, -1, 0, 1, 2)]
        t = np.array([(qa - q) / h for _, qa, _ in st])
        vals = np.array([v for v, _, _ in st])
        c = np.linalg.solve(np.vander(t, 5, increasing=True), vals)  # interpolant in t = (q' − q)/h
        v0, d = c[0], c[1] / h
        sol = st[2][2]
        # J = ∫∫|p̄ x̄| = v̄ ā⁶ J_unit = V ā⁵ J_unit
        lnJ = float(np.log(sol.V) + 5 * st[2][0][2] + np.log(sol.J)) if with_J else np.nan
        rows.append([q, v0[0], d[0], v0[1], d[1], v0[2], d[2], lnJ])
        if errors:
            e0 = _value_errors(sol)
            es = 1.5 / h * np.max([_value_errors(s) for _, _, s in st], axis=0)
            eJ = (sol.err_J / sol.J + relative_errors(sol)[0] + 5 * e0[2]) if with_J else np.nan
            errs.append([e0[0], es[0], e0[1], es[1], e0[2], eJ])
    return (np.array(rows), np.array(errs)) if errors else np.array(rows)


#: w of the solves behind the expansion coefficients (`expansion_coefficients`): small enough that
#: the next terms are resolved by a cubic in w, large enough that (Pe − 1 − 2w)/w² keeps 8 digits.
EXPANSION_W = (1e-4, 3e-2, 14)


def expansion_coefficients(resolution: Resolution = GUIDE_RESOLUTION) -> dict:
    """Coefficients of the expansion about the disk, in w = √(1 − ζ), ε = w²:

        Pe − 1 = 2w + c_pe w² + c_pe3 w³,   v̄ − 1 = 2w + c_v w² + c_v3 w³,
        J_unit = π/12 + J_eps ε + J_eps2 ε²,   IP = (4/3) ε + IP_eps2 ε²,

    each a least-squares fit of a cubic in w to (value − known terms)/w² (or /ε) over solves at
    EXPANSION_W, where the solver is well conditioned (P = x(1 − |s|²) + g, `unit`). Checks, in
    the tests: c_pe − c_v = 2/(3π) (from Pe = v̄/ā, ā = 1 − 2ε/(3π) − 4εw/(3π) + O(ε²)), IP's
    4/3 (force balance), J_eps = −3π/16 to the fit's accuracy.
    """
    from .unit import branch_values, solve_unit

    P = np.polynomial.polynomial
    rows = []
    for w in np.geomspace(*EXPANSION_W):
        zeta = 1.0 - float(w) ** 2
        sol = solve_unit(zeta, resolution)
        _, pe, vbar = branch_values(sol)
        rows.append([math.sqrt(1.0 - zeta), pe, vbar, sol.J, sol.IP])
    w, pe, vbar, J, IP = np.array(rows).T
    eps = w * w
    c_pe = P.polyfit(w, (pe - 1 - 2 * w) / eps, 3)
    c_v = P.polyfit(w, (vbar - 1 - 2 * w) / eps, 3)
    cJ = P.polyfit(w, (J - np.pi / 12) / eps, 3)
    cIP = P.polyfit(w, (IP / eps - 4.0 / 3.0) / eps, 2)
    return {"c_pe": float(c_pe[0]), "c_v": float(c_v[0]), "c_pe3": float(c_pe[1]), "c_v3": float(c_v[1]),
            "J_eps": float(cJ[0]), "J_eps2": float(cJ[2]), "IP_eps2": float(cIP[0])}


def compute(*, resolution: Resolution = GUIDE_RESOLUTION) -> dict:
    """The guide table as a dict (the content of `DATA_FILE`)."""
    checks = {str(n): zeta_inf_by_condition(n) for n in ZETA_INF_RESOLUTIONS}
    zeta_inf = checks[str(ZETA_INF_RESOLUTIONS[1])]
    q_nodes = np.round(np.arange(Q_MIN, Q_MAX + 0.5 * Q_STEP, Q_STEP), 10)
    rows, errs = node_rows(q_nodes, zeta_inf, resolution=resolution, errors=True)
    out = {"zeta_inf": zeta_inf, "zeta_inf_check": checks,
           "resolution": [resolution.degree, resolution.poles], "fd_step": FD_STEP}
    out.update(expansion_coefficients(resolution))
    out.update({k: [float(v) for v in rows[:, i]] for i, k in enumerate(COLUMNS)})
    out.update({k: [float(f"{1.001 * v:.3e}") for v in errs[:, i]] for i, k in enumerate(ERROR_COLUMNS)})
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
