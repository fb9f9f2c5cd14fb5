"""The site is read offline: warn (an error under -W) when a page loads anything from the network.

Sphinx adds MathJax (from a CDN) to the pages with math markup; furo and myst-nb need nothing
remote. After the HTML build every page's <script src>, <link href> and <img src> must be local.
"""

from __future__ import annotations

import re
from pathlib import Path

from sphinx.util import logging

logger = logging.getLogger(__name__)

_REMOTE = re.compile(r"""<(?:script|link|img|iframe)\b[^>]*\b(?:src|href)\s*=\s*["']((?:https?:)?//[^"']+)""",
                     re.IGNORECASE)


def _check(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    for page in sorted(Path(app.outdir).rglob("*.html")):
        text = page.read_text(encoding="utf-8", errors="replace")
        for url in sorted(set(_REMOTE.findall(text))):
            logger.warning("%s loads %s: the site must work offline (file://)",
                           page.relative_to(app.outdir), url, type="offline", subtype="remote")


def setup(app):
    app.connect("build-finished", _check)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
