"""The claims table: every claim is registered once, with an id and a section; every verdict is a term of
the vocabulary; each computed value follows its inputs and each verdict follows its check (perturbed
inputs change it); a set-up with other loads builds the table."""

import re

import numpy as np
import pandas as pd
import pytest

from poroslide import paper, synthetic
from poroslide.contact import contact_at_velocity
from poroslide.friction import friction_ratio
from poroslide.material import Material
from poroslide.pipeline import claims as claims_mod
from poroslide.pipeline.claims import REGISTRY, VERDICTS, Claim, Result, Run, claims_table
from poroslide.pipeline.derived.analysis import peclet_table
from poroslide.pipeline.derived.regimes import friction_guides
from poroslide.pipeline.derived.report_tables import friction_power_laws, peclet_power_law
from poroslide.pipeline.derived.sliding import paper_table
from poroslide.pipeline.report.summary import claims_counts

VELOCITIES_MM_S = np.array([0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0])
EXPONENTS = (0.5, -0.3)  # of the hand-made friction data below and above their peak at VELOCITIES_MM_S[3]
#: Another set-up than the paper's: three other loads, another sphere, film and gel.
OTHER_LOADS_MN = (30.0, 100.0, 400.0)
OTHER_MATERIAL = dict(R=10.0e-3, e0=5.0e-6, E_tilde=15.0e6, kappa=1.0e-16)


def _friction(truth, exponents=EXPONENTS, scale=0.4):
    """Ft = scale Fn (v/v_peak)^k, the exponents below and above the peak; a = b = a0 (the disk)."""
    v, vp = VELOCITIES_MM_S, VELOCITIES_MM_S[3]
    rows = []
    for r in truth["loads"]:
        ft = scale * r["load_mN"] * np.where(v <= vp, (v / vp) ** exponents[0], (v / vp) ** exponents[1])
        rows += [dict(load_mN=r["load_mN"], v_mm_s=x, Ft_mN=f, a_um=r["a0_m"] * 1e6, b_um=r["a0_m"] * 1e6)
                 for x, f in zip(v, ft, strict=True)]
    return pd.DataFrame(rows)


def _collapsing_friction(truth):
    """Ft/Fn = f(Pe) with Pe = τv/a0 at every load (f: 0.3√Pe up to Pe = 2, then falling as Pe^−0.3):
    the data collapse in Pe, not in v."""
    f = _friction(truth)
    tau = {r["load_mN"]: (r["tau_s"], r["a0_m"]) for r in truth["loads"]}
    pe = np.array([tau[L][0] * v * 1e-3 / tau[L][1] for L, v in zip(f.load_mN, f.v_mm_s, strict=True)])
    ratio = np.where(pe <= 2, 0.3 * np.sqrt(pe), 0.3 * np.sqrt(2) * (pe / 2) ** -0.3)
    return f.assign(Ft_mN=ratio * f.load_mN)


def _inputs(material: Material, loads_N, branch, sliding_paper):
    """The products of a run on this set-up, as the rules would write them (the Péclet table is made from
    the friction data and the fits in `_run`, as rule compute_peclet does)."""
    truth = dict(synthetic.truth(material, np.asarray(loads_N)),
                 noise={"friction_Ft_rel": 0.03, "indentation_a_um": 0.5})
    per_load = pd.DataFrame([dict(load_mN=r["load_mN"], tau_s=r["tau_s"] * 1.001, tau_se_s=0.01 * r["tau_s"],
                                  a0_m=r["a0_m"], rms_a_m=0.5e-6) for r in truth["loads"]])
    kappa_se = 0.02e-18 * material.kappa / paper.KAPPA
    fit = dict(E_tilde_Pa=material.E_tilde * 1.001, E_tilde_se_Pa=0.05e6,
               kappa_m4_per_N_s=material.kappa * 0.999, kappa_se_m4_per_N_s=kappa_se)
    return dict(truth=truth, per_load=per_load, material_fit=fit, friction=_friction(truth), branch=branch,
                sliding_paper=sliding_paper)


