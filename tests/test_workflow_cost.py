"""The workflow's cost tables: the dry-run parser, the critical path against brute force on random
DAGs, and the job table read from benchmark files."""

import itertools

import numpy as np
import pandas as pd
import pytest

from poroslide.pipeline.workflow.jobs import critical_path, job_times, path_text, planned_jobs

DRY_RUN = """
Building DAG of jobs...
Job stats:
job          count
---------  -------
all              1
fit              1
make             2
total            4

[Mon Dec 14 03:00:00 2026]
rule make:
    output: data/a.csv
    log: logs/a.log
    jobid: 2
    benchmark: bench/make_a.tsv
    reason: Missing output files: data/a.csv
    wildcards: name=a
    resources: tmpdir=<TBD>

[Mon Dec 14 03:00:00 2026]
localrule make:
    output: data/b.csv
    jobid: 3
    benchmark: bench/make_b.tsv
    wildcards: name=b
    resources: tmpdir=<TBD>

rule fit:
    input: data/a.csv, data/b.csv
    output: results/fit.csv, results/fit.json
    jobid: 1
    benchmark: bench/fit.tsv

localrule all:
    input: results/fit.csv
    jobid: 0
    resources: tmpdir=<TBD>
Job stats:
job          count
"""


def test_planned_jobs_reads_rules_files_and_wildcards():
    jobs = {j["jobid"]: j for j in planned_jobs(DRY_RUN)}
    assert sorted(jobs) == [0, 1, 2, 3]
    assert jobs[1]["rule"] == "fit" and jobs[1]["input"] == ["data/a.csv", "data/b.csv"]
    assert jobs[1]["output"] == ["results/fit.csv", "results/fit.json"]
    assert jobs[2]["wildcards"] == "name=a" and jobs[3]["benchmark"] == "bench/make_b.tsv"
    assert jobs[0]["rule"] == "all" and jobs[0]["benchmark"] is None


def _brute_force(jobs, seconds):
    """The largest sum of times over every chain (each job followed by one of its dependants)."""
    producer = {f: j["jobid"] for j in jobs for f in j["output"]}
    deps = {j["jobid"]: {producer[f] for f in j["input"] if f in producer} for j in jobs}
    best = 0.0
    for n in range(1, len(jobs) + 1):
        for chain in itertools.permutations(deps, n):
            if all(chain[i] in deps[chain[i + 1]] for i in range(n - 1)):
                best = max(best, sum(seconds[k] for k in chain))
    return best


@pytest.mark.parametrize("seed", range(25))
def test_critical_path_is_the_longest_chain(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 7))
    jobs = []
    for k in range(n):  # job k reads outputs of a random subset of earlier jobs
        ins = [f"f{i}" for i in range(k) if rng.random() < 0.4]
        jobs.append(dict(rule=f"r{k}", jobid=k, input=ins, output=[f"f{k}"], benchmark=None, wildcards=""))
    seconds = {k: float(rng.uniform(0, 10)) for k in range(n)}
    path = critical_path(jobs, seconds)
    producer = {f"f{k}": k for k in range(n)}
    # a chain of real dependencies, first to last (consecutive pairs: one fewer than the jobs)
    for a, b in zip(path, path[1:], strict=False):
        assert producer[f"f{a}"] in {producer[f] for f in jobs[b]["input"]}
    assert sum(seconds[k] for k in path) == pytest.approx(_brute_force(jobs, seconds))


def test_job_times_reads_benchmarks_and_marks_the_path(tmp_path):
    (tmp_path / "bench").mkdir()
    for name, s in (("make_a", 2.0), ("make_b", 5.0), ("fit", 1.5)):
        pd.DataFrame(dict(s=[s], max_rss=[100.0])).to_csv(tmp_path / "bench" / f"{name}.tsv", sep="\t",
                                                          index=False)
    table = job_times(planned_jobs(DRY_RUN), tmp_path)
    assert table.set_index("job").s.to_dict() == pytest.approx(
        {"make(name=a)": 2.0, "make(name=b)": 5.0, "fit": 1.5, "all": np.nan}, nan_ok=True)
    assert path_text(table).startswith("make(name=b) (5.0 s) -> fit (1.5 s)")  # `all` (0 s) may end it
    # a job neither making a measured file nor upstream of one keeps no time (an earlier run's file)
    only = job_times(planned_jobs(DRY_RUN), tmp_path, measured=["data/b.csv"]).set_index("job").s
    assert np.isnan(only["fit"]) and np.isnan(only["make(name=a)"]) and only["make(name=b)"] == 5.0
    # jobs upstream of a measured file are measured too
    up = job_times(planned_jobs(DRY_RUN), tmp_path, measured=["results/fit.json"]).set_index("job").s
    assert up[["make(name=a)", "make(name=b)", "fit"]].tolist() == [2.0, 5.0, 1.5]
