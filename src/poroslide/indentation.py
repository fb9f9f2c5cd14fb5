"""Static indentation of a thin poroelastic film by a rigid sphere (paper, Appendix A).

Under a constant load Fn, the indentation depth δ(t) obeys the creep law

    t/τ = artanh(u) − u,   u = δ/δ∞,

with δ∞ = (Fn e0 / (π R Ẽ))^½, a0 = (2 R δ∞)^½ = (4 R e0 Fn / (π Ẽ))^¼,
τ = a0² / (4 κ Ẽ), and the contact radius a = (2 R δ)^½. The law follows from
Darcy flow in the thin film, ∂ε/∂t = −κ∇²p with uniform strain rate in the
contact, and the force balance Fn = ∫∫σ dA; the tests integrate that ODE
independently.

The inversion u(s), s = t/τ, spans s = 1e-12 (u ≈ (3s)^⅓) to s = 1e3, where
1 − u ≈ 2 e^{−2(s+1)} underflows near s ≈ 354. Three regimes, each free of
cancellation:

- u ≤ 1/2: Newton on the series artanh(u) − u = Σ_{k≥1} u^{2k+1}/(2k+1);
- 1/2 < u, s < 3: Newton on x − tanh x = s with x = artanh u, then
  u = tanh x and 1 − u = 2/(1 + e^{2x});
- s ≥ 3: the deficit D = 1 − u solves D = 2q e^{2D}/(1 + q e^{2D}) with
  q = e^{−2} e^{−2s} (because x = s + 1 − D), iterated by Newton, so that D
  keeps full relative precision where x itself cannot.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import _checks

#: u at which the small-s series hands over to the x = artanh(u) Newton.
_U_SERIES = 0.5
_S_SERIES = float(np.arctanh(0.5) - 0.5)  # s at u = 1/2, ≈ 0.0493
#: s above which the deficit iteration is used.
_S_DEFICIT = 3.0
#: terms in the series (u² ≤ 1/4: the tail is below 4^-30).
_N_SERIES = 30
_NEWTON_ITERATIONS = 8
_SERIES_COEF = 1.0 / (2 * np.arange(1, _N_SERIES + 1) + 1)  # 1/3, 1/5, …
#: Newton stops once every step is below this fraction of its iterate: the step before was then
#: already converged to rounding (quadratic convergence), so one more would change nothing.
_STEP_TOL = 4 * np.finfo(float).eps


@dataclass(frozen=True)
class StaticScales:
    """Scales of the static contact at load Fn (SI units; arrays broadcast).

    Attributes
    ----------
    delta_inf : equilibrium depth δ∞ [m]
    a0 : equilibrium contact radius [m]
    tau : poroelastic time τ = a0²/(4κẼ) [s]
    v_c : critical velocity 4Ẽκ/a0 [m/s]
    p0 : pressure scale 2Fn/(π a0²) = Ẽ a0²/(2 R e0) [Pa]
    """

    delta_inf: np.ndarray
    a0: np.ndarray
    tau: np.ndarray
    v_c: np.ndarray
    p0: np.ndarray


def static_scales(R, e0, E_tilde, kappa, Fn) -> StaticScales:
    """δ∞, a0, τ, v_c and p0 from sphere radius R [m], film thickness e0 [m],
    oedometric modulus Ẽ [Pa], κ = permeability/viscosity [m⁴ N⁻¹ s⁻¹] and load Fn [N].

    Examples
    --------
    >>> from poroslide import paper
    >>> s = static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, 0.2)
    >>> round(float(s.a0) * 1e6, 1), round(float(s.tau), 2)
    (147.7, 23.05)
    """
    R = _checks.positive("R", R)
    e0 = _checks.positive("e0", e0)
    E = _checks.positive("E_tilde", E_tilde)
    kappa = _checks.positive("kappa", kappa)
    Fn = _checks.positive("Fn", Fn)
    delta_inf = np.sqrt(Fn * e0 / (np.pi * R * E))
    a0 = np.sqrt(2 * R * delta_inf)
    tau = a0**2 / (4 * kappa * E)
    v_c = 4 * E * kappa / a0
    p0 = 2 * Fn / (np.pi * a0**2)
    return StaticScales(delta_inf, a0, tau, v_c, p0)


def material_constants(R, e0, Fn, a0, tau):
    """The inverse of `static_scales`: Ẽ [Pa] and κ [m⁴ N⁻¹ s⁻¹] from a0 [m] and τ [s] at load Fn [N].

    δ∞ = a0²/(2R), Ẽ = Fn e0/(π R δ∞²), κ = a0²/(4 τ Ẽ) (the same relations, solved the other way).

    Examples
    --------
    >>> from poroslide import paper
    >>> s = static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, 0.2)
    >>> E, kappa = material_constants(paper.R, paper.E0, 0.2, s.a0, s.tau)
    >>> round(float(E) / 1e6, 6), round(float(kappa) * 1e18, 6)
    (43.0, 5.5)
    """
    R = _checks.positive("R", R)
    e0 = _checks.positive("e0", e0)
    Fn = _checks.positive("Fn", Fn)
    a0 = _checks.positive("a0", a0)
    tau = _checks.positive("tau", tau)
    delta_inf = a0**2 / (2 * R)
    E = Fn * e0 / (np.pi * R * delta_inf**2)
    return E, a0**2 / (4 * tau * E)


def creep_time(u):
    """s = t/τ = artanh(u) − u for 0 ≤ u < 1, accurate to a few ulp (series for u ≤ 1/2)."""
    u = _checks.real_array("u", u)
    if ((u < 0) | (u >= 1)).any():
        bad = u[(u < 0) | (u >= 1)].flat[0]
        raise ValueError(f"u must be in [0, 1), got {float(bad)!r}")
    small = u <= _U_SERIES
    with np.errstate(divide="ignore"):
        big = np.arctanh(u) - u
    return np.where(small, _series(np.where(small, u, 0.0)), big)


def _series(u):
    """Σ_{k≥1} u^{2k+1}/(2k+1), truncated where u^{2k} < 1e-17 (u ≤ 1/2).

    The powers u^{2k} come from one cumulative product and the positive terms are summed from the
    smallest up (one array operation each instead of a loop over the terms): term k is below
    4^-k of the first, so the rounding of the later products does not reach the sum."""
    u2 = u * u
    top = float(np.max(u2, initial=0.0))
    n = _N_SERIES if top >= 0.25 else int(np.clip(np.ceil(-17 / np.log10(max(top, 1e-300))), 1, _N_SERIES))
    powers = np.cumprod(np.broadcast_to(u2[..., None], u2.shape + (n,)), axis=-1)
    return (powers[..., ::-1] * _SERIES_COEF[n - 1::-1]).sum(axis=-1) * u


def _invert(s):
    """(u, 1 − u) for s ≥ 0, elementwise."""
    u = np.empty_like(s)
    d = np.empty_like(s)

    lo = s <= _S_SERIES
    if lo.any():
        sl = s[lo]
        x = np.cbrt(3 * sl)  # u ≈ (3s)^⅓ (1 − (3s)^⅔/5)
        x = x * (1 - x * x / 5)
        for _ in range(_NEWTON_ITERATIONS):
            with np.errstate(divide="ignore", invalid="ignore"):
                step = np.where(x > 0, (_series(x) - sl) * (1 - x * x) / (x * x), 0.0)
            x = x - step
            if np.all(np.abs(step) <= _STEP_TOL * x):
                break
        u[lo] = x
        d[lo] = 1 - x

    mid = ~lo & (s < _S_DEFICIT)
    if mid.any():
        sm = s[mid]
        x = np.cbrt(3 * sm) + sm / (1 + sm)  # rough, Newton polishes
        x = np.maximum(x, np.arctanh(_U_SERIES))
        for _ in range(2 * _NEWTON_ITERATIONS):
            t = np.tanh(x)
            step = (x - t - sm) / (t * t)
            x = x - step
            if np.all(np.abs(step) <= _STEP_TOL * x):
                break
        u[mid] = np.tanh(x)
        d[mid] = 2 / (1 + np.exp(2 * x))

    hi = s >= _S_DEFICIT
    if hi.any():
        q = np.exp(-2.0) * np.exp(-2 * s[hi])  # 2s is exact: no rounding in the exponent
        D = 2 * q / (1 + q)
        for _ in range(_NEWTON_ITERATIONS):
            e = q * np.exp(2 * D)
            step = (D - 2 * e / (1 + e)) / (1 - 4 * e / (1 + e) ** 2)
            D = D - step
            if np.all(np.abs(step) <= _STEP_TOL * D):
                break
        d[hi] = D
        u[hi] = 1 - D
    return u, d


def depth_fraction(s):
    """u = δ/δ∞ at s = t/τ ≥ 0: the inverse of the creep law t/τ = artanh(u) − u.

    Relative error ≤ 1e-14 for 1e-12 ≤ s ≤ 300 (checked against mpmath);
    monotone, u(0) = 0, u → 1.

    Parameters
    ----------
    s : array_like
        Normalized time t/τ, finite and ≥ 0 (inf gives u = 1).
    """
    s = _checks.nonnegative("s", s, finite=False)
    return _invert(np.atleast_1d(s).astype(float))[0].reshape(s.shape)[()]


def depth_deficit(s):
    """1 − u = 1 − δ/δ∞ at s = t/τ ≥ 0, without cancellation.

    ≈ 2 e^{−2(s+1)} for large s; underflows to 0 near s ≈ 354, never negative.
    """
    s = _checks.nonnegative("s", s, finite=False)
    return _invert(np.atleast_1d(s).astype(float))[1].reshape(s.shape)[()]


def contact_radius(t, scales: StaticScales, t0: float = 0.0):
    """a(t) = a0 √u((t − t0)/τ) [m]; 0 before loading (t ≤ t0)."""
    t = _checks.real_array("t", t)
    s = np.clip((t - t0) / scales.tau, 0.0, None)
    return scales.a0 * np.sqrt(depth_fraction(s))
