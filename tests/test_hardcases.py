"""The report's hard-cases table: what each row claims follows from the inputs it was given."""

import numpy as np
import pytest

from poroslide import paper
from poroslide.fitting import XTOL, fit_load
from poroslide.indentation import contact_radius, depth_fraction, static_scales
from poroslide.pipeline.report import hardcases

COLUMNS = ["case", "value", "estimated_error", "success", "outcome"]
OTHER = dict(R=10e-3, e0=5e-6, E=15e6, kappa=1e-16)


def _by_case(rows):
    return {r["case"]: r for r in rows}


@pytest.mark.parametrize("material",
                         [dict(R=paper.R, e0=paper.E0, E=paper.E_TILDE, kappa=paper.KAPPA), OTHER],
                         ids=["paper", "other"])
def test_fit_rows_recover_the_material_they_were_given(material):
    rows = _by_case(hardcases._fit_rows(**material, Fn=0.08))
    exact = rows["fit, noise-free data"]
    assert exact["success"] and set(exact) == set(COLUMNS)
    tau_err, E_err = (float(x.split("=")[1]) for x in exact["value"].split(","))
    # noise-free data: the fit is exact to its condition times the data's rounding — the bound of
    # test_fitting.recovery_tol, from the same fit of the same curve (its rms and dof are not in
    # the row): |Δ ln θ| ≤ (se/σ̂) √n 2 MODEL_REL max a + XTOL ‖p‖; the value is printed to 3 digits
    sc = static_scales(material["R"], material["e0"], material["E"], material["kappa"], 0.08)
    t = np.geomspace(0.01 * float(sc.tau), 100 * float(sc.tau), 60)
    a = contact_radius(t, sc)
    f = fit_load(t, a, R=material["R"], e0=material["e0"], Fn=0.08)
    sigma = f.rms * np.sqrt(len(t) / f.dof)
    model_rel = 0.5e-14 + 4 * np.finfo(float).eps

    def tol(se_rel):
        stop = XTOL * np.hypot(np.log(f.a0), np.log(f.tau))
        return 1.005 * (se_rel / sigma * np.sqrt(len(t)) * 2 * model_rel * a.max() + stop)

    assert exact["estimated_error"] == f.tau_se / f.tau  # the same fit
    assert abs(tau_err) <= tol(f.tau_se / f.tau) and abs(E_err) <= tol(f.E_tilde_se / f.E_tilde)
    noisy = rows["fit, 10% noise on a"]
    assert noisy["success"] and 0 < noisy["estimated_error"] < 0.5
    # four points cannot fix three parameters with a residual: refused with the reader's message
    few = rows["fit, 4 points"]
    assert not few["success"] and few["outcome"].startswith("ValueError") and np.isnan(few["estimated_error"])


def test_creep_rows_are_checked_against_mpmath_and_agree():
    rows = hardcases._creep_rows()
    assert len(rows) == 7
    for r in rows:
        # the stated accuracy of depth_fraction (1e-14); beyond s ≈ 354 1 − u is subnormal, and
        # relative to it one spacing (5e-324) is the representation's own error
        d = float(r["value"].split("=")[2])
        assert r["success"] and r["estimated_error"] <= 1e-14 + (5e-324 / d if d > 0 else 0.0), r
        s = float(r["case"].split("=")[1])
        shown = r["value"].split(",")[0].split("=")[1].strip()
        u = float(depth_fraction(s))
        # u as shown to a reader: four significant digits, or near 1 as 1 − (1 − u) to two digits
        if shown.startswith("1 − "):
            assert float(shown[4:]) == pytest.approx(1 - u, rel=5e-2), shown
        else:
            assert float(shown) == pytest.approx(u, rel=5e-4), shown


def test_values_near_one_are_shown_by_their_distance_from_one():
    """Six digits of 1 − 2.5e-11 would print 1: the table shows the distance from 1 instead."""
    assert hardcases._shown(1 - 2.5e-11) == "1 − 2.5e-11"
    assert hardcases._shown(1 + 1e-5) == "1 + 1e-05"
    assert hardcases._shown(1.0) == "1" and hardcases._shown(0.45206103) == "0.4521"
    assert hardcases._shown(2e12) == "2e+12"


@pytest.mark.slow
def test_hard_cases_table_has_every_row_with_a_verdict():
    table = hardcases.hard_cases(R=OTHER["R"], e0=OTHER["e0"], E_tilde=OTHER["E"], kappa=OTHER["kappa"],
                                 Fn=0.08)
    assert list(table.columns) == COLUMNS
    assert table.case.is_unique
    others = [r["case"] for r in hardcases._fit_rows(OTHER["R"], OTHER["e0"], OTHER["E"], OTHER["kappa"],
                                                     0.08)
              + hardcases._creep_rows()]
    assert set(others) < set(table.case)  # the fit and creep cases, plus the contact solver's own
    assert len(table) > len(others)
    assert table.success.map(type).eq(bool).all()
    failed = table[~table.success]
    assert (failed.outcome.str.len() > 0).all()  # every failure says why
    pe0 = table.set_index("case").loc["Pe = 0"]
    assert not pe0.success and pe0.outcome.startswith("ValueError")
