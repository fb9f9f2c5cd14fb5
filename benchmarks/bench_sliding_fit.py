"""Permeability from sliding: the branch interpolant's error against the solver, and time per fit.

Rows `interpolant`: |Δζ| and |Δā|/ā of `branch_interp.branch()` against
`contact_at_velocity` (rtol 1e-12 where it converges, else 1e-10) at points
between the Chebyshev nodes, and the time of one vectorized evaluation of
`param` points against one solver call.
Rows `fit_sliding` / `fit_sliding_joint`: time per fit and recovery error of
v_c (per load) or κ (joint) on noise-free data at the paper's loads, and on
data with 1 µm noise on a and b (error then in units of the fit's SE).
"""

from __future__ import annotations

import time

import numpy as np
import pandas as pd

from _common import best_time, parser, pick, rel, write_csv
from poroslide import paper
from poroslide.branch_interp import VBAR_MAX, branch, nodes
from poroslide.contact import contact_at_velocity
from poroslide.material import Material
from poroslide.sliding_fit import fit_sliding, fit_sliding_joint

MATERIAL = Material(**paper.MATERIAL)
LOADS = np.array(paper.LOADS)


def interpolant_rows(n_points):
    u = nodes()
    mid = 0.5 * (u[1:] + u[:-1])  # between the nodes: where interpolation errors peak
    pick = mid[np.linspace(0, len(mid) - 1, n_points).round().astype(int)]
    rows = []
    for ui in pick:
        vbar = float(np.exp(ui))
        c = contact_at_velocity(vbar, rtol=1e-12)
        if not c.success:
            c = contact_at_velocity(vbar, rtol=1e-10)
        t0 = time.perf_counter()
        c_again = contact_at_velocity(vbar, rtol=1e-10)
        t_solver = time.perf_counter() - t0
        br = branch()(vbar)
        rows.append(dict(method="interpolant", case=f"vbar={vbar:.6g}", param=vbar,
                         err_zeta=abs(br.zeta - c.zeta),
                         err_abar=rel(br.abar, c.abar), solver_error=c.error, time_s=t_solver,
                         nfev=c_again.nfev))
    v = np.geomspace(1.0, VBAR_MAX, 1000)
    rows.append(dict(method="interpolant", case="1000 points, vectorized", param=1000,
                     time_s=best_time(lambda: branch()(v), repeat=5)))
    return rows


def clean_radii(v):
    """(Fn, v, a, b) per load: the model's radii (the fits below use no friction, so none is computed)."""
    out = []
    for Fn in LOADS:
        sc = MATERIAL.scales(Fn)
        cs = [contact_at_velocity(float(vi / sc.v_c), rtol=1e-10) for vi in v]
        if not all(c.success for c in cs):
            raise RuntimeError(f"contact solve failed at Fn={Fn} N: "
                               f"{next(c.message for c in cs if not c.success)}")
        a = np.array([c.abar for c in cs]) * float(sc.a0)
        out.append((Fn, v, a, a * np.array([c.zeta for c in cs])))
    return out


def fit_rows(n_velocities, rng):
    clean = clean_radii(np.geomspace(1e-6, 1e-3, n_velocities))
    rows = []
    for noise in (0.0, 1e-6):
        data = [(Fn, v, a + noise * rng.standard_normal(len(v)), b + noise * rng.standard_normal(len(v)))
                for Fn, v, a, b in clean]
        Fn, v, a, b = data[1]
        vc = float(MATERIAL.scales(Fn).v_c)
        f = fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn)
        err = rel(f.v_c, vc) if noise == 0 else abs(f.v_c - vc) / f.v_c_se
        rows.append(dict(method="fit_sliding (one load, a0 fitted)", case=f"noise {noise * 1e6:g} um",
                         param=len(v), err_vc=err, time_s=best_time(
                             lambda v=v, a=a, b=b, Fn=Fn: fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0,
                                                                      Fn=Fn), repeat=5),
                         nfev=f.nfev))
        j = fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0)
        err = rel(j.kappa, MATERIAL.kappa) if noise == 0 else abs(j.kappa - MATERIAL.kappa) / j.kappa_se
        rows.append(dict(method="fit_sliding_joint (3 loads)", case=f"noise {noise * 1e6:g} um", param=len(v),
                         err_kappa=err, time_s=best_time(
                             lambda data=data: fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0),
                             repeat=5),
                         nfev=j.nfev))
    return rows


def main():
    args = parser(__doc__, "results/benchmarks/sliding_fit.csv").parse_args()
    rng = np.random.default_rng(0)
    # between-node points: the report's set samples the whole branch; the full set every other interval
    rows = interpolant_rows(pick(args, quick=3, report=6, full=16))
    for n in pick(args, quick=[8], report=[8, 20], full=[8, 20]):
        rows += fit_rows(n, rng)
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
