"""The steady sliding contact for every Pe > 0: circular for Pe ≤ 1, the
asymmetric free-boundary solution of MODEL §3 for Pe > 1.

The unknown ζ is found by a one-dimensional root find of Pe(ζ) (or v̄(ζ)) on
the unit-domain solutions of `unit.solve_unit`. The variable of the root find
is w = √(1 − ζ), in which the branch is regular at Pe = 1: an expansion of the
contact condition about the disk gives V = 1 + 2w + O(w²) and
ā = 1 − 2w²/(3π) + O(w³), so Pe − 1 = 2w + O(w²) (checked in the tests).
Below Pe − 1 = `PE_ASYMPTOTIC` that expansion is used directly: there
1 − ζ < 3e-13 and its truncation error is below 1e-18.

Error estimates (`ContactResult.error`) are first-order bounds built from the
boundary misfit η of the lightning fit (maximum principle), propagated to V,
IP, ā, Pe and, through the slope of the branch, to ζ.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq

from .. import _checks
from . import domain
from .lightning import Resolution, fit_harmonic
from .unit import ContactSolverError, DiskSolution, UnitSolution, off_axis_minimum, solve_unit

#: Below this Pe − 1 (or v̄ − 1) the expansion about the disk is used.
PE_ASYMPTOTIC = 1e-6
#: Default relative tolerance on ā and ζ.
RTOL = 1e-10
#: Finest resolution tried before giving up.
MAX_RESOLUTION = Resolution(48, 48)

_STATUS = {
    0: "converged: estimated relative error of abar and zeta within rtol",
    1: "circular contact (Pe <= 1): closed form",
    2: "asymptotic expansion about the disk (Pe - 1 below PE_ASYMPTOTIC)",
    3: "estimated error exceeds rtol at the finest resolution (zeta too close to zeta_inf)",
    4: "minimiser of the contact condition is not on the symmetry axis",
}


@dataclass(frozen=True, eq=False)
class ContactResult:
    """One steady sliding contact, in the normalized variables of the paper.

    Attributes
    ----------
    pe, vbar, abar, zeta : float
        Péclet number τv/a, v/v_c, a/a0 and the asymmetry b/a.
    V : float
        v̄ ā, the one parameter of the branch on the unit domain.
    success : bool
    status : int
    message : str
    error : float
        Estimated relative error bound of ā and ζ (0 for closed forms).
    residual : float
        Boundary misfit η of the pressure solve (|P error| ≤ η in D).
    nfev : int
        Unit-domain solves used.
    unit : DiskSolution or UnitSolution
        The unit-domain solution: p̄(x̄, ȳ) = v̄ ā³ P(x̄/ā, ȳ/ā).
    """

    pe: float
    vbar: float
    abar: float
    zeta: float
    V: float
    success: bool
    status: int
    error: float
    residual: float
    nfev: int
    unit: DiskSolution | UnitSolution = field(repr=False)

    @property
    def message(self) -> str:
        return _STATUS[self.status]

    # ---- fields -------------------------------------------------------
    def _scaled(self, x, y):
        x = _checks.real_array("x", x)
        y = _checks.real_array("y", y)
        x, y = np.broadcast_arrays(x, y)
        s = (x + 1j * y) / self.abar
        return s, domain.contains(s, self.zeta)

    def pressure(self, x, y):
        """Normalized pore pressure p̄ at (x̄, ȳ); 0 outside the contact."""
        s, inside = self._scaled(x, y)
        return np.where(inside, self.vbar * self.abar**3 * self.unit.P(np.where(inside, s, 0)), 0.0)

    def stress(self, x, y):
        """Normalized contact stress σ̄ = ā² − r̄² + p̄ at (x̄, ȳ); 0 outside."""
        s, inside = self._scaled(x, y)
        sig = self.abar**2 * (1 - np.abs(s) ** 2 + self.V * self.unit.P(np.where(inside, s, 0)))
        return np.where(inside, sig, 0.0)

    def network_stress(self, x, y):
        """ā² − r̄² inside the contact, 0 outside."""
        s, inside = self._scaled(x, y)
        return np.where(inside, self.abar**2 * (1 - np.abs(s) ** 2), 0.0)

    def contact_line(self, n: int = 400):
        """(x̄, ȳ) of the closed contact line, counterclockwise from (ā, 0)."""
        t = np.linspace(-np.pi, np.pi, n)
        r = domain.polar_radius(t, self.zeta) * self.abar
        return r * np.cos(t), r * np.sin(t)

    # ---- integrals ------------------------------------------------------
    @property
    def area(self) -> float:
        """Normalized contact area A/a0² = π ā² (1 + ζ)/2."""
        return domain.area(self.zeta) * self.abar**2

    @property
    def lift(self) -> float:
        """∫∫ p̄ dĀ = v̄ ā⁵ IP (the pore-pressure share of the load; π/2 is all)."""
        return self.vbar * self.abar**5 * self.unit.IP

    @property
    def J(self) -> float:
        """∫∫ |p̄ x̄| dĀ = v̄ ā⁶ ∫∫_D |P x| (MODEL §4); π Pe/12 for Pe ≤ 1."""
        return self.vbar * self.abar**6 * self.unit.J

    def force_balance(self) -> float:
        """∫∫ σ̄ dĀ − π/2: zero up to rounding when the result is consistent."""
        u = self.unit
        return self.abar**4 * (u.I0 + self.V * u.IP) - 0.5 * np.pi


def _disk_result(pe: float) -> ContactResult:
    return ContactResult(pe, pe, 1.0, 1.0, pe, True, 1, 0.0, 0.0, 0, DiskSolution())


def _asymptotic_result(pe: float) -> ContactResult:
    w = 0.5 * (pe - 1.0)
    eps = w * w
    abar = 1.0 - 2.0 * eps / (3.0 * np.pi)
    return ContactResult(pe, pe * abar, abar, 1.0 - eps, pe * abar**2, True, 2, 0.0, 0.0, 0, DiskSolution())


def _branch_values(sol) -> tuple[float, float, float]:
    """(ā, Pe, v̄) of a unit solution."""
    abar = (0.5 * np.pi / (sol.I0 + sol.V * sol.IP)) ** 0.25
    return abar, sol.V / abar**2, sol.V / abar


def _relative_errors(sol) -> tuple[float, float]:
    """First-order relative error bounds of ā and of Pe from those of V and IP."""
    S = sol.I0 + sol.V * sol.IP
    da = (abs(sol.IP) * sol.err_V + sol.V * sol.err_IP) / (4 * S)
    dpe = sol.err_V / sol.V + 2 * da
    return da, dpe


@lru_cache(maxsize=1)
def _guide():
    """Coarse table of the branch: (ln(Pe − 1), ln(v̄ − 1)) → w, for starting values and
    slopes of the root find, and d ln ā/dw, for carrying its error to ā."""
    w = np.array([1e-4, 1e-3, 1e-2, 0.03, 0.06, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6,
                  0.63, 0.66, 0.69, 0.71, 0.73, 0.745, 0.76, 0.77, 0.775])
    zetas = 1 - w * w
    rows = []
    for z in zetas:
        sol = solve_unit(float(z), Resolution(36, 36))
        abar, pe, vbar = _branch_values(sol)
        rows.append((np.log(pe - 1), np.log(vbar - 1), np.log(np.sqrt(1 - z)), np.log(abar)))
    rows = np.array(rows)
    # ln ā against w, with ln ā = −2w²/(3π) + … at w = 0
    lna = PchipInterpolator(np.r_[0.0, np.exp(rows[:, 2])], np.r_[0.0, rows[:, 3]])
    return _Guide(rows[:, 0], rows[:, 2]), _Guide(rows[:, 1], rows[:, 2]), lna.derivative()


class _Guide:
    """ln w against ln(q − 1): PCHIP inside the table, the expansion q − 1 ∝ w below it."""

    def __init__(self, x, y):
        self._p = PchipInterpolator(x, y)
        self._x0, self._y0 = x[0], y[0]

    def __call__(self, x):
        x = np.asarray(x, dtype=float)
        return np.where(x >= self._x0, self._p(np.maximum(x, self._x0)), self._y0 + (x - self._x0))[()]

    def slope(self, x):
        """d ln w / d ln(q − 1)."""
        return float(self._p.derivative()(x)) if x >= self._x0 else 1.0


@lru_cache(maxsize=1)
def zeta_limit() -> float:
    """ζ∞: the asymmetry at which min P on the trailing axis reaches 0 (Pe → ∞); ≈ 0.39163."""

    def min_P(zeta):
        fit = fit_harmonic(zeta, lambda z: z.real * np.abs(z) ** 2, Resolution(40, 40))
        x = np.linspace(-zeta, 0, 4001)[1:-1]
        return float(np.min(-x**3 + fit(x + 0j)))

    return brentq(min_P, 0.385, 0.398, xtol=1e-12)


#: Secant iterations before falling back to a bracketing root find.
MAX_SECANT = 8


def _solve_on_branch(target: float, which: int, rtol: float) -> ContactResult:
    """Root find w = √(1 − ζ) so that Pe (which=0) or v̄ (which=1) equals target.

    A secant iteration starts at the guide's w0 with the guide's slope and
    usually converges in 3–4 unit solves; if it leaves (0, w∞) or stalls, a
    bracketing Brent search takes over. The error of ζ combines the root
    find's last step with the solve's Pe error carried through the slope.
    """
    guide, w_max = _guide()[which], float(np.sqrt(1.0 - zeta_limit()))
    x = np.log(target - 1.0)
    w0 = min(float(np.exp(guide(x))), w_max * (1 - 1e-9))
    slope0 = (target - 1.0) / target / (w0 * guide.slope(x))  # d ln(target)/dw
    # w to ≤ rtol/10 relative (so Pe − 1 = 2w + … is met) and ζ = 1 − w² to ≤ rtol/10
    # ... but not below the spacing of w that ζ = 1 − w² can represent (eps/2w)
    xtol = max(0.1 * rtol * min(0.5 * (1.0 - w0 * w0) / w0, w0), 4 * np.finfo(float).eps / w0)
    resolution, nfev = Resolution.for_rtol(rtol), 0
    while True:
        cache: dict[float, UnitSolution | None] = {}

        def F(w):
            """ln(Pe(w)/target); +_BEYOND where no contact exists (ζ ≤ ζ∞)."""
            nonlocal nfev
            if w not in cache:
                nfev += 1
                try:
                    cache[w] = solve_unit(1.0 - w * w, resolution)
                except ContactSolverError:
                    cache[w] = None
            if cache[w] is None:
                return _BEYOND
            return float(np.log(_branch_values(cache[w])[1 + which] / target))

        found = _secant(F, w0, slope0, xtol, w_max)
        if found is None:
            lo, hi = _bracket(F, w0, w_max)
            w = brentq(F, lo, hi, xtol=xtol, rtol=4 * np.finfo(float).eps)
            found = w, xtol, (F(hi) - F(lo)) / (hi - lo)
        w, w_err, slope = found
        if cache.get(w) is None:  # the root sits at ζ∞ to within the misfit
            raise ContactSolverError(f"no contact found for target {target!r}: the root lies at zeta_inf")
        result = _result_from(cache[w], w, w_err, abs(slope), nfev)
        if result.error <= rtol or resolution.degree >= MAX_RESOLUTION.degree:
            break
        resolution = resolution.refined()
    if result.error > rtol:
        result = _with_status(result, False, 3)
    return result


def _secant(F, w0, slope0, xtol, w_max):
    """Secant iteration from w0 with initial slope; (w, error bound of w, slope) or None."""
    w, f, s = w0, F(w0), slope0
    measured = None  # the first secant slope: iterates still far apart, so free of noise
    for _ in range(MAX_SECANT):
        if not np.isfinite(s) or s <= 0 or f >= _BEYOND:
            return None
        w_new = w - f / s
        if not 0.0 < w_new < w_max:
            return None
        if w_new == w:  # converged below the spacing of floats
            return w, 0.0, measured or slope0
        f_new = F(w_new)
        step = abs(w_new - w)
        if step <= xtol and f_new < _BEYOND:
            return w_new, step, measured or slope0
        s = (f_new - f) / (w_new - w)
        measured = measured or s
        w, f = w_new, f_new
    return None


#: Stand-in for ln(Pe/target) beyond ζ∞, where the branch does not exist.
_BEYOND = 1e3


def _bracket(G, w0: float, w_max: float, grow: float = 1.02):
    """Bracket the root of G near the guide's w0, with w0 < w_max = √(1 − ζ∞)."""
    lo, hi = min(w0, w_max) / grow, min(w0 * grow, w_max)
    while G(lo) > 0:
        lo /= grow**4
    while G(hi) < 0:
        if hi == w_max:
            raise ContactSolverError("target beyond the reach of the branch (zeta_inf)")
        hi = min(hi * grow**4, w_max)
    return lo, hi


