"""The notebook runner (poroslide.pipeline.workflow.notebook): one process, parameters as a dict, no shell.

Paths and values hold what a shell or a format string would act on (spaces, quotes, $(…), ;,
braces, backslashes, non-ASCII): they must reach the notebook verbatim, and nothing may run.
"""

import json
import shutil
from pathlib import Path

import jupytext
import nbformat
import pytest

from htmlcheck import embedded_images, problems, soup
from poroslide.pipeline.workflow.notebook import NotebookError, run_notebook

TINY = Path(__file__).parent / "data" / "tiny_notebook.py"
HOSTILE = "dir with space 'q' \"dq\" $(touch INJECTED) ; touch INJECTED2 ; {pm} `touch INJECTED3` é€"


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    """The tiny notebook run once from, and into, folders with hostile names."""
    cwd = tmp_path_factory.mktemp("run")
    d = cwd / HOSTILE
    d.mkdir()
    source = d / "tiny $(touch INJECTED4);é.py"
    shutil.copy(TINY, source)
    params = {"out_json": str(d / "out; $(touch INJECTED5) 'x'.json"), "png": str(d / "fig {0} ü.png"),
              "label": "a \"label\" with $HOME, $(touch INJECTED6), \\n, ; and ünïcode"}
    out = {"ipynb": d / "nb $(x).ipynb", "html": d / "nb $(x).html", "log": d / "logs ;" / "nb.log"}
    nb = run_notebook(source, out["ipynb"], out["html"], params, log=out["log"], cwd=cwd)
    return dict(cwd=cwd, dir=d, params=params, nb=nb, **out)


def test_values_arrive_verbatim_and_no_shell_ran(ran):
    echoed = json.loads(Path(ran["params"]["out_json"]).read_text(encoding="utf-8"))
    for name in ("out_json", "png", "label"):
        assert echoed[name] == ran["params"][name]
    injected = sorted(p.name for p in ran["cwd"].rglob("INJECTED*")) + sorted(
        p.name for p in Path.cwd().glob("INJECTED*"))
    assert injected == []


def test_outputs_log_and_no_leftover_files(ran):
    nb = nbformat.read(ran["ipynb"], as_version=4)
    assert any("injected-parameters" in c.metadata.get("tags", []) for c in nb.cells)
    assert "parameters received" in ran["log"].read_text(encoding="utf-8")
    expected = {ran["ipynb"].name, ran["html"].name, Path(ran["params"]["png"]).name,
                Path(ran["params"]["out_json"]).name, "tiny $(touch INJECTED4);é.py", "logs ;"}
    assert {p.name for p in ran["dir"].iterdir()} == expected  # no .source.ipynb, no hidden temp file


def test_html_shows_the_saved_figure_and_no_code(ran):
    html = ran["html"].read_text(encoding="utf-8")
    assert problems(html) == []
    images = embedded_images(soup(html))
    assert images == [Path(ran["params"]["png"]).read_bytes()]  # the very file, embedded once
    text = soup(html).get_text(" ")
    assert "A tiny notebook" in text and "parameters received" in text
    assert "modules_at_start" not in text and "out_json" not in text  # code and parameters cells are gone
    assert soup(html).title.string == "A tiny notebook"


def test_kernel_starts_without_the_pipeline_stack(ran):
    echoed = json.loads(Path(ran["params"]["out_json"]).read_text(encoding="utf-8"))
    heavy = {"pandas", "matplotlib", "scipy", "numpy", "papermill", "nbconvert", "poroslide"}
    assert heavy.isdisjoint(m.split(".")[0] for m in echoed["modules_at_start"])


def test_failing_cell_raises_and_writes_nothing(tmp_path):
    nb = jupytext.read(TINY)
    nb.cells.append(nbformat.v4.new_code_cell("raise ValueError('broken on purpose')"))
    source = tmp_path / "broken.py"
    jupytext.write(nb, source, fmt="py:percent")
    out = tmp_path / "out"
    with pytest.raises(NotebookError, match=r"broken\.py: cell \[\d+\] raised ValueError: broken on purpose"):
        run_notebook(source, out / "b.ipynb", out / "b.html",
                     {"out_json": str(tmp_path / "o.json"), "png": str(tmp_path / "o.png")},
                     log=tmp_path / "b.log", cwd=tmp_path)
    assert not out.exists() or list(out.iterdir()) == []
    assert "broken on purpose" in (tmp_path / "b.log").read_text()


def test_the_workflow_runs_every_notebook_through_the_runner():
    root = Path(__file__).resolve().parents[1]
    rules = {n: (root / "workflow" / "rules" / n).read_text() for n in ("common.smk", "notebooks.smk",
                                                                        "report.smk")}
    for name in ("notebooks.smk", "report.smk"):
        assert "shell:" not in rules[name], name
        assert '"../scripts/run_notebook.py"' in rules[name], name
    assert "papermill" not in rules["common.smk"].replace("papermill parameter", "")
    # the runner script is thin: it only passes the rule's named inputs, outputs and params
    script = (root / "workflow" / "scripts" / "run_notebook.py").read_text()
    assert "run_notebook(snakemake.input.notebook" in script and "import subprocess" not in script


def test_set_up_parameters_come_from_the_fits_material_json(tmp_path):
    """Notebooks that take R_m, e0_m get them from material.json (the one file with the set-up)."""
    from poroslide.pipeline.workflow.io import DataError
    from poroslide.pipeline.workflow.notebook import setup_parameters

    material = dict(R_m=0.01, e0_m=5e-6, E_tilde_Pa=1.5e7, E_tilde_se_Pa=1e5, kappa_m4_per_N_s=1e-16,
                    kappa_se_m4_per_N_s=1e-18)
    path = tmp_path / "material.json"
    path.write_text(json.dumps(material))
    assert setup_parameters(path, ["R_m", "e0_m"]) == {"R_m": 0.01, "e0_m": 5e-6}
    assert setup_parameters(path, ["R_m"]) == {"R_m": 0.01}
    del material["e0_m"]
    path.write_text(json.dumps(material))
    with pytest.raises(DataError, match=r"material\.json: damaged or stale output of rule "
                                        r"fit_indentation \(no e0_m\)"):
        setup_parameters(path, ["R_m"])


def test_registry_rejects_unknown_sections_and_set_up_keys(tmp_path):
    from poroslide.pipeline.workflow.notebook import read_registry

    path = tmp_path / "notebooks.yaml"
    path.write_text("a:\n  inputs: {x_csv: results/x.csv}\nb:\n")
    assert read_registry(path) == {"a": {"inputs": {"x_csv": "results/x.csv"}, "setup": [], "config": {}},
                                   "b": {"inputs": {}, "setup": [], "config": {}}}
    path.write_text("a:\n  input: {x_csv: results/x.csv}\n")
    with pytest.raises(ValueError, match=r"notebooks\.yaml: a: unknown section\(s\) input; allowed: inputs, "
                                         r"setup, config"):
        read_registry(path)
    path.write_text("a:\n  setup: [R_m, E_tilde_Pa]\n")
    with pytest.raises(ValueError, match=r"a: setup holds \['E_tilde_Pa'\]"):
        read_registry(path)
