"""The Snakemake workflow end to end, on one small build (the session fixture `small_build` of
conftest.py: a set-up other than the paper's with the run-size settings of tests/configs/small.yaml)
that every test reads; tests that change outputs work on a copy of it."""

import hashlib
import json
import os
import signal
import subprocess
import time

import pandas as pd
import pytest

from conftest import ROOT, Workflow

DATA = ["data_synthetic/indentation.csv", "data_synthetic/friction.csv", "data_synthetic/truth.json"]
PRODUCTS = DATA + ["results/fit/per_load.csv", "results/fit/material.json", "results/peclet.csv",
                   "results/model/branch.csv", "results/model/fields_pe30/grid.csv",
                   "results/model/fields_pe1/profile.csv"]
NOTEBOOKS = sorted(p.stem for p in (ROOT / "notebooks").glob("fig*.py"))

pytestmark = pytest.mark.slow


def digest(wf):
    return {f: hashlib.sha256((wf.path / f).read_bytes()).hexdigest() for f in PRODUCTS}


def test_builds_every_product_with_logs_and_benchmarks(small_build):
    for f in PRODUCTS:
        assert (small_build.path / f).stat().st_size > 0, f
    rules = {p.stem for p in (small_build.path / "results/benchmarks/rules").glob("*.tsv")}
    assert {"generate_synthetic", "fit_indentation", "compute_peclet", "solve_branch"} <= rules
    assert (small_build.path / "logs/fit/fit_indentation.log").exists()


