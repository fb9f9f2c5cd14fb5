"""Helpers shared by the benchmark scripts: timing and atomic CSV output."""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np
import pandas as pd

from poroslide.pipeline import io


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


def write_csv(df: pd.DataFrame, path: str | os.PathLike) -> None:
    """Write `df` with the machine and BLAS threading it was measured on, atomically."""
    df = df.assign(machine=f"{platform.machine()} {os.cpu_count()} cpus",
                   blas_threads=os.environ.get("OPENBLAS_NUM_THREADS", "default"))
    io.write_csv(df, path, float_format="%.6g")


def parser(description: str, default_out: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--out", default=default_out, help=f"CSV to write (default {default_out})")
    p.add_argument("--quick", action="store_true", help="fewer cases, for smoke tests")
    return p


def rel(a, b) -> float:
    return float(abs(a - b) / abs(b)) if b != 0 else float(abs(a))


__all__ = ["best_time", "write_csv", "parser", "rel", "np"]
