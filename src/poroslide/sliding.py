"""Steady sliding at Pe ≤ 1: the circular contact in closed form (MODEL §2).

Normalized variables: r̄ = r/a0, p̄ = p/p0 and σ̄ = σ/p0 with
p0 = 2Fn/(π a0²) = Ẽ a0²/(2 R e0). The sphere moves toward +x: x̄ > 0 is the
leading edge. For Pe ≤ 1 the contact stays the static disk ā = 1, ζ = 1 and

    p̄ = Pe x̄ (1 − r̄²),   σ̄ = (1 − r̄²)(1 + Pe x̄).

(The paper's Eq. for p in terms of Fn and Pe has a prefactor Fn/(2π a0²), a
factor 4 too small: see the errata, ``ERRATA.md``, erratum 1.)

Above Pe = 1 the contact loses its circular shape: `poroslide.contact` solves it,
and `poroslide.friction` gives Ft/Fn for every Pe.
"""

from __future__ import annotations

import numpy as np

from . import _checks


def peclet(v, a, tau):
    """The Péclet number Pe = τ v / a (the paper's definition).

    Parameters
    ----------
    v : float or array_like
        Sliding velocity [m/s], > 0.
    a : float or array_like
        Contact radius [m], > 0.
    tau : float or array_like
        Poroelastic time τ = a0²/(4κẼ) [s], > 0 (`poroslide.indentation.static_scales`).

    Returns
    -------
    float or numpy.ndarray
        Pe, broadcast over the arguments.

    Raises
    ------
    ValueError
        If an argument is not finite and > 0.

    See Also
    --------
    poroslide.indentation.static_scales : τ and the critical velocity v_c = a0/τ.

    Examples
    --------
    At the critical velocity v_c = 4Ẽκ/a0 the static contact has Pe = 1:

    >>> from poroslide import paper
    >>> from poroslide.indentation import static_scales
    >>> s = static_scales(**paper.MATERIAL, Fn=0.2)
    >>> round(float(peclet(s.v_c, s.a0, s.tau)), 12)
    1.0
    """
    return _checks.positive("tau", tau) * _checks.positive("v", v) / _checks.positive("a", a)


def _pe_circular(pe):
    pe = _checks.positive("pe", pe)
    if (pe > 1).any():
        raise ValueError(f"pe must be in (0, 1] for the circular contact, got {float(pe.max())!r}")
    return pe


def _inside(x, y):
    x = _checks.real_array("x", x)
    y = _checks.real_array("y", y)
    x, y = np.broadcast_arrays(x, y)
    r2 = x * x + y * y
    return x, r2, r2 <= 1


def pressure_circular(x, y, pe):
    """The normalized pore pressure p̄ = Pe x̄ (1 − r̄²) of the circular contact (Pe ≤ 1).

    Parameters
    ----------
    x, y : float or array_like
        Position x̄ = x/a0 (along the sliding direction; x̄ > 0 is the leading edge) and ȳ = y/a0,
        broadcast together.
    pe : float
        Péclet number, 0 < Pe ≤ 1.

    Returns
    -------
    numpy.ndarray
        p̄ = p/p0, p0 = 2Fn/(π a0²), inside the unit disk; 0 outside.

    Raises
    ------
    ValueError
        If Pe is not in (0, 1].

    See Also
    --------
    stress_circular : The total contact stress σ̄.
    poroslide.contact.ContactResult.pressure : The same field for every Pe.

    Examples
    --------
    >>> print(pressure_circular([0.5, -0.5, 2.0], 0.0, 0.5))
    [ 0.1875 -0.1875  0.    ]
    """
    pe = _pe_circular(pe)
    x, r2, inside = _inside(x, y)
    return np.where(inside, pe * x * (1 - r2), 0.0)