def _run(inputs, **changes) -> Run:
    """The run of these products; the Péclet table from its friction data and fits unless one is given."""
    d = dict(inputs, **changes)
    d.setdefault("peclet", peclet_table(d["friction"], d["per_load"]))
    # the power laws as the rule figure_tables writes them, with the data's stated noise as SE floor
    noise = d["truth"].get("noise", {}).get("friction_Ft_rel", 0.0)
    d.setdefault("guides", friction_guides(d["peclet"], noise=noise))
    d.setdefault("pe_law", peclet_power_law(d["peclet"], noise=noise))
    return Run(**d)


@pytest.fixture(scope="module")
def branch():
    """The model's branch on a coarse grid of v/v_c (the workflow's branch.csv has the same columns)."""
    rows = []
    for vb in np.geomspace(0.05, 300, 31):
        c = contact_at_velocity(vb)
        rows.append(dict(pe=c.pe, vbar=c.vbar, abar=c.abar, zeta=c.zeta, lift=c.lift, J=c.J,
                         Ft_over_Fn=friction_ratio(c), success=c.success))
    return pd.DataFrame(rows)


@pytest.fixture(scope="module")
def inputs(branch):
    return _inputs(Material(**paper.MATERIAL), paper.LOADS, branch, paper_table())


@pytest.fixture(scope="module")
def table(inputs):
    return claims_table(_run(inputs)).set_index("id")


def _check(inputs, claim_id, **changes):
    """The claim's check itself on the changed run, past its `needs` (a check of its logic on another gel)."""
    from poroslide.pipeline.claims.verdicts import checked

    return checked(REGISTRY[claim_id].check(_run(inputs, **changes)), claim_id)


def _again(inputs, claim_id, **changes):
    """The row of one claim on changed products."""
    return claims_table(_run(inputs, **changes)).set_index("id").loc[claim_id]


def test_every_claim_has_a_unique_id_and_a_section():
    ids = [c.id for c in claims_mod.claims()]
    assert len(ids) == len(set(ids)) == len(REGISTRY) >= 45
    for c in REGISTRY.values():
        assert re.fullmatch(r"[a-z]+\.[a-z0-9_]+", c.id), c.id
        assert c.section.strip() and c.statement.strip(), c.id
        assert isinstance(c.paper_value, str) and c.paper_value.strip(), c.id
    statements = [c.statement for c in REGISTRY.values()]
    assert len(statements) == len(set(statements))
    with pytest.raises(ValueError, match="registered twice"):
        claims_mod.claim(ids[0], "x", "y", "z")(lambda run: None)
    with pytest.raises(ValueError, match="needs a section"):
        claims_mod.claim("test.no_section", "", "y", "z")(lambda run: None)
    assert "test.no_section" not in REGISTRY


def test_the_table_has_one_row_per_claim_in_the_registrys_order(inputs, table):
    assert list(table.columns) == claims_mod.COLUMNS[1:]
    assert list(table.index) == [c.id for c in claims_mod.claims()]
    # no benchmark peak given: its claim is not checkable, and says what it needs
    row = table.loc["discussion.extension_peak_at_sqrt3"]
    assert row.verdict == claims_mod.NOT_CHECKABLE and "benchmarks.run: true" in row.why
    peak = dict(pe=1.7320498, zeta=0.95, FtFn=0.53, pe_minus_sqrt3=-1e-6, pe_spread=1e-9, param=2)
    with_peak = claims_table(_run(inputs, peak=peak)).set_index("id")
    assert list(with_peak.index) == [c.id for c in claims_mod.claims()]
    assert with_peak.loc["discussion.extension_peak_at_sqrt3"].verdict == claims_mod.EXTENSION


