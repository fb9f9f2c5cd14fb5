"""Steady sliding at Pe ≤ 1: the circular contact in closed form (MODEL §2).

Normalized variables: r̄ = r/a0, p̄ = p/p0 and σ̄ = σ/p0 with
p0 = 2Fn/(π a0²) = Ẽ a0²/(2 R e0). The sphere moves toward +x: x̄ > 0 is the
leading edge. For Pe ≤ 1 the contact stays the static disk ā = 1, ζ = 1 and

    p̄ = Pe x̄ (1 − r̄²),   σ̄ = (1 − r̄²)(1 + Pe x̄).

(The paper's Eq. for p in terms of Fn and Pe has a prefactor Fn/(2π a0²), a
factor 4 too small: see ERRATA.md.)
"""

from __future__ import annotations

import numpy as np

from . import _checks


def peclet(v, a, tau):
    """Pe = τ v / a (paper's definition), v [m/s], a [m], τ [s] > 0."""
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
    """p̄ = Pe x̄ (1 − r̄²) inside the unit disk, 0 outside; 0 < Pe ≤ 1."""
    pe = _pe_circular(pe)
    x, r2, inside = _inside(x, y)
    return np.where(inside, pe * x * (1 - r2), 0.0)


def stress_circular(x, y, pe):
    """σ̄ = (1 − r̄²)(1 + Pe x̄) inside the unit disk, 0 outside; 0 < Pe ≤ 1."""
    pe = _pe_circular(pe)
    x, r2, inside = _inside(x, y)
    return np.where(inside, (1 - r2) * (1 + pe * x), 0.0)


def dissipation_circular(pe):
    """J = ∫∫ |p̄ x̄| dĀ = π Pe/12 on the unit disk (paper, Appendix C)."""
    return np.pi * _pe_circular(pe) / 12


def energy_release_poro(Fn, R, pe):
    """G_poro = Fn Pe/(6π R) [J/m²] for Pe ≤ 1 (paper Eq. for G_poro)."""
    return _checks.positive("Fn", Fn) * _pe_circular(pe) / (6 * np.pi * _checks.positive("R", R))


def friction_stress_circular(E_tilde, Fn, R, e0, pe):
    """σf = (Ẽ Fn/(18π R e0))^½ √Pe [Pa] for Pe ≤ 1, from G_app = σf² e0/E* = G_poro, E* = Ẽ/3."""
    E = _checks.positive("E_tilde", E_tilde)
    Fn = _checks.positive("Fn", Fn)
    R = _checks.positive("R", R)
    e0 = _checks.positive("e0", e0)
    return np.sqrt(E * Fn / (18 * np.pi * R * e0) * _pe_circular(pe))


def friction_ratio_circular(pe):
    """Ft/Fn = (√2/3) √Pe for Pe ≤ 1 (Ft = σf π a0²)."""
    return np.sqrt(2.0) / 3.0 * np.sqrt(_pe_circular(pe))
