"""Run one notebook for the workflow: jupytext source → executed ``.ipynb`` → HTML for a reader.

Everything happens in this one Python process through the libraries' APIs (``jupytext.read``,
``papermill.execute_notebook``, ``nbconvert.HTMLExporter``): parameters travel as a dict and
paths as Python values, so no value from a config or a file name ever reaches a shell or a
format string. Nothing is written until the notebook has run without error; the two outputs
are then written with `poroslide.pipeline.workflow.outputs.atomic_path`. No intermediate file exists: the
source is converted in memory and papermill is given no output path.

The HTML is a report, not a dump of cells (nbconvert's own mechanisms only):

- code inputs and prompts are excluded (``exclude_input``, ``exclude_*_prompt``);
- the cells tagged `HIDDEN_TAGS` (the parameters cell, papermill's injected parameters) are
  removed whole (``TagRemovePreprocessor``);
- the page loads no script at all: the ``lab`` template's require.js, MathJax and mermaid
  loaders are left out (`TEMPLATE`), its CSS is inlined and figures are embedded as data URIs.
  The notebooks write their text in Unicode (Ẽ, κ, v⁻⁰·⁶), so there is no math to typeset.

What the workflow passes each figure notebook is data, ``workflow/notebooks.yaml``, read by
`read_registry` (the rules and the tests read the same file).
"""

from __future__ import annotations

import logging
import os
import sys
from contextlib import contextmanager
from pathlib import Path

from poroslide.pipeline.workflow.outputs import SETUP_KEYS, atomic_path, read_material

#: Cells removed from the HTML (they stay in the executed notebook).
HIDDEN_TAGS = ("parameters", "injected-parameters", "remove-cell")

#: The ``lab`` template without the blocks that load scripts from the network.
TEMPLATE = """{%- extends 'lab/index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block html_head_js_mathjax -%}{%- endblock html_head_js_mathjax -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
"""


#: The sections of a notebook's entry in the registry (workflow/notebooks.yaml).
REGISTRY_SECTIONS = ("inputs", "setup", "config")


class NotebookError(RuntimeError):
    """A notebook failed to run (the message names it and the failing cell's error)."""


def read_registry(path) -> dict[str, dict]:
    """The figure notebooks' registry (``workflow/notebooks.yaml``): notebook name → {inputs:
    {papermill parameter: file}, setup: [papermill parameter read from the fit's material.json],
    config: {papermill parameter: dotted config key}}, each section present (empty if not given).

    Raises ValueError naming the file and notebook for an unknown section or a set-up parameter
    that material.json does not hold (`poroslide.pipeline.workflow.outputs.SETUP_KEYS`).
    """
    import yaml

    raw = yaml.safe_load(Path(path).read_text(encoding="utf-8")) or {}
    registry = {}
    for name, entry in raw.items():
        entry = entry or {}
        unknown = sorted(set(entry) - set(REGISTRY_SECTIONS))
        if unknown:
            raise ValueError(f"{path}: {name}: unknown section(s) {', '.join(unknown)}; allowed: "
                             f"{', '.join(REGISTRY_SECTIONS)}")
        setup = list(entry.get("setup") or [])
        if not set(setup) <= set(SETUP_KEYS):
            raise ValueError(f"{path}: {name}: setup holds {sorted(set(setup) - set(SETUP_KEYS))}; "
                             f"material.json holds the set-up {', '.join(SETUP_KEYS)}")
        registry[name] = dict(inputs=dict(entry.get("inputs") or {}), setup=setup,
                              config=dict(entry.get("config") or {}))
    return registry


def setup_parameters(material_json, names) -> dict:
    """The papermill parameters `names` (of `SETUP_KEYS`) with their values from the fit's
    material.json (checked by `poroslide.pipeline.workflow.outputs.read_material`)."""
    material = read_material(material_json)
    return {name: material[name] for name in names}


def html_exporter():
    """The HTMLExporter of the report pages (see the module docstring)."""
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter
    from traitlets.config import Config

    c = Config()
    c.HTMLExporter.exclude_input = True
    c.HTMLExporter.exclude_input_prompt = True
    c.HTMLExporter.exclude_output_prompt = True
    c.TagRemovePreprocessor.enabled = True
    c.TagRemovePreprocessor.remove_cell_tags = set(HIDDEN_TAGS)
    return HTMLExporter(config=c, template_name="lab", template_file="poroslide.html.j2",
                        extra_loaders=[DictLoader({"poroslide.html.j2": TEMPLATE})])


def run_notebook(source, ipynb, html, parameters: dict, *, log=None, kernel: str = "python3",
                 cwd=None, title: str | None = None):
    """Execute the jupytext `source` with `parameters`; write the executed notebook to `ipynb`
    and its reader's HTML to `html`. Returns the executed notebook.

    Cell outputs and papermill's messages go to `log` (a path) if given. A failing cell raises
    `NotebookError` naming the notebook, and neither output is written.
    """
    import jupytext
    import nbformat
    import papermill
    from papermill.exceptions import PapermillExecutionError

    source = Path(source)
    with _logging_to(log) as logger:
        try:
            nb = jupytext.read(source)
            try:
                nb = papermill.execute_notebook(nb, None, parameters=dict(parameters), kernel_name=kernel,
                                                progress_bar=False, log_output=log is not None,
                                                shutdown_kernel="immediate",  # all outputs are in
                                                cwd=None if cwd is None else str(cwd))
            except PapermillExecutionError as exc:
                logger.error("%s", exc)  # the failing cell's traceback
                raise NotebookError(f"{source}: cell [{exc.exec_count}] raised {exc.ename}: "
                                    f"{exc.evalue}") from None
            nb.metadata["title"] = title or _first_heading(nb) or source.stem
            body, _ = html_exporter().from_notebook_node(nb)
            with atomic_path(ipynb, suffix=".ipynb") as tmp:
                nbformat.write(nb, tmp)
            with atomic_path(html, suffix=".html") as tmp:
                tmp.write_text(body, encoding="utf-8")
            logger.info("wrote %s and %s", ipynb, html)
            return nb
        except Exception:
            logger.exception("notebook %s failed", source)
            raise


@contextmanager
def _logging_to(log):
    """papermill's logger, this process's stdout/stderr and so the kernel's (which inherits
    them) all go to the file `log` (as ``> log 2>&1`` would); nothing is redirected if None."""
    logger = logging.getLogger("papermill")
    if log is None:
        yield logger
        return
    Path(log).parent.mkdir(parents=True, exist_ok=True)
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    with open(log, "w", encoding="utf-8", buffering=1) as f:
        handler = logging.StreamHandler(f)
        handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
        level = logger.level
        logger.addHandler(handler)
        logger.setLevel(logging.INFO)
        os.dup2(f.fileno(), 1)
        os.dup2(f.fileno(), 2)
        try:
            yield logger
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)
            logger.removeHandler(handler)
            logger.setLevel(level)


def _first_heading(nb) -> str | None:
    """The text of the notebook's first markdown heading (the HTML page's title)."""
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("#"):
                    return line.lstrip("#").strip()
    return None
