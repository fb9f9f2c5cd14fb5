"""The offline explorer page (results/explorer/index.html) in headless Chromium: its numbers are the
library's (every cell of its table against `poroslide.api.predict_sliding` at seeded set-ups, and
at a few points against the contact solver), it fetches nothing, bad input gets its one-line message
and no numbers, its CSV holds the table's doubles, and it lays out at 1280 px and at a phone's width.
The page is built here by `poroslide.pipeline.report.explorer` (as the workflow's rule does); the
pages of whole runs are checked in tests/test_setups.py (setups.check_explorer) and below."""

from __future__ import annotations

import json
import os
import re
import urllib.parse
from pathlib import Path

import numpy as np
import pytest

from browser import Tab, chromium
from poroslide.api import Material, predict_sliding
from poroslide.branch_interp import VBAR_MAX
from poroslide.pipeline.report import explorer
from setups import EXPLORER_MAX_BYTES, draw, explorer_data

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(
        chromium() is None,
        reason="no chromium executable (Debian package "
        "'chromium'; .ci/run installs it with apt-get install -y chromium)",
    ),
]

#: seeds of the set-ups compared with the library (the first SOLVER_SETUPS also with the solver)
SEEDS = [int(s) for s in os.environ.get("POROSLIDE_EXPLORER_SEEDS", "").split(",") if s] or list(
    range(7100, 7124)
)
SOLVER_SETUPS = 3
#: the table's columns (the issue of the page: v_m_s, Pe, a_m, b_m, zeta, Ft_N; Fn_N says which load)
COLUMNS = ["Fn_N", "v_m_s", "Pe", "a_m", "b_m", "zeta", "Ft_N"]
#: every number of the table against the library's interpolant path: both evaluate the same series
RTOL = 1e-10

TABLE = """JSON.stringify({
  head: [...document.querySelectorAll('#predictions thead th')].map(th => th.textContent),
  rows: [...document.querySelectorAll('#predictions tbody tr')]
    .map(tr => [...tr.cells].map(td => td.textContent)),
  message: document.getElementById('messages').hidden ? '' : document.getElementById('messages').textContent,
  results_hidden: document.getElementById('results').hidden,
  ms: document.getElementById('recompute-ms').dataset.ms || null,
})"""


@pytest.fixture(scope="module")
def page(tmp_path_factory) -> Path:
    """A page opened with a set-up of its own (not the paper's): the tests give theirs in the URL."""
    gel = Material(R=8e-3, e0=6e-6, E_tilde=12e6, kappa=3e-17)
    path = tmp_path_factory.mktemp("explorer") / "index.html"
    return explorer.write_page(path, gel, [0.02, 0.09], (1e-7, 1e-3), "Opened with a test set-up.")


@pytest.fixture(scope="module")
def tab():
    with Tab(1280, 900) as t:
        yield t


def url(page: Path, **params) -> str:
    return page.as_uri() + "?" + urllib.parse.urlencode(params)


def read(tab: Tab, address: str) -> dict:
    requests = tab.goto(address)
    assert tab.errors == [], tab.errors
    out = json.loads(tab.evaluate(TABLE))
    out["requests"] = requests
    return out


def case(seed: int):
    """A drawn set-up (tests/setups.draw: R, e0, Ẽ, κ and one to five loads in their documented ranges)
    and 40 velocities from 0.05 v_c of its heaviest load to 2e4 v_c of its lightest, within the branch."""
    s = draw(seed)
    m = s.material
    loads = [L * 1e-3 for L in s.loads_mN]
    v_c = m.scales(np.asarray(loads)).v_c
    rng = np.random.default_rng(seed)
    v = np.sort(
        10 ** rng.uniform(np.log10(0.05 * v_c.min()), np.log10(min(2e4, 0.5 * VBAR_MAX) * v_c.min()), 40)
    )
    return s, m, loads, v


def setup_url(page: Path, m: Material, loads, v, **extra) -> str:
    return url(
        page,
        R_m=repr(m.R),
        e0_m=repr(m.e0),
        E_tilde_Pa=repr(m.E_tilde),
        kappa_m4_per_N_s=repr(m.kappa),
        Fn_N=",".join(map(repr, loads)),
        v_m_s=",".join(map(repr, (float(x) for x in v))),
        **extra,
    )


def table_columns(out: dict) -> dict[str, np.ndarray]:
    assert out["head"] == COLUMNS, out["head"]
    cells = np.array(out["rows"], dtype=object)
    for c in cells.ravel():  # full double precision: 17 significant digits
        assert len(re.sub(r"e.*$", "", c).lstrip("-").replace(".", "").lstrip("0")) == 17, c
    return {c: cells[:, k].astype(float) for k, c in enumerate(COLUMNS)}


