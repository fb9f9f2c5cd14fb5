"""The contact of an incompressible thin layer: the paper's lower bound on a/a0 (Discussion).

At high sliding velocity the film has no time to drain and behaves as an
incompressible elastic layer of shear modulus μ, bonded to the glass substrate.
The paper bounds a/a0 from below by that contact, computed with Perriot et al.'s
layered elastic model (0.60, 0.55, 0.50 at 50, 200, 600 mN). Here the bound is
computed in the thin-layer limit (a ≫ e0), which is closed-form and is the
regime of the experiment (a/e0 ≈ 20–50):

In a thin incompressible layer the lateral displacement is parabolic across the
thickness, u(z) = (1/μ) ∂p/∂r · (z²/2 − c₁ z), so the lateral flux of material is
Q = −k ∂p/∂r with k = e0³/(3μ) when the sphere slides freely on the layer (no
shear at its surface: the paper's "if shear stresses are neglected") and
k = e0³/(12μ) when the layer also sticks to the sphere. Incompressibility turns
the indentation profile d(r) = δ − r²/(2R) into a source:

    k ∇²p = −(δ − r²/(2R)),   p(a) = 0,   p'(a) = 0  (smooth detachment, p ≥ 0).

The solution is p = (a² − r²)² / (32 R k), with δ = a²/(4R), and the load
Fn = π a⁶ / (96 R k) gives

    a = (96 R k Fn / π)^(1/6),   i.e.   a = (32 R e0³ Fn / (π μ))^(1/6)  (slip).

Against the drained contact a0 = (4 R e0 Fn/(π Ẽ))^(1/4) the ratio a/a0 ∝ Fn^(−1/12),
the load dependence of the paper's three values (0.50/0.60 = 0.83 over a
twelve-fold load, against 12^(−1/12) = 0.81). μ follows from Ẽ = 2μ(1 − ν)/(1 − 2ν)
with the drained Poisson ratio ν (paper, Appendix A: ν = 0.45).

The closed form is checked in the tests against a numerical solution of the
obstacle problem (p ≥ 0 with the contact radius free), which does not assume
the detachment condition.

Range of validity. The thin-layer limit drops terms of relative order e0/a, and
at a/e0 of ten or so it is far off: at a/e0 < 9.4 it even gives a/a0 > 1, a
"lower bound" above the static contact. `finite_ratio` measures it: both
contacts, the incompressible one (ν = 1/2) and the drained one (ν = 0.45, the
oedometric a0), solved for a bonded layer of finite thickness with the layered
half-space method of Perriot & Barthel (J. Mater. Res. 19, 600 (2004),
doi:10.1557/jmr.2004.19.2.600): Sneddon's auxiliary function g(t) on [0, a]
obeys the Fredholm equation g + K g = δ − t²/R, its kernel from the layer's
surface compliance `layer_compliance`. At the paper's set-up it gives a/a0 =
0.600, 0.545, 0.503 at 50, 200, 600 mN, the paper's Perriot values 0.60,
0.55, 0.50, where the thin-layer limit gives 0.653, 0.582, 0.531. The
thin-layer ratio is high by `thin_layer_error` ≈ 2/(a/e0) (measured: 30 % at
a/e0 = 7.8, 10 % at 19.7, 5 % at 37). `VALID_A_OVER_E0` is where that error
falls to `TOLERANCE` = 10 %, the precision to which the paper states its bound
(two digits, 0.05 apart at 0.5–0.6); above it the bound is also well below 1. The workflow's table
(`pipeline.derived.analysis.incompressible_validity`) gives both values per load, the finite one up
to a/e0 = `FINITE_MAX_A_OVER_E0`, beyond which the thin-layer excess is below 3 %.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from . import _checks

#: Interface conditions at the sphere and their flux coefficient k·μ/e0³.
INTERFACES = {"slip": 1.0 / 3.0, "stick": 1.0 / 12.0}
#: Largest relative error of the thin-layer a/a0 (`bound_ratio`) against the finite layer (`finite_ratio`)
#: for which the bound is drawn: the paper states its bound to two digits, 0.05 apart.
TOLERANCE = 0.10
#: Smallest a/e0 (thin-layer incompressible a over the film thickness, ν = 0.45, slip) where
#: `thin_layer_error` ≤ `TOLERANCE`: measured 19.7 (tests/test_incompressible.py), rounded up.
VALID_A_OVER_E0 = 20.0
#: The drained Poisson ratio the validity range was measured at (the paper's, Appendix A).
VALID_NU = 0.45


def shear_modulus(E_tilde, nu):
    """The network's shear modulus μ = Ẽ (1 − 2ν) / (2 (1 − ν)).

    Parameters
    ----------
    E_tilde : float or array_like
        Oedometric modulus Ẽ [Pa], > 0.
    nu : float or array_like
        Drained Poisson ratio, −1 < ν < 1/2 (the paper: 0.45).

    Returns
    -------
    float or numpy.ndarray
        μ [Pa].

    Raises
    ------
    ValueError
        If Ẽ ≤ 0 or ν is outside (−1, 1/2).

    Examples
    --------
    The paper's Ẽ = 43 MPa and ν = 0.45 give μ ≈ 3.9 MPa (not the 1 MPa it prints: erratum 4):

    >>> print(f"{float(shear_modulus(43e6, 0.45)) / 1e6:.2f} MPa")
    3.91 MPa
    """
    E = _checks.positive("E_tilde", E_tilde)
    nu = _checks.real_array("nu", nu)
    if ((nu <= -1) | (nu >= 0.5)).any():
        raise ValueError(f"nu must lie in (-1, 0.5) for a drained network, got {nu!r}")
    return E * (1 - 2 * nu) / (2 * (1 - nu))


def flux_coefficient(e0, mu, interface: str = "slip"):
    """The flux coefficient k in Q = −k ∂p/∂r of a bonded thin incompressible layer.

    Parameters
    ----------
    e0 : float
        Layer thickness [m], > 0.
    mu : float
        Shear modulus [Pa], > 0.
    interface : {"slip", "stick"}, optional
        The condition at the sphere: no shear (k = e0³/(3μ)) or no slip (k = e0³/(12μ)).

    Returns
    -------
    float
        k [m³ Pa⁻¹]: e0³/(3μ) or e0³/(12μ).

    Raises
    ------
    ValueError
        If `interface` is not one of the two, or e0, μ ≤ 0.
    """
    if interface not in INTERFACES:
        raise ValueError(f"interface must be one of {sorted(INTERFACES)}, got {interface!r}")
    return INTERFACES[interface] * _checks.positive("e0", e0) ** 3 / _checks.positive("mu", mu)


def contact_radius(R, e0, mu, Fn, interface: str = "slip"):
    """The contact radius of a rigid sphere on a thin bonded incompressible layer.

    a = (96 R k Fn / π)^(1/6) with k from `flux_coefficient`; valid for a ≫ e0
    (`thin_layer_error`).

    Parameters
    ----------
    R : float
        Sphere radius [m], > 0.
    e0 : float
        Layer thickness [m], > 0.
    mu : float
        Shear modulus [Pa], > 0.
    Fn : float or array_like
        Normal load [N], > 0.
    interface : {"slip", "stick"}, optional
        The condition at the sphere (`flux_coefficient`).

    Returns
    -------
    float or numpy.ndarray
        a [m].

    Raises
    ------
    ValueError
        If an argument is out of range.

    See Also
    --------
    bound_ratio : a over the drained contact a0.
    layer_radius : The same contact on a layer of finite thickness.

    Examples
    --------
    >>> a = contact_radius(R=0.02, e0=2e-6, mu=2e6, Fn=0.1)
    >>> round(float(a) * 1e6, 2)
    65.84
    """
    R = _checks.positive("R", R)
    Fn = _checks.positive("Fn", Fn)
    return (96 * R * flux_coefficient(e0, mu, interface) * Fn / np.pi) ** (1 / 6)


def pressure(r, a, R, k):
    """The pressure p(r) = (a² − r²)² / (32 R k) of the thin-layer contact.

    Parameters
    ----------
    r : float or array_like
        Distance from the contact's centre [m].
    a : float
        Contact radius [m] (`contact_radius`).
    R : float
        Sphere radius [m].
    k : float
        Flux coefficient (`flux_coefficient`).

    Returns
    -------
    numpy.ndarray
        p [Pa] inside the contact (|r| < a), 0 outside; p and ∂p/∂r vanish at r = a.
    """
    r = _checks.real_array("r", r)
    return np.where(np.abs(r) < a, (a**2 - r**2) ** 2 / (32 * R * k), 0.0)


def bound_ratio(R, e0, E_tilde, Fn, *, nu: float = 0.45, interface: str = "slip"):
    """The paper's lower bound on a/a0: the incompressible thin-layer contact over the drained one.

    a0 = (4 R e0 Fn / (π Ẽ))^(1/4) is the static contact of
    `poroslide.indentation.static_scales`. The thin-layer limit is high by about 2 e0/a
    (`thin_layer_error`): use it where `is_valid`, `finite_ratio` elsewhere.

    Parameters
    ----------
    R : float
        Sphere radius [m], > 0.
    e0 : float
        Film thickness [m], > 0.
    E_tilde : float
        Oedometric modulus Ẽ [Pa], > 0.
    Fn : float or array_like
        Normal load(s) [N], > 0.
    nu : float, optional
        Drained Poisson ratio (μ from Ẽ by `shear_modulus`).
    interface : {"slip", "stick"}, optional
        The condition at the sphere (`flux_coefficient`).

    Returns
    -------
    ratio : float or numpy.ndarray
        a/a0.
    a : float or numpy.ndarray
        The incompressible contact radius [m].

    Raises
    ------
    ValueError
        If an argument is out of range.

    See Also
    --------
    finite_ratio : The same ratio for a film of finite thickness (the paper's Perriot values).

    Examples
    --------
    The paper's set-up at 50, 200 and 600 mN (the paper: 0.60, 0.55, 0.50):

    >>> from poroslide import paper
    >>> ratio, a = bound_ratio(paper.R, paper.E0, paper.E_TILDE, [0.05, 0.2, 0.6])
    >>> print(", ".join(f"{x:.3f}" for x in ratio))
    0.653, 0.582, 0.531
    >>> print(", ".join(f"{x:.1f}" for x in a / paper.E0))
    22.0, 27.7, 33.3
    """
    from .indentation import static_scales

    a0 = static_scales(R, e0, E_tilde, 1.0, Fn).a0  # κ does not enter a0
    a = contact_radius(R, e0, shear_modulus(E_tilde, nu), Fn, interface)
    return a / a0, a


def is_valid(a, e0):
    """Whether a thin-layer contact is in the bound's range of validity, a/e0 ≥ `VALID_A_OVER_E0`.

    The range was measured for ν = `VALID_NU`, slip at the sphere.

    Parameters
    ----------
    a : float or array_like
        Thin-layer contact radius [m] (`contact_radius`, `bound_ratio`).
    e0 : float
        Film thickness [m], > 0.

    Returns
    -------
    bool or numpy.ndarray of bool
        True where the thin-layer a/a0 is within `TOLERANCE` of the finite layer's.
    """
    return np.asarray(a, float) / _checks.positive("e0", e0) >= VALID_A_OVER_E0


# ---- the finite layer: the measurement of the thin-layer limit's range --------------------------------

def layer_compliance(s, nu):
    """The surface compliance C(s) − 1 of a bonded elastic layer, relative to the half-space.

    C(s), s = k e0, is the compliance of an elastic layer bonded to a rigid substrate, loaded by a
    normal traction with no shear, relative to the half-space: w̃(k) = 2 C(k e0) p̃(k) / (E* k)
    with E* = 2μ/(1 − ν). With κ = 3 − 4ν,

        C(s) = (κ sinh 2s − 2s) / (κ cosh 2s + 2s² + (1 + κ²)/2),

    → 1 for s → ∞ (half-space), → s(1 − 2ν)/(2(1 − ν)²) for s → 0 (the oedometric film,
    w = e0 p/Ẽ) and, at ν = 1/2, → 2s³/3 (the thin incompressible layer, w = −(e0³/3μ) ∇²p).

    Parameters
    ----------
    s : float or array_like
        Wavenumber times thickness, k e0 ≥ 0.
    nu : float
        Poisson ratio of the layer.

    Returns
    -------
    numpy.ndarray
        C − 1, computed without overflow (it is what the kernel of `layer_load` needs).
    """
    s = np.asarray(s, float)
    k, e = 3 - 4 * nu, np.exp(-2 * s)
    num_minus_den = -k * e - 2 * s - 2 * s**2 - (1 + k**2) / 2  # numerator − denominator
    den = k * (1 + e * e) / 2 + e * (2 * s**2 + (1 + k**2) / 2)  # denominator × e^{−2s}
    return num_minus_den * e / den


@lru_cache(maxsize=8)
def _gauss(n: int):
    return np.polynomial.legendre.leggauss(n)


#: The kernel's grids (lengths in e0): F tabulated every DX up to X_MAX, so contacts up to X_MAX/2 wide.
DX, DS, X_MAX = 0.01, 0.0025, 600.0
#: Widest thin-layer contact (a/e0) whose bound `finite_ratio` is computed for by the workflow: the drained
#: contact is then ≈ 150 e0 wide (≈ 900 nodes), and the thin-layer error ≈ 2/(a/e0) is down to 3 %.
FINITE_MAX_A_OVER_E0 = 60.0


@lru_cache(maxsize=4)
def _kernel(nu: float):
    """F(x) = (1/π) ∫₀^∞ (C(s) − 1) cos(s x) ds (lengths in e0) for 0 ≤ x ≤ X_MAX, as a cubic spline.

    The trapezoid rule on s_j = j·DS is a DCT-I onto x_k = k·DX when DS·DX = π/N; C − 1 decays as
    e^{−2s}, so the sum over s ≤ N·DS = π/DX ≈ 314 is the integral. Its error is the Euler–Maclaurin end
    term at s = 0, (DS²/12)·C'(0) (C'(0) = 4(κ − 1)/(1 + κ)², 0 at ν = 1/2), added here, then
    O(DS⁴ x²) ≈ 1e-8. F varies on the scale e0, so the spline on DX changes ψ by ~1e-7."""
    from scipy.fft import dct
    from scipy.interpolate import CubicSpline

    N = int(round(np.pi / (DS * DX)))
    k = 3 - 4 * nu
    f = layer_compliance(np.arange(N + 1) * DS, nu)
    F = (0.5 * DS * dct(f, type=1) + DS**2 / 12 * 4 * (k - 1) / (1 + k) ** 2) / np.pi
    x = np.arange(N + 1) * (np.pi / (N * DS))  # = k·DX up to the rounding of N
    keep = x <= X_MAX
    return CubicSpline(x[keep], F[keep])


def layer_load(a_over_e0, nu, n: int | None = None) -> float:
    """The load ψ = Fn R / (μ a³) of a rigid sphere on a bonded layer at contact radius a.

    The sphere is frictionless and without adhesion. Perriot & Barthel's method: (I + K) g = δ − t²/R
    on [0, a], K(t, t') = F(t − t') + F(t + t') (`_kernel`), by Nyström on `n` Gauss–Legendre nodes;
    δ from g(a) = 0 (the edge without adhesion); Fn = 2E* ∫₀^a g dt. Limits: 16/3 (Hertz, ν = 1/2)
    for a ≪ e0, π (a/e0)³/32 (thin incompressible layer) or π (Ẽ/μ)(a/e0)/4 (oedometric film) for
    a ≫ e0.

    Parameters
    ----------
    a_over_e0 : float
        Contact radius over the layer thickness, in (0, X_MAX/2 − 1].
    nu : float
        Poisson ratio of the layer (1/2: incompressible).
    n : int, optional
        Gauss–Legendre nodes; the kernel is about e0 wide, so the default is max(120, 6 a/e0),
        a few per e0.

    Returns
    -------
    float
        ψ.

    Raises
    ------
    ValueError
        If a/e0 is outside the kernel's table.
    """
    a = float(a_over_e0)
    if not 0 < a <= X_MAX / 2 - 1:
        raise ValueError(f"layer_load: a/e0 must lie in (0, {X_MAX / 2 - 1:g}], the kernel's "
                         f"table; got {a!r}")
    n = n or max(120, int(6 * a))
    F = _kernel(float(nu))
    x, wx = _gauss(n)
    t, wt = 0.5 * a * (x + 1), 0.5 * a * wx
    K = (F(np.abs(t[:, None] - t[None, :])) + F(t[:, None] + t[None, :])) * wt[None, :]
    g1, g2 = np.linalg.solve(np.eye(n) + K, np.column_stack([np.ones(n), t**2])).T  # δ-part, R-part
    Ka = (F(np.abs(a - t)) + F(a + t)) * wt  # the equation at t = a gives g(a)
    delta_R = (a**2 - Ka @ g2) / (1 - Ka @ g1)  # δ R, from g(a) = 0
    return float(2 * (2 / (1 - nu)) * (delta_R * (wt @ g1) - wt @ g2) / a**3)


def layer_radius(R, e0, mu, Fn, nu) -> float:
    """The contact radius of a rigid sphere on a bonded layer of finite thickness.

    The root of Fn R / (μ a³) = ψ(a/e0) (`layer_load`), bracketed about the smaller of the
    thin-layer and the Hertz radius (the layer is stiffer than the half-space, and than the thin
    incompressible layer).

    Parameters
    ----------
    R : float
        Sphere radius [m].
    e0 : float
        Layer thickness [m].
    mu : float
        Shear modulus [Pa].
    Fn : float
        Normal load [N].
    nu : float
        Poisson ratio of the layer (1/2: incompressible).

    Returns
    -------
    float
        The contact radius [m].
    """
    from scipy.optimize import brentq

    target = float(Fn) * float(R) / float(mu) / float(e0) ** 3  # ψ (a/e0)³
    thin = ((32 * target / np.pi) ** (1 / 6) if nu == 0.5
            else (2 * (1 - 2 * nu) / (1 - nu) * target / np.pi) ** 0.25)
    guess = min(thin, (3 * (1 - nu) * target / 8) ** (1 / 3))  # Hertz: a³ = 3 Fn R / (4 E*)
    f = lambda x: np.log(target / x**3) - np.log(layer_load(x, nu))  # noqa: E731
    lo, hi = 0.6 * guess, 1.25 * guess
    while f(lo) < 0:
        lo *= 0.7
    while f(hi) > 0:
        hi *= 1.3
    return e0 * brentq(f, lo, hi, xtol=1e-9 * guess)


def finite_ratio(R, e0, E_tilde, Fn, *, nu: float = 0.45) -> float:
    """The bound a/a0 with both contacts solved for the finite layer, as the paper computes it.

    The incompressible contact (ν = 1/2) over the drained one (ν, μ from Ẽ by `shear_modulus`),
    each by `layer_radius`: Perriot's ratio.

    Parameters
    ----------
    R : float
        Sphere radius [m].
    e0 : float
        Film thickness [m].
    E_tilde : float
        Oedometric modulus Ẽ [Pa].
    Fn : float
        Normal load [N].
    nu : float, optional
        Drained Poisson ratio.

    Returns
    -------
    float
        a/a0.

    See Also
    --------
    bound_ratio : The thin-layer closed form.

    Examples
    --------
    The paper's set-up at 50 mN (the paper: 0.60):

    >>> from poroslide import paper
    >>> print(f"{finite_ratio(paper.R, paper.E0, paper.E_TILDE, 0.05):.3f}")
    0.600
    """
    mu = float(shear_modulus(E_tilde, nu))
    return layer_radius(R, e0, mu, Fn, 0.5) / layer_radius(R, e0, mu, Fn, nu)


def thin_layer_error(a_over_e0, *, nu: float = 0.45) -> float:
    """The relative error of the thin-layer a/a0 (`bound_ratio`) against `finite_ratio`.

    Both ratios depend on the set-up through a/e0 alone, so unit R and e0 serve.

    Parameters
    ----------
    a_over_e0 : float
        The thin-layer contact radius over the film thickness.
    nu : float, optional
        Drained Poisson ratio.

    Returns
    -------
    float
        bound_ratio/finite_ratio − 1 (≈ 2/(a/e0)).

    Examples
    --------
    >>> print(f"{thin_layer_error(19.7):.3f}")
    0.100
    """
    mu = float(shear_modulus(1.0, nu))
    Fn = np.pi * mu * float(a_over_e0) ** 6 / 32  # a⁶ = 32 R e0³ Fn/(π μ) with R = e0 = 1
    return float(bound_ratio(1.0, 1.0, 1.0, Fn, nu=nu)[0]) / finite_ratio(1.0, 1.0, 1.0, Fn, nu=nu) - 1
