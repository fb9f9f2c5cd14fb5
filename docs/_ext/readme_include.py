"""Pages that show sections of the repository's README.md, so that the two never disagree.

A line ``<!-- readme: First heading .. Next heading -->`` in a page's source is replaced, when
Sphinx reads the page, by the README's text from the heading ``First heading`` (any level) up to,
not including, the heading ``Next heading`` (``.. END``: to the end of the file). Links to files
of the repository are rewritten: to the page that shows the file when there is one
(`LINKED_PAGES`), otherwise to the file's path as code. A heading that is not found is a
warning (an error under -W), so a renamed README section cannot silently empty a page.
"""

from __future__ import annotations

import re
from pathlib import Path

from sphinx.util import logging

logger = logging.getLogger(__name__)

#: Repository files shown as pages of the site: path → document name.
LINKED_PAGES = {
    "data_synthetic/README.md": "schemas",
    "src/poroslide/ERRATA.md": "errata",
}
_MARKER = re.compile(r"^<!--\s*readme:\s*(.+?)\s*\.\.\s*(.+?)\s*-->\s*$", re.MULTILINE)
_HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*$")
_LINK = re.compile(r"\[([^\]]+)\]\((?!https?:|mailto:|#)([^)\s]+)\)")


def _section(lines: list[str], start: str, end: str, docname: str) -> str | None:
    def find(title, after=0):
        for i in range(after, len(lines)):
            m = _HEADING.match(lines[i])
            if m and m.group(2) == title:
                return i
        return None

    i = find(start)
    if i is None:
        logger.warning("%s: README.md has no heading %r", docname, start, type="readme", subtype="heading")
        return None
    j = len(lines) if end == "END" else find(end, i + 1)
    if j is None:
        logger.warning("%s: README.md has no heading %r after %r", docname, end, start, type="readme",
                       subtype="heading")
        return None
    return "\n".join(lines[i:j])


def _relink(text: str, docname: str) -> str:
    depth = docname.count("/")

    def sub(m):
        label, target = m.group(1), m.group(2)
        page = LINKED_PAGES.get(target.split("#")[0])
        if page is not None:
            return f"[{label}]({'../' * depth}{page}.md)"
        return label if label.startswith("`") else f"`{label}`"

    return _LINK.sub(sub, text)


def _source_read(app, docname, source):
    text = source[0]
    if "<!-- readme:" not in text:
        return
    readme = Path(app.confdir).parent / "README.md"
    app.env.note_dependency(str(readme))
    lines = readme.read_text(encoding="utf-8").splitlines()

    def sub(m):
        section = _section(lines, m.group(1), m.group(2), docname)
        return "" if section is None else _relink(section, docname)

    source[0] = _MARKER.sub(sub, text)


def setup(app):
    app.connect("source-read", _source_read)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
