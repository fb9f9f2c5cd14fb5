"""The claims table: each computed value follows its inputs, each verdict follows its check."""

import numpy as np
import pandas as pd
import pytest

from poroslide import paper, synthetic
from poroslide.material import Material
from poroslide.pipeline.claims import claims_table
from poroslide.pipeline.report import friction_power_laws

VELOCITIES_MM_S = np.array([0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0])
EXPONENTS = (0.5, -0.3)  # of the hand-made friction data below and above their peak at VELOCITIES_MM_S[3]


def _friction(truth):
    v, vp = VELOCITIES_MM_S, VELOCITIES_MM_S[3]
    rows = []
    for r in truth["loads"]:
        ft = 0.4 * r["load_mN"] * np.where(v <= vp, (v / vp) ** EXPONENTS[0], (v / vp) ** EXPONENTS[1])
        rows += [dict(load_mN=r["load_mN"], v_mm_s=x, Ft_mN=f, a_um=r["a0_m"] * 1e6, b_um=r["a0_m"] * 1e6)
                 for x, f in zip(v, ft)]
    return pd.DataFrame(rows)


def _branch(pe_peak):
    pe = np.geomspace(1.0, 100.0, 41)
    return pd.DataFrame(dict(pe=pe, Ft_over_Fn=0.5 * np.exp(-np.log(pe / pe_peak) ** 2), success=True))


@pytest.fixture(scope="module")
def inputs():
    truth = synthetic.truth(Material(**paper.MATERIAL), np.asarray(paper.LOADS))
    per_load = pd.DataFrame([dict(load_mN=r["load_mN"], tau_s=r["tau_s"], a0_m=r["a0_m"]) for r in truth["loads"]])
    fit = dict(E_tilde_Pa=paper.E_TILDE * 1.01, E_tilde_se_Pa=0.05e6)
    return dict(truth=truth, per_load=per_load, material_fit=fit, friction=_friction(truth), branch=_branch(1.7))


@pytest.fixture(scope="module")
def table(inputs):
    return claims_table(**inputs).set_index("claim")


def _row(table, start):
    hits = [c for c in table.index if c.startswith(start)]
    assert len(hits) == 1, (start, hits)
    return table.loc[hits[0]]


def test_every_claim_has_a_verdict_and_a_check(table):
    assert table.index.is_unique and len(table) >= 20
    assert table.verdict.str.match(r"^(reproduced|partly reproduced|differs because|misprint: )").all()
    assert (table.check.str.len() > 0).all() and (table.paper_value.str.len() > 0).all()


def test_modulus_claim_follows_the_fit(inputs, table):
    row = _row(table, "oedometric modulus")
    assert row.verdict == "reproduced" and f"{paper.E_TILDE * 1.01 / 1e6:.2f}" in row.computed_value
    off = dict(inputs, material_fit=dict(E_tilde_Pa=paper.E_TILDE + 3 * paper.E_TILDE_SE, E_tilde_se_Pa=0.05e6))
    row = _row(claims_table(**off).set_index("claim"), "oedometric modulus")
    assert row.verdict.startswith("differs") and f"{(paper.E_TILDE + 3 * paper.E_TILDE_SE) / 1e6:.2f}" in row.computed_value


def test_tau_claim_quotes_the_truth_and_the_fits(inputs, table):
    row = _row(table, "poroelastic times")
    for r in inputs["truth"]["loads"]:
        assert f"{r['tau_s']:.3g}" in row.computed_value
    assert ", ".join(f"{t:.3g}" for t in paper.TAU) in row.paper_value


def test_peak_velocity_and_exponents_follow_the_friction_data(inputs, table):
    row = _row(table, "critical velocity")
    assert row.computed_value.endswith(", ".join([f"{VELOCITIES_MM_S[3]:.3g}"] * 3) + " mm/s")
    for start, k in zip(("exponent of Ft(v) below", "exponent of Ft(v) above"), EXPONENTS):
        assert float(_row(table, start).computed_value.split()[0]) == pytest.approx(k, abs=0.005)
    # tilt the data by v^0.1 (the peaks stay): both exponents rise by 0.1
    f = inputs["friction"].copy()
    f["Ft_mN"] *= (f.v_mm_s / f.v_mm_s.min()) ** 0.1
    tilted = claims_table(**dict(inputs, friction=f)).set_index("claim")
    for start, k in zip(("exponent of Ft(v) below", "exponent of Ft(v) above"), EXPONENTS):
        assert float(_row(tilted, start).computed_value.split()[0]) == pytest.approx(k + 0.1, abs=0.005)


