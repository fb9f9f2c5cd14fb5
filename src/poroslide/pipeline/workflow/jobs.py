"""What the workflow's own jobs cost: the jobs of the DAG, their times, and the critical path.

The DAG comes from a dry run of Snakemake (`planned_jobs` parses its job listing: rule, jobid,
input, output, benchmark file, wildcards); each job's time from its `benchmark:` file. The
critical path is the chain of dependent jobs with the largest sum of job times: the wall time of
the build with unlimited cores, so the lower bound of what parallel jobs can reach.

Used by the rule `rule_times` (this run's jobs, for the report) and by
benchmarks/bench_workflow.py (a fresh clone's build, timed from outside).
"""

from __future__ import annotations

import re
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

_RULE = re.compile(r"^(?:local)?rule (\w+):\s*$")
_FIELD = re.compile(r"^\s+(input|output|jobid|benchmark|wildcards):\s*(.*)$")


def planned_jobs(dry_run_text: str) -> list[dict]:
    """Jobs of a `snakemake --dry-run` listing: rule, jobid, input, output, benchmark, wildcards."""
    jobs: list[dict] = []
    job: dict | None = None
    for line in dry_run_text.splitlines():
        m = _RULE.match(line)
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
    """The chain of jobs (jobids, first to last) with the largest sum of job times (`seconds`,
    by jobid; a job without a time counts 0)."""
    if not jobs:
        return []
    producer = {f: j["jobid"] for j in jobs for f in j["output"]}
    deps = {j["jobid"]: sorted({producer[f] for f in j["input"] if f in producer} - {j["jobid"]})
            for j in jobs}
    finish: dict[int, float] = {}
    best: dict[int, int | None] = {}

    def visit(k):
        if k not in finish:
            prev = max(deps[k], key=visit, default=None)
            finish[k] = seconds.get(k, 0.0) + (finish[prev] if prev is not None else 0.0)
            best[k] = prev
        return finish[k]

    for k in sorted(deps):  # depth first from the sources up keeps the recursion shallow
        visit(k)
    last = max(deps, key=visit)
    path = [last]
    while best[path[-1]] is not None:
        path.append(best[path[-1]])
    return path[::-1]


def _upstream(jobs: list[dict], files) -> set[int]:
    """The jobids of the jobs that make `files` and of every job they depend on, transitively."""
    producer = {str(Path(f)): j["jobid"] for j in jobs for f in j["output"]}
    inputs = {j["jobid"]: j["input"] for j in jobs}
    todo = [producer[str(Path(f))] for f in files if str(Path(f)) in producer]
    seen = set()
    while todo:
        k = todo.pop()
        if k not in seen:
            seen.add(k)
            todo += [producer[str(Path(f))] for f in inputs[k] if str(Path(f)) in producer]
    return seen


def dry_run_jobs(directory, *, snakefile=None, configfiles=(), config: dict | None = None,
                 targets=(), env: dict | None = None) -> list[dict]:
    """Every job of the DAG (`--forceall`) as `planned_jobs` lists them, from a dry run of Snakemake
    in `directory` (argument list, no shell; `--nolock` and `--rerun-incomplete`, so that it may
    run inside a build, beside the jobs still running).

    `config` (e.g. the settings given with ``--config``) is passed as one more config file, so no
    value is formatted into a command line. `env`: the environment of the run (default: this one)."""
    import yaml  # comes with Snakemake, which this function runs

    cmd = [sys.executable, "-m", "snakemake", "--dry-run", "--forceall", "--nolock", "--rerun-incomplete",
           "-j1"]
    if snakefile is not None:
        cmd += ["--snakefile", str(snakefile)]
    with tempfile.TemporaryDirectory(prefix="poroslide-dag-") as tmp:
        files = [str(Path(f).resolve()) for f in configfiles]
        if config:
            extra = Path(tmp) / "overrides.yaml"
            extra.write_text(yaml.safe_dump(config))
            files.append(str(extra))
        if files:
            cmd += ["--configfile", *files]
        cmd += ["--", *targets] if targets else []
        p = subprocess.run(cmd, cwd=directory, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        tail = "\n".join((p.stdout + p.stderr).splitlines()[-15:])
        raise RuntimeError(f"snakemake --dry-run in {directory} failed ({p.returncode}):\n{tail}")
    jobs = planned_jobs(p.stdout + "\n" + p.stderr)
    if not jobs:
        raise RuntimeError(f"snakemake --dry-run in {directory} listed no job: has its output "
                           "format changed?")
    return jobs


def job_times(jobs: list[dict], directory, *, measured=None) -> pd.DataFrame:
    """One row per job: rule, job (rule and wildcards), jobid, benchmark file, s and max_rss_MB
    read from it (NaN when the job has no benchmark file or it is absent), `critical` (on the
    critical path) and `critical_order` (0 = first job of the path).

    `measured`: if given, only the jobs that make these files, and every job upstream of them, are
    read (the others, e.g. jobs still to run, get NaN: a benchmark file left by an earlier run is not
    this run's time)."""
    directory = Path(directory)
    done = None if measured is None else _upstream(jobs, measured)
    rows = []
    for j in jobs:
        b = directory / j["benchmark"] if j["benchmark"] else None
        if done is not None and j["jobid"] not in done:
            b = None
        t = pd.read_csv(b, sep="\t") if b is not None and b.is_file() else None
        rows.append(dict(rule=j["rule"],
                         job=f"{j['rule']}({j['wildcards']})" if j["wildcards"] else j["rule"],
                         jobid=j["jobid"], benchmark=j["benchmark"] or "",
                         s=float(t.s.iloc[0]) if t is not None else np.nan,
                         max_rss_MB=float(t.max_rss.iloc[0]) if t is not None and "max_rss" in t else np.nan))
    table = pd.DataFrame(rows, columns=["rule", "job", "jobid", "benchmark", "s", "max_rss_MB"])
    path = critical_path(jobs, dict(zip(table.jobid, table.s.fillna(0.0), strict=True)))
    order = {k: i for i, k in enumerate(path)}
    table["critical"] = table.jobid.isin(path)
    table["critical_order"] = table.jobid.map(order).astype("Int64")
    return table.sort_values("s", ascending=False, na_position="last").reset_index(drop=True)


def path_text(table: pd.DataFrame) -> str:
    """The critical path of a `job_times` table as 'job (s) -> job (s) …'."""
    p = table[table.critical].sort_values("critical_order")
    return " -> ".join(f"{j} ({s:.1f} s)" for j, s in zip(p.job, p.s.fillna(0.0), strict=True))