def _with_status(result: ContactResult, success: bool, status: int) -> ContactResult:
    return replace(result, success=success, status=status)


def _result_from(sol, w, w_err, slope, nfev) -> ContactResult:
    """Result of a root find: the error of w (the root find's last step, plus the solve's Pe
    error through the branch's slope d ln Pe/dw from the guide) is carried to ζ and ā."""
    _, dpe = _relative_errors(sol)
    w_total = w_err + dpe / slope
    dlna_dw = abs(float(_guide()[2](w)))
    return _assemble(sol, nfev, dzeta=2 * w * w_total / sol.zeta, dabar=dlna_dw * w_total)


def _assemble(sol, nfev: int, dzeta: float, dabar: float) -> ContactResult:
    """The result at one unit solution; `dzeta`, `dabar` add root-find errors (relative)."""
    abar, pe, vbar = _branch_values(sol)
    da, _ = _relative_errors(sol)
    da += dabar
    om, _ = off_axis_minimum(sol)
    status = 0 if om >= sol.V * (1 - 1e-9) else 4
    return ContactResult(
        pe=pe, vbar=vbar, abar=abar, zeta=sol.zeta, V=sol.V, success=status == 0, status=status,
        error=float(max(da, dzeta)), residual=sol.residual, nfev=nfev, unit=sol,
    )


