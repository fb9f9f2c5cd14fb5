"""Lightning + Vandermonde-with-Arnoldi harmonic solver on D(ζ).

A harmonic function h, even in y, is written as the real part of

    f(z) = Σ_k c_k q_k(z) + Σ_j [ c_j d_j/(z − p_j) + conj(c_j) d_j/(z − conj p_j) ],

where the q_k are the polynomials of a Vandermonde-with-Arnoldi basis (real
coefficients, because the sample points are symmetric under conjugation) and
the poles p_j = i(1 + β_j) cluster exponentially toward the junction z = i from
outside, β_j = L exp(−σ(√n − √j)) (tapered spacing). d_j = β_j scales each term
to O(1) on the boundary. The real coefficients are found by least squares on
boundary samples that cluster toward the junctions like the poles.

The fit evaluates the polynomial part in Newton form at the Leja points of the unit disk
(`_newton_form`: O(degree) per point; the Arnoldi recurrence, O(degree²), defines the basis and
checks it) and each pole pair with one complex division (`_pair_coefficients`).

Because h − h_exact is harmonic, the maximum principle bounds the error of h
everywhere in D by its largest misfit on ∂D; `HarmonicFit.residual` is that
misfit measured on a dense check set separate from the fitting samples.

References
----------
P. D. Brubeck, Y. Nakatsukasa, L. N. Trefethen, "Vandermonde with Arnoldi",
SIAM Rev. 63 (2021) 405–415, doi:10.1137/19M130100X.
A. Gopal, L. N. Trefethen, "Solving Laplace problems with corner
singularities via rational functions", SIAM J. Numer. Anal. 57 (2019)
2074–2094, doi:10.1137/19M125947X.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
import scipy.linalg

from . import quadrature
from .domain import front_arc, rear_arc

#: Tapering constant σ and outer pole distance L of the lightning poles.
SIGMA = 4.0
POLE_SCALE = 1.0


@dataclass(frozen=True)
class Resolution:
    """The size of the lightning basis: polynomial degree and number of poles per junction.

    Parameters
    ----------
    degree : int
        Degree of the Vandermonde-with-Arnoldi polynomial part.
    poles : int
        Lightning poles per junction (0, ±1), clustered exponentially toward it (`pole_offsets`).

    Examples
    --------
    >>> Resolution.for_rtol(1e-10)
    Resolution(degree=35, poles=35)
    """

    degree: int
    poles: int

    @classmethod
    def for_rtol(cls, rtol: float) -> Resolution:
        """A resolution expected to reach a boundary misfit ≲ 1e-2·rtol.

        Measured (``benchmarks/bench_contact.py``); the misfit is checked after each fit.

        Parameters
        ----------
        rtol : float
            Relative tolerance asked of the contact.

        Returns
        -------
        Resolution
            degree = poles = ⌈3.5 log10(1/rtol)⌉, clipped to [8, 48].
        """
        n = int(np.clip(np.ceil(3.5 * np.log10(1.0 / rtol)), 8, 48))
        return cls(degree=n, poles=n)

    def refined(self) -> Resolution:
        """The next finer resolution: six more degrees and six more poles.

        Returns
        -------
        Resolution
            The refined resolution.
        """
        return Resolution(self.degree + 6, self.poles + 6)


def pole_offsets(n: int, sigma: float = SIGMA, scale: float = POLE_SCALE) -> np.ndarray:
    """β_j = L exp(−σ(√n − √j)), j = 1..n: distances of the poles from i."""
    j = np.arange(1, n + 1)
    return scale * np.exp(-sigma * (np.sqrt(n) - np.sqrt(j)))


@lru_cache(maxsize=16)
def _sample_layout(n_poles: int, n_uniform: int):
    """What the fitting samples of `_upper_boundary_samples` share for every ζ: the front-arc
    points, the cos and sin of the rear-arc parameters, and the front rows of `_pole_terms`
    (read-only; cached per resolution)."""
    half = 0.5 * np.pi
    beta = pole_offsets(n_poles)
    cluster = np.concatenate([beta * f for f in (0.3, 1.0, 3.0)])
    cluster = cluster[cluster < half]
    phi = np.concatenate([np.linspace(0.0, half, n_uniform, endpoint=False), half - cluster])
    t = np.concatenate([np.linspace(half, np.pi, n_uniform + 1)[1:], half + cluster])
    front = front_arc(phi)
    out = (front, np.cos(t), np.sin(t), _pole_terms(front, 1j * (1.0 + beta), beta))
    for a in out:
        a.setflags(write=False)
    return out


def _upper_boundary_samples(zeta: float, beta: np.ndarray, n_uniform: int) -> np.ndarray:
    """Samples on the upper half of ∂D, clustered toward i like the poles."""
    front, cos_t, sin_t, _ = _sample_layout(len(beta), n_uniform)
    return np.concatenate([front, zeta * cos_t + 1j * sin_t, [1j]])


def _arnoldi(Z: np.ndarray, degree: int):
    """Vandermonde-with-Arnoldi basis Q (len(Z) × degree+1) and Hessenberg H.

    Z holds the upper half of a conjugation-symmetric point set; inner products
    are Re Σ_Z p conj(q), which equal (half) those over the whole symmetric set
    for polynomials with real coefficients, so H is real and every q_k has real
    coefficients. Classical Gram–Schmidt with one reorthogonalisation (CGS2).
    """
    M = len(Z)
    # rows of Qt are the basis vectors; their real views (2M reals) make Re Q^H q and the
    # update real matrix-vector products over contiguous rows
    Qt = np.empty((degree + 1, M), dtype=complex)
    Qv = Qt.view(float)
    H = np.zeros((degree + 1, degree))
    Qt[0] = 1.0
    for k in range(degree):
        q = Z * Qt[k]
        qv = q.view(float)
        for _ in range(2):
            c = (Qv[: k + 1] @ qv) / M  # Re Q^H q
            H[: k + 1, k] += c
            qv -= c @ Qv[: k + 1]
        H[k + 1, k] = np.sqrt((qv @ qv) / M)
        np.divide(q, H[k + 1, k], out=Qt[k + 1])
    return Qt.T, H


def _arnoldi_eval(z: np.ndarray, H: np.ndarray) -> np.ndarray:
    """The Arnoldi polynomials q_k at new points z (and their derivatives)."""
    degree = H.shape[1]
    Q = np.empty((len(z), degree + 1), dtype=complex)
    Q[:, 0] = 1.0
    for k in range(degree):
        q = z * Q[:, k] - Q[:, : k + 1] @ H[: k + 1, k]
        Q[:, k + 1] = q / H[k + 1, k]
    return Q


def _pole_terms(z: np.ndarray, poles: np.ndarray, beta: np.ndarray, power: int = 1):
    """Complex basis terms of the pole pairs (two real unknowns per pair).

    power = 1 gives the terms themselves, power = 2 their z-derivatives.
    """
    # 1/(z − p) by division, and its square by a product: `** power` on complex arrays
    # calls the general complex power, about 20 times slower.
    ra = 1.0 / (z[:, None] - poles[None, :])
    rb = 1.0 / (z[:, None] - np.conj(poles)[None, :])
    if power == 2:
        ra, rb = ra * ra, rb * rb
    a, b = beta[None, :] * ra, beta[None, :] * rb
    sign = -1.0 if power == 2 else 1.0
    return sign * np.concatenate([a + b, 1j * (a - b)], axis=1)


#: Points per block of `_evaluate` (the arrays of one block stay in cache).
EVAL_BLOCK = 2048
#: Up to this many points × pole pairs, `_evaluate` sums the poles as one matrix product
#: (fewer, larger numpy operations; faster for the small point sets of the root finds).
POLE_MATRIX_MAX = 20_000


@lru_cache(maxsize=8)
def _leja_points(m: int) -> np.ndarray:
    """The first m Leja points of the unit disk from z = 1: exp(2πi v_k), v_k the base-2 van der
    Corput sequence (0, 1/2, 1/4, 3/4, …; read-only, cached). D(ζ) lies in the closed unit disk,
    its front arc on the unit circle."""
    v = np.zeros(m)
    k = np.arange(m)
    f = 0.5
    while np.any(k):
        v += f * (k & 1)
        k >>= 1
        f *= 0.5
    out = np.exp(2j * np.pi * v)
    out.setflags(write=False)
    return out


def _newton_form(H: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The polynomial part p = Σ c_k q_k of a fit in Newton form at the Leja points of the unit
    disk: (nodes z_j, divided differences a_j), p(z) = a_0 + (z − z_0)(a_1 + (z − z_1)(a_2 + …)).

    Evaluating it costs O(degree) per point against O(degree²) for the Arnoldi recurrence.
    Newton interpolation at Leja points is stable on the disk (L. Reichel, "Newton interpolation
    at Leja points", BIT 30 (1990) 332–346), and |p| ≤ 1 on the unit circle for these fits:
    measured against the recurrence on and inside ∂D(ζ), |Δp| ≤ 3.3e-15 for ζ from 0.4 to
    0.99 and degree 35 to 48 (tests/test_contact.py checks it).
    """
    nodes = _leja_points(H.shape[1] + 1)
    a = (_arnoldi_eval(nodes, H) @ c).astype(complex)
    m = len(nodes)
    for j in range(1, m):
        a[j:] = (a[j:] - a[j - 1 : m - 1]) / (nodes[j:] - nodes[: m - j])
    return nodes, a


