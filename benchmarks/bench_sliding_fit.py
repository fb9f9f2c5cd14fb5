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

from _common import best_time, parser, rel, write_csv
from poroslide import paper
from poroslide.branch_interp import VBAR_MAX, branch, nodes
from poroslide.contact import contact_at_velocity
from poroslide.material import Material
from poroslide.sliding_fit import fit_sliding, fit_sliding_joint
from poroslide.synthetic import friction_dataset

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
        rows.append(dict(method="interpolant", case=f"vbar={vbar:.6g}", param=vbar, err_zeta=abs(br.zeta - c.zeta),
                         err_abar=rel(br.abar, c.abar), solver_error=c.error, time_s=t_solver,
                         nfev=c_again.nfev))
    v = np.geomspace(1.0, VBAR_MAX, 1000)
    rows.append(dict(method="interpolant", case="1000 points, vectorized", param=1000,
                     time_s=best_time(lambda: branch()(v), repeat=5)))
    return rows


def load(d, k):
    m = d["load_mN"] == LOADS[k] * 1e3
    return LOADS[k], d["v_mm_s"][m] * 1e-3, d["a_um"][m] * 1e-6, d["b_um"][m] * 1e-6


def fit_rows(n_velocities, rng):
    clean = friction_dataset(MATERIAL, LOADS, np.geomspace(1e-6, 1e-3, n_velocities), noise_Ft_rel=0.0,
                             radii="noise", noise_ab_m=0.0, seed=1)
    rows = []
    for noise in (0.0, 1e-6):
        data = []
        for k in range(len(LOADS)):
            Fn, v, a, b = load(clean, k)
            data.append((Fn, v, a + noise * rng.standard_normal(len(v)), b + noise * rng.standard_normal(len(v))))
        Fn, v, a, b = data[1]
        vc = float(MATERIAL.scales(Fn).v_c)
        f = fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn)
        err = rel(f.v_c, vc) if noise == 0 else abs(f.v_c - vc) / f.v_c_se
        rows.append(dict(method="fit_sliding (one load, a0 fitted)", case=f"noise {noise * 1e6:g} um",
                         param=len(v), err_vc=err, time_s=best_time(
                             lambda: fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn), repeat=5),
                         nfev=f.nfev))
        j = fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0)
        err = rel(j.kappa, MATERIAL.kappa) if noise == 0 else abs(j.kappa - MATERIAL.kappa) / j.kappa_se
        rows.append(dict(method="fit_sliding_joint (3 loads)", case=f"noise {noise * 1e6:g} um", param=len(v),
                         err_kappa=err, time_s=best_time(
                             lambda: fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0), repeat=5), nfev=j.nfev))
    return rows


def main():
    args = parser(__doc__, "results/benchmarks/sliding_fit.csv").parse_args()
    rng = np.random.default_rng(0)
    rows = interpolant_rows(4 if args.quick else 16)
    for n in ([8] if args.quick else [8, 20]):
        rows += fit_rows(n, rng)
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
