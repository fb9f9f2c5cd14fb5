"""The Pe > 1 branch on the unit domain: P(·; ζ), V(ζ) and the integrals.

With s = r̄/ā and P the solution on D(ζ) of −∇²P = 8x, P = 0 on ∂D (MODEL §3),
the normalized fields of the sliding contact are p̄ = v̄ ā³ P(s) and
σ̄ = ā² (1 − |s|² + V P(s)), V = v̄ ā. The contact condition (σ̄ ≥ 0 inside, just
touching zero at an interior point of the trailing half) fixes

    V(ζ) = min over {P < 0} of (1 − |s|²)/(−P),

and the force balance ∫∫σ̄ dĀ = π/2 fixes ā = (π / (2 (I0 + V IP)))^¼.

P is written as x(1 − |s|²) + g with g harmonic (`lightning.fit_harmonic`), g = 0 on the
front arc and g = −(1 − ζ²) x³/ζ² on the rear (`boundary_data`). The disk solution
x(1 − |s|²) is thereby deflated: g, its boundary data and so the fit's misfit are O(1 − ζ), and
1 − ζ² is formed from ε = 1 − ζ (exact in floating point) without cancellation. Next to the disk
(1 − ζ = 1e-13, Pe − 1 ≈ 6e-7) V − 1 and P(x_min) are then fixed to the relative accuracy of the
fit, independently of the BLAS kernel behind the least-squares solve; the earlier form
P = −x|s|² + h (h = x|s|² on ∂D, O(1) data) amplified the fit's absolute misfit by ~1/(4(1 − ζ)).
At ζ = 1, g = 0 and P = x(1 − |s|²) (`DiskSolution`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property, lru_cache

import numpy as np

from . import domain, quadrature
from ._threads import single_threaded
from .lightning import HarmonicFit, Resolution, fit_harmonic

#: Factor between the sampled boundary misfit and the bound used for errors.
RESIDUAL_SAFETY = 2.0
#: Rounding floor of the relative errors of V (the ratio (1 − |x|)(1 + |x|)/(−P) at its minimum:
#: about five roundings) and of ā (the quartic root of the force balance), in units of the
#: machine epsilon 2⁻⁵². With the fit's misfit scaled by 1 − ζ, the misfit term alone falls far
#: below a rounding next to the disk (1e-21 at 1 − ζ = 1e-13), and these floors are what bound
#: ln(Pe − 1) there (1e-9 at Pe − 1 = 1e-6).
ROUNDING_V, ROUNDING_A = 8 * 2.0**-52, 4 * 2.0**-52


def boundary_data(zeta: float):
    """The boundary data of g = h − x on ∂D(ζ), as a function of complex boundary points:
    0 on the front arc (x ≥ 0), −(1 − ζ²) x³/ζ² on the rear half-ellipse, where x(1 − |s|²) =
    (1 − ζ²) x³/ζ². 1 − ζ² = ε(2 − ε) with ε = 1 − ζ, exact for ζ ≥ 1/2 (Sterbenz)."""
    eps = 1.0 - zeta
    c = eps * (2.0 - eps) / (zeta * zeta)

    def data(z):
        x = np.real(z)
        return np.where(x < 0, -c * x * x * x, 0.0)

    return data


def one_minus_r2(z) -> np.ndarray:
    """1 − |z|² as (1 − |x|)(1 + |x|) − y²: exact on the axis next to |x| = 1 (the rear apex of
    a domain close to the disk), where 1 − x·x loses all digits of a value ~2(1 − ζ)."""
    x, y = np.real(z), np.imag(z)
    ax = np.abs(x)
    return (1.0 - ax) * (1.0 + ax) - y * y


def disk_part(z) -> np.ndarray:
    """x(1 − |z|²), the disk's solution and the polynomial part of P."""
    return np.real(z) * one_minus_r2(z)


def disk_part_grad(z):
    """(∂/∂x, ∂/∂y) of x(1 − |z|²)."""
    x, y = np.real(z), np.imag(z)
    return 1.0 - 3.0 * x * x - y * y, -2.0 * x * y


class ContactSolverError(RuntimeError):
    """The unit problem has no admissible contact (for example ζ ≤ ζ∞): it cannot be solved at all."""