def test_other_loads_and_set_up_build_the_table(branch):
    """Three loads that are not the paper's, another R, e0, Ẽ, κ: every claim gives a row; the claims that
    compare a number of the paper's own experiment are not checkable (with the run's set-up named), the
    others are decided on the run's loads."""
    inputs = _inputs(Material(**OTHER_MATERIAL), np.asarray(OTHER_LOADS_MN) * 1e-3, branch, paper_table())
    t = claims_table(_run(inputs)).set_index("id")
    assert len(t) == len(REGISTRY) and set(t.verdict) <= set(VERDICTS)
    own = [c.id for c in claims_mod.claims() if {"paper_setup", "paper_material"} & set(c.needs)]
    assert len(own) >= 5
    for claim_id in own:
        assert t.loc[claim_id].verdict == claims_mod.NOT_CHECKABLE, claim_id
        assert "30, 100, 400 mN" in t.loc[claim_id].why and t.loc[claim_id].computed_value == "—", claim_id
    decided = t[t.verdict != claims_mod.NOT_CHECKABLE]
    assert len(decided) >= len(REGISTRY) - len(own) - 2
    assert "30, 100, 400 mN" in t.loc["discussion.incompressible_lower_bound"].computed_value
    assert "at 30, 100, 400 mN" in t.loc["appendix.tau_per_load"].computed_value
    assert t.loc["friction.critical_velocity"].claim.endswith("for 50, 200, 600 mN")
    assert t.loc["model.static_scale_forms"].computed_value.endswith("at 30, 100, 400 mN")
    assert t.loc["model.static_scale_forms"].verdict == "reproduced"
    assert t.loc["appendix.modulus"].verdict == t.loc["appendix.kappa"].verdict == "input recovered"
    assert t.loc["appendix.tau_per_load"].verdict == "input recovered"
    # the claims on the paper's own numbers do not depend on the run
    default = claims_table(_run(_inputs(Material(**paper.MATERIAL), paper.LOADS, branch, paper_table())))
    for claim_id in ("appendix.tau_scaling", "appendix.kappa_from_paper_tau",
                     "appendix.kappa_from_friction_peaks"):
        assert (t.loc[claim_id] == default.set_index("id").loc[claim_id]).all()


@pytest.mark.slow
def test_a_workflow_run_with_other_loads_writes_the_claims_table(small_build, small_config):
    """The workflow on another set-up (three other loads, another sphere, film and gel: conftest's
    small build) writes results/report/claims.csv from the run's own products."""
    t = pd.read_csv(small_build.path / "results/report/claims.csv").set_index("id")
    loads = ", ".join(f"{L:g}" for L in small_config["loads_mN"]) + " mN"
    assert not set(small_config["loads_mN"]) & {round(L * 1e3) for L in paper.LOADS}
    assert list(t.index) == [c.id for c in claims_mod.claims()]
    assert set(t.verdict) <= set(VERDICTS)
    assert t.loc["friction.critical_velocity"].verdict == claims_mod.NOT_CHECKABLE
    assert loads in t.loc["discussion.incompressible_lower_bound"].computed_value
    assert t.loc["appendix.tau_per_load"].verdict == "input recovered"
    assert t.loc["friction.critical_velocity"].claim.endswith("for 50, 200, 600 mN")


def test_every_verdict_is_a_term_of_the_vocabulary(table):
    assert table.index.is_unique and table.claim.is_unique and len(table) >= 45
    assert set(table.verdict) <= set(VERDICTS)
    # each term is used on full data; only the claim that needs the (absent) benchmark is not checkable
    assert set(table.verdict) == set(VERDICTS)
    not_checkable = list(table.index[table.verdict == claims_mod.NOT_CHECKABLE])
    assert not_checkable == ["discussion.extension_peak_at_sqrt3"]
    for col in ("section", "paper_value", "computed_value", "why", "check"):
        assert (table[col].str.len() > 0).all(), col
    assert all(len(d) > 40 for d in VERDICTS.values())
    assert not table.computed_value.str.contains("nan").any()


def test_sparse_data_give_no_verdict_where_a_number_is_undefined(inputs):
    """Two velocities per load below the peak: the rising exponent (a shared slope and one intercept
    per load) is undefined, so its row is not checkable instead of a verdict drawn from a NaN."""
    f = inputs["friction"]
    sparse = f[f.v_mm_s.isin(VELOCITIES_MM_S[[0, 3, 5, 6]])].reset_index(drop=True)
    t = claims_table(_run(inputs, friction=sparse))
    undefined = t.computed_value.str.contains(r"\bnan\b", case=False)
    assert undefined.any()  # the case this test is about occurs
    assert (t.verdict[undefined & (t.verdict != "misprint")] == claims_mod.NOT_CHECKABLE).all()
    assert t.set_index("id").loc["friction.exponent_below_vc"].verdict == claims_mod.NOT_CHECKABLE
    assert "cannot be checked on this run's data" in claims_counts(t)


