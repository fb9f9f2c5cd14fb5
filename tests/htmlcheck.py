"""What a reader's HTML page must be (used by test_html, test_run_notebook and test_browser):
self-contained, no code, no raw math, tables for people. `problems` lists what is wrong."""

from __future__ import annotations

import base64
import io
import re

from bs4 import BeautifulSoup
from PIL import Image

#: Text that shows LaTeX left for a math renderer: $…$, \(…\), or a TeX command.
RAW_MATH = re.compile(r"\$[^$\s][^$]*\$|\\\(|\\\[|\\(frac|mathrm|tilde|kappa|delta|zeta|alpha|sqrt)\b")


def soup(html: str) -> BeautifulSoup:
    return BeautifulSoup(html, "html.parser")


def embedded_images(doc: BeautifulSoup) -> list[bytes]:
    """The bytes of every <img> (all must be data: URIs)."""
    out = []
    for img in doc.find_all("img"):
        src = img.get("src", "")
        head, _, data = src.partition(",")
        assert head.startswith("data:image/") and head.endswith(";base64"), \
            f"image not embedded: {src[:80]!r}"
        out.append(base64.b64decode(data))
    return out


def visible_text(doc: BeautifulSoup) -> str:
    doc = BeautifulSoup(str(doc), "html.parser")
    for tag in doc(["script", "style"]):
        tag.decompose()
    return doc.get_text(" ")


def problems(html: str, content: bool = True) -> list[str]:
    """Everything in `html` a reader would stumble on, as one line each (empty: fine).
    With `content` false, only the page's make-up (self-contained, no code shown)."""
    doc = soup(html)
    found = []
    for tag in doc.find_all(["script", "img", "iframe", "audio", "video", "source"]):
        src = tag.get("src")
        if src and not src.startswith("data:"):
            found.append(f"<{tag.name}> loads {src[:80]}")
    for tag in doc.find_all("link"):
        if tag.get("href"):
            found.append(f"<link> loads {tag['href'][:80]}")
    for tag in doc.find_all("script"):
        if re.search(r"import\s*\(|https?://", tag.string or ""):
            found.append("inline script loads a module or names a URL")
    for style in doc.find_all("style"):
        if re.search(r"@import|url\(\s*['\"]?https?:", style.string or ""):
            found.append("stylesheet fetches from the network")
    for img in embedded_images(doc):
        try:
            with Image.open(io.BytesIO(img)) as im:
                im.load()
                if min(im.size) == 0:
                    found.append("an embedded image has zero size")
        except Exception as exc:  # noqa: BLE001 - any decoding failure is the finding
            found.append(f"an embedded image does not decode ({exc})")
    if doc.select(".jp-CodeCell .jp-InputArea, .jp-CodeCell .jp-Cell-inputWrapper, "
                  ".jp-CodeMirrorEditor, .input_area"):
        found.append("code input cells are shown")
    if doc.select(".jp-InputPrompt, .jp-OutputPrompt"):
        found.append("In/Out prompts are shown")
    if not content:
        return found
    text = visible_text(doc)
    m = RAW_MATH.search(text)
    if m:
        found.append(f"raw math in the text: {text[max(0, m.start() - 30):m.end() + 30]!r}")
    for phrase in ("Parameters", "injected-parameters"):
        if re.search(rf"#\s*{phrase}\b", text):
            found.append(f"the {phrase} cell is shown")
    for table in doc.find_all("table"):
        found += _table_problems(table)
    return found


def _table_problems(table) -> list[str]:
    out = []
    cells = [c.get_text(" ", strip=True) for c in table.find_all(["td", "th"])]
    if any(re.fullmatch(r"(nan|NaN|None|<NA>)", c) for c in cells):
        out.append("a table shows nan/None")
    if any(c.endswith("…") or c.endswith("...") for c in cells):
        out.append("a table cell is truncated")
    if table.select("tbody th"):
        out.append("a table has an index column")
    if any(re.fullmatch(r"-?\d+\.\d*0{4,}", c) for c in cells):
        out.append("a table shows trailing zeros (e.g. 50.000000)")
    return out
