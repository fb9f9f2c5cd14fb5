"""Shared fixtures: the paper's set-up and material (SI units), from `poroslide.paper`, and the two
workflow builds that the end-to-end tests read. The small build (the HTML checks read it too): the
set-up ``synthetic-across-3loads`` of tests/setups.py (another sphere, film and gel, three other
loads than the paper's) with the run-size settings of tests/configs/small.yaml. The real-data build:
the set-up ``real-above-5loads`` analysed as real data under input names a shell would mangle. Under
pytest-xdist (`-n 2`, as `.ci/run` runs), each build is made once for all workers: the first worker
to need it builds it under a lock, the others wait and read it."""

import collections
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
#: on them while another builds the workflow that most other modules share, instead of waiting for it;
#: the set-ups (one whole build each, the two shared builds among them) so start at once, and the
#: run does not end on one worker's last build while the other has nothing left to do.
FIRST = ("tests/test_setups.py", "tests/test_fem_oracle.py", "tests/test_slurm.py")


#: Modules whose tests xdist hands out one by one (under ``--dist loadscope`` every other module goes to
#: one worker whole, as its tests share module fixtures): each set-up is a whole workflow build and
#: shares nothing, so the set-ups spread over the workers instead of queuing on one.
SPREAD = ("tests/test_setups.py",)


def _module(nodeid: str) -> str:
    return nodeid.split("::", 1)[0]


@pytest.hookimpl(trylast=True)  # after -m and -k have deselected: the sizes are of the tests that run
def pytest_collection_modifyitems(items):
    """`FIRST` first, in its order, then the other modules by their number of tests, largest first
    (xdist's own order for ``--dist loadscope``, which `pytest_xdist_make_scheduler` keeps from
    reordering this one); a stable sort, so each module's tests keep their order."""
    rank = {m: k for k, m in enumerate(FIRST)}
    size = collections.Counter(_module(item.nodeid) for item in items)
    items.sort(key=lambda item: (rank.get(_module(item.nodeid), len(FIRST)), -size[_module(item.nodeid)]))


@pytest.hookimpl(optionalhook=True)  # an xdist hook: pytest -p no:xdist still runs
def pytest_xdist_make_scheduler(config, log):
    """``--dist loadscope`` with the tests of `SPREAD` each a scope of its own, in the order of
    `pytest_collection_modifyitems` (xdist would otherwise sort the scopes by their number of tests,
    and the set-ups, one test each, would run last)."""
    if config.getoption("dist") != "loadscope":
        return None
    from xdist.scheduler import LoadScopeScheduling

    config.option.loadscopereorder = False

    class Scheduling(LoadScopeScheduling):
        def _split_scope(self, nodeid):
            return nodeid if _module(nodeid) in SPREAD else super()._split_scope(nodeid)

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


@pytest.fixture(scope="session")
def real_build(tmp_path_factory) -> Path:
    """The folder of the real-data build of the set-up `setups.REAL_BUILD` (``real-above-5loads``:
    another sphere, film and gel, five loads other than the paper's, velocities across Pe = 1), made
    once by `setups.run`: its dataset drawn by the synthetic generator, then analysed in real-data mode
    under input names a shell would mangle (`setups.REAL_INPUTS`), every figure and page, then its
    Snakemake report (report.html). tests/test_setups.py checks it as that set-up, however it ended
    (its record: `setups.Run.load`)."""
    def build(folder: Path) -> None:
        if setups.run(setups.REAL_BUILD, folder).rc == 0:
            p = setups._snakemake(folder, "--report", "report.html", "--configfile", "setup_real.yaml")
            assert p.returncode == 0, f"snakemake --report failed:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}"

    return built_once(tmp_path_factory, "real_build", build)


@pytest.fixture(scope="session")
def other_run(real_build):
    """`real_build`, which must have finished: (its folder, its config merged over
    workflow/config.yaml). Read by test_figures_follow_data, test_bad_input, test_explorer and
    test_workflow."""
    run = setups.Run.load(real_build)
    assert run.rc == 0, f"the real-data build failed at {run.failed_step}: {run.log}"
    return real_build, run.merged
