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
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

from _common import parser, write_csv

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
    return dict(stage=name, wall_s=statistics.median(times), runs=runs, all_s=" ".join(f"{t:.2f}" for t in times),
                load_before=load0, load_after=os.getloadavg()[0])


_FIELD = re.compile(r"^\s+(input|output|jobid|benchmark|wildcards):\s*(.*)$")


def planned_jobs(dry_run_text: str) -> list[dict]:
    """Jobs of a `snakemake --dry-run` listing: rule, jobid, input, output, benchmark, wildcards."""
    jobs, job = [], None
    for line in dry_run_text.splitlines():
        m = re.match(r"^(?:local)?rule (\w+):\s*$", line)
        if m:
            job = dict(rule=m.group(1), input=[], output=[], benchmark=None, wildcards="")
            jobs.append(job)
            continue
        m = _FIELD.match(line)
        if job is not None and m:
            key, value = m.groups()
            if key in ("input", "output"):
                job[key] = [v.strip() for v in value.split(",") if v.strip()]
            elif key == "jobid":
                job["jobid"] = int(value)
            else:
                job[key] = value.strip()
    return [j for j in jobs if "jobid" in j]


def critical_path(jobs: list[dict], seconds: dict[int, float]) -> list[int]:
    """The chain of jobs (jobids, first to last) with the largest sum of job times."""
    producer = {f: j["jobid"] for j in jobs for f in j["output"]}
    deps = {j["jobid"]: sorted({producer[f] for f in j["input"] if f in producer} - {j["jobid"]}) for j in jobs}
    finish, best = {}, {}

    def visit(k):
        if k not in finish:
            prev = max(deps[k], key=visit, default=None)
            finish[k] = seconds.get(k, 0.0) + (finish[prev] if prev is not None else 0.0)
            best[k] = prev
        return finish[k]

    last = max(deps, key=visit)
    path = [last]
    while best[path[-1]] is not None:
        path.append(best[path[-1]])
    return path[::-1]


def main():
    p = parser(__doc__, "results/benchmarks/workflow.csv")
    p.add_argument("--rules-out", default="results/benchmarks/workflow_rules.csv")
    p.add_argument("--source", default=str(ROOT), help="repository to clone (default: this one, committed state)")
    p.add_argument("--noop-runs", type=int, default=3)
    p.add_argument("--no-tests", action="store_true", help="skip the two test stages")
    p.add_argument("--keep", metavar="DIR", help="clone into DIR (must not exist) and keep it, outputs included")
    args = p.parse_args()
    snakemake = [sys.executable, "-m", "snakemake"]
    with tempfile.TemporaryDirectory(prefix="poroslide-bench-") as tmp:
        clone = Path(args.keep).resolve() if args.keep else Path(tmp) / "clone"
        log = Path(tmp) / "log.txt"
        subprocess.run(["git", "clone", "--quiet", args.source, str(clone)], check=True)
        ENV["PYTHONPATH"] = str(clone / "src")  # the clone's poroslide, for the tests as for the jobs
        dry = subprocess.run(snakemake + ["-j2", "--dry-run"], cwd=clone, env=ENV, capture_output=True, text=True,
                             check=True)
        jobs = planned_jobs(dry.stdout + "\n" + dry.stderr)
        stages = [stage("snakemake -j2 (fresh clone)", snakemake + ["-j2", "--quiet", "rules"], clone, log),
                  stage("snakemake -j2 (no-op rerun)", snakemake + ["-j2", "--quiet", "rules"], clone, log,
                        runs=args.noop_runs)]
        if not args.no_tests:
            stages += [stage("python -m pytest", [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider"],
                             clone, log),
                       stage("python -m pytest -m slow",
                             [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-m", "slow"], clone, log)]
        rows = []
        for j in jobs:
            b = clone / j["benchmark"] if j["benchmark"] else None
            t = pd.read_csv(b, sep="\t") if b is not None and b.exists() else None
            rows.append(dict(rule=j["rule"], job=f"{j['rule']}({j['wildcards']})" if j["wildcards"] else j["rule"],
                             jobid=j["jobid"], benchmark=j["benchmark"] or "",
                             s=float(t.s.iloc[0]) if t is not None else float("nan"),
                             max_rss_MB=float(t.max_rss.iloc[0]) if t is not None and "max_rss" in t else float("nan")))
    table = pd.DataFrame(rows)
    seconds = dict(zip(table.jobid, table.s.fillna(0.0)))
    path = critical_path(jobs, seconds)
    order = {k: i for i, k in enumerate(path)}
    table["critical"] = table.jobid.isin(path)
    table["critical_order"] = table.jobid.map(order).astype("Int64")
    stages += [dict(stage="jobs (sum of job times)", wall_s=float(table.s.sum()), runs=1),
               dict(stage="critical path (sum of job times along it)", wall_s=float(table.s[table.critical].sum()),
                    runs=1, all_s=" -> ".join(table.set_index("jobid").job[k] for k in path))]
    write_csv(pd.DataFrame(stages), args.out)
    write_csv(table.sort_values("s", ascending=False), args.rules_out)
    print(pd.DataFrame(stages)[["stage", "wall_s", "runs"]].to_string(index=False))


if __name__ == "__main__":
    main()
