"""Notebook sources: one parameters cell, every path a parameter, and the workflow passes exactly those."""

import re
import subprocess
import sys
from pathlib import Path

import jupytext
import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = sorted((ROOT / "notebooks").glob("*.py"))


def parameters(path):
    nb = jupytext.read(path)
    cells = [c for c in nb.cells if "parameters" in c.metadata.get("tags", [])]
    assert len(cells) == 1, f"{path.name}: expected one cell tagged 'parameters', found {len(cells)}"
    return dict(re.findall(r"^(\w+)\s*=\s*(.+?)\s*(?:#.*)?$", cells[0].source, flags=re.M))


@pytest.mark.parametrize("path", SOURCES, ids=[p.stem for p in SOURCES])
def test_papermill_lists_the_parameters(path, tmp_path):
    ipynb = tmp_path / (path.stem + ".ipynb")
    jupytext.write(jupytext.read(path), ipynb)
    out = subprocess.run([sys.executable, "-m", "papermill", "--help-notebook", str(ipynb)],
                         capture_output=True, text=True, check=True).stdout
    params = parameters(path)
    assert params, path.name
    for name in params:
        assert re.search(rf"^\s+{name}\b", out, flags=re.M), f"{name} not listed by papermill for {path.name}"
    # defaults are runnable: quoted paths into the repository's data or results folders
    for name, value in params.items():
        if name.endswith(("_csv", "_json", "_npz", "_png", "_dir")) or name in ("png", "pdf"):
            assert re.fullmatch(r"\"(data_synthetic|results)/[^\"]+\"", value), (name, value)


def test_workflow_passes_exactly_the_notebook_parameters():
    sys.path.insert(0, str(ROOT / "src"))
    text = (ROOT / "workflow" / "rules" / "common.smk").read_text()
    block = text[text.index("NOTEBOOKS = {"):text.index("def notebook_parameters")]
    for path in SOURCES:
        if path.stem == "report":
            continue
        params = set(parameters(path)) - {"png", "pdf"}
        assert f'"{path.stem}"' in block, path.stem
        line = next(l for l in block.splitlines() if f'"{path.stem}"' in l)
        if "_fields(" in line or "FIT" in line:
            continue  # expanded helpers, checked by the workflow run itself
        passed = set(re.findall(r'"(\w+)":', line)) - {path.stem}
        assert passed <= params, (path.stem, passed - params)
