"""The workflow's own cost: a fresh `snakemake -j2` in a temporary clone, the no-op rerun, every
job's time (Snakemake `benchmark:` files) with the critical path through the DAG, and the two
test stages (`python -m pytest`, `python -m pytest -m slow`).

Writes two tables (CSV), measured in the clone with this interpreter's environment:
- `--out` (default results/benchmarks/workflow.csv): one row per stage: `stage`, `wall_s`
  (median over `runs`), `runs`, `all_s` (every run), the machine's load average around it;
  plus the rows `jobs (sum of job times)` and `critical path` (longest chain of job times
  through the DAG, the lower bound of the wall time with unlimited cores).
- `--rules-out` (default results/benchmarks/workflow_rules.csv): one row per job: `rule`,
  `job` (rule and wildcards), `s` and `max_rss_MB` from its benchmark file, `critical` (on the
  critical path) and `critical_order`.

Every command is an argument list (no shell). Timings are wall times on the machine as it is:
a loaded machine gives larger numbers (the load columns say how loaded it was).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

from _common import parser, write_csv
from poroslide.pipeline.workflow.jobs import dry_run_jobs, job_times, path_text

ROOT = Path(__file__).resolve().parents[1]
ENV = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MPLBACKEND="Agg")


def timed_run(cmd, cwd, log) -> float:
    """Wall time of one command; its output appended to `log`; raises with the log's tail on failure."""
    t = time.perf_counter()
    with open(log, "a") as f:
        f.write(f"$ {' '.join(cmd)}\n")
        f.flush()
        p = subprocess.run(cmd, cwd=cwd, env=ENV, stdout=f, stderr=subprocess.STDOUT)
    dt = time.perf_counter() - t
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}); see {log}:\n"
                           + "".join(Path(log).read_text().splitlines(keepends=True)[-30:]))
    return dt


def stage(name, cmd, cwd, log, runs=1) -> dict:
    load0 = os.getloadavg()[0]
    times = [timed_run(cmd, cwd, log) for _ in range(runs)]
    return dict(stage=name, wall_s=statistics.median(times), runs=runs,
                all_s=" ".join(f"{t:.2f}" for t in times),
                load_before=load0, load_after=os.getloadavg()[0])


def main():
    p = parser(__doc__, "results/benchmarks/workflow.csv")
    p.add_argument("--rules-out", default="results/benchmarks/workflow_rules.csv")
    p.add_argument("--source", default=str(ROOT), help="repository to clone (default: this one, "
                                                       "committed state)")
    p.add_argument("--noop-runs", type=int, default=3)
    p.add_argument("--no-tests", action="store_true", help="skip the two test stages")
    p.add_argument("--keep", metavar="DIR", help="clone into DIR (must not exist) and keep it, "
                                                 "outputs included")
    args = p.parse_args()
    snakemake = [sys.executable, "-m", "snakemake"]
    with tempfile.TemporaryDirectory(prefix="poroslide-bench-") as tmp:
        clone = Path(args.keep).resolve() if args.keep else Path(tmp) / "clone"
        log = Path(tmp) / "log.txt"
        subprocess.run(["git", "clone", "--quiet", args.source, str(clone)], check=True)
        ENV["PYTHONPATH"] = str(clone / "src")  # the clone's poroslide, for the tests as for the jobs
        jobs = dry_run_jobs(clone, env=ENV)  # the fresh clone: every job of the DAG is planned
        stages = [stage("snakemake -j2 (fresh clone)", snakemake + ["-j2", "--quiet", "rules"], clone, log),
                  stage("snakemake -j2 (no-op rerun)", snakemake + ["-j2", "--quiet", "rules"], clone, log,
                        runs=args.noop_runs)]
        if not args.no_tests:
            stages += [stage("python -m pytest", [sys.executable, "-m", "pytest", "-q", "-p",
                                                  "no:cacheprovider"],
                             clone, log),
                       stage("python -m pytest -m slow",
                             [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-m",
                              "slow"], clone, log)]
        table = job_times(jobs, clone)
    stages += [dict(stage="jobs (sum of job times)", wall_s=float(table.s.sum()), runs=1),
               dict(stage="critical path (sum of job times along it)",
                    wall_s=float(table.s[table.critical].sum()),
                    runs=1, all_s=path_text(table))]
    write_csv(pd.DataFrame(stages), args.out)
    write_csv(table, args.rules_out)
    print(pd.DataFrame(stages)[["stage", "wall_s", "runs"]].to_string(index=False))


if __name__ == "__main__":
    main()
