"""Shared fixtures: the paper's set-up and material (SI units), from `poroslide.paper`."""

import pytest

from poroslide import paper as _paper


@pytest.fixture
def paper():
    return dict(_paper.MATERIAL)


@pytest.fixture(scope="session")
def html_build(tmp_path_factory):
    """One small workflow run (tests/data/html_build.yaml) that builds all 12 HTML pages, shared
    by test_html and test_browser. Returns the scratch folder holding results/.

    POROSLIDE_HTML_BUILD=<folder> checks an existing run there instead (e.g. the repository after
    `snakemake -j2`)."""
    import os
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    if os.environ.get("POROSLIDE_HTML_BUILD"):
        return Path(os.environ["POROSLIDE_HTML_BUILD"]).resolve()
    root = Path(__file__).resolve().parents[1]
    cwd = tmp_path_factory.mktemp("html_build")
    for name in ("Snakefile", "workflow", "src", "benchmarks", "notebooks"):
        src = root / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, cwd / name)
    (cwd / "data_synthetic").mkdir()
    shutil.copy(root / "tests" / "data" / "html_build.yaml", cwd / "config.yaml")
    names = sorted(p.stem for p in (root / "notebooks").glob("fig*.py"))
    targets = [f"results/notebooks/{n}.html" for n in names] + ["results/report/report.html"]
    p = subprocess.run([sys.executable, "-m", "snakemake", "--configfile", "config.yaml", "-j2", *targets],
                       cwd=cwd, env=dict(os.environ, OPENBLAS_NUM_THREADS="1"), capture_output=True,
                       text=True, timeout=1800)
    if p.returncode != 0:
        raise AssertionError(f"snakemake failed:\n{p.stdout[-3000:]}\n{p.stderr[-3000:]}")
    return cwd