class _DiskPressure:
    """P = x(1 − |s|²), the disk's pressure, for the solutions that use it (`DiskSolution`, and
    `ExpansionSolution` to O(ε))."""

    def P(self, z):
        return disk_part(np.asarray(z, dtype=complex))

    def grad_P(self, z):
        return disk_part_grad(np.asarray(z, dtype=complex))


@dataclass(frozen=True, eq=False)
class DiskSolution(_DiskPressure):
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
    err_J: float = 0.0


@dataclass(frozen=True, eq=False)
class ExpansionSolution(_DiskPressure):
    """1 − ζ = ε next to the disk (Pe − 1 below `branch.PE_ASYMPTOTIC`): the expansion about the
    disk in w = √ε (`branch._asymptotic_at_w`; coefficients fitted to the solver in `guide`).

    V, IP = (4/3)ε + c ε² (the lift; 4/3 from the force balance) and J = π/12 + J_eps ε + J_eps2 ε²
    carry absolute error bounds (`err_V`, `err_IP`, `err_J`) from the first term left out. P is the
    disk's x(1 − |s|²): the correction g is O(ε), within ~2ε of P everywhere.
    """

    zeta: float
    V: float
    IP: float
    I0: float
    J: float
    err_V: float
    err_IP: float
    err_J: float
    x_min: float = -1.0
    residual: float = 0.0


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
    #: (min ratio, where) on the grid of `off_axis_minimum` at n = OFF_AXIS_GRID, or None
    off_axis: tuple[float, complex] | None = None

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
        """P = x(1 − |z|²) + g at complex points z (inside D; no check)."""
        z = np.asarray(z, dtype=complex)
        return disk_part(z) + self.fit(z)

    def grad_P(self, z):
        """(∂P/∂x, ∂P/∂y) at complex points z (∂g/∂x = Re f', ∂g/∂y = −Im f')."""
        z = np.asarray(z, dtype=complex)
        fp = self.fit.derivative(z)
        dx, dy = disk_part_grad(z)
        return dx + fp.real, dy - fp.imag

    def P_and_grad(self, z):
        """(P, (∂P/∂x, ∂P/∂y)) at complex points z, in one pass."""
        z = np.asarray(z, dtype=complex)
        f, fp = self.fit.analytic_and_derivative(z)
        dx, dy = disk_part_grad(z)
        return disk_part(z) + f.real, (dx + fp.real, dy - fp.imag)

    @cached_property
    def _J_rules(self) -> list[tuple[float, float]]:
        """∫∫_D |P x| dA by the rules of J_NODES and J_NODES_CHECK points (`dissipation`)."""
        from .dissipation import J_NODES, J_NODES_CHECK, abs_moments

        return abs_moments(self, (J_NODES, J_NODES_CHECK))

    @property
    def J(self) -> float:
        """∫∫_D |P x| dA, as boundary integrals (`dissipation.abs_moments`)."""
        return self._J_rules[0][0]

    @property
    def err_J(self) -> float:
        """Absolute error bound of `J` (`dissipation.abs_moment_error`, with the coarser rule)."""
        from .dissipation import abs_moment_error

        (J, dropped), (J_check, _) = self._J_rules
        return abs_moment_error(self, J, J_check, dropped)

    @cached_property
    def theta_c(self) -> float | None:
        """`dissipation.nodal_angle` of this solution, found once for `J` and the coarser rule of
        `err_J`."""
        from .dissipation import nodal_angle

        return nodal_angle(self)


