"""Draft -- being developed."""
from __future__ import annotations

import time
from typing import Callable, NamedTuple, Optional, Sequence

import numpy as np
import scipy.sparse.linalg as spla
from scipy.optimize import minimize_scalar
from scipy.spatial import cKDTree
from skfem import (Basis, BilinearForm, CellBasis, ElementTriP2, LinearForm,
                   MeshTri1, MeshTri2, asm)
from skfem.helpers import dot, grad

_NSECT = 4                      # sectors of the reference half-polygon
_DPHI = np.pi / _NSECT          # sector opening angle
_COSH = np.cos(_DPHI / 2)
_ELEM = ElementTriP2()
CORNER = np.array([0.0, 1.0])   # curvature-jump point (upper half)


def _blend(p):
    """Map the reference half-polygon onto the closed upper unit half-disk."""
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
    q = p.copy()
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


def graded_reference_mesh(zeta, corner_passes=0, target=None):
    """Coarse reference mesh, a-priori graded, before uniform refinement."""
    m = _base_mesh()
    for j in range(corner_passes):
        c = _phys(m.p[:, m.t].mean(axis=1), zeta)
        d = np.linalg.norm(c - CORNER[:, None], axis=0)
        mk = np.nonzero(d < 0.6 * 0.5**j)[0]
        m = m.refined(mk)
    if target is not None:
        xc, hloc, rad = target
        for _ in range(30):
            pp = _phys(m.p, zeta)
            c = pp[:, m.t].mean(axis=1)
            dk = _diam(pp, m.t)
            d = np.hypot(c[0] - xc, c[1])
            mk = np.nonzero((d < rad + dk) & (dk > hloc))[0]
            if mk.size == 0:
                break
            m = m.refined(mk)
    return m


def physical_mesh(zeta, level, corner_passes=0, target=None):
    m = graded_reference_mesh(zeta, corner_passes, target)
    if level:
        m = m.refined(level)
    m2 = MeshTri2.from_mesh(m)
    from dataclasses import replace
    return replace(m2, doflocs=_phys(m2.doflocs, zeta))


@BilinearForm
def _lap(u, v, w):
    return dot(grad(u), grad(v))


def solve_poisson(mesh, f, intorder=6):
    basis = Basis(mesh, _ELEM, intorder=intorder)
    A = asm(_lap, basis)
    b = asm(LinearForm(lambda v, w: f(w.x) * v), basis)
    bf = mesh.boundary_facets()
    yv = np.abs(mesh.p[1, mesh.facets[:, bf]]).max(axis=0)
    arc = bf[yv > 1e-13]
    D = basis.get_dofs(facets=arc).all()
    N = basis.N
    I = np.setdiff1d(np.arange(N), D)
    u = np.zeros(N)
    lu = spla.splu(A[I][:, I].tocsc(), permc_spec="COLAMD")
    u[I] = lu.solve(b[I])
    ones = asm(LinearForm(lambda v, w: v), basis)
    return basis, u, 2.0 * ones @ u
