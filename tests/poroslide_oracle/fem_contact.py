"""Independent finite-element oracle for the unit contact problem on D(ζ).

The oracle solves, with scikit-fem P2 elements on a curved (quadratic)
mesh and **no** series or rational approximations,

    −∇²P = 8x  in D(ζ),      P = 0  on ∂D(ζ),

where D(ζ) is the union of the right half of the unit disk and the left
half-ellipse with semi-axes ζ (along x) and 1 (along y), 0 < ζ ≤ 1.  For
ζ = 1 the exact solution is P = x(1 − x² − y²).

Derived quantities (see :func:`derived`)::

    IP   = ∫∫_D P dA,        I0 = ∫∫_D (1 − r²) dA = π/4 + π ζ (3 − ζ²)/8,
    V    = min_{P<0} (1 − r²)/(−P),
    ā    = (π / (2 (I0 + V·IP)))^{1/4},   Pe = V/ā²,   v̄ = V/ā.

Method
------
*Geometry.*  P is even in y, so only the upper half of D is meshed, with a
natural (Neumann) condition on y = 0 and P = 0 on the curved arc.  A coarse
reference half-polygon (4 triangles meeting at the origin, vertices on the unit
circle at angles kπ/4) is refined (optionally a-priori graded around the
expected minimiser of the ratio), refined uniformly ``level`` times, and
turned into a quadratic mesh (``MeshTri2``).  All P2 geometry nodes (vertices
*and* edge midpoints) are then pushed through an exact map

    reference polygon --(sector-wise radial blend)--> unit half-disk
                      --((x, y) ↦ (ζx, y) for x < 0)--> upper half of D(ζ).

The polygon boundary goes exactly onto the circle, so every boundary node
(including the boundary-edge midpoints) lies exactly on ∂D(ζ); the ray x = 0
is a line of element edges, so every triangle lies in one half and the
piecewise-affine ζ map is affine on every element.  The boundary is therefore
represented by isoparametric quadratic arcs whose nodes lie on the exact
circle/ellipse; the geometric error of this is O(h⁴) in the integral
functionals used here, the same order as the discretisation error, and it is
removed together with it by the extrapolation.

*Functionals.*  IP is integrated exactly from the FE function (the
isoparametric integrand is a polynomial of degree 3 in reference coordinates).
Point values of the P2 solution converge only like h³ and oscillate
erratically with h (the measured "orders" of a probed minimum jump between
≈1 and ≈5), which defeats Richardson extrapolation.  V is therefore computed
from the *mean-value property*: Q = P + (4/3)x³ is harmonic, so for any disk
B(x0, ρ) ⊂ D and any radial weight w,

    P(x0) = ∫ Q w dA / ∫ w dA − (4/3) x0³,      w = (1 − |x − x0|²/ρ²)⁸₊,

a smooth domain functional of the FE solution that converges like h⁴ (up to
a log factor) just as IP does.  It is evaluated with a degree-14 quadrature on
the elements near the window, using the symmetry in y.  The ratio
(1 − x²)/(−P(x, 0)) is then minimised on a window around the expected
minimiser with ``scipy.optimize.minimize_scalar``.  The plain probed
(interpolated) minimum is also returned (``V_interp``) as a cross-check.

*Convergence.*  The curvature jump at (0, ±1) produces r² log r singular
terms; on uniformly refined meshes IP and V behave like
h⁴(A log h + B) + C h⁵ + D h⁶ …  Measured orders at ζ = 0.7: IP 3.88, 3.94,
3.96, 3.98 (levels 2…7), V 3.86, 3.92 (levels 4…7); the manufactured
solution gives 3.85 → 3.99; the mesh area error is 3.92 → 4.00.  After one
p = 4 step the observed order is ≈ 4 again and after the second ≈ 5, so the
Richardson exponents are (4, 4, 5, 6, …) (the repeated 4 removes the
h⁴ log h term exactly).  A-priori corner grading (``corner_passes``) was
tried and only made the mesh bigger for the same accuracy, so the meshes are
uniform except for the optional grading near the minimiser (see
:func:`make_setup`).

*Accuracy (measured).*  With the default (four levels, finest ≲ 180k
unknowns on the half domain, ≈ 4–6 s CPU per ζ) the estimates of
:func:`extrapolated` are ≈ 1e-11 relative for IP (1e-8 relative at
ζ = 0.999, where IP ≈ 1.3e-3), 1e-9 … 2e-8 relative for V, 1e-10 for ā and
2e-9 … 2e-8 relative for Pe (0.56 ≤ ζ ≤ 0.999).  Against a five-level run up to
526k unknowns the actual errors were 10–30 times smaller than the estimates.
:func:`contact_at_peclet_fem` gives ζ and ā to ≈ 1e-9 … 5e-9 and 1e-10 …
1e-9 (estimates) in 8–17 s CPU for 1.1 ≤ Pe ≤ 1000.

*Error estimate.*  The difference between the last two entries of the highest
tableau column that has two entries.  This is (at least) the error of the
second-to-last extrapolation and is used as a conservative estimate for the
returned (last, highest-order) value.

The module is independent of ``poroslide`` on purpose.
"""
from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import NamedTuple