def _pair_coefficients(coef_poles, poles, beta):
    """(s, A, B) of the pole pairs: with p = i s (poles on the imaginary axis) and γ = c₁ + i c₂
    the pair's two real unknowns (`coef_poles` holds the c₁ of all pairs, then the c₂),
    β (γ/(z − p) + γ̄/(z − p̄)) = (A z − B) / ((z − p)(z − p̄)), A = 2 Re βγ, B = 2 s Im βγ:
    one complex division per pair instead of two."""
    n = len(poles)
    g = beta * (coef_poles[:n] + 1j * coef_poles[n:])
    s = poles.imag
    return s, 2.0 * g.real, 2.0 * s * g.imag


#: Up to this many points, `_evaluate` works in Python complex scalars (no numpy call overhead:
#: the root finds' one-point evaluations).
SCALAR_MAX = 2


def _evaluate_scalars(z, nodes, newton, pairs, derivative, both):
    s, A, B = (v.tolist() for v in pairs)
    nodes, newton = nodes.tolist(), newton.tolist()
    out, out_d = [], []
    for zz in z.tolist():
        f, fp = newton[-1], 0j
        for zk, ak in zip(nodes[-2::-1], newton[-2::-1], strict=True):
            t = zz - zk
            fp = fp * t + f
            f = f * t + ak
        for sj, aj, bj in zip(s, A, B, strict=True):
            r = 1.0 / ((zz - 1j * sj) * (zz + 1j * sj))
            u = (aj * zz - bj) * r
            f += u
            fp += (aj - 2.0 * zz * u) * r
        out.append(f)
        out_d.append(fp)
    out, out_d = np.array(out, dtype=complex), np.array(out_d, dtype=complex)
    if both:
        return out, out_d
    return out_d if derivative else out