def test_a_verdict_outside_the_vocabulary_is_refused():
    bad = Claim("test.bad_verdict", "x", "claim", "1",
                lambda run: Result("1", "reproduced, roughly", "why", "check"))
    with pytest.raises(ValueError, match="'reproduced, roughly' of the claim 'test.bad_verdict' is not one"):
        bad.row(None)


def test_summary_counts_every_verdict(table):
    text = claims_counts(table.reset_index())
    assert text.startswith(f"{len(table)} quantitative statements checked: ")
    counts = table.verdict.value_counts()
    assert f"{counts['input recovered']} are inputs the fits recovered" in text
    assert f"{counts[claims_mod.EXTENSION]} depend on this project's extension" in text
    with pytest.raises(ValueError, match="row 1 has the verdict 'differs because x'"):
        claims_counts(pd.DataFrame(dict(verdict=["reproduced", "differs because x"])))


def test_modulus_and_kappa_are_inputs_recovered_until_the_fit_misses(inputs, table):
    row = table.loc["appendix.modulus"]
    assert row.verdict == "input recovered" and f"{paper.E_TILDE * 1.001 / 1e6:.2f}" in row.computed_value
    off = dict(inputs["material_fit"], E_tilde_Pa=paper.E_TILDE + 5 * 0.05e6)
    assert _again(inputs, "appendix.modulus", material_fit=off).verdict == "differs"
    assert table.loc["appendix.kappa"].verdict == "input recovered"
    off = dict(inputs["material_fit"], kappa_m4_per_N_s=paper.KAPPA * 1.1)
    assert _again(inputs, "appendix.kappa", material_fit=off).verdict == "differs"


def test_tau_rows_quote_the_truth_and_the_fits(inputs, table):
    row = table.loc["appendix.tau_per_load"]
    for r in inputs["truth"]["loads"]:
        assert f"{r['tau_s']:.3g}" in row.computed_value
    assert row.verdict == "input recovered" and ", ".join(f"{t:.3g}" for t in paper.TAU) in row.paper_value
    bad = inputs["per_load"].assign(tau_s=lambda d: d.tau_s * 1.2)
    assert _again(inputs, "appendix.tau_per_load", per_load=bad).verdict == "differs"
    assert table.loc["appendix.tau_scaling"].verdict == "differs"


def test_exponents_follow_the_friction_data(inputs, table):
    row = table.loc["friction.exponent_below_vc"]
    assert float(row.computed_value.split()[0]) == pytest.approx(EXPONENTS[0], abs=0.005)
    assert row.verdict == "differs"
    assert float(table.loc["friction.exponent_above_vc"].computed_value.split()[0].replace("−", "-")) == \
        pytest.approx(EXPONENTS[1], abs=0.005)
    # the paper's own rising exponent in the data: the verdict turns
    flat = _friction(inputs["truth"], exponents=(paper.FT_EXPONENT_LOW, EXPONENTS[1]))
    row = _again(inputs, "friction.exponent_below_vc", friction=flat)
    assert float(row.computed_value.split()[0]) == pytest.approx(paper.FT_EXPONENT_LOW, abs=0.005)
    assert row.verdict == "reproduced"


def test_friction_variation_and_stress_ratio_follow_the_data(inputs, table):
    row = table.loc["friction.variation_over_velocities"]
    assert row.verdict == claims_mod.EXTENSION and "vary only" in row.why
    steep = _friction(inputs["truth"], exponents=(1.0, -1.0))
    assert "vary by more than 10×" in _again(inputs, "friction.variation_over_velocities", friction=steep).why
    assert table.loc["discussion.stress_ratio"].verdict == "differs"  # Fn/Ft = 2.5 at the peak
    low_friction = _friction(inputs["truth"], scale=0.02)
    assert _again(inputs, "discussion.stress_ratio", friction=low_friction).verdict == "reproduced"