import numpy as np
import scipy.sparse.linalg as spla
from scipy.optimize import brentq, minimize_scalar
from scipy.spatial import cKDTree
from skfem import Basis, BilinearForm, CellBasis, ElementTriP2, LinearForm, MeshTri1, MeshTri2, asm
from skfem.helpers import dot, grad

__all__ = [
    "I0", "derived", "physical_mesh", "solve_poisson", "PointEval",
    "Mollified", "Setup", "make_setup", "auto_levels", "FEMSolution",
    "solve_unit_fem", "richardson", "observed_orders", "Extrapolated",
    "extrapolated", "ContactFEM", "contact_at_peclet_fem", "offaxis_scan",
    "dist_to_boundary", "manufactured", "solve_manufactured",
]

DEFAULT_MAX_NDOFS = 180_000
DEFAULT_EXPONENTS = (4, 4, 5, 6, 7)

_NSECT = 4                      # sectors of the reference half-polygon
_DPHI = np.pi / _NSECT          # sector opening angle
_COSH = np.cos(_DPHI / 2)
_ELEM = ElementTriP2()
CORNER = np.array([0.0, 1.0])   # curvature-jump point (upper half)


# --------------------------------------------------------------------------
# closed forms and derived quantities
# --------------------------------------------------------------------------
def I0(zeta: float) -> float:
    """I0(ζ) = ∫∫_D (1 − x² − y²) dA = π/4 + π ζ (3 − ζ²)/8."""
    return 0.25 * np.pi + np.pi * zeta * (3.0 - zeta**2) / 8.0


def derived(zeta: float, IP: float, V: float) -> tuple[float, float, float]:
    """Return (ā, Pe, v̄) from IP and V.

    ā = (π / (2 (I0 + V·IP)))^{1/4},  Pe = V/ā²,  v̄ = V/ā.
    """
    abar = (np.pi / (2.0 * (I0(zeta) + V * IP))) ** 0.25
    return abar, V / abar**2, V / abar


# --------------------------------------------------------------------------
# geometry
# --------------------------------------------------------------------------
def _blend(p):
    """Map the reference half-polygon onto the closed upper unit half-disk.

    Sector-wise radial stretch blended in with t², t = normalised distance to
    the polygon side along the sector bisector.  Identity on the sector rays
    (in particular on y = 0 and on x = 0), polygon sides go onto the circle.
    """
    x, y = p[0], np.abs(p[1])
    phi = np.arctan2(y, x)
    k = np.clip(np.floor(phi / _DPHI), 0, _NSECT - 1)
    pk = (k + 0.5) * _DPHI
    t = (x * np.cos(pk) + y * np.sin(pk)) / _COSH
    r = np.hypot(x, y)
    s = np.where(r > 0, t / np.where(r > 0, r, 1.0), 1.0)
    fac = 1.0 + (s - 1.0) * t**2
    return np.vstack([x * fac, y * fac])


def _zmap(p, zeta):
    q = np.array(p, dtype=float, copy=True)
    q[0] = np.where(q[0] < 0, zeta * q[0], q[0])
    return q


def _phys(p, zeta):
    return _zmap(_blend(p), zeta)


def _base_mesh():
    ang = np.linspace(0.0, np.pi, _NSECT + 1)
    p = np.hstack([[[0.0], [0.0]], np.vstack([np.cos(ang), np.sin(ang)])])
    t = np.array([[0, k + 1, k + 2] for k in range(_NSECT)]).T
    return MeshTri1(p, t)


def _diam(p, t):
    e = [np.linalg.norm(p[:, t[i]] - p[:, t[j]], axis=0)
         for i, j in ((0, 1), (1, 2), (0, 2))]
    return np.max(e, axis=0)


def _graded_reference_mesh(zeta, corner_passes=0, target=None):
    m = _base_mesh()
    for j in range(corner_passes):
        c = _phys(m.p[:, m.t].mean(axis=1), zeta)
        d = np.linalg.norm(c - CORNER[:, None], axis=0)
        m = m.refined(np.nonzero(d < 0.3 * 0.5**j)[0])
    if target is not None:
        xc, hloc, rad = target
        for _ in range(40):
            pp = _phys(m.p, zeta)
            c = pp[:, m.t].mean(axis=1)
            dk = _diam(pp, m.t)
            d = np.hypot(c[0] - xc, c[1])
            mk = np.nonzero((d < rad + dk) & (dk > hloc))[0]
            if mk.size == 0:
                break
            m = m.refined(mk)
    return m