def rel(a, b):
    return np.abs(a - b) / np.maximum(np.abs(b), np.finfo(float).tiny)


def test_every_number_is_the_librarys_at_seeded_setups(page, tab):
    worst = {c: 0.0 for c in COLUMNS}
    for seed in SEEDS:
        s, m, loads, v = case(seed)
        out = read(tab, setup_url(page, m, loads, v))
        assert out["message"] == "" and out["requests"] == [
            page.as_uri() + out["requests"][0][len(page.as_uri()) :]
        ]
        got = table_columns(out)
        want = predict_sliding(m, loads, v)
        assert len(got["v_m_s"]) == want.nrows, (s.describe(), len(got["v_m_s"]), want.nrows)
        for c in COLUMNS:
            r = rel(got[c], want[c])
            worst[c] = max(worst[c], float(r.max()))
            assert r.max() <= RTOL, (
                f"{c}: page against library {r.max():.2e} at v = {want['v_m_s'][r.argmax()]!r}, "
                f"Fn = {want['Fn_N'][r.argmax()]!r}; {s.describe()}; replay: "
                f"POROSLIDE_EXPLORER_SEEDS={seed}"
            )
        assert (want["regime"] == "Pe>1").any() and (want["regime"] == "Pe<=1").any()  # both regimes met
    print(
        f"explorer against the library, {len(SEEDS)} set-ups: largest relative differences "
        + ", ".join(f"{c} {w:.1e}" for c, w in worst.items())
    )


def test_numbers_agree_with_the_solver_within_its_bounds(page, tab):
    """At a few points the page against the solver path (method="solver"): within RTOL plus the stated
    bounds of both paths (the interpolant's ā, ζ ≤ 1e-10 and S ≤ 1e-7; the solver's per row)."""
    worst = {}
    for seed in SEEDS[:SOLVER_SETUPS]:
        s, m, loads, _ = case(seed)
        v_c = float(m.scales(loads[0]).v_c)
        v = np.array([0.5, 1.5, 7.0, 300.0, 2e4]) * v_c
        out = read(tab, setup_url(page, m, loads[:1], v))
        got = table_columns(out)
        interp = predict_sliding(m, loads[:1], v)
        solver = predict_sliding(m, loads[:1], v, method="solver")
        bound = {"Pe": "a_rel_error", "a_m": "a_rel_error", "b_m": None, "zeta": None, "Ft_N": "Ft_rel_error"}
        for c, b in bound.items():
            if b is None:  # b = a ζ: the sum of a's relative bound and ζ's absolute one over ζ
                tol = (
                    interp["a_rel_error"]
                    + solver["a_rel_error"]
                    + (interp["zeta_abs_error"] + solver["zeta_abs_error"]) / solver["zeta"]
                )
            else:
                tol = interp[b] + solver[b]
            r = rel(got[c], solver[c])
            worst[c] = max(worst.get(c, 0.0), float(r.max()))
            assert (r <= RTOL + tol).all(), (c, r, tol, s.describe())
    print(
        "explorer against the solver: largest relative differences "
        + ", ".join(f"{c} {w:.1e}" for c, w in worst.items())
    )


def test_nothing_is_fetched(page, tab):
    out = read(tab, page.as_uri())
    assert out["requests"] == [page.as_uri()], out["requests"]
    html = page.read_text()
    # no address the browser could fetch: no src, no stylesheet link, no url(), no fetch or XHR in the script
    assert not re.search(r"<(script|img|link|iframe)[^>]*\s(src|href)=", html, flags=re.I)
    assert not re.search(r"url\((?!#)|@import|fetch\(|XMLHttpRequest|import\(", html)  # url(#id): in-page
    assert "Content-Security-Policy" in html and "default-src 'none'" in html
    assert page.stat().st_size <= EXPLORER_MAX_BYTES
    assert out["message"] == "" and not out["results_hidden"] and len(out["rows"]) == 2 * 200


