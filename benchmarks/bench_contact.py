"""The Pe > 1 lightning solver: work against precision.

Three tables in one CSV (column `table`):
- `unit`: one unit-domain solve at resolution n (degree = poles = n) for
  several ζ; error of V and IP against n = 56, and the boundary misfit.
- `peclet`: `contact_at_peclet(pe, rtol)`; error of ā and ζ against rtol = 1e-13
  and the estimated error the result reports; time per Pe point.
- `branch`: `trace_branch(1e3, 200)`, the whole branch, total time.
"""

from __future__ import annotations

import time

import pandas as pd

from _common import best_time, parser, rel, write_csv
from poroslide.contact import Resolution, contact_at_peclet, solve_unit, trace_branch


def main():
    args = parser(__doc__, "results/benchmarks/contact.csv").parse_args()
    zetas = [0.9, 0.56] if args.quick else [0.95, 0.9, 0.7, 0.56, 0.45, 0.42]
    ns = [8, 16, 24, 32] if args.quick else [8, 12, 16, 20, 24, 28, 32, 36, 40, 44, 48]
    rows = []
    for z in zetas:
        ref = solve_unit(z, Resolution(56, 56))
        for n in ns:
            sol = solve_unit(z, Resolution(n, n))
            t = best_time(lambda: solve_unit(z, Resolution(n, n)), repeat=3)
            rows.append(dict(table="unit", method="lightning", param=n, zeta=z, pe=ref.V / ((ref.I0 + ref.V * ref.IP) / (0.5 * 3.141592653589793)) ** -0.5,
                             time_s=t, err_V=rel(sol.V, ref.V), err_IP=rel(sol.IP, ref.IP), residual=sol.residual))
    pes = [2.0, 50.0] if args.quick else [1.1, 2.0, 10.0, 50.0, 1000.0, 1e4]
    rtols = [1e-6, 1e-10] if args.quick else [1e-4, 1e-6, 1e-8, 1e-10, 1e-12]
    for pe in pes:
        ref = contact_at_peclet(pe, rtol=1e-13)
        for rtol in rtols:
            r = contact_at_peclet(pe, rtol=rtol)
            t = best_time(lambda: contact_at_peclet(pe, rtol=rtol), repeat=3, min_total=0.2)
            rows.append(dict(table="peclet", method="lightning", param=rtol, zeta=r.zeta, pe=pe, time_s=t,
                             err_abar=rel(r.abar, ref.abar), err_zeta=rel(r.zeta, ref.zeta), est_error=r.error,
                             residual=r.residual, nfev=r.nfev, success=r.success))
    n_branch = 40 if args.quick else 200
    t = time.perf_counter()
    pts = trace_branch(1e3, n_branch)
    t = time.perf_counter() - t
    rows.append(dict(table="branch", method="lightning", param=n_branch, pe=pts[-1].pe, time_s=t,
                     est_error=max(p.error for p in pts), success=all(p.success for p in pts)))
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