def physical_mesh(zeta: float, level: int, corner_passes: int = 0,
                  target: tuple[float, float, float] | None = None):
    """Quadratic mesh (``MeshTri2``) of the upper half of D(ζ).

    Parameters
    ----------
    zeta : float
        Semi-axis of the rear half-ellipse, 0 < ζ ≤ 1.
    level : int
        Number of uniform refinements of the (graded) coarse mesh.
    corner_passes : int
        Optional a-priori local refinements around the curvature jump (0, 1).
    target : (x_c, h_loc, radius) or None
        Refine the coarse mesh until the elements within ``radius`` of
        (x_c, 0) have diameter ≤ ``h_loc`` (before the uniform refinements).

    Returns
    -------
    skfem.MeshTri2
        Every geometry node (vertex or edge midpoint) on the boundary lies
        exactly on ∂D(ζ).
    """
    m = _graded_reference_mesh(zeta, corner_passes, target)
    if level:
        m = m.refined(level)
    m2 = MeshTri2.from_mesh(m)
    return replace(m2, doflocs=_phys(m2.doflocs, zeta))


@BilinearForm
def _lap(u, v, w):
    return dot(grad(u), grad(v))


def solve_poisson(mesh, f: Callable, intorder: int = 6):
    """P2 solve of −∇²u = f, u = 0 on the arc, ∂u/∂y = 0 on y = 0.

    Returns
    -------
    basis, u, integral
        ``integral`` is ∫∫ over the *full* (symmetric) domain of u_h.
    """
    basis = Basis(mesh, _ELEM, intorder=intorder)
    A = asm(_lap, basis)
    b = asm(LinearForm(lambda v, w: f(w.x) * v), basis)
    bf = mesh.boundary_facets()
    yv = np.abs(mesh.p[1, mesh.facets[:, bf]]).max(axis=0)
    D = basis.get_dofs(facets=bf[yv > 1e-13]).all()
    I = np.setdiff1d(np.arange(basis.N), D)
    u = np.zeros(basis.N)
    u[I] = spla.splu(A[I][:, I].tocsc(), permc_spec="COLAMD").solve(b[I])
    ones = asm(LinearForm(lambda v, w: v), basis)
    return basis, u, 2.0 * float(ones @ u)


# --------------------------------------------------------------------------
# evaluation of the FE solution
# --------------------------------------------------------------------------
class PointEval:
    """Evaluate a P2 field on the isoparametric mesh at physical points.

    Point location: k-d tree on element centroids, then Newton inversion of
    the quadratic element map on the nearest candidates.  ``y`` is replaced by
    ``|y|`` (the solution is even in y).  Call with an array of shape (2, ...).
    """

    def __init__(self, basis, u):
        self.u = u
        m = basis.mesh
        self.ed = basis.element_dofs                      # (6, ne)
        self.Xg = m.doflocs[:, self.ed]                   # (2, 6, ne)
        self.tree = cKDTree(m.p[:, m.t].mean(axis=1).T)

    @staticmethod
    def _shape(X):
        x, y = X
        l0 = 1 - x - y
        phi = np.array([l0 * (2 * l0 - 1), x * (2 * x - 1), y * (2 * y - 1),
                        4 * l0 * x, 4 * x * y, 4 * l0 * y])
        dx = np.array([1 - 4 * l0, 4 * x - 1, 0 * x,
                       4 * (l0 - x), 4 * y, -4 * y])
        dy = np.array([1 - 4 * l0, 0 * x, 4 * y - 1,
                       -4 * x, 4 * x, 4 * (l0 - y)])
        return phi, dx, dy

    def locate(self, q, k: int = 12):
        """Return (element, reference coords, min barycentric) per point."""
        q = np.asarray(q, float).reshape(2, -1).copy()
        q[1] = np.abs(q[1])
        n = q.shape[1]
        k = min(k, self.Xg.shape[2])
        cand = self.tree.query(q.T, k)[1].reshape(n, k).T    # (k, n)
        Xg = self.Xg[:, :, cand]                              # (2, 6, k, n)
        X = np.full((2,) + cand.shape, 1.0 / 3)
        with np.errstate(all="ignore"):
            for _ in range(30):
                phi, dx, dy = self._shape(X)
                F = np.einsum('cikn,ikn->ckn', Xg, phi)
                J00 = np.einsum('ikn,ikn->kn', Xg[0], dx)
                J01 = np.einsum('ikn,ikn->kn', Xg[0], dy)
                J10 = np.einsum('ikn,ikn->kn', Xg[1], dx)
                J11 = np.einsum('ikn,ikn->kn', Xg[1], dy)
                r = q[:, None, :] - F
                det = J00 * J11 - J01 * J10
                d0 = (J11 * r[0] - J01 * r[1]) / det
                d1 = (-J10 * r[0] + J00 * r[1]) / det
                X = X + np.clip(np.nan_to_num(np.array([d0, d1])), -2, 2)
                if np.nanmax(np.abs([d0, d1])) < 1e-14:
                    break
            bary = np.minimum(np.minimum(X[0], X[1]), 1 - X[0] - X[1])
        bary = np.where(np.isfinite(bary), bary, -np.inf)
        j = np.argmax(bary, axis=0)
        idx = np.arange(n)
        return cand[j, idx], X[:, j, idx], bary[j, idx]

    def __call__(self, q):
        q = np.asarray(q, float)
        shp = q.shape[1:]
        el, X, _ = self.locate(q)
        phi = self._shape(X)[0]
        return np.einsum('in,in->n', self.u[self.ed[:, el]], phi).reshape(shp)


