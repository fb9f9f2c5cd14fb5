"""Helpers shared by the benchmark scripts: timing and atomic CSV output."""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np
import pandas as pd

from poroslide.pipeline.workflow import io


def best_time(fn, *, repeat: int = 5, min_total: float = 0.05) -> float:
    """Best-of-`repeat` wall time of fn() in seconds (each repeat loops to ≥ min_total/repeat)."""
    fn()
    loops = 1
    while True:
        t = time.perf_counter()
        for _ in range(loops):
            fn()
        dt = time.perf_counter() - t
        if dt * repeat >= min_total or loops >= 1 << 12:
            break
        loops *= 4
    times = [dt / loops]
    for _ in range(repeat - 1):
        t = time.perf_counter()
        for _ in range(loops):
            fn()
        times.append((time.perf_counter() - t) / loops)
    return float(min(times))


#: The case set of this run, set by `parser().parse_args()`: "quick" (smoke test), "report" (the
#: default: the cases behind every speed-against-error statement of the report) or "full".
CASE_SET = "report"


def timed(fn):
    """(wall time [s], result) of one call of fn(): for cases that run a second or more."""
    t = time.perf_counter()
    result = fn()
    return time.perf_counter() - t, result


def write_csv(df: pd.DataFrame, path: str | os.PathLike) -> None:
    """Write `df` with the case set, the machine and BLAS threading it was measured on, atomically."""
    df = df.assign(case_set=CASE_SET, machine=f"{platform.machine()} {os.cpu_count()} cpus",
                   blas_threads=os.environ.get("OPENBLAS_NUM_THREADS", "default"))
    io.write_csv(df, path, float_format="%.6g")


class _Parser(argparse.ArgumentParser):
    def parse_args(self, *args, **kwargs):
        global CASE_SET
        ns = super().parse_args(*args, **kwargs)
        if ns.quick and ns.full:
            self.error("--quick and --full exclude each other")
        CASE_SET = "quick" if ns.quick else "full" if ns.full else "report"
        ns.case_set = CASE_SET
        return ns


def parser(description: str, default_out: str) -> argparse.ArgumentParser:
    p = _Parser(description=description)
    p.add_argument("--out", default=default_out, help=f"CSV to write (default {default_out})")
    p.add_argument("--quick", action="store_true", help="fewest cases, for smoke tests")
    p.add_argument("--full", action="store_true",
                   help="every case (default: the cases behind the report's speed-against-error statements)")
    return p


def pick(args, *, quick, report, full):
    """The cases of the run's case set (`args.case_set`)."""
    return {"quick": quick, "report": report, "full": full}[args.case_set]


def rel(a, b) -> float:
    return float(abs(a - b) / abs(b)) if b != 0 else float(abs(a))


__all__ = ["best_time", "write_csv", "parser", "pick", "rel", "timed", "np"]
