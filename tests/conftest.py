"""Shared fixtures: the paper's set-up and material (SI units), from `poroslide.paper`, and the one
small workflow build (tests/configs/small.yaml) that every end-to-end test reads, the HTML
checks included."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from poroslide import paper as _paper

ROOT = Path(__file__).resolve().parents[1]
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
        """Copy Snakefile, workflow/, src/, benchmarks/, notebooks/ to `tmp`; config: the small one,
        or a dict written in its place."""
        for name in ("Snakefile", "workflow", "src", "benchmarks", "notebooks"):
            src = ROOT / name
            (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp / name)
        (tmp / "data_synthetic").mkdir()
        if config is None:
            shutil.copy(SMALL_CONFIG, tmp / "small.yaml")
        else:
            (tmp / "small.yaml").write_text(yaml.safe_dump(config))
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
        p = subprocess.run(self.command(*args), cwd=self.path, env=env, capture_output=True, text=True, timeout=900)
        if check and p.returncode != 0:
            raise AssertionError(f"snakemake {' '.join(args)} failed:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
        return p


@pytest.fixture(scope="session")
def small_config() -> dict:
    return yaml.safe_load(SMALL_CONFIG.read_text())


@pytest.fixture(scope="session")
def small_build(tmp_path_factory) -> Workflow:
    """The whole workflow built once, with -j2, on the small configuration (read-only for tests:
    a test that changes outputs works on `small_build.copy(tmp_path)`)."""
    wf = Workflow.scratch(tmp_path_factory.mktemp("small_build"))
    wf.run("-j2")
    return wf


@pytest.fixture(scope="session")
def html_build(request) -> Path:
    """The folder holding the HTML pages that test_html and test_browser check: the small build's,
    or, with POROSLIDE_HTML_BUILD=<folder>, an existing run there (e.g. the repository after
    `snakemake -j2`)."""
    if os.environ.get("POROSLIDE_HTML_BUILD"):
        return Path(os.environ["POROSLIDE_HTML_BUILD"]).resolve()
    return request.getfixturevalue("small_build").path
