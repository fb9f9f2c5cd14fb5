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

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.optimize import brentq

from .. import _checks
from . import domain
from .lightning import Resolution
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
    """Coarse table of the branch used only to bracket the root: (log Pe−1, log v̄−1) → w."""
    zetas = np.array([1 - 1e-6, 1 - 1e-4, 0.99, 0.95, 0.9, 0.8, 0.7, 0.6, 0.5, 0.45, 0.42, 0.405, 0.398])
    rows = []
    for z in zetas:
        sol = solve_unit(float(z), Resolution(36, 36))
        _, pe, vbar = _branch_values(sol)
        rows.append((np.log(pe - 1), np.log(vbar - 1), np.log(np.sqrt(1 - z))))
    rows = np.array(rows)
    return PchipInterpolator(rows[:, 0], rows[:, 2]), PchipInterpolator(rows[:, 1], rows[:, 2])


def zeta_limit() -> float:
    """ζ∞: the asymmetry at which min P on the trailing axis reaches 0 (Pe → ∞)."""
    return _zeta_limit()


@lru_cache(maxsize=1)
def _zeta_limit() -> float:
    def min_P(z):
        sol = fit_only(z)
        x = np.linspace(-z, 0, 4001)[1:-1]
        return float(np.min(sol(x)))

    return brentq(min_P, 0.385, 0.398, xtol=1e-12)


def fit_only(zeta: float):
    """P on the trailing axis as a function of x (for ζ∞ only)."""
    from .lightning import fit_harmonic

    fit = fit_harmonic(zeta, lambda z: z.real * np.abs(z) ** 2, Resolution(40, 40))
    return lambda x: -x**3 + fit(x + 0j)


def _solve_on_branch(target: float, which: int, rtol: float) -> ContactResult:
    """Root find w = √(1 − ζ) so that Pe (which=0) or v̄ (which=1) equals target."""
    resolution = Resolution.for_rtol(rtol)
    nfev = 0
    while True:
        cache: dict[float, UnitSolution] = {}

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
            return np.log(_branch_values(cache[w])[1 + which] / target)

        w0 = float(np.exp(_guide()[which](np.log(target - 1.0))))
        lo, hi = _bracket(F, w0, np.sqrt(1.0 - zeta_limit()))
        # xtol on w: ζ = 1 − w² to ≤ rtol/10 relative, and w itself (hence
        # Pe − 1 = 2w + O(w²)) to ≤ rtol/10 relative
        xtol = 0.1 * rtol * min(0.5 * (1.0 - hi * hi) / hi, lo)
        w = brentq(F, lo, hi, xtol=xtol, rtol=4 * np.finfo(float).eps)
        if cache.get(w) is None:  # the root sits at ζ∞ to within the misfit
            nfev += 1
            cache[w] = solve_unit(1.0 - lo * lo, resolution)
            w = lo
        sol = cache[w]
        result = _result_from(sol, target, which, F, w, nfev, lo, hi)
        if result.error <= rtol or resolution.degree >= MAX_RESOLUTION.degree:
            break
        resolution = resolution.refined()
    if result.error > rtol:
        result = _with_status(result, False, 3)
    return result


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
    from dataclasses import replace

    return replace(result, success=success, status=status)


def _result_from(sol, target, which, F, w, nfev, lo, hi) -> ContactResult:
    """Result of a root find: the Pe (or v̄) error is carried to ζ through the branch's slope."""
    _, dpe = _relative_errors(sol)
    zl, zh = 1 - lo * lo, 1 - hi * hi
    slope = abs((F(lo) - F(hi)) / (zl - zh)) if zl != zh else np.inf  # |d ln Pe/dζ|
    return _assemble(sol, nfev, dzeta=dpe / slope / sol.zeta)


def _assemble(sol, nfev: int, dzeta: float) -> ContactResult:
    abar, pe, vbar = _branch_values(sol)
    da, _ = _relative_errors(sol)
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
        result = _assemble(sol, nfev, dzeta=0.0)
        if result.error <= rtol or resolution.degree >= MAX_RESOLUTION.degree:
            break
        resolution = resolution.refined()
    return result if result.error <= rtol else _with_status(result, False, 3)


def branch(pe_max: float = 1e3, n: int = 200, *, rtol: float = RTOL) -> list[ContactResult]:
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