def _s_contact(x):
    """Particular solution s with Δs = 8x (so P + s is harmonic)."""
    return (4.0 / 3.0) * x[0] ** 3


class Mollified:
    """u(x0, 0) from the mean-value property of the harmonic u + s.

    Parameters
    ----------
    basis, u
        FE basis and solution (upper half mesh).
    xa, xb : float
        Range of x0 that will be queried.
    rho : float
        Radius of the averaging disk; B((x0, 0), ρ) must lie inside D for all
        x0 in [xa, xb].
    s : callable
        Particular solution with Δs = f (for −Δu = f).
    """

    def __init__(self, basis, u, xa, xb, rho, s=_s_contact, intorder=14,
                 kpow=8):
        m = basis.mesh
        pv = m.p[:, m.t]
        lo, hi = pv.min(axis=1), pv.max(axis=1)
        pad = 1.2 * rho
        sel = np.nonzero((hi[0] > xa - pad) & (lo[0] < xb + pad)
                         & (lo[1] < pad))[0]
        qb = CellBasis(m, _ELEM, intorder=intorder, elements=sel)
        X = np.asarray(qb.global_coordinates()).reshape(2, -1)
        self.X = X
        self.g = np.asarray(qb.interpolate(u)).reshape(-1) + s(X)
        self.dx = qb.dx.reshape(-1)
        self.rho, self.kpow, self.s = rho, kpow, s

    def __call__(self, x0: float) -> float:
        d2 = ((self.X[0] - x0) ** 2 + self.X[1] ** 2) / self.rho**2
        w = np.clip(1.0 - d2, 0.0, None) ** self.kpow * self.dx
        return float((w @ self.g) / w.sum() - self.s(np.array([x0, 0.0])))


def dist_to_boundary(x0: float, zeta: float) -> float:
    """Distance from (x0, 0), −ζ < x0 < 1, to ∂D(ζ) (dense sampling)."""
    t = np.linspace(0.5 * np.pi, 1.5 * np.pi, 40001)
    de = np.hypot(zeta * np.cos(t) - x0, np.sin(t)).min()
    t = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 40001)
    dc = np.hypot(np.cos(t) - x0, np.sin(t)).min()
    return float(min(de, dc))


# --------------------------------------------------------------------------
# one solve
# --------------------------------------------------------------------------
class Setup(NamedTuple):
    """Fixed (level-independent) choices for computing V at one ζ.

    x_t, d_t : expected minimiser on y = 0 and its distance to ∂D.
    rho : radius of the mean-value disk.  xa, xb : search window.
    target : a-priori grading of the coarse mesh (or None).
    mollify : False for ζ so close to 1 that the minimiser is (numerically)
        on the boundary; V is then the probed minimum.
    """
    zeta: float
    x_t: float
    d_t: float
    rho: float
    xa: float
    xb: float
    target: tuple[float, float, float] | None
    mollify: bool


def _ratio_grid_min(ev, zeta, xa, xb, n=801):
    xs = np.linspace(xa, xb, n)
    P = ev(np.array([xs, 0 * xs]))
    neg = P < 0
    if not neg.any():
        raise ValueError(f"P_h ≥ 0 on y = 0 for ζ = {zeta}: beyond ζ∞?")
    g = np.where(neg, (1 - xs**2) / np.where(neg, -P, 1.0), np.inf)
    i = int(np.argmin(g))
    return xs[i], g[i], xs[1] - xs[0]


def _probe_min(ev, zeta, xa, xb):
    """Grid + bounded Brent minimisation of the probed ratio on [xa, xb]."""
    x0, _, dx = _ratio_grid_min(ev, zeta, xa, xb)

    def g(x):
        P = ev(np.array([[x], [0.0]]))[0]
        return (1 - x * x) / -P if P < 0 else np.inf

    lo, hi = max(xa, x0 - dx), min(xb, x0 + dx)
    r = minimize_scalar(g, bounds=(lo, hi), method="bounded",
                        options=dict(xatol=1e-12))
    return float(r.x), float(r.fun)


