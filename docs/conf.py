"""Sphinx configuration of the poroslide documentation.

Build (warnings are errors)::

    python -m sphinx -W --keep-going -b html docs docs/_build/html

The site is read offline (file://): no intersphinx (it fetches inventories over the network), and
no page needs MathJax: formulas are written in Unicode, as in the docstrings (this machine has no
LaTeX/dvipng for sphinx.ext.imgmath, and MathJax is loaded from a CDN at view time; Sphinx adds it
only to pages with math markup, and the build checks that none has).
"""

from __future__ import annotations

import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT / "src"))
sys.path.insert(0, str(DOCS / "_ext"))

import poroslide  # noqa: E402

project = "poroslide"
author = "the poroslide authors"
copyright = "2026, the poroslide authors"
version = release = poroslide.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "numpydoc",
    "myst_nb",
    "offline_check",
    "bars",
    "readme_include",
    "soft_xref",
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb"}
exclude_patterns = ["_build", "jupyter_execute", "**.ipynb_checkpoints", "README.md"]
root_doc = "index"
language = "en"

# -- cross-references ----------------------------------------------------------------------------
# `name` in a docstring links to the documented object it names, else is shown as code (soft_xref)
default_role = "poroslide-soft"
nitpicky = True
# Without intersphinx (offline) the standard library's and numpy's types have no target: their
# names in signatures are shown as text.
nitpick_ignore_regex = [
    (r"py:(class|obj|data)", r"(numpy|np|scipy|pandas|pd|collections\.abc|typing|types)\..*"),
    (r"py:(class|obj)", r"(int|float|complex|str|bool|bytes|dict|list|tuple|set|frozenset|object|None|"
                        r"callable|Callable|Path|MappingProxyType|Mapping|Sequence|Iterable|ndarray|"
                        r"array_like|array|optional|default|mapping|sequence|function|iterable|"
                        r"os\.PathLike|pathlib\.Path)"),
]

# -- autodoc / autosummary / numpydoc --------------------------------------------------------------
autodoc_default_options = {"member-order": "bysource"}
autodoc_typehints = "none"  # the numpydoc sections give every type
autosummary_generate = False
add_module_names = False

numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_attributes_as_param_list = True
numpydoc_xref_param_type = False
# Checked on every object of the API reference (numpydoc's codes): GL08 a docstring; GL06/GL07
# known sections in the usual order; PR01 every parameter documented, PR02 none that is not in
# the signature, PR03 in the signature's order, PR07 each with a description, PR10 "name : type";
# RT01 a Returns section where the function returns a value, RT03 with a description.
# The entry points also need See Also and Examples: tests/test_docs.py checks those.
numpydoc_validation_checks = {"GL06", "GL07", "GL08", "PR01", "PR02", "PR03", "PR07", "PR10", "RT01", "RT03"}
# The result types (ContactResult, LoadFit, ...) are frozen dataclasses that the solvers and fits
# make: their fields are documented under Attributes, and the class line says `numpydoc ignore=PR01`
# (the constructor's arguments are those fields, plus private ones).
# Not validated: a module constant. Sphinx shows its `#:` comment, but numpydoc's validator reads
# the docstring of the value's type (None for STATUS, a mappingproxy: GL08 whatever is written).
numpydoc_validation_exclude = {r"^poroslide\.results\.STATUS$"}

# -- MyST / MyST-NB ------------------------------------------------------------------------------------
myst_enable_extensions = ["colon_fence", "deflist", "dollarmath"]
myst_heading_anchors = 3
nb_execution_mode = "force"
nb_execution_raise_on_error = True
nb_execution_timeout = 600
nb_execution_show_tb = True
nb_merge_streams = True
nb_kernel_rgx_aliases = {".*": "python3"}

# -- HTML ------------------------------------------------------------------------------------------------
html_theme = "furo"
html_title = f"poroslide {release}"
html_static_path = ["_static"]
html_css_files = ["tables.css"]
html_show_sourcelink = False
html_copy_source = False
html_last_updated_fmt = None