GOOD = dict(
    R_m="0.01", e0_m="5e-6", E_tilde_Pa="2e7", kappa_m4_per_N_s="2e-17", Fn_N="0.1", v_m_s="1e-6,1e-4"
)
BAD = [
    (dict(R_m="-1"), r"^R \(sphere radius, m\) must be a number > 0, got \"-1\"$"),
    (dict(e0_m="3 um"), r"^e0 \(film thickness, m\) must be a number > 0, got \"3 um\"$"),
    (
        dict(E_tilde_Pa="43"),
        r"^E_tilde = 43\.0 Pa is outside what a hydrogel film gives, \[1000, 1000000000\]: "
        r"is E_tilde in Pa",
    ),
    (dict(kappa_m4_per_N_s="5.5"), r"^kappa = 5\.50 m⁴/\(N s\) is outside what a hydrogel film gives"),
    (dict(Fn_N="0.1, abc"), r"^Fn \(loads, N\) must be a number > 0, got \"abc\"$"),
    (dict(Fn_N=""), r"^Fn \(loads, N\) needs at least one value > 0$"),
    (dict(Fn_N="1,2,3,4,5,6,7,8,9"), r"^Fn \(loads, N\): at most 8 loads, got 9$"),
    (
        dict(e0_m="1e-8"),
        r"^at Fn = 0\.1 N the equilibrium depth δ∞ = .* reaches the film thickness e0 = "
        r"1\.00e-8 m: the thin-film model does not apply",
    ),
    (dict(R_m="10"), r"^a0/R = .* at Fn = 0\.1 N is outside what a hydrogel film gives, \[0\.0001, 0\.1\]"),
    (dict(v_m_s="1e-6,0"), r"^v \(velocities, m/s\) must be a number > 0, got \"0\"$"),
    (
        dict(v_m_s="", v_min_m_s="1e-3", v_max_m_s="1e-5"),
        r"^v_max \(fastest velocity, m/s\) must exceed v_min",
    ),
    (
        dict(v_m_s="", v_min_m_s="1e-6", v_max_m_s="1e-3", n_v="1"),
        r"^n \(number of velocities\) must be a whole number in \[2, 5000\], got \"1\"$",
    ),
]


@pytest.mark.parametrize(
    "change,message", BAD, ids=[",".join(f"{k}={v}" for k, v in c.items()) for c, _ in BAD]
)
def test_bad_input_gets_its_message_and_no_numbers(page, tab, change, message):
    out = read(tab, url(page, **{**GOOD, **change}))
    assert re.search(message, out["message"]), out["message"]
    assert "\n" not in out["message"]
    assert out["results_hidden"] and out["rows"] == []


def test_the_range_checks_can_be_lifted_but_not_the_film_check(page, tab):
    out = read(tab, url(page, **{**GOOD, "kappa_m4_per_N_s": "5e-10", "any_range": "1"}))
    assert out["message"] == "" and len(out["rows"]) == 2
    out = read(tab, url(page, **{**GOOD, "e0_m": "1e-8", "any_range": "1"}))
    assert "thin-film model does not apply" in out["message"] and out["rows"] == []


def test_points_beyond_the_branch_are_left_out_and_said(page, tab):
    m = Material(R=0.01, e0=5e-6, E_tilde=2e7, kappa=2e-17)
    v_c = float(m.scales(0.1).v_c)
    out = read(tab, setup_url(page, m, [0.1], [2 * v_c, 2 * VBAR_MAX * v_c]))
    assert len(out["rows"]) == 1 and out["message"].startswith("1 of 2 points left out: v/v_c above 100000")


def test_the_csv_holds_the_tables_doubles(page, tab):
    s, m, loads, v = case(SEEDS[0])
    out = read(tab, setup_url(page, m, loads, v))
    href = tab.evaluate("document.getElementById('csv').href")
    text = urllib.parse.unquote(href.split(",", 1)[1])
    lines = text.strip().split("\n")
    head = lines[0].split(",")
    assert set(COLUMNS) <= set(head) and {"regime", "a_over_a0", "Ft_over_Fn", "vbar"} <= set(head)
    rows = [dict(zip(head, line.split(","), strict=True)) for line in lines[1:]]
    got = table_columns(out)
    for c in COLUMNS:  # the same doubles: 17 digits and the shortest repr read back equal
        assert np.array_equal(np.array([float(r[c]) for r in rows]), got[c]), c
    assert [r["regime"] for r in rows] == list(predict_sliding(m, loads, v)["regime"])


def test_a_recomputation_records_its_time(page, tab):
    """The page times each recomputation (its inputs read, numbers computed, plots, sketch and table
    drawn, layout done) in #recompute-ms; benchmarks/bench_explorer.py reads it over repeats."""
    read(tab, url(page, **{**GOOD, "v_m_s": "", "v_min_m_s": "1e-7", "v_max_m_s": "1e-2", "n_v": "500"}))
    tab.evaluate(
        "(() => { const e = document.getElementById('E_tilde_Pa'); e.value = '2.1e7';"
        " e.dispatchEvent(new Event('input', {bubbles: true})); })()"
    )
    out = json.loads(tab.evaluate(TABLE))
    assert len(out["rows"]) == 500 and float(out["ms"]) > 0
    assert tab.evaluate("document.getElementById('recompute-ms').dataset.points") == "500"
    assert float(out["rows"][0][COLUMNS.index("v_m_s")]) == pytest.approx(1e-7, rel=1e-15)


