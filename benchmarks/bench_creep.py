"""Creep-law inversion: poroslide's regime-split Newton against scipy.optimize.brentq.

Writes one row per (method, s-range): time per point and the worst relative
error of u and of 1 − u against mpmath at 50 digits.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np
import pandas as pd
from scipy.optimize import brentq

from _common import best_time, parser, pick, write_csv
from poroslide.indentation import depth_deficit, depth_fraction


def reference(s):
    with mp.workdps(50):
        x = mp.findroot(lambda x: x - mp.tanh(x) - mp.mpf(s),
                        mp.cbrt(3 * mp.mpf(s)) if s < 1 else mp.mpf(s) + 1)
        return float(mp.tanh(x)), float(2 / (1 + mp.exp(2 * x)))


def brentq_u(s):
    """The obvious alternative: brentq on artanh(u) − u − s over (0, 1)."""
    if s == 0:
        return 0.0

    def f(u):
        return np.arctanh(u) - u - s

    hi = 1 - 1e-16
    if f(hi) < 0:
        return hi
    return brentq(f, 0.0, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=200)


def main():
    args = parser(__doc__, "results/benchmarks/creep.csv").parse_args()
    n = pick(args, quick=40, report=100, full=200)
    ranges = {"1e-12..1e-3": (1e-12, 1e-3), "1e-3..1": (1e-3, 1.0), "1..30": (1.0, 30.0),
              "30..300": (30.0, 300.0)}
    rows = []
    for name, (lo, hi) in ranges.items():
        s = np.geomspace(lo, hi, n)
        ref = np.array([reference(x) for x in s])
        u_p, d_p = depth_fraction(s), depth_deficit(s)
        u_b = np.array([brentq_u(x) for x in s])
        d_b = 1 - u_b
        for method, u, d, fn in [
            ("poroslide (vectorized)", u_p, d_p, lambda s=s: depth_fraction(s)),
            ("poroslide (one call per point)", u_p, d_p, lambda s=s: [depth_fraction(x) for x in s]),
            ("scipy brentq", u_b, d_b, lambda s=s: [brentq_u(x) for x in s]),
        ]:
            t = best_time(fn, repeat=3)
            rows.append(dict(method=method, s_range=name, n_points=n, time_per_point_s=t / n,
                             max_rel_err_u=float(np.max(np.abs(u - ref[:, 0]) / ref[:, 0])),
                             max_rel_err_deficit=float(np.max(np.abs(d - ref[:, 1]) / ref[:, 1]))))
    big = np.geomspace(1e-12, 300, 100_000)
    rows.append(dict(method="poroslide (vectorized)", s_range="1e-12..300, 1e5 points", n_points=big.size,
                     time_per_point_s=best_time(lambda: depth_fraction(big), repeat=3) / big.size,
                     max_rel_err_u=np.nan, max_rel_err_deficit=np.nan))
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
