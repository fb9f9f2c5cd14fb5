"""The Pe > 1 branch on the unit domain: P(·; ζ), V(ζ) and the integrals.

With s = r̄/ā and P the solution on D(ζ) of −∇²P = 8x, P = 0 on ∂D (MODEL §3),
the normalized fields of the sliding contact are p̄ = v̄ ā³ P(s) and
σ̄ = ā² (1 − |s|² + V P(s)), V = v̄ ā. The contact condition (σ̄ ≥ 0 inside, just
touching zero at an interior point of the trailing half) fixes

    V(ζ) = min over {P < 0} of (1 − |s|²)/(−P),

and the force balance ∫∫σ̄ dĀ = π/2 fixes ā = (π / (2 (I0 + V IP)))^¼.

P is written as −x|s|² + h with h harmonic, h = x|s|² on ∂D, computed by the
lightning solver (`lightning.fit_harmonic`). At ζ = 1 the closed form
P = x(1 − |s|²) is used (`DiskSolution`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.optimize import brentq

from . import domain, quadrature
from .lightning import HarmonicFit, Resolution, fit_harmonic


#: Factor between the sampled boundary misfit and the bound used for errors.
RESIDUAL_SAFETY = 2.0


def _data(z):
    return z.real * np.abs(z) ** 2


class ContactSolverError(RuntimeError):
    """The unit problem has no admissible contact (for example ζ ≤ ζ∞)."""


@dataclass(frozen=True, eq=False)
class DiskSolution:
    """ζ = 1: P = x(1 − |s|²) exactly; V = 1 (the circular contact at Pe = 1)."""

    zeta: float = 1.0
    V: float = 1.0
    x_min: float = -1.0
    residual: float = 0.0
    err_V: float = 0.0
    err_IP: float = 0.0
    IP: float = 0.0
    I0: float = 0.5 * np.pi
    J: float = np.pi / 12.0

    def P(self, z):
        z = np.asarray(z, dtype=complex)
        return z.real * (1.0 - np.abs(z) ** 2)


@dataclass(frozen=True, eq=False)
class UnitSolution:
    """P(·; ζ) on D(ζ) from a lightning fit, with V, IP, I0 and their error bounds.

    Attributes
    ----------
    zeta : float
    fit : HarmonicFit
    residual : float
        Boundary misfit η; by the maximum principle |P − P_exact| ≤ η in D.
    V, x_min : float
        The contact-condition ratio and its minimiser (on y = 0, x < 0).
    IP, I0 : float
        ∫∫_D P dA and ∫∫_D (1 − |s|²) dA.
    err_V, err_IP : float
        First-order error bounds from η' = RESIDUAL_SAFETY·η (the sampled misfit
        may miss the true maximum between samples): err_V = V η' / |P(x_min)|,
        err_IP = η' |D|.
    """

    zeta: float
    fit: HarmonicFit
    V: float
    x_min: float
    P_min: float
    IP: float
    I0: float

    @property
    def residual(self) -> float:
        return self.fit.residual

    @property
    def err_V(self) -> float:
        return self.V * RESIDUAL_SAFETY * self.residual / abs(self.P_min)

    @property
    def err_IP(self) -> float:
        return RESIDUAL_SAFETY * self.residual * domain.area(self.zeta)

    def P(self, z):
        """P at complex points z (inside D; no check)."""
        z = np.asarray(z, dtype=complex)
        return -z.real * np.abs(z) ** 2 + self.fit(z)

    def grad_P(self, z):
        """(∂P/∂x, ∂P/∂y) at complex points z."""
        z = np.asarray(z, dtype=complex)
        x, y = z.real, z.imag
        fp = self.fit.derivative(z)
        return -3 * x**2 - y**2 + fp.real, -2 * x * y - fp.imag

    @cached_property
    def J(self) -> float:
        """∫∫_D |P x| dA, with each ray split at the zeros of P."""
        return _abs_moment(self)


def _ratio_on_axis(sol_P, x):
    P = sol_P(x + 0j)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(P < 0, (1 - x * x) / -P, np.inf)


def _axis_minimum(zeta, P, dPdx):
    """Minimise (1 − x²)/(−P) over y = 0, −ζ < x < 0; returns (V, x_min, P_min)."""
    d = np.concatenate([np.logspace(-13, np.log10(zeta), 160), np.linspace(0, zeta, 161)[1:-1]])
    x = np.sort(-zeta + d)
    x = x[(x > -zeta) & (x < 0)]
    R = _ratio_on_axis(P, x)
    k = int(np.argmin(R))
    if not np.isfinite(R[k]):
        raise ContactSolverError(
            f"P ≥ 0 on the whole trailing axis for zeta={zeta!r}: no sliding contact exists "
            "(zeta is at or below the limit zeta_inf of the branch)"
        )

    def dR(xx):  # derivative of N/(−P), numerator of the quotient rule
        p = P(np.array([xx + 0j]))[0]
        return -2 * xx * (-p) + (1 - xx * xx) * dPdx(xx)

    lo, hi = x[max(k - 1, 0)], x[min(k + 1, len(x) - 1)]
    if k == 0 or k == len(x) - 1 or dR(lo) * dR(hi) > 0:
        xm = x[k]
    else:
        xm = brentq(dR, lo, hi, xtol=1e-15, rtol=4 * np.finfo(float).eps)
    pm = P(np.array([xm + 0j]))[0]
    return (1 - xm * xm) / -pm, xm, pm


def solve_unit(zeta: float, resolution: Resolution | None = None) -> DiskSolution | UnitSolution:
    """Solve the unit problem on D(ζ), 0 < ζ ≤ 1.

    Raises
    ------
    ContactSolverError
        If P ≥ 0 along the trailing axis (ζ at or below ζ∞).
    """
    if zeta == 1.0:
        return DiskSolution()
    resolution = resolution or Resolution(30, 30)
    fit = fit_harmonic(zeta, _data, resolution)

    def P(z):
        return -z.real * np.abs(z) ** 2 + fit(z)

    def dPdx(x):
        return -3 * x * x + fit.derivative(np.array([x + 0j]))[0].real

    V, xm, pm = _axis_minimum(zeta, P, dPdx)
    z, dz = quadrature.boundary_rule(zeta)
    IP = -domain.integral_x_r2(zeta) + float((np.sum(fit.analytic(z) * np.conj(z) * dz) / 2j).real)
    return UnitSolution(zeta, fit, V, xm, pm, IP, domain.integral_network(zeta))


def off_axis_minimum(sol, n: int = 60) -> tuple[float, complex]:
    """Smallest ratio (1 − |s|²)/(−P) on a polar grid of the trailing half.

    A diagnostic for the assumption that the minimiser lies on y = 0; returns
    (min ratio, where).
    """
    th = np.linspace(0.5 * np.pi, np.pi, n)[1:]
    r = np.linspace(0, 1, n + 1)[1:-1]
    rho = domain.polar_radius(th, sol.zeta)
    z = (rho[:, None] * r[None, :]) * np.exp(1j * th[:, None])
    P = sol.P(z)
    with np.errstate(divide="ignore", invalid="ignore"):
        R = np.where(P < 0, (1 - np.abs(z) ** 2) / -P, np.inf)
    k = np.unravel_index(np.argmin(R), R.shape)
    return float(R[k]), complex(z[k])


def _abs_moment(sol, n_samples: int = 48, n_bisect: int = 52, n: int = 10, smallest: float = 1e-8) -> float:
    """∫∫_D |P x| dA by polar Gauss rules split at the sign change of P on each ray.

    θ ∈ [0, π] (upper half, doubled) uses panels graded toward the junction;
    along each ray [0, ρ(θ)] is split at the zero of P, located by bisection
    from a sign change of samples (P changes sign at most once per ray on this
    branch; more than one change raises, so the rule is never silently wrong).
    """
    zeta = sol.zeta
    g, w = quadrature.panel_rule(quadrature.graded_panels(0.5 * np.pi, grading=0.15, smallest=smallest), n)
    th, wt = np.concatenate([g, np.pi - g]), np.concatenate([w, w])
    rho = domain.polar_radius(th, zeta)
    e = np.exp(1j * th)
    ray = lambda u: sol.P(rho[:, None] * u * e[:, None])
    s = np.linspace(0, 1, n_samples + 1)[1:-1]
    sign = np.sign(ray(s[None, :]))
    changes = sign[:, :-1] * sign[:, 1:] < 0
    if (changes.sum(axis=1) > 1).any():
        raise ContactSolverError(f"P changes sign more than once along a ray for zeta={zeta!r}")
    has = changes.any(axis=1)
    k = np.argmax(changes, axis=1)
    lo, hi = s[k], s[np.minimum(k + 1, len(s) - 1)]
    slo = np.sign(ray(lo[:, None]))[:, 0]
    for _ in range(n_bisect):
        mid = 0.5 * (lo + hi)
        same = np.sign(ray(mid[:, None]))[:, 0] == slo
        lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
    cut = np.where(has, 0.5 * (lo + hi), 1.0)
    # two segments per ray, [0, cut] and [cut, 1], each a composite Gauss rule
    # graded toward its right end (the boundary is where P is least smooth).
    g, w = quadrature.panel_rule(quadrature.graded_panels(1.0, grading=0.15, smallest=1e-4), n)
    u = np.concatenate([cut[:, None] * g, cut[:, None] + (1 - cut[:, None]) * g], axis=1)
    wu = np.concatenate([cut[:, None] * w, (1 - cut[:, None]) * w], axis=1)
    r = rho[:, None] * u
    z = r * e[:, None]
    integrand = np.abs(sol.P(z) * z.real) * r * rho[:, None] * wu
    return float(2.0 * np.sum(wt * integrand.sum(axis=1)))
