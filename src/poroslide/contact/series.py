"""The paper's plain harmonic series for P on the unit domain D(ζ) (a baseline).

Delavoipière et al. write the pore pressure of the asymmetric contact as
(their Eq. for p̄ with the normalization of MODEL §3)

    P = −x |s|² + h,    h = Σ_{n=0}^{N} α_n rⁿ cos nθ = Re Σ α_n zⁿ,

with the α_n chosen so that P = 0 on the contact line, that is h = x|s|² = r³ cos θ
on ∂D(ζ). Here the α_n are found by least squares at collocation points on the
upper half of ∂D (h is even in y term by term), equispaced in the paper's
boundary parameter θ: the polar angle φ on the front arc, the ellipse parameter
t on the rear arc (x = ζ cos t, y = sin t). The basis is the plain monomials, with
no Arnoldi orthogonalisation and no poles. It is the baseline against which the
lightning solver (`lightning.py`) is measured: the boundary has a curvature jump
at z = ±i, so h has a weak singularity there and the misfit decays only
algebraically in N (about N⁻², see the tests), while the least-squares matrix
becomes ill-conditioned as N grows (`SeriesSolution.cond`).

Because h − h_exact is harmonic, the maximum principle bounds |P − P_exact| in D by
the largest boundary misfit, measured on the dense check set
`lightning.check_points` (graded toward the junction, separate from the
collocation points).

References
----------
J. Delavoipière, Y. Tran, E. Verneuil, B. Heurtefeu, C.-Y. Hui, A. Chateauminois,
"Friction of poroelastic contacts with thin hydrogel films", Langmuir 34 (2018)
9617–9626, doi:10.1021/acs.langmuir.8b01466 (arXiv:1807.07502) — section
"Asymmetric contacts" and Appendix B.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.linalg
from numpy.polynomial import polynomial as npoly
from scipy.stats import binom

from .. import _checks
from . import domain
from .dissipation import _abs_moment
from .lightning import check_points
from .unit import _axis_minimum

#: Largest degree N accepted (beyond it the monomial matrix is numerically singular anyway).
MAX_TERMS = 400
#: Collocation points per unknown on the upper half boundary (both arcs together).
OVERSAMPLING = 4
#: Factor between the sampled boundary misfit and the bound used for errors, the
#: convention of `unit.UnitSolution` (for the series, the misfit on a 20 times
#: denser set exceeds the sampled one by < 0.5%, measured for N ≤ 320, ζ ≥ 0.45).
RESIDUAL_SAFETY = 2.0


def _data(z):
    return z.real * np.abs(z) ** 2


def collocation_points(zeta: float, n_terms: int) -> np.ndarray:
    """Upper-half boundary points, equispaced in the paper's boundary parameter θ.

    With m = ⌊OVERSAMPLING·(N+1)/2⌋ + 10: m + 1 points φ ∈ [0, π/2] on the front
    arc (ending at the junction z = i) and m points t ∈ (π/2, π] on the rear arc,
    2m + 1 ≈ OVERSAMPLING·(N+1) + 21 in all (the lower half follows by symmetry).
    """
    m = OVERSAMPLING * (n_terms + 1) // 2 + 10
    half = 0.5 * np.pi
    phi = np.linspace(0.0, half, m + 1)
    t = np.linspace(half, np.pi, m + 1)[1:]
    return np.concatenate([domain.front_arc(phi), domain.rear_arc(t, zeta)])


def monomial_moments(zeta: float, n_terms: int) -> np.ndarray:
    """m_n = ∫∫_D Re zⁿ dA = ∫∫_D rⁿ cos nθ dA, n = 0..N, in closed form.

    Right half disk: π/2 for n = 0, else 2 sin(nπ/2)/(n(n+2)). Left half-ellipse:
    with z = ζu + iv = A w + B w̄ (w = u + iv on the left half unit disk,
    A = (1+ζ)/2, B = (ζ−1)/2), zⁿ = Σ_k C(n,k) A^{n−k} B^k w^{n−k} w̄^k and
    ∫∫ w^{n−k} w̄^k = I(n−2k)/(n+2), I(m) = ∫_{π/2}^{3π/2} e^{imθ} dθ. Since
    A + |B| = 1, C(n,k) A^{n−k} |B|^k is the binomial pmf with p = (1−ζ)/2, so the
    sum has no cancellation beyond rounding.
    """
    n = np.arange(n_terms + 1)
    right = np.where(n == 0, 0.5 * np.pi, 2.0 * np.sin(0.5 * np.pi * n) / np.where(n == 0, 1, n * (n + 2)))
    k = n[None, :]
    m = n[:, None] - 2 * k
    re_I = np.where(m == 0, np.pi, -2.0 * np.sin(0.5 * np.pi * m) / np.where(m == 0, 1, m))
    weights = (-1.0) ** k * binom.pmf(k, n[:, None], 0.5 * (1.0 - zeta))  # 0 for k > n
    left = zeta / (n + 2) * np.sum(weights * re_I, axis=1)
    return right + left


@dataclass(frozen=True, eq=False)
class SeriesSolution:
    """P(·; ζ) on D(ζ) from the plain series, with the attributes of `unit.UnitSolution`.

    Attributes
    ----------
    zeta : float
    alpha : ndarray
        α_0..α_N (real), h = Σ α_n rⁿ cos nθ.
    V, x_min, P_min : float
        The contact-condition ratio min_{P<0} (1 − |s|²)/(−P), its minimiser (on
        y = 0, x < 0) and P there.
    IP, I0 : float
        ∫∫_D P dA (exact for the series) and ∫∫_D (1 − |s|²) dA.
    residual : float
        Max boundary misfit η on the dense check set; |P − P_exact| ≤ η in D
        (up to the sampling of the boundary).
    err_V, err_IP : float
        First-order error bounds from η' = RESIDUAL_SAFETY·η, as for
        `UnitSolution`: err_V = V η' / |P(x_min)|, err_IP = η' |D|.
    cond : float
        2-norm condition number of the collocation matrix (ratio of its extreme
        singular values).
    n_points : int
        Collocation points used (upper half boundary).
    """

    zeta: float
    alpha: np.ndarray
    V: float
    x_min: float
    P_min: float
    IP: float
    I0: float
    residual: float
    cond: float
    n_points: int

    @property
    def n_terms(self) -> int:
        return len(self.alpha) - 1

    @property
    def err_V(self) -> float:
        """First-order bound V η' / |P(x_min)| on the error of V (0 at ζ = 1, V = 1 exactly)."""
        return 0.0 if self.zeta == 1.0 else self.V * RESIDUAL_SAFETY * self.residual / abs(self.P_min)

    @property
    def err_IP(self) -> float:
        """η' |D|, the maximum-principle bound on the error of IP."""
        return RESIDUAL_SAFETY * self.residual * domain.area(self.zeta)

    def analytic(self, z) -> np.ndarray:
        """f(z) = Σ α_n zⁿ (complex); h = Re f."""
        return npoly.polyval(np.asarray(z, dtype=complex), self.alpha)

    def P(self, z):
        """P at complex points z (inside D; no check)."""
        z = np.asarray(z, dtype=complex)
        return -z.real * np.abs(z) ** 2 + self.analytic(z).real

    def grad_P(self, z):
        """(∂P/∂x, ∂P/∂y) at complex points z."""
        z = np.asarray(z, dtype=complex)
        x, y = z.real, z.imag
        fp = npoly.polyval(z, npoly.polyder(self.alpha))
        return -3 * x**2 - y**2 + fp.real, -2 * x * y - fp.imag

    @cached_property
    def J(self) -> float:
        """∫∫_D |P x| dA (same rule as `UnitSolution.J`)."""
        return _abs_moment(self)


