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
from collections.abc import Callable

import numpy as np

from . import _checks
from .contact import ContactResult, contact_at_peclet
from .errors import DegradedResultWarning

Closure = Callable[[float], float]


class FrictionClosureError(ValueError):
    """The α(ζ) closure makes σf² negative, or does not vanish at ζ = 1: a configuration error."""


def alpha_zero(zeta: float) -> float:
    """The default closure α ≡ 0: the energy balance with the friction stress alone.

    Parameters
    ----------
    zeta : float
        Asymmetry ζ = b/a of the contact (unused).

    Returns
    -------
    float
        0.0.
    """
    return 0.0


def alpha_linear(alpha0: float) -> Closure:
    """The linear closure α(ζ) = α0 (1 − ζ): zero for the circular contact, growing with asymmetry.

    Parameters
    ----------
    alpha0 : float
        Slope α0 ≥ 0.

    Returns
    -------
    callable
        α(ζ), named ``alpha_linear(<alpha0>)``, for `friction_ratio` and the workflow's
        ``friction.alpha`` setting.

    Raises
    ------
    ValueError
        If α0 is negative or not finite.

    Examples
    --------
    >>> alpha = alpha_linear(0.05)
    >>> alpha(1.0), round(alpha(0.6), 12)
    (0.0, 0.02)
    """
    alpha0 = float(_checks.nonnegative("alpha0", alpha0, ndim=0))

    def alpha(zeta: float) -> float:
        return alpha0 * (1.0 - zeta)

    alpha.__name__ = f"alpha_linear({alpha0:g})"
    return alpha


def shear_term(contact: ContactResult) -> float:
    """The shear term S = 2 J (1 + ζ)² ā³ / (3π) of a contact: (Ft/Fn)² when α = 0.

    Parameters
    ----------
    contact : poroslide.contact.ContactResult
        A steady contact.

    Returns
    -------
    float
        S (dimensionless); 2 Pe/9 on the circular contact.
    """
    return 2.0 * contact.J * (1.0 + contact.zeta) ** 2 * contact.abar**3 / (3.0 * np.pi)


def shear_term_error(contact: ContactResult) -> float:
    """The relative error bound of `shear_term`: e_J + 2ζ e_ζ/(1 + ζ) + 3 e_ā.

    Parameters
    ----------
    contact : poroslide.contact.ContactResult
        A steady contact, with its bounds on J (``J_error``), ā and ζ (``errors``).

    Returns
    -------
    float
        A bound on |ΔS| / S.
    """
    e = contact.errors
    e_z, e_a = e.get("zeta", 0.0), e.get("abar", 0.0)
    return float(contact.J_error + 2 * contact.zeta * e_z / (1 + contact.zeta) + 3 * e_a)


def friction_ratio(contact: ContactResult, alpha: Closure = alpha_zero) -> float:
    """The friction coefficient Ft/Fn = (S − α(ζ))^½ of a computed contact (MODEL §4).

    S is the `shear_term`; at Pe ≤ 1 this is the paper's (√2/3)√Pe, above Pe = 1 it is this
    project's extension of the paper.

    Parameters
    ----------
    contact : poroslide.contact.ContactResult
        A steady contact (`poroslide.contact.contact_at_peclet` or
        `poroslide.contact.contact_at_velocity`).
    alpha : callable, optional
        The closure α(ζ) ≥ 0 with α(1) = 0; default `alpha_zero`.

    Returns
    -------
    float
        Ft/Fn. Its relative error bound is `friction_ratio_error`.

    Raises
    ------
    FrictionClosureError
        If α(ζ) < 0, α(1) ≠ 0, or α(ζ) exceeds the shear term (σf² < 0).

    See Also
    --------
    friction_ratio_at_peclet : Solves the contact at a Péclet number first.
    poroslide.sliding.friction_ratio_circular : The closed form at Pe ≤ 1.

    Examples
    --------
    >>> from poroslide.contact import contact_at_peclet
    >>> c = contact_at_peclet(50.0)
    >>> print(f"{friction_ratio(c):.4f}")
    0.2329
    >>> print(f"with alpha = 0.05 (1 - zeta): {friction_ratio(c, alpha_linear(0.05)):.4f}")
    with alpha = 0.05 (1 - zeta): 0.1800
    """
    a = float(alpha(contact.zeta))
    if not np.isfinite(a) or a < 0:
        raise FrictionClosureError(f"alpha(zeta) must be finite and >= 0, got {a!r} at zeta={contact.zeta!r}")
    if alpha(1.0) != 0.0:
        raise FrictionClosureError("alpha(zeta) must vanish at zeta=1 (circular contact), got "
                                   f"{alpha(1.0)!r}")
    s = shear_term(contact)
    if a > s:
        raise FrictionClosureError(
            f"alpha(zeta)={a:.6g} exceeds 2J(1+zeta)^2 abar^3/(3 pi)={s:.6g} at Pe={contact.pe:.6g}: "
            "sigma_f^2 would be negative; choose a smaller closure"
        )
    return float(np.sqrt(s - a))


