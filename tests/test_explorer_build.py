"""How the explorer page is built (`poroslide.pipeline.report.explorer`), without a browser: what it
embeds is the library's, nothing is left of the template, bad set-ups are refused before anything is
written, and the workflow's page opens with the run's set-up (tests/test_explorer.py runs the page
itself in headless Chromium)."""

import json
import math
import re

import pandas as pd
import pytest

from poroslide.api import Material
from poroslide.branch_interp import ERROR_BOUND, VBAR_MAX, branch
from poroslide.material import PLAUSIBLE
from poroslide.pipeline.report import explorer
from setups import EXPLORER_MAX_BYTES, explorer_data

GEL = Material(R=7e-3, e0=4e-6, E_tilde=9e6, kappa=4e-17)


def test_the_page_embeds_the_shipped_branch_and_ranges(tmp_path):
    page = explorer.write_page(tmp_path / "index.html", GEL, [0.01, 0.05], (1e-7, 1e-3), "a source line")
    d = explorer_data(page)
    b = branch()
    for name in ("coef_w", "coef_lna", "coef_lns"):  # JSON keeps every double exactly
        assert d["branch"][name] == getattr(b, name).tolist()
    assert d["branch"]["u_max"] == b.u_max and d["branch"]["vbar_max"] == VBAR_MAX
    assert d["branch"]["error_bound"] == ERROR_BOUND
    assert d["plausible"]["Ẽ"][:2] == list(PLAUSIBLE["Ẽ"][:2])
    assert d["defaults"] == {
        **GEL.to_dict(),
        "Fn_N": [0.01, 0.05],
        "v_min_m_s": 1e-7,
        "v_max_m_s": 1e-3,
        "n_v": explorer.N_VELOCITIES,
    }
    html = page.read_text()
    assert re.search(r"@[A-Z_]+@", html) is None  # every placeholder of the template filled
    assert page.stat().st_size <= EXPLORER_MAX_BYTES
    assert "a source line" in d["source"]


def test_a_source_text_cannot_close_the_data_script(tmp_path):
    text = 'R = 5 mm </script><script>alert("x")</script>'
    page = explorer.write_page(tmp_path / "index.html", GEL, [0.01], (1e-7, 1e-3), text)
    html = page.read_text()
    assert html.count("</script>") == 2  # the data's and the program's own
    assert explorer_data(page)["source"] == text


@pytest.mark.parametrize(
    "loads,v_range,message",
    [
        ([], (1e-7, 1e-3), r"^loads_N: the page takes 1 to 8 loads, got 0$"),
        ([0.01] * 9, (1e-7, 1e-3), r"^loads_N: the page takes 1 to 8 loads, got 9$"),
        ([0.01], (1e-3, 1e-7), r"^v_range_m_s must be 0 < slowest < fastest"),
        ([0.01], (0.0, 1e-3), r"^v_range_m_s must be 0 < slowest < fastest"),
        ([500.0], (1e-7, 1e-3), r"^at Fn = 500 N the equilibrium depth .* thin-film model does not apply"),
    ],
)
def test_bad_setups_are_refused_before_anything_is_written(tmp_path, loads, v_range, message):
    with pytest.raises(ValueError, match=message):
        explorer.write_page(tmp_path / "index.html", GEL, loads, v_range, "x")
    assert not list(tmp_path.iterdir())


FIT = {
    "R_m": 7e-3,
    "e0_m": 4e-6,
    "E_tilde_Pa": 9.1e6,
    "E_tilde_se_Pa": 2e4,
    "kappa_m4_per_N_s": 4.1e-17,
    "kappa_se_m4_per_N_s": 1e-19,
}
TRUTH = {"R_m": 7e-3, "e0_m": 4e-6, "E_tilde_Pa": 9e6, "kappa_m4_per_N_s": 4e-17}


def _friction(loads_mN, v_mm_s):
    return pd.DataFrame([(L, v) for L in loads_mN for v in v_mm_s], columns=["load_mN", "v_mm_s"])


def test_the_runs_page_opens_with_its_setup():
    f = _friction([30, 10, 90], [0.002, 0.5, 0.01])
    synthetic = explorer.run_setup(f, FIT, TRUTH)
    assert synthetic["material"] == Material(R=7e-3, e0=4e-6, E_tilde=9e6, kappa=4e-17)  # the truth
    assert synthetic["loads_N"] == [0.01, 0.03, 0.09]
    v_c = synthetic["material"].scales([0.01, 0.03, 0.09]).v_c  # from v_c/10 of the heaviest load
    lo, hi = synthetic["v_range_m_s"]  # whole decades around the data's and 0.1-100 v_c
    assert lo <= min(2e-6, 0.1 * v_c.min()) and hi >= max(5e-4, 100 * v_c.max())
    assert math.log10(lo).is_integer() and math.log10(hi).is_integer() and hi / lo <= 1e4
    assert "drawn from" in synthetic["source"] and "9 MPa" in synthetic["source"]
    real = explorer.run_setup(f, FIT, None)
    assert real["material"] == Material(R=7e-3, e0=4e-6, E_tilde=9.1e6, kappa=4.1e-17)  # the fit
    assert "fitted to your indentation data" in real["source"] and "± 0.02 MPa" in real["source"]
    json.dumps(real["source"])


def test_many_loads_show_eight_from_lightest_to_heaviest_and_the_range_covers_data_and_branch():
    f = _friction(list(range(10, 130, 10)), [1e-6, 50.0])  # 1 nm/s to 5 cm/s
    s = explorer.run_setup(f, FIT, None)
    assert len(s["loads_N"]) == 8 and s["loads_N"][0] == 0.01 and s["loads_N"][-1] == pytest.approx(0.12)
    assert "8 of its 12 loads" in s["source"]
    v_c = s["material"].scales(s["loads_N"]).v_c
    # the data's slowest velocity; the fastest capped within the branch (v/v_c <= 5e4 at every load)
    lo, hi = s["v_range_m_s"]
    assert lo == 1e-9 and hi == 0.1 <= 5e4 * v_c.min()  # the decade above 5 cm/s, within the branch
    capped = explorer.run_setup(_friction([10, 20], [1e-6, 5e3]), FIT, None)  # 5 m/s: beyond v/v_c = 5e4
    cap = 5e4 * capped["material"].scales([0.01, 0.02]).v_c.min()
    assert 0.99 * cap <= capped["v_range_m_s"][1] <= cap