def make_setup(zeta: float, x_t: float | None = None) -> Setup:
    """Locate the minimiser roughly and fix ρ, window and grading.

    A coarse solve (level 4, plus a locally graded re-solve when the
    minimiser is close to the boundary) gives x_t.  Then ρ = 0.45 d_t and the
    window is x_t ± 0.3 d_t, so that every averaging disk stays inside D.
    If ρ < 0.03 (minimiser close to ∂D: ζ ≳ 0.99 or ζ ≲ 0.47) the coarse mesh
    is graded to element size ≤ 8ρ near the window (otherwise uniform level-7
    meshes already have h ≈ ρ/10).
    """
    if x_t is None:
        basis, u, _ = solve_poisson(physical_mesh(zeta, 4), _f_contact)
        ev = PointEval(basis, u)
        x_t, _, _ = _ratio_grid_min(ev, zeta, -zeta + 1e-9, 0.0, 1601)
        for _ in range(3):
            d = dist_to_boundary(x_t, zeta)
            if d > 0.12 or d < 2e-3:
                break
            tgt = (x_t, 2.0 * d, 3.0 * d)
            basis, u, _ = solve_poisson(physical_mesh(zeta, 3, target=tgt),
                                        _f_contact)
            ev = PointEval(basis, u)
            lo, hi = max(-zeta + 1e-9, x_t - 1.5 * d), min(0.0, x_t + 2 * d)
            x_t, _, _ = _ratio_grid_min(ev, zeta, lo, hi, 1601)
    x_t = float(x_t)
    d_t = dist_to_boundary(x_t, zeta)
    if d_t < 2e-3:
        return Setup(zeta, x_t, d_t, 0.0, -zeta, 0.0, None, False)
    rho = 0.45 * d_t
    target = (x_t, 8 * rho, 1.5 * (0.3 * d_t + rho)) if rho < 0.03 else None
    return Setup(zeta, x_t, d_t, rho, x_t - 0.3 * d_t, x_t + 0.3 * d_t,
                 target, True)


def _f_contact(x):
    return 8.0 * x[0]


class FEMSolution(NamedTuple):
    """Result of one FE solve (see :func:`solve_unit_fem`)."""
    zeta: float
    level: int
    IP: float
    V: float
    x_min: float
    V_interp: float
    x_min_interp: float
    ndofs: int
    h: float
    P: Callable
    setup: Setup
    seconds: float
    basis: object
    u: np.ndarray


def solve_unit_fem(zeta: float, level: int, setup: Setup | None = None
                   ) -> FEMSolution:
    """Solve −∇²P = 8x on D(ζ), P = 0 on ∂D, and extract IP and V.

    Parameters
    ----------
    zeta : float
        0 < ζ ≤ 1.
    level : int
        Uniform refinement level (ndofs ≈ 8·4^level on the half domain).
    setup : Setup, optional
        Level-independent choices (window, ρ, grading); computed with
        :func:`make_setup` if omitted.  Pass the same setup to all levels of
        an extrapolation.

    Returns
    -------
    FEMSolution
        ``IP`` (exact quadrature of P_h over the full domain), ``V`` and
        ``x_min`` from the mean-value (mollified) point values, ``V_interp``
        and ``x_min_interp`` from probing P_h directly, ``ndofs`` (half
        domain), ``h`` (largest element diameter), ``P`` a callable
        ``P(pts)`` with pts of shape (2, ...) evaluating P_h.
    """
    t0 = time.process_time()
    if setup is None:
        setup = make_setup(zeta)
    mesh = physical_mesh(zeta, level, target=setup.target)
    basis, u, IP = solve_poisson(mesh, _f_contact)
    ev = PointEval(basis, u)
    if setup.mollify:
        xi, Vi = _probe_min(ev, zeta, setup.xa, setup.xb)
        M = Mollified(basis, u, setup.xa, setup.xb, setup.rho)

        def g(x):
            P = M(x)
            return (1 - x * x) / -P if P < 0 else np.inf

        xs = np.linspace(setup.xa, setup.xb, 41)
        gs = np.array([g(x) for x in xs])
        i = int(np.clip(np.argmin(gs), 1, len(xs) - 2))
        r = minimize_scalar(g, bounds=(xs[i - 1], xs[i + 1]), method="bounded",
                            options=dict(xatol=1e-12))
        xm, V = float(r.x), float(r.fun)
        tol = 1e-3 * (setup.xb - setup.xa)
        if not (setup.xa + tol < xm < setup.xb - tol):
            raise RuntimeError(f"minimiser {xm} at the edge of the window "
                               f"[{setup.xa}, {setup.xb}] (ζ = {zeta})")
    else:
        xi, Vi = _probe_min(ev, zeta, -zeta + 1e-7, 0.0)
        xm, V = xi, Vi
    h = float(_diam(mesh.p, mesh.t).max())
    return FEMSolution(zeta, level, IP, V, xm, Vi, xi, int(basis.N), h, ev,
                       setup,
                       time.process_time() - t0, basis, u)


