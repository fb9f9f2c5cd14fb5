"""The 12 HTML pages of a workflow run read as reports: each passes the structural checks of
`htmlcheck.problems` (self-contained, no code, no raw math, tables for people) and embeds
exactly the figure files the run saved. Slow: it needs the workflow run of conftest.html_build."""

from pathlib import Path

import pytest

from htmlcheck import embedded_images, problems, soup

ROOT = Path(__file__).resolve().parents[1]
FIGURES = sorted(p.stem for p in (ROOT / "notebooks").glob("fig*.py"))
REPORT_FIGURES = ["coverage", "work_precision", "closure"]  # in the order the report discusses them

pytestmark = pytest.mark.slow


def page(build, name):
    path = build / ("results/report/report.html" if name == "report" else f"results/notebooks/{name}.html")
    return path.read_text(encoding="utf-8")


def test_there_are_twelve_pages():
    assert len(FIGURES) == 11 and (ROOT / "notebooks" / "report.py").exists()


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