def stress_circular(x, y, pe):
    """The normalized total contact stress σ̄ = (1 − r̄²)(1 + Pe x̄) of the circular contact (Pe ≤ 1).

    Parameters
    ----------
    x, y : float or array_like
        Position x̄ = x/a0, ȳ = y/a0, broadcast together.
    pe : float
        Péclet number, 0 < Pe ≤ 1.

    Returns
    -------
    numpy.ndarray
        σ̄ = σ/p0 inside the unit disk (the network stress 1 − r̄² plus p̄); 0 outside.

    Raises
    ------
    ValueError
        If Pe is not in (0, 1].

    See Also
    --------
    pressure_circular : The pore pressure p̄.

    Examples
    --------
    At Pe = 1 σ̄ has a double zero at the trailing edge x̄ = −1; above Pe = 1 it would turn
    negative inside the disk, and the contact detaches there.

    >>> print(stress_circular([0.5, -0.5, -1.0], 0.0, 1.0))
    [1.125 0.375 0.   ]
    """
    pe = _pe_circular(pe)
    x, r2, inside = _inside(x, y)
    return np.where(inside, (1 - r2) * (1 + pe * x), 0.0)


def dissipation_circular(pe):
    """The dissipation integral J = ∫∫ |p̄ x̄| dĀ = π Pe/12 of the circular contact (Appendix C).

    Parameters
    ----------
    pe : float or array_like
        Péclet number, 0 < Pe ≤ 1.

    Returns
    -------
    float or numpy.ndarray
        J, in the normalized variables (dissipation per unit sliding distance
        W/Δ = p0 a0³ J/R).

    Raises
    ------
    ValueError
        If Pe is not in (0, 1].

    See Also
    --------
    poroslide.contact.ContactResult.J : J for every Pe.
    """
    return np.pi * _pe_circular(pe) / 12


def energy_release_poro(Fn, R, pe):
    """The poroelastic energy release rate G_poro = Fn Pe/(6π R) for Pe ≤ 1 (the paper's Eq. Gporo).

    Parameters
    ----------
    Fn : float or array_like
        Normal load [N], > 0.
    R : float
        Sphere radius [m], > 0.
    pe : float or array_like
        Péclet number, 0 < Pe ≤ 1.

    Returns
    -------
    float or numpy.ndarray
        G_poro [J m⁻²] (the paper prints J m⁻¹: erratum 3).

    Raises
    ------
    ValueError
        If an argument is out of range.

    See Also
    --------
    poroslide.friction.energy_release_poro : G_poro for every Pe.

    Examples
    --------
    >>> from poroslide import paper
    >>> print(f"{energy_release_poro(0.2, paper.R, 1.0):.3f} J/m²")
    0.410 J/m²
    """
    return _checks.positive("Fn", Fn) * _pe_circular(pe) / (6 * np.pi * _checks.positive("R", R))


def friction_stress_circular(E_tilde, Fn, R, e0, pe):
    """The friction stress σf = (Ẽ Fn/(18π R e0))^½ √Pe for Pe ≤ 1.

    From the energy balance G_app = σf² e0/E* = G_poro with E* = Ẽ/3 (the paper's Eq.
    shear_stress_Pe).

    Parameters
    ----------
    E_tilde : float
        Oedometric modulus Ẽ [Pa], > 0.
    Fn : float or array_like
        Normal load [N], > 0.
    R : float
        Sphere radius [m], > 0.
    e0 : float
        Swollen film thickness [m], > 0.
    pe : float or array_like
        Péclet number, 0 < Pe ≤ 1.

    Returns
    -------
    float or numpy.ndarray
        σf [Pa].

    Raises
    ------
    ValueError
        If an argument is out of range.

    See Also
    --------
    friction_ratio_circular : Ft/Fn = σf π a0²/Fn.
    """
    E = _checks.positive("E_tilde", E_tilde)
    Fn = _checks.positive("Fn", Fn)
    R = _checks.positive("R", R)
    e0 = _checks.positive("e0", e0)
    return np.sqrt(E * Fn / (18 * np.pi * R * e0) * _pe_circular(pe))


def friction_ratio_circular(pe):
    """The friction coefficient Ft/Fn = (√2/3) √Pe of the circular contact (Pe ≤ 1).

    Parameters
    ----------
    pe : float or array_like
        Péclet number, 0 < Pe ≤ 1.

    Returns
    -------
    float or numpy.ndarray
        Ft/Fn, with Ft = σf π a0² (`friction_stress_circular`).

    Raises
    ------
    ValueError
        If Pe is not in (0, 1].

    See Also
    --------
    poroslide.friction.friction_ratio_at_peclet : Ft/Fn for every Pe.

    Examples
    --------
    >>> print(friction_ratio_circular([0.25, 1.0]).round(4))
    [0.2357 0.4714]
    """
    return np.sqrt(2.0) / 3.0 * np.sqrt(_pe_circular(pe))