def friction_ratio_error(contact: ContactResult, alpha: Closure = alpha_zero) -> float:
    """The relative error bound of ``friction_ratio(contact, alpha)``.

    From the contact's bounds on J (``ContactResult.J_error``), ā and ζ: the shear term
    s = 2J(1+ζ)²ā³/(3π) has relative error e_J + 2ζ e_ζ/(1+ζ) + 3 e_ā; α(ζ) moves by
    |α′(ζ)| ζ e_ζ (central difference); Ft/Fn = √(s − α) has half the relative error
    of s − α.

    Parameters
    ----------
    contact : poroslide.contact.ContactResult
        A steady contact.
    alpha : callable, optional
        The closure α(ζ); default `alpha_zero`.

    Returns
    -------
    float
        A bound on |ΔFt/Fn| / (Ft/Fn).
    """
    e_z = contact.errors.get("zeta", 0.0)
    s = shear_term(contact)
    zeta = contact.zeta
    h = 1e-6 * min(zeta, 1.0 - zeta) if zeta < 1.0 else 0.0
    dalpha = abs(float(alpha(zeta + h)) - float(alpha(zeta - h))) / (2 * h) if h > 0 else 0.0
    ds = s * shear_term_error(contact) + dalpha * zeta * e_z
    return float(0.5 * ds / (s - float(alpha(zeta))))


def friction_ratio_at_peclet(pe, alpha: Closure = alpha_zero, *, rtol: float = 1e-10) -> float:
    """The friction coefficient Ft/Fn at a Péclet number (solves the contact first).

    A number cannot carry the contact's status: when the contact did not meet `rtol` (success
    False: ζ so close to ζ∞ that min P is of the order of the misfit) or the error bound of Ft/Fn
    (`friction_ratio_error`) exceeds `rtol`, a `~poroslide.errors.DegradedResultWarning` says so
    and gives the bound. `poroslide.contact.contact_at_peclet` with `friction_ratio` gives the
    result with its status.

    Parameters
    ----------
    pe : float
        Péclet number τv/a, > 0.
    alpha : callable, optional
        The closure α(ζ); default `alpha_zero`.
    rtol : float, optional
        Relative tolerance of the contact solve.

    Returns
    -------
    float
        Ft/Fn.

    Raises
    ------
    FrictionClosureError
        If the closure makes σf² negative.
    ValueError
        If pe is not a finite number > 0, or above ``poroslide.contact.PE_MAX``.

    Warns
    -----
    poroslide.errors.DegradedResultWarning
        If the contact or Ft/Fn missed `rtol`.

    See Also
    --------
    friction_ratio : Ft/Fn of a contact already solved.

    Examples
    --------
    The friction peak of the model (α ≡ 0) lies at Pe* ≈ 1.7320498:

    >>> print(f"{friction_ratio_at_peclet(0.5):.6f} {friction_ratio_at_peclet(1.7320498):.6f}")
    0.333333 0.529625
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
    """The poroelastic energy release rate G_poro = W/(Δ π a) = 2 Fn J/(π² R ā) of a contact.

    Parameters
    ----------
    contact : poroslide.contact.ContactResult
        A steady contact.
    Fn : float
        Normal load [N], > 0.
    R : float
        Sphere radius [m], > 0.

    Returns
    -------
    float
        G_poro [J m⁻²]; Fn Pe/(6πR) at Pe ≤ 1.

    See Also
    --------
    poroslide.sliding.energy_release_poro : The closed form at Pe ≤ 1.
    """
    Fn = _checks.positive_scalar("Fn", Fn)
    R = _checks.positive_scalar("R", R)
    return 2.0 * Fn * contact.J / (np.pi**2 * R * contact.abar)


def alpha_for_exponent(pe, vbar, ratio_alpha0, exponent: float):
    """The closure α(ζ) that would make Ft ∝ v^exponent above the friction peak.

    Given the branch computed with α = 0 (arrays Pe, v̄ and Ft/Fn there), the
    target above the peak is Ft/Fn = (Ft/Fn)_peak (v̄/v̄_peak)^exponent at fixed
    load (v ∝ v̄), and the energy balance of MODEL §4 gives
    α = (Ft/Fn)²_{α=0} − (Ft/Fn)²_target.

    Parameters
    ----------
    pe, vbar, ratio_alpha0 : array_like
        Pe, v̄ and Ft/Fn (α = 0) along the branch, increasing in Pe.
    exponent : float
        The target exponent of Ft against v above the peak (the paper observes −0.6).

    Returns
    -------
    above : numpy.ndarray of bool
        The points at or above the friction peak.
    alpha : numpy.ndarray
        α at those points; nan below the peak.
    """
    import numpy as np

    pe, vbar, f0 = (np.asarray(a, float) for a in (pe, vbar, ratio_alpha0))
    k = int(np.argmax(f0))
    above = np.arange(len(pe)) >= k
    target = f0[k] * (vbar / vbar[k]) ** exponent
    return above, np.where(above, f0**2 - target**2, np.nan)