def test_friction_peak_claim_follows_the_branch(inputs, table):
    def peak(b):
        return f"Pe = {b.pe[b.Ft_over_Fn.idxmax()]:.2f} "

    row = _row(table, "the friction peak is at Pe")
    assert row.computed_value.startswith(peak(inputs["branch"])) and row.verdict == "reproduced"
    far = _branch(40.0)
    row = _row(claims_table(**dict(inputs, branch=far)).set_index("claim"), "the friction peak is at Pe")
    assert row.computed_value.startswith(peak(far)) and row.verdict.startswith("differs")


def test_friction_peak_row_says_whether_pe_star_is_sqrt3(inputs, table):
    assert not [c for c in table.index if "Pe* = √3" in c]  # no benchmark row given: no claim
    peak = dict(pe=1.7320498, zeta=0.95039, FtFn=0.529625, pe_minus_sqrt3=-1.0e-6, pe_spread=1.3e-11, param=4)
    row = _row(claims_table(**dict(inputs, peak=peak)).set_index("claim"), "the friction peak of this project")
    assert row.verdict.startswith("differs because Pe* is not √3") and "-1e-06" in row.computed_value
    vague = _row(claims_table(**dict(inputs, peak=dict(peak, pe_spread=1e-6))).set_index("claim"),
                 "the friction peak of this project")
    assert "do not resolve" in vague.verdict
    single = _row(claims_table(**dict(inputs, peak=dict(peak, pe_spread=0.0, param=1))).set_index("claim"),
                  "the friction peak of this project")
    assert "do not resolve" in single.verdict


def test_incompressible_bound_row_follows_the_set_up(inputs, table):
    """The bound is computed for the run's R, e0, Ẽ (the bound a/a0 scales as Ẽ^(1/12))."""
    from poroslide import incompressible

    row = _row(table, "incompressible-layer a/a0")
    t = inputs["truth"]
    bound, _ = incompressible.bound_ratio(t["R_m"], t["e0_m"], t["E_tilde_Pa"], np.asarray(paper.LOADS))
    assert ", ".join(f"{b:.3g}" for b in bound) in row.computed_value and row.verdict.startswith("partly reproduced")
    stiff = dict(inputs, truth=dict(t, E_tilde_Pa=2 * t["E_tilde_Pa"]))
    row2 = _row(claims_table(**stiff).set_index("claim"), "incompressible-layer a/a0")
    assert ", ".join(f"{b * 2 ** (1 / 12):.3g}" for b in bound) in row2.computed_value


def test_friction_power_laws_recover_an_exact_power_law():
    v = np.geomspace(1e-3, 1.0, 7)
    ft = np.where(v <= v[3], 2.0 * v**0.25, 2.0 * v[3] ** 0.25 * (v / v[3]) ** -0.6)
    laws = friction_power_laws(pd.DataFrame(dict(load_mN=30.0, v_mm_s=v, Ft_mN=ft, a_um=1.0, b_um=1.0)))
    r = laws.iloc[0]
    assert r.peak_inside and r.v_peak_mm_s == v[3] and r.n_below == 4 and r.n_above == 4
    assert r.exponent_below == pytest.approx(0.25, abs=1e-12) and r.exponent_above == pytest.approx(-0.6, abs=1e-12)
    rising = friction_power_laws(pd.DataFrame(dict(load_mN=30.0, v_mm_s=v, Ft_mN=v**0.5, a_um=1.0, b_um=1.0)))
    assert not rising.peak_inside.iloc[0] and rising.n_above.iloc[0] == 1 and np.isnan(rising.exponent_above.iloc[0])
