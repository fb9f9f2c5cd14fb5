"""The report's first screen (poroslide.pipeline.report.summary) on small tables of the report's schemas."""

import numpy as np
import pandas as pd
import pytest

from htmlcheck import problems, soup
from poroslide.pipeline.figures import datanote
from poroslide.pipeline.report import summary


@pytest.fixture
def tables():
    rec = []
    for load, z in ((50.0, 0.5), (600.0, -1.9), (np.nan, 1.2)):
        for q, truth in (("τ [s]", 10.0), ("Ẽ [Pa] (this load)", 43e6), ("κ [m⁴/N s] (this load)", 5.5e-18)):
            if np.isnan(load) and q.startswith("τ"):
                continue
            q = q.replace("this load", "joint") if np.isnan(load) else q
            se = 0.01 * truth
            rec.append(dict(load_mN=load, quantity=q, truth=truth, estimate=truth + z * se, se=se))
    rec = pd.DataFrame(rec)
    rec["rel_error"] = rec.estimate / rec.truth - 1
    rec["z"] = (rec.estimate - rec.truth) / rec.se
    cov = pd.DataFrame(dict(parameter=["E_tilde_Pa", "tau_s"], load=["joint", "50 mN"], n=[200, 200],
                            nominal_68=0.6827, coverage_68=[0.70, 0.66], coverage_68_se=[0.033, 0.033],
                            nominal_95=0.9545, coverage_95=[0.95, 0.96], coverage_95_se=[0.015, 0.015],
                            off_68=[False, False], off_95=[False, False]))
    claims = pd.DataFrame(dict(verdict=["reproduced", "differs", "misprint", "reproduced",
                                        "input recovered"]))
    ratios = pd.DataFrame(dict(vbar=[2.0, 2.0, 5.0], paper_err_abar=[1e-2, 1e-3, 1e-3],
                               speed_ratio=[3.0, 15.0, 40.0]))
    hard = pd.DataFrame(dict(case=list("abcd"), estimated_error=[1e-12, np.nan, 2e-10, np.nan],
                             success=[True, True, False, False],
                             outcome=["converged", "asymptotic", "error exceeds rtol",
                                      "ValueError: pe must be > 0"]))
    hard.loc[1, "estimated_error"] = 0.0
    return rec, cov, claims, ratios, hard


def test_summary_states_each_verdict(tables):
    text = summary.report_summary(*tables)
    assert "Ẽ = 43.52 ± 0.43 MPa (true 43.00, error +1.2 %, z = +1.2)" in text
    assert "|z| ≤ 1.9" in text
    # median of 70 and 66
    assert "calibrated — no observed coverage" in text and "70 %" not in text and "68 %" in text
    assert ("5 quantitative statements checked: 1 are inputs the fits recovered, 2 reproduced, 1 differ, "
            "each with its reason, 1 are misprints") in text
    assert "3.0–40 times faster" in text and "2 velocities" in text
    assert ("4 edge cases: 2 succeed with their estimated error, 1 return success = False with a reason, "
            "1 raise") in text
    assert "every one succeeds with an error estimate or fails with a reason" in text
    assert "$" not in text and "nan" not in text.lower()


def test_verdicts_change_with_the_data(tables):
    rec, cov, claims, ratios, hard = tables
    cov.loc[0, "off_95"] = True
    hard.loc[0, "estimated_error"] = np.nan
    text = summary.report_summary(rec, cov, claims, ratios.iloc[:0], hard)
    assert "**not calibrated everywhere** — 1 of 4 coverages" in text
    assert "1 return a value without an error estimate" in text
    assert "No run of the paper's procedure reached" in text


def test_overview_table_has_one_row_per_load_and_units(tables):
    html = summary.overview_table(tables[0]).to_html()
    doc = soup(html)
    heads = [th.get_text() for th in doc.select("thead th")]
    assert heads[:5] == ["load", "Ẽ true (MPa)", "Ẽ fitted (MPa)", "Ẽ error (%)", "z(Ẽ)"]
    assert "κ fitted (10⁻¹⁸ m⁴ N⁻¹ s⁻¹)" in heads and "τ fitted (s)" in heads
    rows = [[td.get_text() for td in tr.find_all("td")] for tr in doc.select("tbody tr")]
    assert [r[0] for r in rows] == ["50 mN", "600 mN", "joint"]
    assert rows[2][heads.index("τ fitted (s)")] == "—" and rows[1][heads.index("z(Ẽ)")] == "−1.9"
    assert problems(html) == []


def test_data_note_says_synthetic_with_the_truth(tmp_path, monkeypatch):
    import json

    monkeypatch.chdir(tmp_path)
    (tmp_path / "data_synthetic").mkdir()
    (tmp_path / "data_synthetic" / "truth.json").write_text(json.dumps(dict(
        seed=7, R_m=0.02, e0_m=3e-6, E_tilde_Pa=40e6, kappa_m4_per_N_s=5e-18, friction_radii="noise",
        loads=[{"load_mN": 50.0}, {"load_mN": 600.0}], noise={"indentation_a_um": 0.5,
                                                              "friction_Ft_rel": 0.03})))
    text = datanote.data_note(friction_csv="data_synthetic/friction.csv",
                              grid_csv="results/model/fields_pe30/grid.csv")
    assert "**synthetic**" in text and "seed 7" in text
    assert "R = 20.0 mm" in text and "loads 50, 600 mN" in text
    assert "model fields (dimensionless): ` results/model/fields_pe30/grid.csv `" in text
    assert "user's files" not in text


def test_data_note_names_the_users_files_and_cannot_inject_html(tmp_path):
    from nbconvert.filters.markdown_mistune import markdown2html_mistune

    name = str(tmp_path / "my `data` <img src=x onerror=alert(1)>.csv")
    text = datanote.data_note(friction_csv=name)
    assert "**the user's files**" in text and "synthetic" not in text
    html = markdown2html_mistune(text)
    assert "<img" not in html and "&lt;img" in html
