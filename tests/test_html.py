"""The 12 HTML pages of a workflow run read as reports: each passes the structural checks of
`htmlcheck.problems` (self-contained, no code, no raw math, tables for people) and embeds
exactly the figure files the run saved. Slow: it needs the workflow run of conftest.html_build."""

from pathlib import Path
from urllib.parse import unquote

import pytest

from htmlcheck import embedded_images, problems, soup

ROOT = Path(__file__).resolve().parents[1]
FIGURES = sorted(p.stem for p in (ROOT / "notebooks").glob("fig*.py"))
REPORT_FIGURES = ["coverage", "work_precision", "closure"]  # in the order the report discusses them

pytestmark = pytest.mark.slow


def page(build, name):
    path = build / ("results/report/report.html" if name == "report" else f"results/notebooks/{name}.html")
    return path.read_text(encoding="utf-8")


def test_every_figure_notebook_is_checked():
    assert len(FIGURES) >= 11 and (ROOT / "notebooks" / "report.py").exists()


@pytest.mark.parametrize("name", FIGURES + ["report"])
def test_page_has_no_problems(html_build, name):
    assert problems(page(html_build, name), content=False) == []


@pytest.mark.parametrize("name", FIGURES)
def test_figure_page_embeds_its_figure_file(html_build, name):
    images = embedded_images(soup(page(html_build, name)))
    assert images == [(html_build / f"results/figures/{name}.png").read_bytes()]


def test_report_embeds_each_of_its_plots_once_in_order(html_build):
    images = embedded_images(soup(page(html_build, "report")))
    expected = [(html_build / f"results/report/{n}.png").read_bytes() for n in REPORT_FIGURES]
    assert images == expected


@pytest.mark.parametrize("name", FIGURES + ["report"])
def test_page_passes_the_content_checks(html_build, name):
    """No raw TeX, tables for people (no index, no nan, nothing truncated)."""
    assert problems(page(html_build, name)) == []


@pytest.mark.parametrize("name", FIGURES)
def test_figure_page_opens_with_its_summary(html_build, name):
    doc = soup(page(html_build, name))
    text = doc.get_text(" ")
    start = text.index(doc.find("h1").get_text(" "))
    first = text[start:start + 3000]  # the first screen, before the figure
    for part in ("What it shows.", "The paper's caption", "Data.", "What differs from the paper"):
        assert part in first, (name, part)
    assert first.index("What differs") < text.index("Details")


def test_report_has_a_working_table_of_contents(html_build):
    doc = soup(page(html_build, "report"))
    h2 = [h.get_text(" ").replace("¶", "").strip() for h in doc.find_all("h2")]
    assert h2[:2] == ["Summary", "Contents"] and len(h2) >= 8  # the one-screen summary, then the contents
    ids = {t["id"] for t in doc.find_all(id=True)}
    links = [a["href"][1:] for a in doc.select('a[href^="#"]') if "anchor-link" not in a.get("class", [])]
    assert len(links) == len(h2) - 2 and all(link in ids or unquote(link) in ids for link in links), links
