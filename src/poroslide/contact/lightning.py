"""Lightning + Vandermonde-with-Arnoldi harmonic solver on D(ζ).

A harmonic function h, even in y, is written as the real part of

    f(z) = Σ_k c_k q_k(z) + Σ_j [ c_j d_j/(z − p_j) + conj(c_j) d_j/(z − conj p_j) ],

where the q_k are the polynomials of a Vandermonde-with-Arnoldi basis (real
coefficients, because the sample points are symmetric under conjugation) and
the poles p_j = i(1 + β_j) cluster exponentially toward the junction z = i from
outside, β_j = L exp(−σ(√n − √j)) (tapered spacing). d_j = β_j scales each term
to O(1) on the boundary. The real coefficients are found by least squares on
boundary samples that cluster toward the junctions like the poles.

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
    """Basis size: polynomial degree and number of poles per junction."""

    degree: int
    poles: int

    @classmethod
    def for_rtol(cls, rtol: float) -> "Resolution":
        """A resolution expected to reach boundary misfit ≲ 1e-2·rtol (measured,
        see benchmarks/bench_contact.py); the misfit is checked after each fit."""
        n = int(np.clip(np.ceil(3.5 * np.log10(1.0 / rtol)), 8, 48))
        return cls(degree=n, poles=n)

    def refined(self) -> "Resolution":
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
    Q = np.empty((M, degree + 1), dtype=complex)
    H = np.zeros((degree + 1, degree))
    Q[:, 0] = 1.0
    for k in range(degree):
        q = Z * Q[:, k]
        for _ in range(2):
            c = (np.conj(q) @ Q[:, : k + 1]).real / M  # Re Q^H q, conjugating the vector, not Q
            H[: k + 1, k] += c
            q = q - Q[:, : k + 1] @ c
        H[k + 1, k] = np.sqrt(np.vdot(q, q).real / M)
        Q[:, k + 1] = q / H[k + 1, k]
    return Q, H


def _arnoldi_eval(z: np.ndarray, H: np.ndarray) -> np.ndarray:
    """The Arnoldi polynomials q_k at new points z (and their derivatives)."""
    degree = H.shape[1]
    Q = np.empty((len(z), degree + 1), dtype=complex)
    Q[:, 0] = 1.0
    for k in range(degree):
        q = z * Q[:, k] - Q[:, : k + 1] @ H[: k + 1, k]
        Q[:, k + 1] = q / H[k + 1, k]
    return Q


def _arnoldi_eval_derivative(z: np.ndarray, H: np.ndarray) -> np.ndarray:
    degree = H.shape[1]
    Q = np.empty((len(z), degree + 1), dtype=complex)
    D = np.zeros_like(Q)
    Q[:, 0] = 1.0
    for k in range(degree):
        Q[:, k + 1] = (z * Q[:, k] - Q[:, : k + 1] @ H[: k + 1, k]) / H[k + 1, k]
        D[:, k + 1] = (Q[:, k] + z * D[:, k] - D[:, : k + 1] @ H[: k + 1, k]) / H[k + 1, k]
    return D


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


#: Points per block of `_evaluate` (the basis of one block stays in cache).
EVAL_BLOCK = 2048
#: Up to this many points × pole terms, `_evaluate` sums the poles as one matrix product
#: (fewer, larger numpy operations; faster for the small point sets of the root finds).
POLE_MATRIX_MAX = 40_000


def _evaluate(z, H, coef, poles, beta, *, derivative: bool, both: bool = False):
    """f(z), or f'(z), or both (`both`), of real coefficients `coef` on the basis of `HarmonicFit`.

    Sums term by term, without forming the basis matrix of all points: the Arnoldi
    recurrence for the polynomial part, in blocks of EVAL_BLOCK points (memory
    O(degree · EVAL_BLOCK)), and each pole pair as β (γ/(z − p) + γ̄/(z − p̄)) with
    γ = c₁ + i c₂ (the two real unknowns of the pair).
    """
    derivative = derivative or both
    degree = H.shape[1]
    n = len(poles)
    c = coef[: degree + 1]
    gb = beta * (coef[degree + 1 : degree + 1 + n] + 1j * coef[degree + 1 + n :])
    p_all, g_all = np.concatenate([poles, np.conj(poles)]), np.concatenate([gb, np.conj(gb)])
    cols = [(H[: k + 1, k], H[k + 1, k]) for k in range(degree)]
    out = np.empty(len(z), dtype=complex)
    out_d = np.empty(len(z), dtype=complex) if both else None
    for s in range(0, len(z), EVAL_BLOCK):
        zb = z[s : s + EVAL_BLOCK]
        # the real coefficients of the recurrence act on real and imaginary parts alike: real
        # views (degree + 1, 2 × points) halve the work of the products with H
        Q = np.empty((degree + 1, len(zb)), dtype=complex)
        Qv = Q.view(float)
        Q[0] = 1.0
        if derivative:
            D = np.empty_like(Q)
            Dv = D.view(float)
            D[0] = 0.0
        for k, (hk, hd) in enumerate(cols):
            np.multiply(zb, Q[k], out=Q[k + 1])
            Qv[k + 1] -= hk @ Qv[: k + 1]
            Qv[k + 1] /= hd
            if derivative:
                np.multiply(zb, D[k], out=D[k + 1])
                D[k + 1] += Q[k]
                Dv[k + 1] -= hk @ Dv[: k + 1]
                Dv[k + 1] /= hd
        f = (c @ Qv).view(complex) if (both or not derivative) else None
        fp = (c @ Dv).view(complex) if derivative else None
        if len(zb) * len(p_all) <= POLE_MATRIX_MAX:
            R = 1.0 / (zb[:, None] - p_all[None, :])
            if f is not None:
                f += R @ g_all
            if fp is not None:
                fp -= (R * R) @ g_all
        else:
            for p, g in zip(p_all, g_all):
                r = 1.0 / (zb - p)
                if f is not None:
                    f += g * r
                if fp is not None:
                    fp -= g * (r * r)
        if both:
            out[s : s + EVAL_BLOCK], out_d[s : s + EVAL_BLOCK] = f, fp
        else:
            out[s : s + EVAL_BLOCK] = fp if derivative else f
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
    #: f at the upper-half nodes of `quadrature.boundary_rule(zeta)` (None if not kept)
    boundary_f: np.ndarray | None = None

    def analytic(self, z) -> np.ndarray:
        """f(z) (complex), whose real part is h."""
        z = np.asarray(z, dtype=complex)
        return _evaluate(z.ravel(), self.H, self.coef.real, self.poles, self.beta, derivative=False).reshape(z.shape)

    def derivative(self, z) -> np.ndarray:
        """f'(z); ∂h/∂x = Re f', ∂h/∂y = −Im f'."""
        z = np.asarray(z, dtype=complex)
        return _evaluate(z.ravel(), self.H, self.coef.real, self.poles, self.beta, derivative=True).reshape(z.shape)

    def analytic_and_derivative(self, z) -> tuple[np.ndarray, np.ndarray]:
        """(f(z), f'(z)) in one pass of the recurrence."""
        z = np.asarray(z, dtype=complex)
        f, fp = _evaluate(z.ravel(), self.H, self.coef.real, self.poles, self.beta, derivative=True, both=True)
        return f.reshape(z.shape), fp.reshape(z.shape)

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