def test_replicates_run_in_chunks_of_seeds_per_job(small_build, small_config):
    rep = small_config["replicates"]
    chunks = sorted((small_build.path / "results/benchmarks/rules/replicates").glob("*.tsv"))
    assert len(chunks) == -(-rep["n"] // rep["seeds_per_job"]) > 1  # one job per chunk
    rows = pd.read_csv(small_build.path / "results/replicates/all.csv")
    assert list(rows["seed"].drop_duplicates()) == [s * 1000 for s in range(rep["n"])]
    coverage = pd.read_csv(small_build.path / "results/replicates/coverage.csv")
    assert (coverage["n"] == rep["n"]).all()


def test_every_figure_notebook_runs_on_the_small_inputs(small_build):
    assert len(NOTEBOOKS) == 12
    for name in NOTEBOOKS:
        for f in (f"results/figures/{name}.png", f"results/figures/{name}.pdf",
                  f"results/notebooks/{name}.ipynb", f"results/notebooks/{name}.html"):
            assert (small_build.path / f).stat().st_size > 0, f
        nb = json.loads((small_build.path / f"results/notebooks/{name}.ipynb").read_text())
        errors = [o for c in nb["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])
                  if o.get("output_type") == "error"]
        assert not errors, name


def test_second_run_has_nothing_to_do(small_build):
    p = small_build.run("-j2", "--dry-run")
    assert "Nothing to be done" in p.stdout + p.stderr


def test_every_output_is_a_target_or_read_by_another_job(small_build, other_run):
    """No output that only a job's side effect makes: a deleted one would never be rebuilt (rule all
    asks for it, or a job that reads it does), in synthetic and in real-data mode."""
    from poroslide.pipeline.workflow.jobs import planned_jobs

    real, _ = other_run
    runs = [(small_build.path, small_build.command("-n", "--forceall")[3:]),
            (real, ["-n", "--forceall", "--configfile", "setup_real.yaml"])]
    for folder, args in runs:
        p = subprocess.run(Workflow.SNAKEMAKE + args, cwd=folder, capture_output=True, text=True, timeout=600,
                           env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
        jobs = planned_jobs(p.stdout + p.stderr)
        assert len(jobs) > 20, p.stderr[-2000:]
        read = set().union(*(j["input"] for j in jobs))
        assert [(j["rule"], o) for j in jobs for o in j["output"] if o not in read] == [], folder


#: Outputs of four kinds, deleted together from a copy of the small build: a figure (PNG), a figure's
#: PDF, a figure's axes record and a report figure.
DELETED = ("results/figures/figS1_indentation.png", "results/figures/fig02_friction_velocity.pdf",
           "results/figures/fig05_contact_shape.axes.json", "results/report/coverage.png")


def test_deleted_outputs_are_rebuilt(small_build, tmp_path):
    """Each deleted output is planned as missing, rebuilt by one run, and the run after it has nothing
    to do. (One run for the four: each output's own job and the report after it, instead of the
    report four times.)"""
    wf = small_build.copy(tmp_path)
    for deleted in DELETED:
        (wf.path / deleted).unlink()
    plan = wf.run("-n")
    missing = [line for line in plan.stdout.splitlines() if "Missing output files" in line]
    for deleted in DELETED:
        assert any(deleted in line for line in missing), f"{deleted} not planned:\n{plan.stdout[-3000:]}"
    wf.run("-j2")
    for deleted in DELETED:
        assert (wf.path / deleted).is_file(), deleted
    after = wf.run("-n")
    assert "Nothing to be done" in after.stdout + after.stderr, after.stdout[-2000:]


def test_a_moved_project_has_nothing_to_do(small_build, tmp_path):
    """The clone and its results copied elsewhere together are up to date: the jobs' recorded inputs
    (notebooks, benchmark scripts) are paths relative to the working directory, not absolute ones."""
    wf = small_build.copy(tmp_path)
    plan = wf.run("-n")
    assert "Nothing to be done" in plan.stdout + plan.stderr, plan.stdout[-2000:]


def test_figures_are_deterministic(small_build, tmp_path):
    wf = small_build.copy(tmp_path)
    names = ("fig02_friction_velocity", "figS2_branch")
    before = {n: (wf.path / f"results/figures/{n}.png").read_bytes() for n in names}
    # targets before --forcerun, which takes every value after it (as rules or files)
    wf.run("-j2", *(f"results/figures/{n}.png" for n in names), "--forcerun", *(f"render_{n}" for n in names))
    for n, b in before.items():
        assert (wf.path / f"results/figures/{n}.png").read_bytes() == b, n


def test_data_and_fits_are_byte_identical_when_regenerated(small_build, tmp_path):
    wf = small_build.copy(tmp_path)
    data_products = [f for f in PRODUCTS if not f.startswith("results/model/")]  # the model reads no data
    wf.run("-j2", *data_products, "--forcerun", "generate_synthetic")  # targets first: see above
    for f in data_products:
        assert (wf.path / f).stat().st_mtime > (small_build.path / f).stat().st_mtime, f  # rebuilt
    assert digest(wf) == digest(small_build)


def test_recovered_parameters_are_close_to_the_truth(small_build):
    truth = json.loads((small_build.path / "data_synthetic/truth.json").read_text())
    mat = json.loads((small_build.path / "results/fit/material.json").read_text())
    for k in ("E_tilde_Pa", "kappa_m4_per_N_s"):
        se = mat[k.replace("_Pa", "_se_Pa").replace("_m4", "_se_m4")]
        assert abs(mat[k] - truth[k]) < 5 * se, k
    # the set-up, for the rules after the fit
    assert (mat["R_m"], mat["e0_m"]) == (truth["R_m"], truth["e0_m"])
    pe = pd.read_csv(small_build.path / "results/peclet.csv")
    friction = pd.read_csv(small_build.path / "data_synthetic/friction.csv")
    assert set(pe.columns) >= {"Pe", "a_over_a0", "Ft_over_Fn"} and len(pe) == len(friction) > 0


def test_kill_9_then_restart_completes_with_the_same_outputs(small_build, tmp_path):
    wf = small_build.copy(tmp_path)
    for f in PRODUCTS:  # back to a tree without these products (Snakemake's records kept)
        (wf.path / f).unlink()
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.Popen(wf.command("-j1", *PRODUCTS), cwd=wf.path, env=env, stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 120
    while not (wf.path / "data_synthetic/truth.json").exists() and time.time() < deadline:
        time.sleep(0.2)
    time.sleep(1.0)  # let the next job start
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    assert not (wf.path / "results/peclet.csv").exists()  # killed before the end
    wf.run("--unlock")
    wf.run("-j2", "--rerun-incomplete", *PRODUCTS)
    assert digest(wf) == digest(small_build)


def test_bad_config_stops_before_any_output(tmp_path, small_config):
    bad = dict(small_config, material={"R_m": -1.0, "e0_m": 3.1e-6, "E_tilde_Pa": 43e6,
                                       "kappa_m4_per_N_s": 5.5e-18})
    wf = Workflow.scratch(tmp_path, bad)
    p = wf.run("-j2", check=False)
    assert p.returncode != 0
    assert "config: material.R_m must be > 0, got -1.0" in p.stderr
    assert not (wf.path / "results").exists() and not any((wf.path / "data_synthetic").iterdir())


def own_material(small_build):
    """Real-data mode needs R and e0 from the user's config: those the synthetic data were drawn with."""
    truth = json.loads((small_build.path / "data_synthetic/truth.json").read_text())
    return {"R_m": truth["R_m"], "e0_m": truth["e0_m"]}


def test_real_data_mode_runs_without_truth(small_build, small_config, tmp_path):
    cfg = dict(small_config, synthetic=False, material=own_material(small_build),
               inputs={"indentation": str(small_build.path / "data_synthetic/indentation.csv"),
                       "friction": str(small_build.path / "data_synthetic/friction.csv")})
    wf = Workflow.scratch(tmp_path, cfg)
    p = wf.run("-j2", "--dry-run")
    plan = p.stdout + p.stderr
    for rule in ("generate_synthetic", "fit_replicate", "collect_replicates", "render_report"):
        assert rule not in plan, rule  # what needs the truth is not planned
    for rule in ("fit_indentation", "compute_peclet", "solve_branch", "render_fig05_contact_shape"):
        assert rule in plan, rule
    # run the data-dependent part (the model branch and fields do not read the data)
    wf.run("-j2", "results/peclet.csv", "results/figures/fig05_contact_shape.png")
    assert not (wf.path / "data_synthetic/truth.json").exists()
    assert not (wf.path / "results/replicates").exists() and not (wf.path / "results/report").exists()
    assert (wf.path / "results/figures/fig05_contact_shape.png").exists()
    for f in ("results/fit/per_load.csv", "results/peclet.csv"):
        assert (wf.path / f).read_bytes() == (small_build.path / f).read_bytes(), f


def test_real_data_mode_rejects_a_malformed_csv_before_running(small_build, small_config, tmp_path):
    bad = tmp_path / "friction.csv"
    text = (small_build.path / "data_synthetic/friction.csv").read_text().splitlines()
    text[3] = text[3].replace(text[3].split(",")[2], "oops", 1)
    bad.write_text("\n".join(text) + "\n")
    cfg = dict(small_config, synthetic=False, material=own_material(small_build),
               inputs={"indentation": str(small_build.path / "data_synthetic/indentation.csv"),
                       "friction": str(bad)})
    (tmp_path / "wf").mkdir()
    wf = Workflow.scratch(tmp_path / "wf", cfg)
    p = wf.run("-j2", check=False)
    assert p.returncode != 0
    assert f"input error: {bad}: line 4, column Ft_mN: 'oops' is not a finite number" in p.stderr
    assert not (wf.path / "results").exists()


def test_runs_from_any_directory_with_outputs_in_the_chosen_folder(small_build, small_config, tmp_path):
    """`snakemake -s <clone>/Snakefile -d <dir> --configfile <elsewhere>/mine.yaml`, started from a third
    folder: the config's relative inputs are read from its own folder, every output lands under <dir>,
    nothing in the clone or the starting folder; the results equal the clone's own run's."""
    clone = small_build.copy(tmp_path)  # a clone with the small build's data (the inputs below)
    mine = tmp_path / "lab" / "mine.yaml"
    (mine.parent / "data").mkdir(parents=True)
    for kind in ("indentation", "friction"):
        source = clone.path / f"data_synthetic/{kind}.csv"
        (mine.parent / "data" / f"{kind}.csv").write_bytes(source.read_bytes())
    cfg = dict(small_config, synthetic=False, material=own_material(small_build),
               inputs={"indentation": "data/indentation.csv", "friction": "data/friction.csv"})
    mine.write_text(__import__("yaml").safe_dump(cfg))
    start, out = tmp_path / "elsewhere", tmp_path / "my results"
    start.mkdir()
    before = sorted(p.relative_to(clone.path) for p in clone.path.rglob("*"))
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.run([*Workflow.SNAKEMAKE, "-s", str(clone.path / "Snakefile"), "-d", str(out), "-j2",
                        "--configfile", str(mine), "--", "results/peclet.csv"],
                       cwd=start, env=env, capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stderr[-3000:]
    assert (out / "results/peclet.csv").read_bytes() == (small_build.path / "results/peclet.csv").read_bytes()
    assert list(start.iterdir()) == []
    assert sorted(p.relative_to(clone.path) for p in clone.path.rglob("*")) == before
