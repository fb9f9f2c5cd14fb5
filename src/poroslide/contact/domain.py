"""The unit contact domain D(ζ) of the Pe > 1 branch (MODEL §3).

D(ζ) is the union of the right half of the unit disk and the left half of the
ellipse with semi-axes ζ (along x) and 1 (along y). Its boundary is C¹, with a
jump in curvature at the junctions z = ±i. Points are complex numbers
z = x + iy throughout the contact package.

The closed forms here (area, I0, ∫∫ x r²) are checked in the tests against
quadrature.
"""

from __future__ import annotations

import numpy as np


def polar_radius(theta, zeta: float) -> np.ndarray:
    """Distance from the origin to ∂D(ζ) along the ray at polar angle θ."""
    c, s = np.cos(theta), np.sin(theta)
    back = c < 0
    return np.where(back, 1.0 / np.sqrt((c / zeta) ** 2 + s**2), 1.0)


def contains(z, zeta: float) -> np.ndarray:
    """True where z lies in the closed domain D(ζ)."""
    z = np.asarray(z, dtype=complex)
    x, y = z.real, z.imag
    xs = np.where(x < 0, x / zeta, x)
    return xs**2 + y**2 <= 1.0


def front_arc(phi) -> np.ndarray:
    """z = e^{iφ}, |φ| ≤ π/2."""
    return np.exp(1j * np.asarray(phi, dtype=float))


def rear_arc(t, zeta: float) -> np.ndarray:
    """z = ζ cos t + i sin t, π/2 ≤ t ≤ 3π/2 (the half-ellipse, t its parameter)."""
    t = np.asarray(t, dtype=float)
    return zeta * np.cos(t) + 1j * np.sin(t)


def area(zeta: float) -> float:
    """|D(ζ)| = π(1 + ζ)/2."""
    return 0.5 * np.pi * (1.0 + zeta)


def integral_network(zeta: float) -> float:
    """I0(ζ) = ∫∫_D (1 − |z|²) dA = π/4 + π ζ (3 − ζ²)/8."""
    return 0.25 * np.pi + np.pi * zeta * (3.0 - zeta**2) / 8.0


def integral_disk_part(zeta: float) -> float:
    """∫∫_D x (1 − |z|²) dA = (4/15)(1 − ζ²)², with 1 − ζ² = ε(2 − ε), ε = 1 − ζ: O(ε²) and
    without cancellation next to the disk (the polynomial part of P, `unit.disk_part`)."""
    eps = 1.0 - zeta
    return (4.0 / 15.0) * (eps * (2.0 - eps)) ** 2


def integral_x_r2(zeta: float) -> float:
    """∫∫_D x |z|² dA = 2/5 − ζ² (4ζ² + 2)/15 (zero at ζ = 1 by symmetry)."""
    return 0.4 - zeta**2 * (4.0 * zeta**2 + 2.0) / 15.0
