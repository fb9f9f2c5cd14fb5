"""The report's hard-cases table: what each row claims follows from the inputs it was given."""

import numpy as np
import pytest

from poroslide import paper
from poroslide.indentation import depth_fraction
from poroslide.pipeline import hardcases

COLUMNS = ["case", "value", "estimated_error", "success", "outcome"]
OTHER = dict(R=10e-3, e0=5e-6, E=15e6, kappa=1e-16)


def _by_case(rows):
    return {r["case"]: r for r in rows}


@pytest.mark.parametrize("material", [dict(R=paper.R, e0=paper.E0, E=paper.E_TILDE, kappa=paper.KAPPA), OTHER],
                         ids=["paper", "other"])
def test_fit_rows_recover_the_material_they_were_given(material):
    rows = _by_case(hardcases._fit_rows(**material, Fn=0.08))
    exact = rows["fit, noise-free data"]
    assert exact["success"] and set(exact) == set(COLUMNS)
    tau_err, E_err = (float(x.split("=")[1]) for x in exact["value"].split(","))
    assert abs(tau_err) < 1e-8 and abs(E_err) < 1e-8  # noise-free data: the fit is exact
    noisy = rows["fit, 10% noise on a"]
    assert noisy["success"] and 0 < noisy["estimated_error"] < 0.5
    # four points cannot fix three parameters with a residual: refused with the reader's message
    few = rows["fit, 4 points"]
    assert not few["success"] and few["outcome"].startswith("ValueError") and np.isnan(few["estimated_error"])


def test_creep_rows_are_checked_against_mpmath_and_agree():
    rows = hardcases._creep_rows()
    assert len(rows) == 7
    for r in rows:
        assert r["success"] and r["estimated_error"] < 1e-13, r
        s = float(r["case"].split("=")[1])
        u = float(r["value"].split(",")[0].split("=")[1])
        assert u == pytest.approx(float(depth_fraction(s)), rel=1e-15)


@pytest.mark.slow
def test_hard_cases_table_has_every_row_with_a_verdict():
    table = hardcases.hard_cases(R=OTHER["R"], e0=OTHER["e0"], E_tilde=OTHER["E"], kappa=OTHER["kappa"], Fn=0.08)
    assert list(table.columns) == COLUMNS
    assert table.case.is_unique
    others = [r["case"] for r in hardcases._fit_rows(OTHER["R"], OTHER["e0"], OTHER["E"], OTHER["kappa"], 0.08)
              + hardcases._creep_rows()]
    assert set(others) < set(table.case)  # the fit and creep cases, plus the contact solver's own
    assert len(table) > len(others)
    assert table.success.map(type).eq(bool).all()
    failed = table[~table.success]
    assert (failed.outcome.str.len() > 0).all()  # every failure says why
    pe0 = table.set_index("case").loc["Pe = 0"]
    assert not pe0.success and pe0.outcome.startswith("ValueError")