def contact_at_zeta(zeta, *, rtol: float = RTOL) -> ContactResult:
    """The contact on the branch with asymmetry ζ ∈ (ζ∞, 1]: one unit solve, no root find.

    `error` bounds the relative error of ā (ζ is exact); Pe follows from ζ.
    Raises `ContactSolverError` for ζ ≤ ζ∞.
    """
    zeta = _checks.in_interval("zeta", zeta, 0.0, 1.0)
    rtol = _check_rtol(rtol)
    if zeta == 1.0:
        return _disk_result(1.0)
    resolution, nfev = Resolution.for_rtol(rtol), 0
    while True:
        sol = solve_unit(zeta, resolution)
        nfev += 1
        result = _assemble(sol, nfev, dzeta=0.0, dabar=0.0)
        if result.error <= rtol or resolution.degree >= MAX_RESOLUTION.degree:
            break
        resolution = resolution.refined()
    return result if result.error <= rtol else _with_status(result, False, 3)


def trace_branch(pe_max: float = 1e3, n: int = 200, *, rtol: float = RTOL) -> list[ContactResult]:
    """`n` contacts along the branch from Pe = 1 to about `pe_max`, one unit solve each.

    The points are parametrized by ζ, placed (through a coarse guide of the
    branch) near Pe values evenly spaced in log Pe; each is an exact point of
    the branch with its own error estimate, but its Pe is not exactly the
    target. Use `contact_at_peclet` for given Pe values.
    """
    pe_max = _checks.positive_scalar("pe_max", pe_max)
    if pe_max <= 1 or int(n) < 2:
        raise ValueError(f"pe_max must be > 1 and n >= 2, got pe_max={pe_max!r}, n={n!r}")
    targets = np.geomspace(1.0, pe_max, int(n))[1:]
    w = np.exp(_guide()[0](np.log(targets - 1.0)))
    return [_disk_result(1.0)] + [contact_at_zeta(1.0 - wi * wi, rtol=rtol) for wi in w]


