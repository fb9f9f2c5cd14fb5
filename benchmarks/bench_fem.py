"""scikit-fem P1 and P2 on D(ζ) against the lightning solver: work against precision.

P2: the test oracle's solver (tests/poroslide_oracle/fem_contact.py: curved quadratic
mesh, mean-value point evaluation) at uniform levels. P1: linear elements on
the straight-sided version of the same meshes, V from interpolated point values
along the axis. Errors of IP and V against lightning at n = 56 (itself checked
against the extrapolated P2 oracle in tests/test_fem_oracle.py).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import scipy.sparse.linalg as spla
from scipy.optimize import minimize_scalar

from _common import parser, pick, rel, write_csv
from poroslide.contact import Resolution, solve_unit

# The FEM oracle is test code, not part of the installed package: import it from the repository's tests/.
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from poroslide_oracle.fem_contact import physical_mesh, solve_unit_fem  # noqa: E402  (after the path)


def p1_solve(zeta, level):
    from skfem import Basis, BilinearForm, ElementTriP1, LinearForm, MeshTri, asm
    from skfem.helpers import dot, grad

    t0 = time.process_time()
    m2 = physical_mesh(zeta, level)
    mesh = MeshTri(m2.p, m2.t)
    basis = Basis(mesh, ElementTriP1())
    A = asm(BilinearForm(lambda u, v, w: dot(grad(u), grad(v))), basis)
    b = asm(LinearForm(lambda v, w: 8 * w.x[0] * v), basis)
    bf = mesh.boundary_facets()
    on_axis = np.abs(mesh.p[1, mesh.facets[:, bf]]).max(axis=0) < 1e-13
    D = basis.get_dofs(facets=bf[~on_axis]).all()
    I = np.setdiff1d(np.arange(basis.N), D)
    u = np.zeros(basis.N)
    u[I] = spla.splu(A[I][:, I].tocsc()).solve(b[I])
    IP = 2.0 * float(asm(LinearForm(lambda v, w: v), basis) @ u)

    def ratio(x):  # just above the axis, which is a boundary of the half-domain mesh
        P = float((basis.probes(np.array([[x], [1e-12]])) @ u)[0])
        return (1 - x * x) / -P if P < 0 else np.inf

    xs = np.linspace(-zeta * 0.999, -1e-3, 200)
    k = int(np.argmin([ratio(x) for x in xs]))
    r = minimize_scalar(ratio, bounds=(xs[max(k - 1, 0)], xs[min(k + 1, len(xs) - 1)]), method="bounded")
    return IP, float(r.fun), int(basis.N), time.process_time() - t0


def main():
    args = parser(__doc__, "results/benchmarks/fem.csv").parse_args()
    zetas = pick(args, quick=[0.7], report=[0.56], full=[0.9, 0.7, 0.56])
    levels_p1 = pick(args, quick=[2, 3, 4], report=[2, 3, 4, 5, 6], full=[2, 3, 4, 5, 6])
    levels_p2 = pick(args, quick=[2, 3], report=[2, 3, 4, 5], full=[2, 3, 4, 5])
    rows = []
    for z in zetas:
        ref = solve_unit(z, Resolution(56, 56))
        for level in levels_p1:
            IP, V, n, t = p1_solve(z, level)
            rows.append(dict(method="scikit-fem P1", param=level, zeta=z, ndofs=n, time_s=t,
                             err_V=rel(V, ref.V), err_IP=rel(IP, ref.IP)))
        for level in levels_p2:
            s = solve_unit_fem(z, level)
            rows.append(dict(method="scikit-fem P2", param=level, zeta=z, ndofs=s.ndofs, time_s=s.seconds,
                             err_V=rel(s.V, ref.V), err_IP=rel(s.IP, ref.IP)))
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