def _evaluate(z, nodes, newton, pairs, *, derivative: bool, both: bool = False):
    """f(z), or f'(z), or both (`both`), of a `HarmonicFit`: its polynomial part in Newton form
    (`nodes`, `newton`; see `_newton_form`), and its pole pairs (`pairs` = (s, A, B) of
    `_pair_coefficients`).

    In blocks of EVAL_BLOCK points; up to SCALAR_MAX points in Python scalars.
    """
    derivative = derivative or both
    if len(z) <= SCALAR_MAX:
        return _evaluate_scalars(z, nodes, newton, pairs, derivative, both)
    s, A, B = pairs
    last = newton[-1]
    out = np.empty(len(z), dtype=complex)
    out_d = np.empty(len(z) if both else 0, dtype=complex)  # filled (and returned) only when both
    for k in range(0, len(z), EVAL_BLOCK):
        zb = z[k : k + EVAL_BLOCK]
        f = np.full(len(zb), last, dtype=complex)
        fp = np.zeros(len(zb), dtype=complex) if derivative else None
        t = np.empty_like(f)
        for zk, ak in zip(nodes[-2::-1], newton[-2::-1], strict=True):
            np.subtract(zb, zk, out=t)
            if derivative:
                fp *= t
                fp += f
            f *= t
            f += ak
        if len(zb) * len(s) <= POLE_MATRIX_MAX:
            # (z − p)(z − p̄) as a product: no cancellation next to the poles
            R = 1.0 / ((zb[:, None] - 1j * s[None, :]) * (zb[:, None] + 1j * s[None, :]))
            RA, RB = R @ A, R @ B
            f += zb * RA - RB
            if derivative:
                R2 = R * R
                fp += RA - 2.0 * zb * (zb * (R2 @ A) - R2 @ B)
        else:
            for sj, aj, bj in zip(s, A, B, strict=True):
                r = 1.0 / ((zb - 1j * sj) * (zb + 1j * sj))
                u = (aj * zb - bj) * r
                f += u
                if derivative:
                    fp += (aj - 2.0 * zb * u) * r
        if both:
            out[k : k + EVAL_BLOCK], out_d[k : k + EVAL_BLOCK] = f, fp
        else:
            out[k : k + EVAL_BLOCK] = fp if derivative else f
    return (out, out_d) if both else out


