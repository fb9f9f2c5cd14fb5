"""Absolute values in docstrings: ``|p x|`` is mathematics here, never a reST substitution.

The docstrings write formulas in Unicode (``J = ∫∫ |p̄ x̄| dĀ``); reST would read ``|p̄ x̄|`` as a
substitution reference. Before numpydoc parses a docstring, every ``|`` outside inline literals
is escaped.
"""

from __future__ import annotations

import re

_LITERAL = re.compile(r"(``.+?``)")


def _escape(line: str) -> str:
    parts = _LITERAL.split(line)
    return "".join(p if i % 2 else re.sub(r"(?<!\\)\|", r"\\|", p) for i, p in enumerate(parts))


def _process(app, what, name, obj, options, lines):
    lines[:] = [_escape(line) for line in lines]


def setup(app):
    app.connect("autodoc-process-docstring", _process, priority=100)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