def test_contact_frequency_uses_a0(inputs, table):
    row = table.loc["friction.contact_frequency"]
    f = 1e-3 / min(r["a0_m"] for r in inputs["truth"]["loads"])
    assert row.verdict == "reproduced" and f"max v/a0 = {f:.2f} Hz" in row.computed_value
    fast = inputs["friction"].assign(v_mm_s=lambda d: 2 * d.v_mm_s)
    assert _again(inputs, "friction.contact_frequency", friction=fast).verdict == "differs"


def test_zeta_rise_and_water_content_follow_the_data(inputs, table):
    assert table.loc["shape.zeta_minimum_then_rise"].verdict == "differs"
    dip = inputs["friction"].copy()
    dip.loc[dip.v_mm_s == VELOCITIES_MM_S[-2], "b_um"] *= 0.8  # ζ falls to 0.8, then back to 1
    assert _again(inputs, "shape.zeta_minimum_then_rise", friction=dip).verdict == "reproduced"
    assert table.loc["experimental.water_content"].verdict == "reproduced"
    big = inputs["friction"].assign(a_um=lambda d: 1.5 * d.a_um)  # δ ×2.25: the film would dry out
    assert _again(inputs, "experimental.water_content", friction=big).verdict == "differs"


def test_collapse_and_low_load_discrepancy_follow_the_data(inputs, table):
    assert table.loc["shape.master_curves"].verdict == "differs"  # the hand-made data collapse in v
    good = _collapsing_friction(inputs["truth"])
    assert _again(inputs, "shape.master_curves", friction=good).verdict == "reproduced"
    assert _again(inputs, "discussion.lowest_load_discrepancy", friction=good).verdict == "differs"
    lifted = good.assign(Ft_mN=lambda d: np.where(d.load_mN == d.load_mN.min(), 1.3, 1.0) * d.Ft_mN)
    assert _again(inputs, "discussion.lowest_load_discrepancy", friction=lifted).verdict == "reproduced"


def test_the_two_exponents_of_the_paper_are_inconsistent_unless_equal(inputs, table, monkeypatch):
    row = table.loc["discussion.exponents_consistent"]
    assert row.verdict == "differs" and "d log Pe/d log v at Pe < 1 = 1.0000" in row.computed_value
    monkeypatch.setattr(paper, "FT_EXPONENT_LOW", paper.FRICTION_PE_EXPONENT)
    assert _again(inputs, "discussion.exponents_consistent").verdict == "reproduced"


def test_cavitation_verdict_follows_where_the_suction_peaks(inputs, table):
    row = table.loc["friction.cavitation_onset"]
    assert row.verdict == "differs" and "strongest suction" in row.computed_value
    leaky = dict(inputs["truth"], kappa_m4_per_N_s=100 * inputs["truth"]["kappa_m4_per_N_s"])  # v_c × 100
    # another gel
    assert _again(inputs, "friction.cavitation_onset", truth=leaky).verdict == claims_mod.NOT_CHECKABLE
    assert _check(inputs, "friction.cavitation_onset", truth=leaky).verdict == "reproduced"


def test_friction_peak_rows_depend_on_the_extension(inputs, table):
    row = table.loc["discussion.friction_peak_near_pe1"]
    b = inputs["branch"]
    assert row.verdict == claims_mod.EXTENSION
    assert row.computed_value.startswith(f"Pe = {b.pe[b.Ft_over_Fn.idxmax()]:.2f} ")
    assert "close to 1" in row.why
    far = b.assign(Ft_over_Fn=0.5 * np.exp(-np.log(b.pe / 40.0) ** 2))
    assert "far from 1" in _again(inputs, "discussion.friction_peak_near_pe1", branch=far).why
    assert table.loc["discussion.extension_peak_at_sqrt3"].verdict == claims_mod.NOT_CHECKABLE  # no benchmark
    peak = dict(pe=1.7320498, zeta=0.95039, FtFn=0.529625, pe_minus_sqrt3=-1.0e-6, pe_spread=1.3e-11, param=4)
    row = _again(inputs, "discussion.extension_peak_at_sqrt3", peak=peak)
    assert row.verdict == claims_mod.EXTENSION and row.why.startswith("Pe* is not √3")
    assert "−1e-06" in row.computed_value
    assert "do not resolve" in _again(inputs, "discussion.extension_peak_at_sqrt3",
                                      peak=dict(peak, pe_spread=1e-6)).why
    assert "do not resolve" in _again(inputs, "discussion.extension_peak_at_sqrt3",
                                      peak=dict(peak, pe_spread=0.0, param=1)).why


