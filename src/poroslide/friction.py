"""Friction for every Pe: the paper's Pe ≤ 1 estimate and this project's Pe > 1 extension.

The extension (MODEL §4; not in the paper): dissipation per unit sliding
distance W/Δ = (1/R) ∫∫ |p x| dA on the computed contact, G_poro = W/(Δ π a),
and the energy balance with the paper's G_app for Pe > 1,

    (e0/E*) (σf² + α(ζ) σn²) = G_poro,   σn = Fn/A,   Ft = σf A,   E* = Ẽ/3,

where A is the contact area. In normalized form

    (Ft/Fn)² = 2 J (1 + ζ)² ā³ / (3π) − α(ζ),   J = ∫∫ |p̄ x̄| dĀ,

which is (√2/3)² Pe at Pe ≤ 1 (J = π Pe/12, ā = ζ = 1). α(ζ) is a closure the
paper leaves open; it must vanish at ζ = 1. The default is α ≡ 0.
"""

from __future__ import annotations

import warnings
from typing import Callable

import numpy as np

from . import _checks
from .contact import ContactResult, contact_at_peclet
from .errors import DegradedResultWarning

Closure = Callable[[float], float]


class FrictionClosureError(ValueError):
    """The α(ζ) closure makes σf² negative: a configuration error."""


def alpha_zero(zeta: float) -> float:
    """α ≡ 0 (the default closure)."""
    return 0.0


def alpha_linear(alpha0: float) -> Closure:
    """α(ζ) = α0 (1 − ζ), α0 ≥ 0: zero for the circular contact, growing with asymmetry."""
    alpha0 = float(_checks.nonnegative("alpha0", alpha0, ndim=0))

    def alpha(zeta: float) -> float:
        return alpha0 * (1.0 - zeta)

    alpha.__name__ = f"alpha_linear({alpha0:g})"
    return alpha


def shear_term(contact: ContactResult) -> float:
    """2 J (1 + ζ)² ā³ / (3π): (Ft/Fn)² when α = 0."""
    return 2.0 * contact.J * (1.0 + contact.zeta) ** 2 * contact.abar**3 / (3.0 * np.pi)


def friction_ratio(contact: ContactResult, alpha: Closure = alpha_zero) -> float:
    """Ft/Fn on a computed contact, with the closure α(ζ).

    Raises
    ------
    FrictionClosureError
        If α(ζ) < 0, α(1) ≠ 0, or α(ζ) exceeds the shear term (σf² < 0).
    """
    a = float(alpha(contact.zeta))
    if not np.isfinite(a) or a < 0:
        raise FrictionClosureError(f"alpha(zeta) must be finite and >= 0, got {a!r} at zeta={contact.zeta!r}")
    if alpha(1.0) != 0.0:
        raise FrictionClosureError(f"alpha(zeta) must vanish at zeta=1 (circular contact), got {alpha(1.0)!r}")
    s = shear_term(contact)
    if a > s:
        raise FrictionClosureError(
            f"alpha(zeta)={a:.6g} exceeds 2J(1+zeta)^2 abar^3/(3 pi)={s:.6g} at Pe={contact.pe:.6g}: "
            "sigma_f^2 would be negative; choose a smaller closure"
        )
    return float(np.sqrt(s - a))


def friction_ratio_error(contact: ContactResult, alpha: Closure = alpha_zero) -> float:
    """Relative error bound of `friction_ratio(contact, alpha)`.

    From the contact's bounds on J (`ContactResult.J_error`), ā and ζ: the shear term
    s = 2J(1+ζ)²ā³/(3π) has relative error e_J + 2ζ e_ζ/(1+ζ) + 3 e_ā; α(ζ) moves by
    |α'(ζ)| ζ e_ζ (central difference); Ft/Fn = √(s − α) has half the relative error
    of s − α.
    """
    e = contact.errors
    e_z, e_a = e.get("zeta", 0.0), e.get("abar", 0.0)
    s = shear_term(contact)
    zeta = contact.zeta
    h = 1e-6 * min(zeta, 1.0 - zeta) if zeta < 1.0 else 0.0
    dalpha = abs(float(alpha(zeta + h)) - float(alpha(zeta - h))) / (2 * h) if h > 0 else 0.0
    ds = s * (contact.J_error + 2 * zeta * e_z / (1 + zeta) + 3 * e_a) + dalpha * zeta * e_z
    return float(0.5 * ds / (s - float(alpha(zeta))))


def friction_ratio_at_peclet(pe, alpha: Closure = alpha_zero, *, rtol: float = 1e-10) -> float:
    """Ft/Fn at Péclet number pe > 0 (solves the contact first).

    A number cannot carry the contact's status: when the contact did not meet `rtol` (success
    False: ζ so close to ζ∞ that min P is of the order of the misfit) or the error bound of Ft/Fn
    (`friction_ratio_error`) exceeds `rtol`, a `DegradedResultWarning` says so and gives the
    bound. `contact_at_peclet` with `friction_ratio` gives the result with its status.
    """
    contact = contact_at_peclet(pe, rtol=rtol)
    ratio = friction_ratio(contact, alpha)
    err = friction_ratio_error(contact, alpha)
    if not contact.success or err > rtol:
        why = "" if contact.success else (f"the contact did not meet rtol (status {contact.status}: "
                                          f"{contact.message}); ")
        warnings.warn(f"friction ratio at Pe={contact.pe!r}: {why}the error bound of Ft/Fn is {err:.1e} "
                      f"(rtol={rtol:g})", DegradedResultWarning, stacklevel=2)
    return ratio


def energy_release_poro(contact: ContactResult, Fn, R) -> float:
    """G_poro = W/(Δ π a) = 2 Fn J/(π² R ā) [J/m²]; Fn [N], R [m]."""
    Fn = _checks.positive_scalar("Fn", Fn)
    R = _checks.positive_scalar("R", R)
    return 2.0 * Fn * contact.J / (np.pi**2 * R * contact.abar)


def alpha_for_exponent(pe, vbar, ratio_alpha0, exponent: float):
    """The closure α(ζ) that would make Ft ∝ v^exponent above the friction peak.

    Given the branch computed with α = 0 (arrays Pe, v̄ and Ft/Fn there), the
    target above the peak is Ft/Fn = (Ft/Fn)_peak (v̄/v̄_peak)^exponent at fixed
    load (v ∝ v̄), and the energy balance of MODEL §4 gives
    α = (Ft/Fn)²_{α=0} − (Ft/Fn)²_target. Returns (mask of the points used, α).
    """
    import numpy as np

    pe, vbar, f0 = (np.asarray(a, float) for a in (pe, vbar, ratio_alpha0))
    k = int(np.argmax(f0))
    above = np.arange(len(pe)) >= k
    target = f0[k] * (vbar / vbar[k]) ** exponent
    return above, np.where(above, f0**2 - target**2, np.nan)
