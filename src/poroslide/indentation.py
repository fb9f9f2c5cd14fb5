"""Static indentation of a thin poroelastic film by a rigid sphere (paper, Appendix A).

Under a constant load Fn, the indentation depth δ(t) obeys the creep law

    t/τ = artanh(u) − u,   u = δ/δ∞,

with δ∞ = (Fn e0 / (π R Ẽ))^½, a0 = (2 R δ∞)^½ = (4 R e0 Fn / (π Ẽ))^¼,
τ = a0² / (4 κ Ẽ), and the contact radius a = (2 R δ)^½. The law follows from
Darcy flow in the thin film, ∂ε/∂t = −κ∇²p with uniform strain rate in the
contact, and the force balance Fn = ∫∫σ dA; the tests integrate that ODE
independently.

The inversion u(s), s = t/τ, spans s = 1e-12 (u ≈ (3s)^⅓) to s = 1e3, where
1 − u ≈ 2 e^{−2(s+1)} leaves the normal floating-point range near s ≈ 354 and is 0
from s ≈ 372. Three regimes, each free of cancellation:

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

    Made by `static_scales` (or `poroslide.material.Material.scales`); each field has the
    shape of the load(s) given.

    Parameters
    ----------
    delta_inf : numpy.ndarray
        Equilibrium depth δ∞ = (Fn e0/(π R Ẽ))^½ [m].
    a0 : numpy.ndarray
        Equilibrium contact radius a0 = (2 R δ∞)^½ [m].
    tau : numpy.ndarray
        Poroelastic time τ = a0²/(4κẼ) [s].
    v_c : numpy.ndarray
        Critical velocity v_c = 4Ẽκ/a0 = a0/τ [m/s], where Pe = 1 on the static contact.
    p0 : numpy.ndarray
        Pressure scale 2Fn/(π a0²) = Ẽ a0²/(2 R e0) [Pa] of the normalized p̄, σ̄.
    """

    delta_inf: np.ndarray
    a0: np.ndarray
    tau: np.ndarray
    v_c: np.ndarray
    p0: np.ndarray


