"""The workflow through workflow/profiles/slurm on a real SLURM (single node, started by .ci/slurm.sh).

The replicate study of tests/configs/slurm.yaml runs once through the profile and once locally with
-j2, each in a scratch copy of the repository: every job must go through sbatch and end COMPLETED,
and the outputs must be the same files with the same bytes.
"""

import hashlib
import os
import re
import shutil
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
CONFIG = ROOT / "tests" / "configs" / "slurm.yaml"
TARGET = "results/replicates/coverage.csv"
OUTPUTS = "results/replicates"
SUBMITTED = re.compile(r"Job (\d+) has been submitted with SLURM jobid (\d+)")
FINISHED = re.compile(r"Finished jobid: (\d+) \(Rule: (\w+)\)")


def scratch(tmp: Path) -> Path:
    """A copy of the workflow's files (not its outputs) and the test config."""
    for name in ("Snakefile", "workflow", "src", "benchmarks", "notebooks"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp / name)
    (tmp / "data_synthetic").mkdir()
    shutil.copy(CONFIG, tmp / "slurm.yaml")
    return tmp


def snakemake(cwd, *args, env=None):
    env = dict(env or os.environ, OPENBLAS_NUM_THREADS="1")
    return subprocess.run(SNAKEMAKE + [TARGET, *args, "--configfile", "slurm.yaml"], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=1800)


def ok(p):
    assert p.returncode == 0, f"snakemake failed:\n{p.stdout[-3000:]}\n{p.stderr[-5000:]}"
    return p.stdout + p.stderr


def one_line_error(p):
    """The last line of a run that stopped with a SLURM error (asserts there is one)."""
    assert p.returncode != 0, p.stderr[-2000:]
    lines = [line for line in p.stderr.splitlines() if line.strip()]
    assert lines and lines[-1].startswith("SLURM error: "), p.stderr[-2000:]
    return lines[-1]


def files(cwd):
    root = cwd / OUTPUTS
    return {str(f.relative_to(root)): hashlib.sha256(f.read_bytes()).hexdigest()
            for f in sorted(root.rglob("*")) if f.is_file()}


def slurm_up():
    """A SLURM controller answers with a node that takes jobs (idle, or busy with other jobs)."""
    try:
        p = subprocess.run(["sinfo", "-h", "-N", "-o", "%t"], capture_output=True, text=True, timeout=30)
    except FileNotFoundError:
        return False
    return p.returncode == 0 and bool({"idle", "mix", "alloc", "comp"} & set(p.stdout.split()))


@pytest.fixture(scope="module")
def slurm():
    """A running SLURM: the one already here, or a single-node one started (and stopped) by .ci/slurm.sh."""
    if slurm_up():
        yield
        return
    p = subprocess.run(["bash", str(ROOT / ".ci" / "slurm.sh"), "start"], capture_output=True, text=True,
                       timeout=900)
    if p.returncode == 3:  # not root, no apt-get, or apt-get failed
        pytest.skip(f"SLURM cannot be installed or started here: {p.stderr.strip()}")
    assert p.returncode == 0, f".ci/slurm.sh start failed:\n{p.stdout}\n{p.stderr}"
    yield
    subprocess.run(["bash", str(ROOT / ".ci" / "slurm.sh"), "stop"], check=True, timeout=120)


@pytest.fixture(scope="module")
def local(tmp_path_factory):
    cwd = scratch(tmp_path_factory.mktemp("local"))
    return cwd, ok(snakemake(cwd, "-j2"))


@pytest.fixture(scope="module")
def cluster(slurm, tmp_path_factory):
    cwd = scratch(tmp_path_factory.mktemp("slurm"))
    # the profile's 40 s before each status check suits a shared cluster; this one-node cluster
    # answers at once, so the test polls every 5 s (its MinJobAge, 1 h, is far above 3 × 5 s)
    log = ok(snakemake(cwd, "--profile", "workflow/profiles/slurm",
                       "--slurm-init-seconds-before-status-checks",
                       "5"))
    return cwd, log


@pytest.mark.slow
def test_every_job_goes_through_sbatch_and_completes(cluster, local):
    cwd, log = cluster
    submitted = dict(SUBMITTED.findall(log))  # snakemake job id -> SLURM job id
    finished = dict(FINISHED.findall(log))  # snakemake job id -> rule
    assert submitted and set(submitted) == set(finished), log[-3000:]
    assert len(set(submitted.values())) == len(submitted)
    # the same jobs as the local run of the same target
    assert Counter(finished.values()) == Counter(rule for _, rule in FINISHED.findall(local[1]))
    states = Counter()
    for job, slurm_id in submitted.items():
        p = subprocess.run(["scontrol", "show", "job", "--oneliner", slurm_id],
                           capture_output=True, text=True, timeout=30)
        assert p.returncode == 0, f"SLURM job {slurm_id}: {p.stderr}"
        fields = dict(f.split("=", 1) for f in p.stdout.split() if "=" in f)
        assert fields["JobState"] == "COMPLETED" and fields["ExitCode"] == "0:0", p.stdout
        assert fields["BatchFlag"] == "1", p.stdout  # a batch job: submitted with sbatch
        assert fields["Comment"].startswith(f"rule_{finished[job]}"), p.stdout
        states[fields["JobState"]] += 1
    ids = sorted(submitted.values(), key=int)
    print(f"\n{len(ids)} SLURM jobs (ids {ids[0]}-{ids[-1]}): {dict(states)}; "
          f"rules {dict(Counter(finished.values()))}")
    # SLURM's own job logs are deleted once a job succeeds (README "On a cluster")
    assert not list((cwd / ".snakemake" / "slurm_logs").rglob("*.log"))


@pytest.mark.slow
def test_cluster_outputs_are_byte_identical_to_a_local_run(cluster, local):
    on_cluster, here = files(cluster[0]), files(local[0])
    assert "coverage.csv" in here and len(here) > 2
    assert on_cluster == here


@pytest.mark.slow
def test_a_partition_that_does_not_exist_stops_the_run_before_any_submission(slurm, tmp_path):
    cwd = scratch(tmp_path)
    profile = cwd / "workflow" / "profiles" / "slurm" / "config.yaml"
    text = profile.read_text()
    assert '# slurm_partition: "standard"' in text
    profile.write_text(text.replace('# slurm_partition: "standard"', 'slurm_partition: "no_such_partition"'))
    p = snakemake(cwd, "--profile", "workflow/profiles/slurm")
    assert "partition 'no_such_partition'" in one_line_error(p)
    assert not SUBMITTED.search(p.stderr) and not (cwd / "results").exists()


@pytest.mark.slow
def test_without_slurm_the_profile_stops_with_one_line_before_any_job(tmp_path):
    """Where sbatch/squeue are not on PATH (no SLURM here, or hidden from PATH here)."""
    (tmp_path / "wf").mkdir()
    cwd = scratch(tmp_path / "wf")
    bin_dir = tmp_path / "bin"  # PATH: this Python's scripts and `which` (the plugin calls it), no SLURM
    bin_dir.mkdir()
    (bin_dir / "which").symlink_to(shutil.which("which"))
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{bin_dir}")
    p = snakemake(cwd, "--profile", "workflow/profiles/slurm", env=env)
    assert "sbatch" in one_line_error(p) and "not found on PATH" in p.stderr
    assert not (cwd / "results").exists() and not (cwd / "logs").exists()