def fit_series(zeta: float, n_terms: int):
    """Least-squares α_0..α_N; returns (alpha, residual, cond, n_points)."""
    Z = collocation_points(zeta, n_terms)
    A = np.vander(Z, n_terms + 1, increasing=True).real  # rⁿ cos nθ
    alpha, _, _, sv = scipy.linalg.lstsq(A, _data(Z), check_finite=False)
    zc = check_points(zeta)
    residual = float(np.max(np.abs(npoly.polyval(zc, alpha).real - _data(zc))))
    return alpha, residual, float(sv[0] / sv[-1]), len(Z)


def solve_unit_series(zeta, n_terms) -> SeriesSolution:
    """Solve the unit problem on D(ζ) with the paper's plain harmonic series.

    Parameters
    ----------
    zeta : float
        Asymmetry of the domain, in (0, 1].
    n_terms : int
        N, the highest degree of the series h = Σ_{n=0}^{N} α_n rⁿ cos nθ
        (N + 1 coefficients), in [1, MAX_TERMS].

    Returns
    -------
    SeriesSolution

    Raises
    ------
    ValueError
        For ζ outside (0, 1] or N outside [1, MAX_TERMS].
    poroslide.contact.ContactSolverError
        If P ≥ 0 along the trailing axis (ζ at or below ζ∞), as `solve_unit`.

    Notes
    -----
    The coefficients minimise Σ (h − r³ cos θ)² over `collocation_points`
    (equispaced in the boundary parameter, ``OVERSAMPLING`` points per unknown),
    solved by SVD-based least squares on the unscaled monomial matrix. V is the
    minimum of (1 − x²)/(−P) on the trailing axis found as in `solve_unit`;
    IP = −∫∫ x|s|² + Σ α_n m_n with the exact moments of `monomial_moments`.
    At ζ = 1 the fit reproduces P = x(1 − |s|²) to rounding (α_1 = 1); there the
    minimiser of the ratio is the boundary point x = −1, where it is 0/0 and
    rounding in P decides a sampled minimum, so its limit V = 1 is returned
    (x_min = −1, P_min = 0), as in `unit.DiskSolution`.

    Examples
    --------
    >>> sol = solve_unit_series(1.0, 10)
    >>> float(round(sol.alpha[1], 12)), bool(sol.residual < 1e-14)
    (1.0, True)
    """
    zeta = _checks.in_interval("zeta", zeta, 0.0, 1.0)
    n_terms = _check_terms(n_terms)
    alpha, residual, cond, m = fit_series(zeta, n_terms)

    def P(z):
        return -z.real * np.abs(z) ** 2 + npoly.polyval(z, alpha).real

    if zeta == 1.0:  # minimiser at the boundary point −1, where the ratio is 0/0
        V, xm, pm = 1.0, -1.0, 0.0
    else:
        V, xm, pm = _axis_minimum(zeta, P)
    IP = -domain.integral_x_r2(zeta) + float(monomial_moments(zeta, n_terms) @ alpha)
    return SeriesSolution(
        zeta, alpha, float(V), float(xm), float(pm), IP, domain.integral_network(zeta), residual, cond, m
    )


def _check_terms(n_terms) -> int:
    if isinstance(n_terms, bool) or not isinstance(n_terms, (int, np.integer)):
        raise ValueError(f"n_terms must be an integer in [1, {MAX_TERMS}], got {n_terms!r}")
    if not 1 <= n_terms <= MAX_TERMS:
        raise ValueError(f"n_terms must be an integer in [1, {MAX_TERMS}], got {n_terms!r}")
    return int(n_terms)