def test_closure_row_reads_the_alpha_that_the_branch_needs(table):
    row = table.loc["discussion.closure_alpha_shape"]
    assert row.verdict == claims_mod.EXTENSION and "not monotone" in row.why and "not at ζ = 1" in row.why


def test_incompressible_bound_rows_follow_the_set_up(inputs, table):
    """The bound is computed for the run's R, e0, Ẽ (the bound a/a0 scales as Ẽ^(1/12))."""
    from poroslide import incompressible

    row = table.loc["discussion.incompressible_bound"]
    t = inputs["truth"]
    bound, _ = incompressible.bound_ratio(t["R_m"], t["e0_m"], t["E_tilde_Pa"], np.asarray(paper.LOADS))
    assert ", ".join(f"{b:.3g}" for b in bound) in row.computed_value and row.verdict == "partly reproduced"
    stiff = dict(t, E_tilde_Pa=2 * t["E_tilde_Pa"])
    assert _again(inputs, "discussion.incompressible_bound", truth=stiff).verdict == claims_mod.NOT_CHECKABLE
    row2 = _check(inputs, "discussion.incompressible_bound", truth=stiff)
    assert ", ".join(f"{b * 2 ** (1 / 12):.3g}" for b in bound) in row2.computed
    # the model's 1 mm/s contacts
    assert table.loc["discussion.incompressible_lower_bound"].verdict == "differs"
    # with the finite-layer bound of rule figure_tables (here: values within the paper's last digit of its
    # own)
    finite = pd.DataFrame(dict(load_mN=1e3 * np.asarray(paper.LOADS),
                               a_over_a0_finite=np.asarray(paper.A_OVER_A0_INCOMPRESSIBLE) + 0.003))
    row3 = _again(inputs, "discussion.incompressible_bound", bounds=finite)
    assert row3.verdict == "reproduced" and row3.computed_value.startswith("finite bonded layer")
    assert ", ".join(f"{b:.3g}" for b in bound) in row3.computed_value  # the thin-layer limit beside it


def test_misprints_are_found_by_computation(table):
    misprints = table[table.verdict == "misprint"]
    assert len(misprints) == 5
    assert "4 × the printed form" in table.loc["model.pressure_prefactor"].computed_value
    assert "J m⁻², not J m⁻¹" in table.loc["discussion.g_poro"].why


def test_friction_power_laws_recover_an_exact_power_law():
    v = np.geomspace(1e-3, 1.0, 7)
    ft = np.where(v <= v[3], 2.0 * v**0.25, 2.0 * v[3] ** 0.25 * (v / v[3]) ** -0.6)
    laws = friction_power_laws(pd.DataFrame(dict(load_mN=30.0, v_mm_s=v, Ft_mN=ft, a_um=1.0, b_um=1.0)))
    r = laws.iloc[0]
    assert r.peak_inside and r.v_peak_mm_s == v[3] and r.n_below == 4 and r.n_above == 4
    assert r.exponent_below == pytest.approx(0.25, abs=1e-12)
    assert r.exponent_above == pytest.approx(-0.6, abs=1e-12)
    rising = friction_power_laws(pd.DataFrame(dict(load_mN=30.0, v_mm_s=v, Ft_mN=v**0.5, a_um=1.0, b_um=1.0)))
    assert not rising.peak_inside.iloc[0] and rising.n_above.iloc[0] == 1
    assert np.isnan(rising.exponent_above.iloc[0])


def test_friction_peak_reads_the_benchmarks_peak_row():
    from poroslide.pipeline.derived.report_tables import friction_peak

    bench = pd.DataFrame(dict(table=["unit", "peak",
                                     "peak"], pe=[2.0, 1.7, 1.73205], pe_minus_sqrt3=[np.nan, -0.03, -1e-6]))
    assert friction_peak(bench)["pe"] == 1.73205 and friction_peak(bench[bench.table == "unit"]) is None