@pytest.mark.parametrize("width,height,mobile", [(1280, 900, False), (390, 844, True)])
def test_the_page_lays_out_at_desktop_and_phone_widths(page, tmp_path, width, height, mobile):
    with Tab(width, height, mobile) as t:
        t.goto(page.as_uri())
        assert t.errors == []
        shape = json.loads(
            t.evaluate("""JSON.stringify({
          scroll: document.documentElement.scrollWidth, inner: innerWidth,
          figures: [...document.querySelectorAll('.plots figure')].map(f => {
            const r = f.getBoundingClientRect(), s = f.querySelector('svg');
            return {left: r.left, right: r.right, width: r.width,
                    paths: s ? s.querySelectorAll('path').length : 0,
                    dashed: s ? s.querySelectorAll('path[stroke-dasharray]').length : 0};
          }),
          form: document.getElementById('inputs').getBoundingClientRect().width,
        })""")
        )
        shot = tmp_path / f"explorer_{width}px.png"
        t.screenshot(shot)
        print(f"screenshot: {shot}")
    assert shape["scroll"] <= shape["inner"], shape  # nothing wider than the screen
    assert len(shape["figures"]) == 6
    for f in shape["figures"]:
        assert (
            f["left"] >= 0 and f["right"] <= shape["inner"] + 0.5 and f["width"] >= min(300, 0.7 * width)
        ), f
        assert f["paths"] >= 2, f
    # the velocity plots mark the regimes: each has dashed (Pe ≤ 1) and solid (Pe > 1) lines per load
    for f in shape["figures"][1:5]:
        assert f["dashed"] >= 2 and f["paths"] - f["dashed"] >= 2, f
    assert shape["form"] >= (280 if width > 800 else 0.8 * width), shape


def test_the_pages_of_runs_open_with_their_setup(small_build, other_run):
    """Built by the workflow in both modes: synthetic (the material the data were drawn from) and
    real data (the fitted material), each within budget and loading without errors."""
    real_path, real_config = other_run
    cases = [
        (small_build.path, json.loads((small_build.path / "data_synthetic/truth.json").read_text())),
        (real_path, json.loads((real_path / "results/fit/material.json").read_text())),
    ]
    with Tab(1280, 900) as t:
        for folder, gel in cases:
            p = folder / "results/explorer/index.html"
            d = explorer_data(p)["defaults"]
            assert (d["E_tilde_Pa"], d["kappa_m4_per_N_s"]) == (gel["E_tilde_Pa"], gel["kappa_m4_per_N_s"])
            assert p.stat().st_size <= EXPLORER_MAX_BYTES
            assert t.goto(p.as_uri()) == [p.as_uri()] and t.errors == []
            out = json.loads(t.evaluate(TABLE))
            assert out["message"] == "" and len(out["rows"]) == len(d["Fn_N"]) * d["n_v"]
    assert real_config["synthetic"] is False


def test_a_shared_link_says_where_its_values_come_from_and_reset_restores_the_run(page, tab):
    read(tab, url(page, **GOOD))
    source = tab.evaluate("document.getElementById('source').textContent")
    assert source.startswith("The values below come from this page's address (R_m, e0_m, E_tilde_Pa,")
    share = tab.evaluate("document.getElementById('share').getAttribute('href')")
    assert urllib.parse.parse_qs(share[1:])["R_m"] == ["0.01"]  # the link recreates the set-up
    tab.evaluate("document.getElementById('reset').click()")
    d = explorer_data(page)["defaults"]
    assert tab.evaluate("document.getElementById('R_m').value") == repr(d["R_m"])
    assert tab.evaluate("document.getElementById('source').textContent") == explorer_data(page)["source"]
    rows = json.loads(tab.evaluate(TABLE))["rows"]
    assert len(rows) == len(d["Fn_N"]) * d["n_v"]


def test_the_creep_curve_is_the_librarys(page, tab):
    """a(t) = a0 √u(t/τ): the page's inverse of the creep law against `indentation.depth_fraction` (itself
    within 1e-14 of mpmath) over t/τ from 1e-12 to 300, through the series, Newton and saturated ranges."""
    from poroslide.indentation import depth_fraction

    read(tab, page.as_uri())
    s = np.concatenate([np.geomspace(1e-12, 300, 400), [0.0, 0.0493, 0.0494, 3.0, 3.01]])
    got = np.array(tab.evaluate(f"{json.dumps(s.tolist())}.map(depthFraction)"))
    want = depth_fraction(s)
    assert got[s == 0].tolist() == [0.0]
    r = rel(got[s > 0], want[s > 0])
    assert r.max() <= 1e-12, (r.max(), s[s > 0][r.argmax()])
    print(f"explorer's creep curve against the library: largest relative difference {r.max():.1e}")
