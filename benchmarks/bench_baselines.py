"""The paper's methods as baselines: the plain harmonic series (unit problem, N terms)
and the incremental Δζ/Δā march of Appendix B, against the lightning solver.

Tables (column `table`):
- `unit`: series at N terms vs lightning at resolution n, same ζ; errors of V
  and IP against lightning at n = 56.
- `velocity`: `paper_procedure(vbar, dzeta=d, dabar=d, n_terms=20)` and
  `contact_at_velocity(vbar, rtol)`; errors of ā and ζ against rtol = 1e-13.
"""

from __future__ import annotations

import pandas as pd

from _common import best_time, parser, pick, rel, timed, write_csv
from poroslide.contact import Resolution, contact_at_velocity, solve_unit
from poroslide.contact.baseline import paper_procedure
from poroslide.contact.series import solve_unit_series


def main():
    args = parser(__doc__, "results/benchmarks/baselines.csv").parse_args()
    zetas = pick(args, quick=[0.7], report=[0.56], full=[0.9, 0.7, 0.56, 0.45])
    Ns = pick(args, quick=[10, 40], report=[5, 10, 20, 40, 80, 160, 320], full=[5, 10, 20, 40, 80, 160, 320])
    rows = []
    for z in zetas:
        ref = solve_unit(z, Resolution(56, 56))
        for N in Ns:
            sol = solve_unit_series(z, N)
            rows.append(dict(table="unit", method="plain series", param=N, zeta=z,
                             time_s=best_time(lambda z=z, N=N: solve_unit_series(z, N), repeat=3),
                             err_V=rel(sol.V, ref.V), err_IP=rel(sol.IP, ref.IP), residual=sol.residual))
    # steps of the paper's procedure per v̄ (its cost grows as 1/step and with v̄: 0.3–45 s per call)
    all_steps = [4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4]
    steps = pick(args, quick={2.0: [4e-3, 1e-3]}, report={2.0: [4e-3, 2e-3, 1e-3], 20.0: [4e-3]},
                 full={2.0: all_steps, 20.0: all_steps})
    for vb in steps:
        ref = contact_at_velocity(vb, rtol=1e-13)
        for d in steps[vb]:
            t, r = timed(lambda vb=vb, d=d: paper_procedure(vb, dzeta=d, dabar=d, n_terms=20))
            rows.append(dict(table="velocity", method="paper procedure (N=20)", param=d, vbar=vb, time_s=t,
                             err_abar=rel(r.abar, ref.abar), err_zeta=rel(r.zeta, ref.zeta), n_solves=r.nfev,
                             success=r.success))
        for rtol in [1e-3, 1e-6, 1e-10]:
            r = contact_at_velocity(vb, rtol=rtol)
            rows.append(dict(table="velocity", method="lightning", param=rtol, vbar=vb,
                             time_s=best_time(lambda vb=vb, rtol=rtol: contact_at_velocity(vb, rtol=rtol),
                                              repeat=3),
                             err_abar=rel(r.abar, ref.abar), err_zeta=rel(r.zeta, ref.zeta), n_solves=r.nfev,
                             success=r.success))
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
