"""The Pe > 1 lightning solver: work against precision, speed as users call it, the friction peak.

Tables in one CSV (column `table`):
- `unit`: one unit-domain solve at resolution n (degree = poles = n) for
  several ζ; error of V and IP against n = 56, and the boundary misfit.
- `peclet`: `contact_at_peclet(pe, rtol)`; true error (max over ā, ζ, Pe, v̄, V)
  against rtol = 1e-13, the estimated error the result reports, median time per
  Pe point, unit solves.
- `friction`: J, lift and Ft/Fn at the default rtol against rtol = 1e-13 with
  a finer J rule, beside their error estimates.
- `speed`: per Pe point, median time in a default environment (no threading
  variable) and with OPENBLAS_NUM_THREADS=1, measured in child processes of this
  run, with unit solves; `first_call` is the first call after import.
- `branch`: `trace_branch(1e3, 200)`, the whole branch, median time (single-threaded; also in
  the default environment in the full set).
- `peak`: the friction peak Pe*, ζ*, (Ft/Fn)* (α ≡ 0) from a polynomial fit of
  the shear term against ζ near its maximum, with the spread over fits.

Case sets (`CASES`): `report` (the default) keeps what the report and the claims read: the
unit table at ζ = 0.56 over every resolution, every Pe of the `peclet` table at
rtol 1e-6 and 1e-10, the speed table and the whole branch in one child process per
environment, two estimates of the friction peak (its spread needs two); `full` every case,
`quick` a smoke set.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time

import numpy as np

if "--probe" not in sys.argv:  # the probe child imports only the solver (pandas would add ~0.4 s)
    import pandas as pd

    from _common import best_time, parser, rel, write_csv

SPEED_PES = [1.1, 2.0, 10.0, 50.0, 1000.0]
WP_PES = [1.1, 10.0, 1e3, 1e6, 1e9]
FIELDS = ("pe", "vbar", "abar", "zeta", "V")

#: The cases of each case set.
CASES = {
    "quick": dict(speed_rounds=1, speed_repeat=3, branch_n=40, branch_repeat=1, branch_envs=("default", "1"),
                  unit_zetas=[0.9, 0.56], unit_ns=[8, 16, 24, 32], unit_min_total=0.02,
                  wp_pes=[10.0, 1e6], wp_rtols=[1e-6, 1e-10], wp_repeat=3,
                  friction_pes=[30.0], peak_fits=[(2e-3, 6, 13)]),
    "report": dict(speed_rounds=1, speed_repeat=5, branch_n=200, branch_repeat=1, branch_envs=("1",),
                   unit_zetas=[0.56], unit_ns=list(range(8, 49, 4)), unit_min_total=0.02,
                   wp_pes=WP_PES, wp_rtols=[1e-6, 1e-10], wp_repeat=3,
                   friction_pes=[2.0, 1e3], peak_fits=[(2e-3, 6, 13), (1e-3, 6, 13)]),
    "full": dict(speed_rounds=2, speed_repeat=9, branch_n=200, branch_repeat=3, branch_envs=("default", "1"),
                 unit_zetas=[0.95, 0.9, 0.7, 0.56, 0.45, 0.42], unit_ns=list(range(8, 49, 4)),
                 unit_min_total=0.05,
                 wp_pes=WP_PES, wp_rtols=[1e-4, 1e-6, 1e-8, 1e-10, 1e-12], wp_repeat=7,
                 friction_pes=[1.1, 2.0, 10.0, 30.0, 1e3, 1e4],
                 peak_fits=[(4e-3, 8, 17), (2e-3, 6, 13), (1e-3, 6, 13), (2e-3, 8, 21)]),
}


def median_time(fn, repeat: int = 7) -> float:
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return float(np.median(ts))


def probe(case_set: str) -> dict:
    """Run in a child process: import and first-call cost, then medians per point (this process's
    env)."""
    c = CASES[case_set]
    t0 = time.perf_counter()
    from poroslide.contact import contact_at_peclet, trace_branch

    t_import = time.perf_counter() - t0
    t = time.perf_counter()
    contact_at_peclet(50.0)
    first = time.perf_counter() - t
    later = median_time(lambda: contact_at_peclet(50.0), 5)
    points = {}
    for pe in SPEED_PES:
        r = contact_at_peclet(pe)
        points[str(pe)] = dict(ms=1e3 * median_time(lambda pe=pe: contact_at_peclet(pe), c["speed_repeat"]),
                               nfev=r.nfev, nit=r.nit)
    n = c["branch_n"]
    env = os.environ.get("OPENBLAS_NUM_THREADS", "default")
    branch = (median_time(lambda: trace_branch(1e3, n), c["branch_repeat"]) if env in c["branch_envs"]
              else float("nan"))
    return dict(import_s=t_import, first_s=first, later_s=later, points=points, branch_s=branch, branch_n=n)


def run_probe(env_threads: str | None, case_set: str) -> dict:
    env = dict(os.environ)
    env.pop("OPENBLAS_NUM_THREADS", None)
    if env_threads is not None:
        env["OPENBLAS_NUM_THREADS"] = env_threads
    cmd = [sys.executable, __file__, "--probe", "--probe-case-set", case_set]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def speed_rows(case_set: str) -> list[dict]:
    # alternate the two environments (twice in the full set), and keep the median of each
    runs = {"default": [], "1": []}
    for _ in range(CASES[case_set]["speed_rounds"]):
        runs["default"].append(run_probe(None, case_set))
        runs["1"].append(run_probe("1", case_set))
    rows = []

    def med(env, f):
        return float(np.median([f(r) for r in runs[env]]))

    for pe in SPEED_PES:
        k = str(pe)
        rows.append(dict(table="speed", method="lightning", param=1e-10, pe=pe,
                         ms_default=med("default", lambda r, k=k: r["points"][k]["ms"]),
                         ms_single=med("1", lambda r, k=k: r["points"][k]["ms"]),
                         nfev=runs["1"][0]["points"][k]["nfev"], nit=runs["1"][0]["points"][k]["nit"]))
    rows.append(dict(table="speed", method="first_call", param=1e-10, pe=50.0,
                     ms_default=1e3 * med("default", lambda r: r["first_s"]),
                     ms_single=1e3 * med("1", lambda r: r["first_s"]),
                     later_ms_default=1e3 * med("default", lambda r: r["later_s"]),
                     later_ms_single=1e3 * med("1", lambda r: r["later_s"]),
                     import_ms_single=1e3 * med("1", lambda r: r["import_s"])))
    n = runs["1"][0]["branch_n"]
    rows.append(dict(table="branch", method="lightning", param=n, pe=1e3,
                     time_s=med("1", lambda r: r["branch_s"]),
                     ms_default=1e3 * med("default", lambda r: r["branch_s"]),
                     ms_single=1e3 * med("1", lambda r: r["branch_s"])))
    return rows


def unit_rows(case_set: str) -> list[dict]:
    from poroslide.contact import Resolution, solve_unit
    from poroslide.contact.unit import branch_values

    c = CASES[case_set]
    zetas, ns = c["unit_zetas"], c["unit_ns"]
    rows = []
    for z in zetas:
        ref = solve_unit(z, Resolution(56, 56))
        for n in ns:
            sol = solve_unit(z, Resolution(n, n))
            t = best_time(lambda z=z, n=n: solve_unit(z, Resolution(n, n)), repeat=3,
                          min_total=c["unit_min_total"])
            rows.append(dict(table="unit", method="lightning", param=n, zeta=z, pe=branch_values(ref)[1],
                             time_s=t, err_V=rel(sol.V, ref.V), err_IP=rel(sol.IP, ref.IP),
                             residual=sol.residual))
    return rows


def peclet_rows(case_set: str) -> list[dict]:
    from poroslide.contact import contact_at_peclet

    c = CASES[case_set]
    pes, rtols = c["wp_pes"], c["wp_rtols"]
    rows = []
    for pe in pes:
        ref = contact_at_peclet(pe, rtol=1e-13)
        for rtol in rtols:
            r = contact_at_peclet(pe, rtol=rtol)
            t = median_time(lambda pe=pe, rtol=rtol: contact_at_peclet(pe, rtol=rtol), c["wp_repeat"])
            true = max(rel(getattr(r, f), getattr(ref, f)) for f in FIELDS)
            rows.append(dict(table="peclet", method="lightning", param=rtol, zeta=r.zeta, pe=pe, time_s=t,
                             err_true=true, err_abar=rel(r.abar, ref.abar), err_zeta=rel(r.zeta, ref.zeta),
                             est_error=r.error, ref_est_error=ref.error, residual=r.residual, nfev=r.nfev,
                             nit=r.nit, success=r.success, status=r.status))
    return rows


def friction_rows(case_set: str) -> list[dict]:
    from poroslide.contact import contact_at_peclet
    from poroslide.contact.dissipation import abs_moment_slices
    from poroslide.friction import friction_ratio, friction_ratio_error

    rows = []
    for pe in CASES[case_set]["friction_pes"]:
        r, ref = contact_at_peclet(pe), contact_at_peclet(pe, rtol=1e-13)
        J_ref = ref.vbar * ref.abar**6 * abs_moment_slices(ref.unit, n=24, n_samples=60)
        f_ref = np.sqrt(2 * J_ref * (1 + ref.zeta) ** 2 * ref.abar**3 / (3 * np.pi))
        rows.append(dict(table="friction", method="lightning", param=1e-10, pe=pe,
                         err_J=rel(r.J, J_ref), est_J=r.J_error, err_lift=rel(r.lift, ref.lift),
                         est_lift=r.lift_error,
                         err_FtFn=rel(friction_ratio(r), f_ref), est_FtFn=friction_ratio_error(r)))
    return rows


def peak_rows(case_set: str) -> list[dict]:
    """Maximise the shear term S(ζ) = (Ft/Fn)² (α ≡ 0) along the branch."""
    from poroslide.contact import contact_at_zeta
    from poroslide.friction import shear_term

    def S(z):
        return shear_term(contact_at_zeta(float(z), rtol=1e-13))

    # coarse: the maximum lies near ζ = 0.9504 (Pe ≈ 1.732)
    zs = np.linspace(0.93, 0.97, 9)
    z0 = zs[int(np.argmax([S(z) for z in zs]))]
    est = []
    for half, deg, m in CASES[case_set]["peak_fits"]:
        z = np.linspace(z0 - half, z0 + half, m)
        p = np.polynomial.Chebyshev.fit(z, [S(v) for v in z], deg)
        roots = p.deriv().roots()
        roots = roots[np.isreal(roots)].real
        roots = roots[(roots > z[0]) & (roots < z[-1])]
        zstar = float(roots[np.argmin(abs(roots - z0))])
        z0 = zstar
        est.append(zstar)
    zstar = est[-1]
    c = contact_at_zeta(zstar, rtol=1e-13)
    pes = [contact_at_zeta(z, rtol=1e-13).pe for z in est]
    return [dict(table="peak", method="lightning", param=len(est), zeta=zstar, pe=c.pe,
                 pe_spread=float(np.ptp(pes)), zeta_spread=float(np.ptp(est)),
                 FtFn=float(np.sqrt(shear_term(c))), pe_minus_sqrt3=c.pe - np.sqrt(3.0))]


def main():
    if "--probe" in sys.argv:  # a child of speed_rows
        import argparse

        a = argparse.ArgumentParser()
        a.add_argument("--probe", action="store_true")
        a.add_argument("--probe-case-set", choices=sorted(CASES), default="report")
        print(json.dumps(probe(a.parse_args().probe_case_set)))
        return
    p = parser(__doc__, "results/benchmarks/contact.csv")
    args = p.parse_args()
    cs = args.case_set
    rows = speed_rows(cs)  # first: the children must not compete with this process
    rows += unit_rows(cs) + peclet_rows(cs) + friction_rows(cs) + peak_rows(cs)
    write_csv(pd.DataFrame(rows), args.out)


if __name__ == "__main__":
    main()
