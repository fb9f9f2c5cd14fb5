"""The Snakemake workflow end to end on a small configuration, in a scratch copy of the repository."""

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = [sys.executable, "-m", "snakemake"]
SMALL = yaml.safe_load((ROOT / "tests" / "configs" / "small.yaml").read_text())  # the small build
PRODUCTS = ["data_synthetic/indentation.csv", "data_synthetic/friction.csv", "data_synthetic/truth.json",
            "results/fit/per_load.csv", "results/fit/material.json", "results/peclet.csv",
            "results/model/branch.csv", "results/model/fields_pe30/grid.csv", "results/model/fields_pe1/profile.csv"]
NOTEBOOKS = sorted(p.stem for p in (ROOT / "notebooks").glob("fig*.py"))

pytestmark = pytest.mark.slow


def scratch(tmp: Path, config: dict | None = None) -> Path:
    """A copy of the workflow's files (not its outputs) with a config override file."""
    for name in ("Snakefile", "workflow", "src", "benchmarks", "notebooks"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp / name)
    (tmp / "data_synthetic").mkdir()
    (tmp / "small.yaml").write_text(yaml.safe_dump(config if config is not None else SMALL))
    return tmp


def run(cwd, *args, check=True):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.run(SNAKEMAKE + ["--configfile", "small.yaml", *args], cwd=cwd, env=env,
                       capture_output=True, text=True, timeout=600)
    if check and p.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return p


def digest(cwd):
    return {f: hashlib.sha256((cwd / f).read_bytes()).hexdigest() for f in PRODUCTS}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    cwd = scratch(tmp_path_factory.mktemp("wf"))
    run(cwd, "-j2")
    return cwd


def test_builds_every_product_with_logs_and_benchmarks(built):
    for f in PRODUCTS:
        assert (built / f).stat().st_size > 0, f
    rules = {p.stem for p in (built / "results/benchmarks/rules").glob("*.tsv")}
    assert {"generate_synthetic", "fit_indentation", "compute_peclet", "solve_branch"} <= rules
    assert (built / "logs/fit/fit_indentation.log").exists()


def test_every_figure_notebook_runs_on_the_small_inputs(built):
    assert len(NOTEBOOKS) == 12
    for name in NOTEBOOKS:
        for f in (f"results/figures/{name}.png", f"results/figures/{name}.pdf",
                  f"results/notebooks/{name}.ipynb", f"results/notebooks/{name}.html"):
            assert (built / f).stat().st_size > 0, f
        nb = json.loads((built / f"results/notebooks/{name}.ipynb").read_text())
        errors = [o for c in nb["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])
                  if o.get("output_type") == "error"]
        assert not errors, name


def test_figures_are_deterministic(built):
    before = {n: (built / f"results/figures/{n}.png").read_bytes() for n in ("fig02_friction_velocity", "figS2_branch")}
    run(built, "-j2", "--forcerun", "render_fig02_friction_velocity", "render_figS2_branch")
    for n, b in before.items():
        assert (built / f"results/figures/{n}.png").read_bytes() == b, n


def test_second_run_has_nothing_to_do(built):
    p = run(built, "-j2", "--dry-run")
    assert "Nothing to be done" in p.stdout + p.stderr


def test_synthetic_data_are_byte_identical_when_regenerated(built):
    before = digest(built)
    run(built, "-j2", "--forcerun", "generate_synthetic")
    assert digest(built) == before


def test_recovered_parameters_are_close_to_the_truth(built):
    truth = json.loads((built / "data_synthetic/truth.json").read_text())
    mat = json.loads((built / "results/fit/material.json").read_text())
    for k in ("E_tilde_Pa", "kappa_m4_per_N_s"):
        se = mat[k.replace("_Pa", "_se_Pa").replace("_m4", "_se_m4")]
        assert abs(mat[k] - truth[k]) < 5 * se, k
    pe = pd.read_csv(built / "results/peclet.csv")
    assert set(pe.columns) >= {"Pe", "a_over_a0", "Ft_over_Fn"} and len(pe) == 8


def test_kill_9_then_restart_completes_with_the_same_outputs(built, tmp_path):
    cwd = scratch(tmp_path)
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.Popen(SNAKEMAKE + ["--configfile", "small.yaml", "-j1"], cwd=cwd, env=env,
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 120
    while not (cwd / "data_synthetic/truth.json").exists() and time.time() < deadline:
        time.sleep(0.2)
    time.sleep(1.0)  # let the next job start
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    assert not (cwd / "results/peclet.csv").exists()  # killed before the end
    run(cwd, "--unlock")
    run(cwd, "-j2", "--rerun-incomplete", *PRODUCTS)
    assert digest(cwd) == digest(built)


def test_bad_config_stops_before_any_output(tmp_path):
    bad = dict(SMALL, material={"R_m": -1.0, "e0_m": 3.1e-6, "E_tilde_Pa": 43e6, "kappa_m4_per_N_s": 5.5e-18})
    cwd = scratch(tmp_path, bad)
    p = run(cwd, "-j2", check=False)
    assert p.returncode != 0
    assert "config: material.R_m must be > 0, got -1.0" in p.stderr
    assert not (cwd / "results").exists() and not any((cwd / "data_synthetic").iterdir())


def own_material(built):
    """Real-data mode needs R and e0 from the user's config: those the synthetic data were drawn with."""
    truth = json.loads((built / "data_synthetic/truth.json").read_text())
    return {"R_m": truth["R_m"], "e0_m": truth["e0_m"]}


def test_real_data_mode_runs_without_truth(built, tmp_path):
    cfg = dict(SMALL, synthetic=False, material=own_material(built),
               inputs={"indentation": str(built / "data_synthetic/indentation.csv"),
                       "friction": str(built / "data_synthetic/friction.csv")})
    cwd = scratch(tmp_path, cfg)
    run(cwd, "-j2")
    assert not (cwd / "data_synthetic/truth.json").exists()
    assert not (cwd / "results/replicates").exists() and not (cwd / "results/report").exists()
    assert (cwd / "results/figures/fig05_contact_shape.png").exists()
    assert (cwd / "results/fit/per_load.csv").read_bytes() == (built / "results/fit/per_load.csv").read_bytes()
    assert (cwd / "results/peclet.csv").read_bytes() == (built / "results/peclet.csv").read_bytes()


def test_real_data_mode_rejects_a_malformed_csv_before_running(built, tmp_path):
    bad = tmp_path / "friction.csv"
    text = (built / "data_synthetic/friction.csv").read_text().splitlines()
    text[3] = text[3].replace(text[3].split(",")[2], "oops", 1)
    bad.write_text("\n".join(text) + "\n")
    cfg = dict(SMALL, synthetic=False, material=own_material(built),
               inputs={"indentation": str(built / "data_synthetic/indentation.csv"), "friction": str(bad)})
    (tmp_path / "wf").mkdir()
    cwd = scratch(tmp_path / "wf", cfg)
    p = run(cwd, "-j2", check=False)
    assert p.returncode != 0
    assert f"input error: {bad}: line 4, column Ft_mN: 'oops' is not a finite number" in p.stderr
    assert not (cwd / "results").exists()