def contact_at_peclet(pe, *, rtol: float = RTOL) -> ContactResult:
    """The steady sliding contact at Péclet number `pe` = τv/a.

    Parameters
    ----------
    pe : float
        Péclet number, > 0.
    rtol : float
        Target relative error of ā and ζ, in [1e-13, 1e-2].

    Returns
    -------
    ContactResult
        Circular (ζ = 1, ā = 1) for pe ≤ 1. `success` is False, with a
        message, when the estimated error exceeds `rtol` at the finest
        resolution (pe so large that ζ is within ~1e-6 of ζ∞).

    Examples
    --------
    >>> r = contact_at_peclet(50.0)
    >>> round(r.zeta, 2), r.success
    (0.56, True)
    """
    pe = _checks.positive_scalar("pe", pe)
    rtol = _check_rtol(rtol)
    if pe <= 1.0:
        return _disk_result(pe)
    if pe - 1.0 < PE_ASYMPTOTIC:
        return _asymptotic_result(pe)
    return _solve_on_branch(pe, 0, rtol)


def contact_at_velocity(vbar, *, rtol: float = RTOL) -> ContactResult:
    """The steady sliding contact at normalized velocity v̄ = v/v_c (> 0).

    Same result and conventions as `contact_at_peclet`; for v̄ ≤ 1 the
    contact is circular and Pe = v̄.
    """
    vbar = _checks.positive_scalar("vbar", vbar)
    rtol = _check_rtol(rtol)
    if vbar <= 1.0:
        return _disk_result(vbar)
    if vbar - 1.0 < PE_ASYMPTOTIC:
        # v̄ = Pe ā and ā − 1 = O((Pe − 1)²): to this order Pe = v̄
        r = _asymptotic_result(vbar)
        return _with_status(r, True, 2)
    return _solve_on_branch(vbar, 1, rtol)


def _check_rtol(rtol) -> float:
    rtol = _checks.positive_scalar("rtol", rtol)
    if not 1e-13 <= rtol <= 1e-2:
        raise ValueError(f"rtol must be in [1e-13, 1e-2], got {rtol!r}")
    return rtol
