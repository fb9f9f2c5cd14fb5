"""Shared fixtures: the paper's set-up and material (SI units), from `poroslide.paper`, and the one
small workflow build that every end-to-end test reads, the HTML checks included: the set-up
``synthetic-across-3loads`` of tests/setups.py (another sphere, film and gel, three other loads than
the paper's) with the run-size settings of tests/configs/small.yaml. Under pytest-xdist (`-n 2`, as
`.ci/run` runs), each build is made once for all workers: the first worker to need it builds it
under a lock, the others wait and read it."""

import contextlib
import fcntl
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from poroslide import paper as _paper

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "tests") not in sys.path:
    sys.path.insert(0, str(ROOT / "tests"))
import setups  # noqa: E402

SMALL_CONFIG = ROOT / "tests" / "configs" / "small.yaml"


@pytest.fixture
def paper():
    return dict(_paper.MATERIAL)


class Workflow:
    """A scratch copy of the workflow's files (not its outputs) with a config file `small.yaml`."""

    SNAKEMAKE = [sys.executable, "-m", "snakemake"]

    def __init__(self, path: Path):
        self.path = path

    @classmethod
    def scratch(cls, tmp: Path, config: dict | None = None) -> "Workflow":
        """Copy Snakefile, workflow/, src/, benchmarks/, notebooks/ and the FEM oracle the benchmarks
        import (tests/poroslide_oracle/) to `tmp`, with the config file small.yaml: `config`, or the
        small build's (`small_config_of`)."""
        for name in ("Snakefile", "workflow", "src", "benchmarks", "notebooks", "tests/poroslide_oracle"):
            src = ROOT / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp / name)
        (tmp / "data_synthetic").mkdir()
        (tmp / "small.yaml").write_text(yaml.safe_dump(small_config_of() if config is None else config,
                                                       allow_unicode=True))
        return cls(tmp)

    def copy(self, tmp: Path) -> "Workflow":
        """A copy of this tree with its outputs and Snakemake's records (mtimes kept)."""
        dst = tmp / "copy"
        shutil.copytree(self.path, dst, symlinks=True)
        return Workflow(dst)

    def command(self, *args) -> list[str]:
        return self.SNAKEMAKE + ["--configfile", "small.yaml", *args]

    def run(self, *args, check=True):
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
        p = subprocess.run(self.command(*args), cwd=self.path, env=env, capture_output=True, text=True,
                           timeout=900)
        if check and p.returncode != 0:
            raise AssertionError(f"snakemake {' '.join(args)} "
                                 f"failed:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
        return p


#: Modules whose slow tests share no build, queued first (in this order): under xdist a worker starts
#: on them while another builds the workflow that most other modules share, instead of waiting for it.
FIRST = ("tests/test_setups.py", "tests/test_fem_oracle.py", "tests/test_slurm.py")


#: Modules whose tests xdist hands out one by one (under ``--dist loadscope`` every other module goes to
#: one worker whole, as its tests share module fixtures): each set-up is a whole workflow build and
#: shares nothing, so the set-ups spread over the workers instead of queuing on one.
SPREAD = ("tests/test_setups.py",)


def pytest_collection_modifyitems(items):
    rank = {m: k for k, m in enumerate(FIRST)}
    # a stable sort: the other modules stay in the order they were collected
    items.sort(key=lambda item: rank.get(item.nodeid.split("::", 1)[0], len(FIRST)))


@pytest.hookimpl(optionalhook=True)  # an xdist hook: pytest -p no:xdist still runs
def pytest_xdist_make_scheduler(config, log):
    """``--dist loadscope`` with the tests of `SPREAD` each a scope of its own."""
    if config.getoption("dist") != "loadscope":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class Scheduling(LoadScopeScheduling):
        def _split_scope(self, nodeid):
            module = nodeid.split("::", 1)[0]
            return nodeid if module in SPREAD else super()._split_scope(nodeid)

    return Scheduling(config, log)


def built_once(tmp_path_factory, name: str, build) -> Path:
    """Folder `name`, filled by `build(folder)` once per test run however many xdist workers ask for
    it (every worker's basetemp is a child of one folder, which holds the builds and their locks).
    A failed build leaves no mark, so the next worker to ask builds it again and reports its failure."""
    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent
    folder, done = base / name, base / f"{name}.built"
    with open(base / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            with contextlib.suppress(FileNotFoundError):
                shutil.rmtree(folder)
            folder.mkdir()
            build(folder)
            done.touch()
    return folder


def small_config_of() -> dict:
    """The small build's config: the set-up `setups.SMALL_BUILD` (``synthetic-across-3loads``) with the
    run-size settings of tests/configs/small.yaml over it."""
    return setups.merge(setups.SMALL_BUILD.config(), yaml.safe_load(SMALL_CONFIG.read_text()))


@pytest.fixture(scope="session")
def small_config() -> dict:
    return small_config_of()


@pytest.fixture(scope="session")
def small_build(tmp_path_factory) -> Workflow:
    """The whole workflow built once, with -j2, on the small configuration (read-only for tests:
    a test that changes outputs works on `small_build.copy(tmp_path)`). tests/test_setups.py checks
    it as its set-up ``synthetic-across-3loads``."""
    return Workflow(built_once(tmp_path_factory, "small_build", lambda f: Workflow.scratch(f).run("-j2")))


@pytest.fixture(scope="session")
def html_build(request) -> Path:
    """The folder holding the HTML pages that test_html and test_browser check: the small build's,
    or, with POROSLIDE_HTML_BUILD=<folder>, an existing run there (e.g. the repository after
    `snakemake -j2`)."""
    if os.environ.get("POROSLIDE_HTML_BUILD"):
        return Path(os.environ["POROSLIDE_HTML_BUILD"]).resolve()
    return request.getfixturevalue("small_build").path


def _snakemake(cwd, *args):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    p = subprocess.run([sys.executable, "-m",
                        "snakemake", *args], cwd=cwd, env=env, capture_output=True, text=True,
                       timeout=1800)
    assert p.returncode == 0, f"snakemake {' '.join(args)} failed:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}"


@pytest.fixture(scope="session")
def other_run(tmp_path_factory):
    """A real-data build on another set-up than the paper's (tests/configs/other_setup.yaml): its
    dataset made with the synthetic generator, then analysed as real data, every figure and the
    report, under input names that a shell would mangle (tests/configs/other_setup_real.yaml).
    Shared by test_figures_follow_data and test_bad_input. Returns (folder, merged config)."""
    configs = ["tests/configs/other_setup.yaml", "other_setup_real.yaml"]
    config = yaml.safe_load((ROOT / "tests/configs/other_setup.yaml").read_text())
    config.update(yaml.safe_load((ROOT / "tests/configs/other_setup_real.yaml").read_text()))
    return built_once(tmp_path_factory, "other", lambda cwd: _build_other(cwd, config, configs)), config


def _build_other(cwd: Path, config: dict, configs: list[str]) -> None:
    for name in ("Snakefile", "workflow", "src", "benchmarks", "notebooks", "tests"):
        (shutil.copytree if (ROOT / name).is_dir() else shutil.copy)(ROOT / name, cwd / name)
    (cwd / "data_synthetic").mkdir()
    generate = ["tests/configs/other_setup.yaml"]
    _snakemake(cwd, "-j2", "data_synthetic/indentation.csv", "data_synthetic/friction.csv",
               "--configfile", *generate)
    for kind in ("indentation", "friction"):
        target = cwd / config["inputs"][kind]
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(cwd / "data_synthetic" / f"{kind}.csv", target)
    (cwd / "data_synthetic" / "truth.json").unlink()
    # a copy in the run's folder: relative inputs are read from the folder of the config file that names them
    shutil.copy(ROOT / "tests/configs/other_setup_real.yaml", cwd / "other_setup_real.yaml")
    _snakemake(cwd, "-j2", "--configfile", *configs)
    _snakemake(cwd, "--report", "report.html", "--configfile", *configs)
