"""Quadrature rules on D(ζ) and its boundary, graded toward the junctions ±i.

The harmonic part of the pore pressure has a weak singularity at the junctions
(curvature jump) and, in the lightning representation, poles clustered
exponentially close to them from outside. Gauss–Legendre panels whose lengths
shrink geometrically toward the junctions integrate both to near machine
precision (the tests check each rule against closed forms).
"""

from __future__ import annotations

from functools import cache, lru_cache

import numpy as np

from .domain import front_arc, polar_radius, rear_arc

#: Gauss points per panel, geometric ratio of neighbouring panels, smallest and
#: longest panel (the cap keeps degree-50 polynomials integrated to rounding).
NODES_PER_PANEL = 12
GRADING = 0.2
SMALLEST_PANEL = 1e-12
LONGEST_PANEL = 0.2


@cache
def _gauss(n: int):
    x, w = np.polynomial.legendre.leggauss(n)
    return x, w


def graded_panels(length: float, *, grading: float = GRADING, smallest: float = SMALLEST_PANEL,
                  longest: float = np.inf):
    """Panel edges on [0, length], shrinking geometrically toward `length`; panels longer
    than `longest` are split evenly."""
    n = max(1, int(np.ceil(np.log(smallest / length) / np.log(grading))))
    edges = np.concatenate([length * (1.0 - grading ** np.arange(0, n + 1)), [length]])
    edges = np.unique(edges)
    pieces = [np.linspace(a, b, max(1, int(np.ceil((b - a) / longest))) + 1)[:-1]
              for a, b in zip(edges[:-1], edges[1:], strict=True)]
    return np.concatenate(pieces + [[length]])


def panel_rule(edges, n: int = NODES_PER_PANEL):
    """Composite Gauss–Legendre nodes and weights on consecutive `edges`."""
    x, w = _gauss(n)
    a, b = np.asarray(edges[:-1]), np.asarray(edges[1:])
    h = 0.5 * (b - a)
    nodes = (0.5 * (a + b))[:, None] + h[:, None] * x[None, :]
    weights = h[:, None] * w[None, :]
    return nodes.ravel(), weights.ravel()


def _graded_at_end(length, n):
    """Rule on [0, length] graded toward `length`, panels at most LONGEST_PANEL long."""
    return panel_rule(graded_panels(length, longest=LONGEST_PANEL), n)


@lru_cache(maxsize=16)
def _graded_at_ends(length, n):
    """Rule on [0, 2·length] graded toward 0 and 2·length (read-only; cached, as it does not
    depend on ζ)."""
    g, w = _graded_at_end(length, n)
    s, w = np.concatenate([length - g, length + g]), np.concatenate([w, w])
    s.setflags(write=False)
    w.setflags(write=False)
    return s, w


def _graded_at_middle(length, n):
    """Rule on [0, 2·length] graded toward the midpoint `length`."""
    g, w = _graded_at_end(length, n)
    return np.concatenate([g, 2 * length - g]), np.concatenate([w, w])


@lru_cache(maxsize=64)
def boundary_rule(zeta: float, n: int = NODES_PER_PANEL):
    """Nodes z, and dz-weights, for ∮_{∂D} f(z) dz counterclockwise.

    Returns ``(z, dz)`` with ``∮ f dz ≈ Σ f(z) dz``. The front arc uses φ ∈
    [-π/2, π/2]; the rear arc uses the ellipse parameter t ∈ [π/2, 3π/2];
    both are graded toward the junctions at their ends.
    """
    half = 0.5 * np.pi
    s, w = _graded_at_ends(half, n)  # s ∈ [0, π], graded toward both ends
    phi = s - half
    zf = front_arc(phi)
    dzf = 1j * zf * w
    t = s + half
    zb = rear_arc(t, zeta)
    dzb = (-zeta * np.sin(t) + 1j * np.cos(t)) * w
    z = np.concatenate([zf, zb])
    dz = np.concatenate([dzf, dzb])
    z.setflags(write=False)
    dz.setflags(write=False)
    return z, dz


@lru_cache(maxsize=64)
def area_rule_upper(zeta: float, n: int = NODES_PER_PANEL):
    """Polar nodes and weights for ∫∫ over the upper half (y ≥ 0) of D(ζ).

    θ ∈ [0, π] is split at π/2 and graded toward it; each ray r ∈ [0, ρ(θ)]
    has panels graded toward the boundary. Returns ``(z, w)``.
    """
    half = 0.5 * np.pi
    th, wt = _graded_at_middle(half, n)
    redges = graded_panels(1.0, grading=0.3, smallest=1e-6)
    r, wr = panel_rule(redges, n)
    rho = polar_radius(th, zeta)
    R = rho[:, None] * r[None, :]
    W = wt[:, None] * (rho[:, None] * wr[None, :]) * R
    z = (R * np.exp(1j * th[:, None])).ravel()
    w = W.ravel()
    z.setflags(write=False)
    w.setflags(write=False)
    return z, w
