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
"""

from __future__ import annotations

import numpy as np

from . import _checks

#: Interface conditions at the sphere and their flux coefficient k·μ/e0³.
INTERFACES = {"slip": 1.0 / 3.0, "stick": 1.0 / 12.0}


def shear_modulus(E_tilde, nu):
    """μ = Ẽ (1 − 2ν) / (2 (1 − ν)) from the oedometric modulus and the drained Poisson ratio."""
    E = _checks.positive("E_tilde", E_tilde)
    nu = _checks.real_array("nu", nu)
    if ((nu <= -1) | (nu >= 0.5)).any():
        raise ValueError(f"nu must lie in (-1, 0.5) for a drained network, got {nu!r}")
    return E * (1 - 2 * nu) / (2 * (1 - nu))


def flux_coefficient(e0, mu, interface: str = "slip"):
    """k in Q = −k ∂p/∂r for a bonded thin incompressible layer of thickness e0 and shear modulus μ."""
    if interface not in INTERFACES:
        raise ValueError(f"interface must be one of {sorted(INTERFACES)}, got {interface!r}")
    return INTERFACES[interface] * _checks.positive("e0", e0) ** 3 / _checks.positive("mu", mu)


def contact_radius(R, e0, mu, Fn, interface: str = "slip"):
    """Contact radius a [m] of a rigid sphere (radius R) on a thin bonded incompressible layer.

    a = (96 R k Fn / π)^(1/6) with k from `flux_coefficient`; valid for a ≫ e0.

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
    """p(r) = (a² − r²)² / (32 R k) inside the contact, 0 outside."""
    r = _checks.real_array("r", r)
    return np.where(np.abs(r) < a, (a**2 - r**2) ** 2 / (32 * R * k), 0.0)


def bound_ratio(R, e0, E_tilde, Fn, *, nu: float = 0.45, interface: str = "slip"):
    """a/a0: the incompressible thin-layer contact against the drained (oedometric) one.

    a0 = (4 R e0 Fn / (π Ẽ))^(1/4) is the static contact of `indentation.static_scales`;
    returns (ratio, a) with a the incompressible contact radius [m].
    """
    from .indentation import static_scales

    a0 = static_scales(R, e0, E_tilde, 1.0, Fn).a0  # κ does not enter a0
    a = contact_radius(R, e0, shear_modulus(E_tilde, nu), Fn, interface)
    return a / a0, a