def _ratio(x, P):
    """(1 − x²)/(−P) where P < 0, else inf (1 − x² as (1 − |x|)(1 + |x|))."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(P < 0, one_minus_r2(x) / -P, np.inf)


#: Zoom rounds and points per round of the axis minimisation (each round shrinks the
#: bracket 64-fold; the last parabola, through samples ~1e-6 apart, leaves |ΔV|/V ≲ 1e-20).
AXIS_ZOOM_ROUNDS, AXIS_ZOOM_POINTS = 2, 129
#: Grid of the off-axis check of each solution (`off_axis_minimum`, (n − 1)² points): at n = 60
#: and n = 30 alike the grid's smallest ratio lies on the axis for every ζ from 0.9999 to ζ∞
#: (measured), so the coarser grid gives the same verdict at a quarter of the cost.
OFF_AXIS_GRID = 30


@lru_cache(maxsize=64)
def _axis_scan(zeta: float) -> np.ndarray:
    """The scan of `_axis_minimum`: −ζ < x < 0, graded toward the apex x = −ζ (read-only)."""
    d = np.concatenate([np.logspace(-13, np.log10(zeta), 160), np.linspace(0, zeta, 161)[1:-1]])
    x = np.unique(-zeta + d)
    x = x[(x > -zeta) & (x < 0)]
    x.setflags(write=False)
    return x


def _axis_minimum(zeta, P, *, scan_P=None):
    """Minimise (1 − x²)/(−P) over y = 0, −ζ < x < 0; returns (V, x_min, P_min).

    A scan (`_axis_scan`, graded toward the apex x = −ζ, where the minimiser moves as ζ → ζ∞;
    `scan_P` gives P there if already evaluated) is followed by vectorised zoom rounds around
    the smallest sample and a parabola through the smallest sample of the last round and its
    neighbours.
    """
    x = _axis_scan(zeta)
    R = _ratio(x, P(x + 0j) if scan_P is None else scan_P)
    k = int(np.argmin(R))
    if not np.isfinite(R[k]):
        raise ContactSolverError(
            f"P ≥ 0 on the whole trailing axis for zeta={zeta!r}: no sliding contact exists "
            "(zeta is at or below the limit zeta_inf of the branch)"
        )
    lo, hi, x_best = x[max(k - 1, 0)], x[min(k + 1, len(x) - 1)], x[k]
    r3 = None
    for _ in range(AXIS_ZOOM_ROUNDS):
        xs = np.linspace(lo, hi, AXIS_ZOOM_POINTS)
        Rs = _ratio(xs, P(xs + 0j))
        j = int(np.argmin(Rs))
        if not np.isfinite(Rs[j]):
            r3 = None
            break
        x_best = xs[j]
        lo, hi = xs[max(j - 1, 0)], xs[min(j + 1, len(xs) - 1)]
        r3 = Rs[[max(j - 1, 0), j, min(j + 1, len(xs) - 1)]] if 0 < j < len(xs) - 1 else None
    xm = float(x_best)
    # parabola through (lo, xm, hi), the last round's samples, when xm is interior
    if r3 is not None and np.isfinite(r3).all() and lo < xm < hi:
        den = (r3[0] - 2 * r3[1] + r3[2])
        if den > 0:
            h = 0.5 * (hi - lo)
            cand = xm + 0.5 * h * (r3[0] - r3[2]) / den
            if lo < cand < hi:
                pc = float(P(np.array([cand + 0j]))[0])
                if pc < 0 and float(one_minus_r2(cand)) / -pc <= r3[1]:
                    return float(one_minus_r2(cand)) / -pc, float(cand), pc
    pm = float(P(np.array([xm + 0j]))[0])
    return float(one_minus_r2(xm)) / -pm, xm, pm


@lru_cache(maxsize=64)
def _off_axis_grid(zeta: float, n: int) -> np.ndarray:
    """The polar grid of `off_axis_minimum` on the trailing half ((n − 1)² points, read-only)."""
    th = np.linspace(0.5 * np.pi, np.pi, n)[1:]
    r = np.linspace(0, 1, n + 1)[1:-1]
    rho = domain.polar_radius(th, zeta)
    z = (rho[:, None] * r[None, :]) * np.exp(1j * th[:, None])
    z.setflags(write=False)
    return z


def _grid_minimum(z, P) -> tuple[float, complex]:
    with np.errstate(divide="ignore", invalid="ignore"):
        R = np.where(P < 0, one_minus_r2(z) / -P, np.inf)
    k = np.unravel_index(np.argmin(R), R.shape)
    return float(R[k]), complex(z[k])


@single_threaded
def solve_unit(zeta: float, resolution: Resolution | None = None) -> DiskSolution | UnitSolution:
    """Solve the unit problem on D(ζ), 0 < ζ ≤ 1: P, V(ζ) and the integrals (MODEL §3).

    P solves −∇²P = 8x in D(ζ) (half disk ∪ half ellipse), P = 0 on its boundary; the contact
    condition gives V(ζ) = min over {P < 0} of (1 − |s|²)/(−P). The fit's check pass also
    evaluates P on the axis scan and on the grid of `off_axis_minimum` (one evaluation instead of
    three).

    Parameters
    ----------
    zeta : float
        Asymmetry ζ of the domain, ζ∞ < ζ ≤ 1.
    resolution : Resolution, optional
        The lightning basis; default Resolution(30, 30).

    Returns
    -------
    DiskSolution or UnitSolution
        The closed form at ζ = 1; otherwise the lightning fit with V, its minimiser x_min,
        IP = ∫∫ P, I0 = ∫∫ (1 − |s|²), the boundary misfit ``residual`` and error bounds.

    Raises
    ------
    ContactSolverError
        If P ≥ 0 along the trailing axis (ζ at or below ζ∞).

    See Also
    --------
    poroslide.contact.contact_at_zeta : The contact (ā, Pe, v̄ and the fields) at ζ.

    Examples
    --------
    >>> sol = solve_unit(0.6)
    >>> print(f"V = {sol.V:.6f}, minimiser at x = {sol.x_min:.4f}")
    V = 14.478270, minimiser at x = -0.4419
    >>> bool(sol.residual < 1e-10)
    True
    """
    if zeta == 1.0:
        return DiskSolution()
    resolution = resolution or Resolution(30, 30)
    xs, grid = _axis_scan(zeta), _off_axis_grid(zeta, OFF_AXIS_GRID)
    extra = np.concatenate([xs + 0j, grid.ravel()])
    fit = fit_harmonic(zeta, boundary_data(zeta), resolution, extra=extra)
    assert fit.extra_f is not None  # evaluated at `extra`, given
    P_extra = disk_part(extra) + fit.extra_f.real

    def P(z):
        return disk_part(z) + fit(z)

    V, xm, pm = _axis_minimum(zeta, P, scan_P=P_extra[: len(xs)])
    off_axis = _grid_minimum(grid, P_extra[len(xs) :].reshape(grid.shape))
    IP = domain.integral_disk_part(zeta) + boundary_integral_h(fit)
    return UnitSolution(zeta, replace(fit, extra_f=None), V, xm, pm, IP, domain.integral_network(zeta),
                        off_axis=off_axis)


def boundary_integral_h(fit: HarmonicFit) -> float:
    """∫∫_D Re f dA (for the fit of g) = Re (1/2i) ∮ f z̄ dz (`quadrature.boundary_rule`), from the upper
    half of the rule: f(z̄) = conj f(z) (real coefficients) makes the lower half's sum −conj of the
    upper half's, so the integral is Im Σ_upper f z̄ dz."""
    z, dz = quadrature.boundary_rule(fit.zeta)
    up = z.imag > 0
    f = fit.boundary_f if fit.boundary_f is not None else fit.analytic(z[up])
    return float(np.sum(f * np.conj(z[up]) * dz[up]).imag)


