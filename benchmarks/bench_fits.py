"""Indentation fits: time against recovery error on noise-free synthetic curves.

Rows: per-load fit (analytic Jacobian, as in poroslide.fitting, and the same
fit with scipy's finite-difference Jacobian as the plain alternative) and the
joint fit of three loads, at several numbers of points per curve; errors of τ
(or Ẽ and κ) against the truth the curves were drawn from.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from _common import best_time, parser, pick, rel, write_csv
from poroslide import paper
from poroslide.fitting import fit_joint, fit_load
from poroslide.indentation import contact_radius, depth_fraction, static_scales

R, E0, E, KAPPA = paper.R, paper.E0, paper.E_TILDE, paper.KAPPA  # the benchmark's set-up: the paper's


def curve(Fn, n):
    sc = static_scales(R, E0, E, KAPPA, Fn)
    t = np.geomspace(0.01 * float(sc.tau), 100 * float(sc.tau), n)
    return t, contact_radius(t, sc), sc


def finite_difference_fit(t, a, a0g, taug):
    """The same model and parameters, fitted with least_squares' default 2-point Jacobian."""
    res = least_squares(lambda p: np.exp(p[0]) * np.sqrt(depth_fraction(t / np.exp(p[1]))) - a,
                        [np.log(a0g), np.log(taug)], method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    return float(np.exp(res.x[1]))


def main():
    args = parser(__doc__, "results/benchmarks/fits.csv").parse_args()
    rows = []
    for n in pick(args, quick=[20, 60], report=[10, 20, 60, 200, 600], full=[10, 20, 60, 200, 600]):
        t, a, sc = curve(0.2, n)
        tau = float(sc.tau)
        f = fit_load(t, a, R=R, e0=E0, Fn=0.2)
        rows.append(dict(method="fit_load (analytic Jacobian)", param=n, time_s=best_time(
            lambda t=t, a=a: fit_load(t, a, R=R, e0=E0, Fn=0.2), repeat=3), err_tau=rel(f.tau, tau),
            err_E=rel(f.E_tilde, E), err_kappa=rel(f.kappa, KAPPA), nfev=f.nfev))
        tau_fd = finite_difference_fit(t, a, float(a.max()) * 1.02, f.tau * 1.3)
        rows.append(dict(method="least_squares, finite-difference Jacobian", param=n, time_s=best_time(
            lambda t=t, a=a, f=f: finite_difference_fit(t, a, float(a.max()) * 1.02, f.tau * 1.3), repeat=3),
            err_tau=rel(tau_fd, tau)))
        curves = [(Fn, *curve(Fn, n)[:2]) for Fn in (0.05, 0.2, 0.6)]
        j = fit_joint(curves, R=R, e0=E0)
        rows.append(dict(method="fit_joint (3 loads)", param=n, time_s=best_time(
            lambda curves=curves: fit_joint(curves, R=R, e0=E0), repeat=3), err_E=rel(j.E_tilde, E),
            err_kappa=rel(j.kappa, KAPPA), err_tau=rel(j.tau[1], tau), nfev=j.nfev))
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