# --------------------------------------------------------------------------
# extrapolation
# --------------------------------------------------------------------------
def richardson(values: Sequence[float], exponents: Sequence[int] =
               DEFAULT_EXPONENTS, ratio: float = 2.0):
    """Richardson tableau for values on meshes with h halving each time.

    Returns
    -------
    best, err, table
        ``best`` is the single entry of the last column, ``err`` the absolute
        difference of the last two entries of the last column with two
        entries, ``table`` the list of columns.
    """
    cols = [np.asarray(values, float)]
    for p in exponents:
        c = cols[-1]
        if c.size < 2:
            break
        f = ratio**p
        cols.append((f * c[1:] - c[:-1]) / (f - 1.0))
    two = [c for c in cols if c.size >= 2][-1]
    return float(cols[-1][-1]), float(abs(two[-1] - two[-2])), cols


def observed_orders(values: Sequence[float]) -> np.ndarray:
    """log2 of successive difference ratios (observed convergence orders)."""
    d = np.diff(np.asarray(values, float))
    return np.log2(np.abs(d[:-1] / d[1:]))


class Extrapolated(NamedTuple):
    """Extrapolated quantities at one ζ with error estimates."""
    zeta: float
    IP: float
    V: float
    abar: float
    pe: float
    vbar: float
    err_IP: float
    err_V: float
    err_abar: float
    err_pe: float
    err_vbar: float
    x_min: float
    err_x_min: float
    ndofs: int
    seconds: float
    levels: tuple
    raw: tuple


def auto_levels(setup: Setup, max_ndofs: int = DEFAULT_MAX_NDOFS,
                nlevels: int = 4) -> tuple:
    """``nlevels`` consecutive levels, the finest with ndofs ≤ ``max_ndofs``.

    ndofs ≈ 2 n0 4^L on the half domain, n0 = elements of the (graded)
    coarse mesh.
    """
    n0 = _graded_reference_mesh(setup.zeta, 0, setup.target).t.shape[1]
    Lmax = int(np.floor(np.log(1.03 * max_ndofs / (2.0 * n0)) / np.log(4.0)))
    Lmax = max(Lmax, nlevels)
    return tuple(range(Lmax - nlevels + 1, Lmax + 1))


def extrapolated(zeta: float, levels: Sequence[int] | None = None,
                 exponents: Sequence[int] = DEFAULT_EXPONENTS,
                 setup: Setup | None = None,
                 max_ndofs: int = DEFAULT_MAX_NDOFS) -> Extrapolated:
    """Solve on several uniform levels and Richardson-extrapolate.

    Parameters
    ----------
    zeta : float
    levels : sequence of int, optional
        Consecutive refinement levels; default :func:`auto_levels` (four
        levels, the finest with at most ``max_ndofs`` unknowns).
    exponents : sequence of int
        Richardson exponents, default (4, 4, 5, 6, 7).
    setup : Setup, optional
        Default :func:`make_setup`.

    Returns
    -------
    Extrapolated
        IP, V, ā, Pe and v̄ are each extrapolated from their per-level values;
        the error estimates are described in :func:`richardson`.  ``ndofs``
        is that of the finest level (half domain) and ``seconds`` the total
        CPU time.
    """
    t0 = time.process_time()
    if setup is None:
        setup = make_setup(zeta)
    if levels is None:
        levels = auto_levels(setup, max_ndofs)
    sols = [solve_unit_fem(zeta, L, setup) for L in levels]
    IPs = np.array([s.IP for s in sols])
    Vs = np.array([s.V for s in sols])
    der = np.array([derived(zeta, a, b) for a, b in zip(IPs, Vs, strict=True)])
    out = {}
    for name, vals in (("IP", IPs), ("V", Vs), ("abar", der[:, 0]),
                       ("pe", der[:, 1]), ("vbar", der[:, 2]),
                       ("x_min", [s.x_min for s in sols])):
        out[name] = richardson(vals, exponents)[:2]
    raw = tuple((s.level, int(s.ndofs), s.IP, s.V, s.x_min, s.V_interp)
                for s in sols)
    return Extrapolated(
        zeta, out["IP"][0], out["V"][0], out["abar"][0], out["pe"][0],
        out["vbar"][0], out["IP"][1], out["V"][1], out["abar"][1],
        out["pe"][1], out["vbar"][1], out["x_min"][0], out["x_min"][1],
        int(sols[-1].ndofs), time.process_time() - t0, tuple(levels), raw)


