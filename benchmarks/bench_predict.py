"""Predictions for your own gel: time and error of `poroslide.api.predict_sliding` and of the
`poroslide predict` command line, through the interpolant and through the solver.

Rows, for 1000 velocities log-spaced from 1e-4 to 10 mm/s at the paper's loads:
- interface "library": the wall time of one `predict_sliding` call (in-process, after a first call),
  median, minimum and maximum over `runs` calls;
- interface "command line": the wall time of a whole ``poroslide predict`` process (start-up,
  imports, computing, writing the CSV), median, minimum and maximum over `runs` runs.
Path "interpolant" is the default; path "solver" runs `contact_at_velocity` at every point above
v_c (the report's case set times it on `n_solver` velocities per load; ``--full`` on all 1000).
The error columns compare the interpolant path with the solver path at the solver's velocities:
the largest difference, and whether every difference lies within the sum of both paths' stated
bounds (``within_bounds``).
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from _common import parser, pick, write_csv
from poroslide import paper
from poroslide.api import predict_sliding
from poroslide.material import Material

MATERIAL = Material(**paper.MATERIAL)
LOADS = [float(x) for x in paper.LOADS]
V_RANGE = (1e-7, 1e-2)  # m/s: 1e-4 to 10 mm/s


def _cli_times(args, runs):
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "p.csv"
        for _ in range(runs):
            t = time.perf_counter()
            subprocess.run(
                [sys.executable, "-m", "poroslide.cli", "predict", *args, "-o", str(out)],
                check=True,
                capture_output=True,
            )
            times.append(time.perf_counter() - t)
    return np.array(times)


def _material_args():
    m = MATERIAL
    return [
        "--R",
        repr(m.R),
        "--e0",
        repr(m.e0),
        "--E-tilde",
        repr(m.E_tilde),
        "--kappa",
        repr(m.kappa),
        "--Fn",
        ",".join(repr(F) for F in LOADS),
    ]


def _errors(fast, slow):
    """Largest differences of the interpolant path against the solver path, and whether each lies within
    the sum of the two paths' bounds."""
    out, ok = {}, True
    for col, err, kind in [
        ("a_m", "a_rel_error", "rel"),
        ("zeta", "zeta_abs_error", "abs"),
        ("Ft_N", "Ft_rel_error", "rel"),
        ("lift_fraction", "lift_fraction_abs_error", "abs"),
    ]:
        d = np.abs(fast[col] - slow[col])
        bound = fast[err] + slow[err]
        if kind == "rel":
            d, bound = d / np.abs(slow[col]), bound
        out[f"max_diff_{col}"] = float(np.max(d))
        out[f"max_bound_{col}"] = float(np.max(fast[err]))
        ok &= bool(np.all(d <= bound))
    out["within_bounds"] = ok
    return out


def main():
    args = parser(__doc__.splitlines()[0], "results/benchmarks/predict.csv").parse_args()
    n = pick(args, quick=200, report=1000, full=1000)
    n_solver = pick(args, quick=5, report=100, full=1000)
    runs = pick(args, quick=2, report=7, full=11)
    v = np.geomspace(*V_RANGE, n)
    rows = []
    predict_sliding(MATERIAL, LOADS, v)  # first call: the interpolant's data read, numpy warmed
    lib = []
    for _ in range(runs):
        t0 = time.perf_counter()
        predict_sliding(MATERIAL, LOADS, v)
        lib.append(time.perf_counter() - t0)
    lib = np.array(lib)
    cli = _cli_times([*_material_args(), "--n", str(n)], runs)
    base = dict(n_velocities=n, n_loads=len(LOADS), v_min_m_s=V_RANGE[0], v_max_m_s=V_RANGE[1])
    rows.append(
        dict(
            base,
            path="interpolant",
            interface="library",
            wall_s=float(np.median(lib)),
            wall_min_s=float(lib.min()),
            wall_max_s=float(lib.max()),
            runs=runs,
            per_point_s=float(np.median(lib)) / (n * len(LOADS)),
        )
    )
    rows.append(
        dict(
            base,
            path="interpolant",
            interface="command line",
            wall_s=float(np.median(cli)),
            wall_min_s=float(cli.min()),
            wall_max_s=float(cli.max()),
            runs=runs,
            per_point_s=float(np.median(cli)) / (n * len(LOADS)),
        )
    )
    vs = np.geomspace(*V_RANGE, n_solver)
    t0 = time.perf_counter()
    slow = predict_sliding(MATERIAL, LOADS, vs, method="solver")
    t_slow = time.perf_counter() - t0
    above = int(np.sum(slow["vbar"] > 1))
    fast = predict_sliding(MATERIAL, LOADS, vs)
    err = _errors(fast, slow)
    rows.append(
        dict(
            base,
            n_velocities=n_solver,
            path="solver",
            interface="library",
            wall_s=t_slow,
            wall_min_s=t_slow,
            wall_max_s=t_slow,
            runs=1,
            per_point_s=t_slow / max(above, 1),
            solver_points=above,
            **err,
        )
    )
    cli_slow = _cli_times([*_material_args(), "--n", str(n_solver), "--method", "solver"], 1)
    rows.append(
        dict(
            base,
            n_velocities=n_solver,
            path="solver",
            interface="command line",
            wall_s=float(cli_slow[0]),
            wall_min_s=float(cli_slow[0]),
            wall_max_s=float(cli_slow[0]),
            runs=1,
            per_point_s=float(cli_slow[0]) / max(above, 1),
            solver_points=above,
        )
    )
    df = pd.DataFrame(rows)
    write_csv(df, args.out)
    print(df.to_string())


if __name__ == "__main__":
    main()