def static_scales(R, e0, E_tilde, kappa, Fn) -> StaticScales:
    """The scales of the static contact: δ∞, a0, τ, v_c and p0 (MODEL §1, §2).

    δ∞ = (Fn e0/(π R Ẽ))^½, a0 = (2 R δ∞)^½ = (4 R e0 Fn/(π Ẽ))^¼, τ = a0²/(4κẼ),
    v_c = 4Ẽκ/a0, p0 = 2Fn/(π a0²). This is the one place the library computes them.

    Parameters
    ----------
    R : float or array_like
        Sphere radius [m], > 0.
    e0 : float or array_like
        Swollen film thickness [m], > 0.
    E_tilde : float or array_like
        Oedometric modulus Ẽ [Pa], > 0.
    kappa : float or array_like
        κ = permeability/viscosity [m⁴ N⁻¹ s⁻¹], > 0.
    Fn : float or array_like
        Normal load(s) [N], > 0.

    Returns
    -------
    StaticScales
        δ∞ [m], a0 [m], τ [s], v_c [m/s], p0 [Pa], broadcast over the arguments.

    Raises
    ------
    ValueError
        If an argument is not finite and > 0.

    See Also
    --------
    material_constants : The inverse: Ẽ and κ from a0 and τ.
    poroslide.material.Material.scales : The same for a `~poroslide.material.Material`.

    Examples
    --------
    The paper's set-up at 200 mN:

    >>> from poroslide import paper
    >>> s = static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, 0.2)
    >>> print(f"a0 = {float(s.a0) * 1e6:.1f} µm, tau = {float(s.tau):.2f} s")
    a0 = 147.7 µm, tau = 23.05 s
    >>> print(f"v_c = {float(s.v_c) * 1e6:.2f} µm/s")
    v_c = 6.41 µm/s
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
    """The inverse of `static_scales`: Ẽ and κ from the static radius a0 and the time τ at a load.

    δ∞ = a0²/(2R), Ẽ = Fn e0/(π R δ∞²), κ = a0²/(4 τ Ẽ) (the same relations, solved the other way).

    Parameters
    ----------
    R : float or array_like
        Sphere radius [m], > 0.
    e0 : float or array_like
        Swollen film thickness [m], > 0.
    Fn : float or array_like
        Normal load [N], > 0.
    a0 : float or array_like
        Equilibrium contact radius [m], > 0.
    tau : float or array_like
        Poroelastic time [s], > 0.

    Returns
    -------
    E_tilde : float or numpy.ndarray
        Oedometric modulus Ẽ [Pa].
    kappa : float or numpy.ndarray
        κ = permeability/viscosity [m⁴ N⁻¹ s⁻¹].

    Raises
    ------
    ValueError
        If an argument is not finite and > 0.

    See Also
    --------
    static_scales : The forward relations.
    poroslide.fitting.fit_load : a0 (through δ∞) and τ fitted to a curve a(t).

    Examples
    --------
    >>> from poroslide import paper
    >>> s = static_scales(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA, 0.2)
    >>> E, kappa = material_constants(paper.R, paper.E0, 0.2, s.a0, s.tau)
    >>> print(f"{float(E) / 1e6:.6f} MPa, {float(kappa) * 1e18:.6f}e-18 m⁴/(N s)")
    43.000000 MPa, 5.500000e-18 m⁴/(N s)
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
    """The creep law s = t/τ = artanh(u) − u: the time at which u = δ/δ∞ is reached.

    Accurate to a few units in the last place (the series Σ u^(2k+1)/(2k+1) for u ≤ 1/2, where
    artanh(u) − u would cancel).

    Parameters
    ----------
    u : float or array_like
        Depth fraction δ/δ∞, 0 ≤ u < 1.

    Returns
    -------
    float or numpy.ndarray
        s = t/τ.

    Raises
    ------
    ValueError
        If u is outside [0, 1).

    See Also
    --------
    depth_fraction : The inverse, u(s).

    Examples
    --------
    >>> print(creep_time([0.1, 0.5, 0.9]))
    [0.00033535 0.04930614 0.57221949]
    """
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
    s : float or array_like
        Normalized time t/τ, ≥ 0 (inf gives u = 1).

    Returns
    -------
    float or numpy.ndarray
        u, of the shape of `s` (a float for a scalar).

    Raises
    ------
    ValueError
        If s is negative or nan.

    See Also
    --------
    creep_time : The creep law itself, s(u).
    depth_deficit : 1 − u without cancellation, for large s.
    contact_radius : a(t) = a0 √u.

    Examples
    --------
    >>> u = depth_fraction([1e-12, 1.0, 10.0])
    >>> print(", ".join(f"{x:.6f}" for x in u))
    0.000144, 0.961180, 1.000000
    >>> print(f"{float(creep_time(u[1])):.12f}")
    1.000000000000
    """
    s = _checks.nonnegative("s", s, finite=False)
    return _invert(np.atleast_1d(s).astype(float))[0].reshape(s.shape)[()]


def depth_deficit(s):
    """The depth deficit 1 − u = 1 − δ/δ∞ at s = t/τ ≥ 0, without cancellation.

    ≈ 2 e^{−2(s+1)} for large s; it leaves the normal floating-point range near s ≈ 354 and is 0
    from s ≈ 372 on, never negative.

    Parameters
    ----------
    s : float or array_like
        Normalized time t/τ, ≥ 0 (inf gives 0).

    Returns
    -------
    float or numpy.ndarray
        1 − u, of the shape of `s`.

    Raises
    ------
    ValueError
        If s is negative or nan.

    See Also
    --------
    depth_fraction : u itself.

    Examples
    --------
    >>> print([f"{d:.6e}" for d in depth_deficit([10.0, 100.0])])
    ['5.578936e-10', '3.745801e-88']
    """
    s = _checks.nonnegative("s", s, finite=False)
    return _invert(np.atleast_1d(s).astype(float))[1].reshape(s.shape)[()]


def contact_radius(t, scales: StaticScales, t0: float = 0.0):
    """The contact radius a(t) = a0 √u((t − t0)/τ) under a constant load; 0 before loading.

    Parameters
    ----------
    t : float or array_like
        Time [s] (any sign).
    scales : StaticScales
        The static contact's scales at the load (`static_scales`).
    t0 : float, optional
        Loading time [s]: a = 0 for t ≤ t0.

    Returns
    -------
    numpy.ndarray
        a [m], broadcast over `t` and the scales.

    See Also
    --------
    depth_fraction : u(t/τ).
    poroslide.fitting.fit_load : The fit of this curve to data.

    Examples
    --------
    >>> from poroslide import paper
    >>> s = static_scales(**paper.MATERIAL, Fn=0.2)
    >>> print((contact_radius([0.0, 10.0, 100.0], s) * 1e6).round(2))
    [  0.   136.95 147.66]
    """
    t = _checks.real_array("t", t)
    s = np.clip((t - t0) / scales.tau, 0.0, None)
    return scales.a0 * np.sqrt(depth_fraction(s))