# --------------------------------------------------------------------------
# root finding in Pe
# --------------------------------------------------------------------------
class ContactFEM(NamedTuple):
    """ζ and ā for a target Pe, with error estimates."""
    pe: float
    zeta: float
    abar: float
    err_zeta: float
    err_abar: float
    IP: float
    V: float
    ndofs: int
    seconds: float
    per_level: tuple


_ZETA_SCAN = (0.9999, 0.999, 0.995, 0.99, 0.97, 0.94, 0.9, 0.85, 0.8, 0.75,
              0.7, 0.65, 0.6, 0.55, 0.5, 0.47, 0.45, 0.43, 0.41, 0.40)


def _rough_pe(zeta, level=4):
    """Cheap probed Pe on a uniform mesh (bracketing only)."""
    basis, u, IP = solve_poisson(physical_mesh(zeta, level), _f_contact)
    _, V, _ = _ratio_grid_min(PointEval(basis, u), zeta, -zeta + 1e-9, 0.0,
                              1601)
    return derived(zeta, IP, V)[1]


def _pe_at(zeta, level, setup=None):
    s = solve_unit_fem(zeta, level, setup)
    a, pe, _ = derived(zeta, s.IP, s.V)
    return pe, a, s


def contact_at_peclet_fem(pe: float, levels: Sequence[int] | None = None,
                          exponents: Sequence[int] = DEFAULT_EXPONENTS,
                          bracket: tuple[float, float] | None = None,
                          max_ndofs: int = DEFAULT_MAX_NDOFS,
                          ) -> ContactFEM:
    """ζ(Pe) and ā(Pe) by refine-then-root-find plus Richardson.

    1. Bracket (scan of ζ) and ``brentq`` on a cheap probed Pe from a
       uniform level-4 mesh: only a starting value.
    2. Fix the setup (window, ρ, grading) at that ζ.  On each level solve
       Pe_L(ζ_L) = pe by secant iterations started from the previous level's
       root and slope (two or three solves per level; the slope barely
       changes between levels).  ā_L is interpolated to ζ_L from the last two
       iterates.
    3. Richardson-extrapolate the sequences ζ_L and ā_L (same expansion in h
       as IP and V) with the error estimate of :func:`richardson`.
    """
    t0 = time.process_time()
    if bracket is None:
        bracket = _bracket_zeta(pe)
    z0 = brentq(_rough_misfit, *bracket, args=(pe,), xtol=1e-7)
    setup = make_setup(z0)
    if levels is None:
        levels = auto_levels(setup, max_ndofs)
    L0 = levels[0]
    # slope dPe/dζ on the coarsest level with the fixed setup
    dz = 1e-5
    slope = (_pe_at(z0 + dz, L0, setup)[0] - _pe_at(z0 - dz, L0, setup)[0]) \
        / (2 * dz)
    z, per = z0, []
    for L in levels:
        row, z, slope = _secant_level(pe, z, slope, L, setup)
        per.append(row)
    zs = [q[1] for q in per]
    As = [q[2] for q in per]
    zr, ze, _ = richardson(zs, exponents)
    ar, ae, _ = richardson(As, exponents)
    return ContactFEM(pe, zr, ar, ze, ae, per[-1][4], per[-1][5], per[-1][3],
                      time.process_time() - t0, tuple(per))


def _rough_misfit(z, pe):
    """Cheap probed Pe(ζ) − pe; 1e12 beyond ζ∞ (no P < 0 on the axis)."""
    try:
        return _rough_pe(z) - pe
    except ValueError:
        return 1e12


def _bracket_zeta(pe):
    """(ζ_lo, ζ_hi) from the scan of ζ, the rough Pe(ζ) − pe changing sign."""
    prev = None
    for z in _ZETA_SCAN:
        if _rough_misfit(z, pe) > 0:
            if prev is None:
                raise ValueError(f"Pe = {pe} needs ζ > {z}")
            return (z, prev)
        prev = z
    raise ValueError(f"Pe = {pe} beyond ζ = {_ZETA_SCAN[-1]}")