def off_axis_minimum(sol, n: int = 60) -> tuple[float, complex]:
    """Smallest ratio (1 − |s|²)/(−P) on a polar grid of the trailing half.

    A diagnostic for the assumption that the minimiser lies on y = 0; returns
    (min ratio, where). At n = OFF_AXIS_GRID, the value `solve_unit` found with its fit.
    """
    if n == OFF_AXIS_GRID and getattr(sol, "off_axis", None) is not None:
        return sol.off_axis
    z = _off_axis_grid(sol.zeta, n)
    return _grid_minimum(z, sol.P(z))


def branch_values(sol) -> tuple[float, float, float]:
    """(ā, Pe, v̄) of a unit solution (MODEL §3): ā = (π/(2(I0 + V·IP)))^¼, Pe = V/ā², v̄ = V/ā."""
    abar = (0.5 * np.pi / (sol.I0 + sol.V * sol.IP)) ** 0.25
    return abar, sol.V / abar**2, sol.V / abar


def relative_errors(sol) -> tuple[float, float, float, float]:
    """First-order relative error bounds of V, ā, Pe, v̄ at the unit solution's own ζ (from err_V
    and err_IP through ā = (π/(2(I0 + V·IP)))^¼, Pe = V/ā², v̄ = V/ā)."""
    S = sol.I0 + sol.V * sol.IP
    eV = sol.err_V / sol.V + ROUNDING_V
    da = (abs(sol.IP) * sol.err_V + sol.V * sol.err_IP) / (4 * S) + ROUNDING_A
    return eV, da, eV + 2 * da, eV + da