def fit_harmonic(zeta: float, data, resolution: Resolution, *, n_uniform: int | None = None) -> HarmonicFit:
    """Least-squares lightning fit of h = data(z) on ∂D(ζ).

    `data` maps complex boundary points to real values and must be even in y. The fit
    keeps f at the upper-half nodes of `quadrature.boundary_rule` (`HarmonicFit.boundary_f`),
    evaluated with its check set.
    """
    beta = pole_offsets(resolution.poles)
    poles = 1j * (1.0 + beta)
    if n_uniform is None:
        n_uniform = 4 * resolution.degree + 40
    Z = _upper_boundary_samples(zeta, beta, n_uniform)
    Q, H = _arnoldi(Z, resolution.degree)
    front_terms = _sample_layout(len(beta), n_uniform)[3]  # the front rows do not depend on ζ
    nf = len(front_terms)
    terms = np.concatenate([front_terms, _pole_terms(Z[nf:], poles, beta)])
    A = np.concatenate([Q, terms], axis=1).real
    coef, *_ = scipy.linalg.lstsq(A, data(Z), lapack_driver="gelsy", check_finite=False)
    fit = HarmonicFit(zeta, resolution, H, poles, beta, coef.astype(complex), np.nan)
    zc, nb = fit_check_points(zeta)
    f = fit.analytic(zc)
    f.setflags(write=False)
    return replace(fit, residual=float(np.max(np.abs(f.real - data(zc)))), boundary_f=f[:nb])
