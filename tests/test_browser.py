"""The report and a figure page rendered by headless Chromium (Debian's `chromium`; .ci/run
installs it): in the DOM the browser builds, every embedded image decodes, no code cell is
shown, nothing is requested from the network, and no raw TeX is left in the text.
Slow: it needs the workflow run of conftest.html_build."""

import json
import re

import pytest

from browser import chromium, render
from htmlcheck import RAW_MATH

pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(chromium() is None, reason="no chromium executable (Debian package "
                                 "'chromium'; .ci/run installs it with apt-get install -y chromium)")]

#: Evaluated in the page after its load event.
DOM = """JSON.stringify({
  images: [...document.images].map(i => ({complete: i.complete, w: i.naturalWidth, h: i.naturalHeight})),
  code_inputs: document.querySelectorAll(
    '.jp-CodeCell .jp-InputArea, .jp-CodeMirrorEditor, .highlight').length,
  prompts: document.querySelectorAll('.jp-InputPrompt, .jp-OutputPrompt').length,
  scripts_with_src: document.querySelectorAll('script[src], link[href]').length,
  headings: [...document.querySelectorAll('h1, h2')].map(h => h.innerText),
  text: document.body.innerText,
})"""


@pytest.mark.parametrize("page,n_images", [("results/report/report.html", 3),
                                           ("results/notebooks/fig05_contact_shape.html", 1)])
def test_page_renders_offline_with_its_figures_and_without_code(html_build, page, n_images):
    requests, value = render((html_build / page).as_uri(), DOM)
    dom = json.loads(value)
    assert [u for u in requests if not u.startswith(("file:", "data:"))] == []
    assert len(dom["images"]) == n_images
    assert all(i["complete"] and i["w"] > 0 and i["h"] > 0 for i in dom["images"]), dom["images"]
    assert dom["code_inputs"] == 0 and dom["prompts"] == 0 and dom["scripts_with_src"] == 0
    assert dom["headings"] and dom["headings"][0]
    assert "import " not in dom["text"] and not re.search(r"^\s*\w+_csv\s*=", dom["text"], flags=re.M)
    assert RAW_MATH.search(dom["text"]) is None, RAW_MATH.search(dom["text"])