def _secant_level(pe, z, slope, L, setup):
    """Root ζ_L of Pe_L(ζ) = pe on level L: secant iterations from ζ = z and
    the slope dPe/dζ.

    Returns the per-level row (L, ζ_L, ā_L, ndofs, IP, V, iterations), ā_L
    interpolated to ζ_L from the last two iterates, then ζ_L and the last
    slope (the next level's start)."""
    its = []                                   # (ζ, Pe_L, ā_L)
    zc, step, s = z, 0.0, None
    for _ in range(6):
        p, a, s = _pe_at(zc, L, setup)
        its.append((zc, p, a))
        if len(its) >= 2 and its[-1][0] != its[-2][0]:
            slope = (its[-1][1] - its[-2][1]) / (its[-1][0] - its[-2][0])
        step = -(p - pe) / slope
        if abs(step) < 1e-10:      # remaining error ~ step × 1e-3
            break
        zc = zc + step
    else:
        raise RuntimeError(f"secant did not converge on level {L}")
    zr, _, ar = its[-1]
    if len(its) >= 2 and its[-1][0] != its[-2][0]:
        ar += (its[-1][2] - its[-2][2]) / (its[-1][0] - its[-2][0]) * step
    row = (L, float(zr + step), float(ar), int(s.ndofs), s.IP, s.V, len(its))
    return row, zr + step, slope


# --------------------------------------------------------------------------
# checks
# --------------------------------------------------------------------------
def offaxis_scan(sol: FEMSolution, ntheta: int = 60, nrad: int = 40,
                 smax: float = 0.995):
    """Coarse 2-D scan of (1 − r²)/(−P_h) over the upper half of D.

    Points (s R(θ) cos θ, s R(θ) sin θ), θ ∈ (0, π), s ∈ (0, smax], R the
    boundary radius.  Returns (min ratio, x, y) over points with P_h < 0.
    """
    zeta = sol.zeta
    th = np.linspace(0.0, np.pi, ntheta + 2)[1:-1]
    s = np.linspace(0.0, smax, nrad + 1)[1:]
    T, S = np.meshgrid(th, s)
    c, sn = np.cos(T), np.sin(T)
    R = np.where(c < 0, 1 / np.sqrt((c / zeta) ** 2 + sn**2), 1.0)
    X, Y = S * R * c, S * R * sn
    P = sol.P(np.array([X.ravel(), Y.ravel()]))
    N = 1 - X.ravel() ** 2 - Y.ravel() ** 2
    neg = P < 0
    g = np.where(neg, N / np.where(neg, -P, 1.0), np.inf)
    i = int(np.argmin(g))
    return float(g[i]), float(X.ravel()[i]), float(Y.ravel()[i])


def manufactured(zeta: float):
    """Manufactured solution u = (1 − (x/ζ)² − y²)(1 − x² − y²) on D(ζ).

    u vanishes on the ellipse (first factor) and on the circle (second
    factor), so on all of ∂D(ζ); it is smooth and even in y.

    Returns
    -------
    u, f, s, integral
        f = −Δu, s a particular solution of Δs = f (u + s is harmonic),
        integral = ∫∫_D u dA by tensor Gauss quadrature (exact up to
        rounding for this polynomial).
    """
    k = 1.0 / zeta**2

    def u(x):
        return (1 - k * x[0] ** 2 - x[1] ** 2) * (1 - x[0] ** 2 - x[1] ** 2)

    # −Δ(ab) = −aΔb − bΔa − 2∇a·∇b with a = 1 − kx² − y², b = 1 − x² − y²
    # = 4a + (2k + 2) b − 8(k x² + y²) = c0 + cx x² + cy y²
    c0 = 4 + 2 * k + 2
    cx = -4 * k - (2 * k + 2) - 8 * k
    cy = -4 - (2 * k + 2) - 8

    def f(x):
        return c0 + cx * x[0] ** 2 + cy * x[1] ** 2

    def s(x):
        return c0 * (x[0] ** 2 + x[1] ** 2) / 4 + cx * x[0] ** 4 / 12 \
            + cy * x[1] ** 4 / 12

    r, wr = np.polynomial.legendre.leggauss(12)
    r, wr = 0.5 * (r + 1), 0.5 * wr
    t, wt = np.polynomial.legendre.leggauss(40)
    t, wt = 0.5 * np.pi * t, 0.5 * np.pi * wt           # (−π/2, π/2)
    R, Tt = np.meshgrid(r, t)
    W = np.outer(wt, wr) * R
    right = np.sum(W * u(np.array([R * np.cos(Tt), R * np.sin(Tt)])))
    left = zeta * np.sum(W * u(np.array([-zeta * R * np.cos(Tt),
                                         R * np.sin(Tt)])))
    return u, f, s, float(right + left)


def solve_manufactured(zeta: float, level: int, x0: float, rho: float):
    """FE solve of the manufactured problem.

    Returns
    -------
    (integral_h, point_h, P)
        ∫∫ u_h, the mean-value point value at (x0, 0) with disk radius ρ,
        and a probe evaluator of u_h.
    """
    u, f, s, _ = manufactured(zeta)
    basis, uh, I = solve_poisson(physical_mesh(zeta, level), f)
    M = Mollified(basis, uh, x0, x0, rho, s=s)
    return I, M(x0), PointEval(basis, uh)