@dataclass(frozen=True, eq=False)
class HarmonicFit:
    """h = Re f on D(ζ), fitted to boundary data; immutable.

    Attributes
    ----------
    zeta, resolution : the domain and basis size.
    residual : max |h − data| on a dense boundary check set (error bound in D).

    The real coefficients `coef` multiply complex basis terms in `analytic`;
    the least-squares matrix is ill-conditioned, as usual for lightning bases,
    but the fit is backward stable and `residual` measures what matters.
    """

    zeta: float
    resolution: Resolution
    H: np.ndarray
    poles: np.ndarray
    beta: np.ndarray
    coef: np.ndarray
    residual: float
    #: the form `_evaluate` uses, made once by `fit_harmonic`: the polynomial part in Newton form
    #: (`_newton_form`: Leja nodes and divided differences) and the pole pairs' (s, A, B)
    #: (`_pair_coefficients`)
    nodes: np.ndarray
    newton: np.ndarray
    pairs: tuple
    #: f at the upper-half nodes of `quadrature.boundary_rule(zeta)` (None if not kept)
    boundary_f: np.ndarray | None = None
    #: f at the `extra` points of `fit_harmonic` (None if none were asked for)
    extra_f: np.ndarray | None = None

    def _evaluate(self, z, derivative: bool, both: bool = False):
        z = np.asarray(z, dtype=complex)
        out = _evaluate(z.ravel(), self.nodes, self.newton, self.pairs, derivative=derivative, both=both)
        return tuple(v.reshape(z.shape) for v in out) if both else out.reshape(z.shape)

    def analytic(self, z) -> np.ndarray:
        """f(z) (complex), whose real part is h."""
        return self._evaluate(z, derivative=False)

    def derivative(self, z) -> np.ndarray:
        """f'(z); ∂h/∂x = Re f', ∂h/∂y = −Im f'."""
        return self._evaluate(z, derivative=True)

    def analytic_and_derivative(self, z) -> tuple[np.ndarray, np.ndarray]:
        """(f(z), f'(z)) in one pass."""
        return self._evaluate(z, derivative=True, both=True)

    def __call__(self, z) -> np.ndarray:
        return self.analytic(z).real


def check_points(zeta: float) -> np.ndarray:
    """Upper half of ∂D, graded toward the junction down to 1e-14, for residuals.

    About five times denser than the fitting samples; the fits are even in y
    by construction, so the upper half suffices. The misfit between samples can
    exceed the sampled maximum slightly (measured: < 1%), hence the factor
    `unit.RESIDUAL_SAFETY` in the error bounds.
    """
    half = 0.5 * np.pi
    d = np.concatenate([np.logspace(-14, np.log10(half), 300), np.linspace(0, half, 721)[1:-1]])
    return np.concatenate([front_arc(half - d), rear_arc(half + d, zeta), [1.0, -zeta + 0j]])


#: Log-graded and even samples per arc of the fit's check set (`fit_check_points`).
CHECK_LOG, CHECK_EVEN = 75, 181


@lru_cache(maxsize=1)
def _check_layout():
    """The ζ-independent part of `fit_check_points`: front-arc points, cos and sin of the rear
    parameters."""
    half = 0.5 * np.pi
    d = np.concatenate([np.logspace(-14, np.log10(half), CHECK_LOG), np.linspace(0, half, CHECK_EVEN)[1:-1]])
    return front_arc(half - d), np.cos(half + d), np.sin(half + d)


@lru_cache(maxsize=64)
def fit_check_points(zeta: float) -> tuple[np.ndarray, int]:
    """The check set of `fit_harmonic`: the upper-half nodes of `quadrature.boundary_rule`
    (where `solve_unit` needs f for IP anyway) followed by a graded set like `check_points`
    at a quarter of its density; returns (points, number of boundary-rule nodes first).

    Measured against 20 400 graded samples per arc (ζ from 0.999 to 0.395, n = 12…48, misfits
    above 1e-13): the sampled maximum is ≥ 0.90 of the dense one (`check_points`: ≥ 0.99), well
    inside the factor `unit.RESIDUAL_SAFETY` = 2 of the error bounds.
    """
    zb, _ = quadrature.boundary_rule(zeta)
    upper = zb[zb.imag > 0]
    front, cos_t, sin_t = _check_layout()
    z = np.concatenate([upper, front, zeta * cos_t + 1j * sin_t, [1.0, -zeta + 0j]])
    z.setflags(write=False)
    return z, len(upper)


def uniform_samples(degree: int) -> int:
    """Evenly spaced fitting samples per arc (besides those clustered toward the junctions).

    Measured over 33 ζ from 1 − 1e-8 to ζ∞ + 1e-6 at degree 21–48: 3·degree + 20 leaves the
    misfit where 4·degree + 40 (the earlier choice, 30 % more rows) had it (median ratio
    1.00–1.07, the largest misfit of each degree within 4 %; larger ratios only where both are
    rounding, ≤ 3e-15).
    """
    return 3 * degree + 20


def fit_harmonic(zeta: float, data, resolution: Resolution, *, n_uniform: int | None = None,
                 extra=None) -> HarmonicFit:
    """Least-squares lightning fit of h = data(z) on ∂D(ζ).

    `data` maps complex boundary points to real values and must be even in y. The fit
    keeps f at the upper-half nodes of `quadrature.boundary_rule` (`HarmonicFit.boundary_f`),
    evaluated with its check set, and at the points `extra` if given (`HarmonicFit.extra_f`).
    """
    beta = pole_offsets(resolution.poles)
    poles = 1j * (1.0 + beta)
    if n_uniform is None:
        n_uniform = uniform_samples(resolution.degree)
    Z = _upper_boundary_samples(zeta, beta, n_uniform)
    Q, H = _arnoldi(Z, resolution.degree)
    front_terms = _sample_layout(len(beta), n_uniform)[3]  # the front rows do not depend on ζ
    nf = len(front_terms)
    terms = np.concatenate([front_terms, _pole_terms(Z[nf:], poles, beta)])
    A = np.concatenate([Q, terms], axis=1).real
    coef, *_ = scipy.linalg.lstsq(A, data(Z), lapack_driver="gelsy", check_finite=False)
    nodes, newton = _newton_form(H, coef[: resolution.degree + 1])
    pairs = _pair_coefficients(coef[resolution.degree + 1 :], poles, beta)
    fit = HarmonicFit(zeta, resolution, H, poles, beta, coef.astype(complex), np.nan, nodes, newton, pairs)
    zc, nb = fit_check_points(zeta)
    nc = len(zc)
    f = fit.analytic(zc if extra is None else np.concatenate([zc, np.ravel(extra)]))
    f.setflags(write=False)
    return replace(fit, residual=float(np.max(np.abs(f[:nc].real - data(zc)))), boundary_f=f[:nb],
                   extra_f=None if extra is None else f[nc:])
