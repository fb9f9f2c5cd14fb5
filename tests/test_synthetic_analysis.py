"""Synthetic datasets and the analysis steps the workflow calls."""

import numpy as np
import pandas as pd
import pytest

import poroslide
from poroslide import paper, synthetic
from poroslide.contact import guide
from poroslide.contact.branch import SLOPE_SAFETY
from poroslide.fitting import XTOL
from poroslide.friction import friction_ratio, friction_ratio_error
from poroslide.material import Material
from poroslide.pipeline.derived import analysis
from poroslide.pipeline.workflow import io

MAT = Material(paper.R, paper.E0, paper.E_TILDE, paper.KAPPA)
LOADS = np.array([0.05, 0.2, 0.6])
TIMES = np.geomspace(0.1, 3000, 40)
V = np.array([1e-6, 1e-5, 1e-4, 1e-3])
EPS = np.finfo(float).eps
#: Relative accuracy of the indentation model as data and as fitted model (see test_fitting):
#: depth_fraction's 1e-14 halved by the square root, the products, and the data's µm round trip.
MODEL_REL = 0.5e-14 + 6 * EPS


def recovery_tol(se_rel, rms, n, dof, a_max, p_norm):
    """test_fitting.recovery_tol from a table's columns: |Δ ln θ| ≤ (se/σ̂) √n 2 MODEL_REL max a
    + XTOL ‖p‖, σ̂ = rms √(n/dof) (the fit's covariance is σ̂²(JᵀJ)⁻¹, so se/σ̂ = ‖G_i‖)."""
    sigma = rms * np.sqrt(n / dof)
    return se_rel / sigma * np.sqrt(n) * 2 * MODEL_REL * a_max + XTOL * p_norm


def friction(seed=1, noise=0.0, radii="noise"):
    return pd.DataFrame(synthetic.friction_dataset(MAT, LOADS, V, noise_Ft_rel=noise, noise_ab_m=noise * 1e-5,
                                                   seed=seed, radii=radii))


def indentation(**kw):
    return pd.DataFrame(synthetic.indentation_dataset(MAT, LOADS, TIMES, **kw))


def test_same_seed_same_bytes(tmp_path):
    for k in range(2):
        io.write_csv(indentation(noise_a_m=5e-7, seed=11), tmp_path / f"i{k}.csv")
        io.write_csv(friction(seed=11, noise=0.03), tmp_path / f"f{k}.csv")
    assert (tmp_path / "i0.csv").read_bytes() == (tmp_path / "i1.csv").read_bytes()
    assert (tmp_path / "f0.csv").read_bytes() == (tmp_path / "f1.csv").read_bytes()
    other = indentation(noise_a_m=5e-7, seed=12)
    assert not np.array_equal(other["a_um"], pd.read_csv(tmp_path / "i0.csv")["a_um"])


def test_streams_are_independent():
    """Changing the friction noise leaves the indentation draws unchanged (separate streams)."""
    a = indentation(noise_a_m=5e-7, seed=3)
    friction(seed=3, noise=0.5)
    b = indentation(noise_a_m=5e-7, seed=3)
    pd.testing.assert_frame_equal(a, b)


def test_noise_free_friction_follows_the_model():
    df = friction(noise=0.0)
    """The datum and a solve here are both within their bounds of the exact point at that v̄ (the
    same v̄ up to the unit round trip of v, whose ulp moves the point by far less), plus the
    conversions to µm and mN (≤ 4 roundings)."""
    sc = MAT.scales(0.2)
    row = df[(df.load_mN == 200) & np.isclose(df.v_mm_s, 1.0)].iloc[0]
    c = poroslide.contact_at_velocity(1e-3 / float(sc.v_c))
    assert abs(row.a_um / (c.abar * float(sc.a0) * 1e6) - 1) <= 2 * c.errors["abar"] + 4 * EPS
    assert abs(row.b_um / row.a_um - c.zeta) <= 2 * c.zeta * c.errors["zeta"] + 4 * EPS
    assert abs(row.Ft_mN / row.load_mN / friction_ratio(c) - 1) <= 2 * friction_ratio_error(c) + 4 * EPS


def test_noise_free_pipeline_recovers_truth_and_peclet():
    ind = indentation(noise_a_m=0.0, seed=0)
    per_load, material = analysis.fit_indentation_table(ind, R=MAT.R, e0=MAT.e0)
    a_max = ind.a_um.max() * 1e-6
    n_all = len(ind)
    p_joint = np.linalg.norm(np.log([material["E_tilde_Pa"], material["kappa_m4_per_N_s"]]))
    for q, se, truth_q in (("E_tilde_Pa", "E_tilde_se_Pa", MAT.E_tilde),
                           ("kappa_m4_per_N_s", "kappa_se_m4_per_N_s", MAT.kappa)):
        tol = recovery_tol(material[se] / material[q], material["rms_a_m"], n_all, material["dof"], a_max,
                           p_joint)
        assert abs(np.log(material[q] / truth_q)) <= tol, q
    truth = synthetic.truth(MAT, LOADS)
    n_load = ind.groupby("load_mN").size().to_numpy()
    p_load = np.hypot(np.log(per_load["a0_m"]), np.log(per_load["tau_s"])).to_numpy()
    rms, dof = per_load["rms_a_m"].to_numpy(), per_load["dof"].to_numpy()
    se_tau, se_a0 = ((per_load[se] / per_load[q]).to_numpy()
                     for se, q in (("tau_se_s", "tau_s"), ("a0_se_m", "a0_m")))
    tol_tau = recovery_tol(se_tau, rms, n_load, dof, a_max, p_load)
    tol_a0 = recovery_tol(se_a0, rms, n_load, dof, a_max, p_load)
    tau_true = np.array([load["tau_s"] for load in truth["loads"]])
    assert np.all(np.abs(np.log(per_load["tau_s"].to_numpy() / tau_true)) <= tol_tau)
    # Pe = τ_fit v/a: off by τ's recovery error (and a few roundings); below v_c, a = a0 exactly
    # (the disk) against the fitted a0, and Pe = v τ_fit/a0 against v/v_c = v τ/a0
    pe = analysis.peclet_table(friction(), per_load)
    sc = MAT.scales(pe["load_mN"].to_numpy() * 1e-3)
    k = np.searchsorted(np.sort(per_load["load_mN"].to_numpy()), pe["load_mN"].to_numpy())
    e_tau, e_a0 = tol_tau[k] + 8 * EPS, tol_a0[k] + 8 * EPS
    np.testing.assert_allclose(pe["Pe"], sc.tau * pe["v_mm_s"] * 1e-3 / (pe["a_um"] * 1e-6), rtol=e_tau.max())
    below = (pe["v_mm_s"] * 1e-3 < sc.v_c).to_numpy()
    np.testing.assert_allclose(pe.loc[below, "a_over_a0"], 1.0, rtol=e_a0[below].max())
    np.testing.assert_allclose(pe.loc[below, "Pe"], (pe["v_mm_s"] * 1e-3 / sc.v_c)[below],
                               rtol=(e_tau + e_a0)[below].max())


def test_peclet_table_names_a_load_without_fit():
    per_load = pd.DataFrame({"load_mN": [50.0], "tau_s": [10.0], "a0_m": [1e-4]})
    with pytest.raises(ValueError, match=r"friction load_mN=200 has no indentation fit"):
        analysis.peclet_table(friction().query("load_mN == 200"), per_load)


def test_branch_table_spans_pe_and_is_continuous():
    b = analysis.branch_table(pe_max=100.0, n=20)
    assert b["pe"].min() < 1 < 100 * 0.9 < b["pe"].max() and b["success"].all()
    assert (np.diff(b["pe"]) > 0).all() and (np.diff(b["abar"]) <= 0).all()
    at1 = b[b.pe == 1.0].Ft_over_Fn.iloc[0]
    assert at1 == pytest.approx(np.sqrt(2) / 3, rel=1e-14)  # the disk's closed form, a few roundings


def test_field_tables_shapes_and_contact_line():
    grid, line, profile, meta = analysis.field_tables(30.0, n_grid=41)
    assert len(grid) == 41 * 41 and meta["success"]
    # σ̄ ≥ 0 to the bound of test_contact's defining conditions, from the same solve: the fit's
    # ratio ≥ V_solve − 2 err_V, V − V_solve the root find's miss, plus rounding
    r = poroslide.contact_at_peclet(30.0)
    assert r.abar == meta["abar"]  # the same solve
    u = r.unit
    miss = guide.load().slope(r._q, 0) * r._dq / SLOPE_SAFETY
    P_max = 1.0  # |P| ≤ 0.77 on D: |x(1 − |s|²)| ≤ 0.385 and, by the maximum principle, |g| ≤ (1 − ζ²)ζ
    tol = r.abar**2 * P_max * (1.01 * miss * r.V + 2 * u.err_V) + 16 * EPS * r.abar**2 * (1 + r.V * P_max)
    assert (grid["sigma"] >= -tol).all()
    outside = (grid.x**2 + grid.y**2) > 1.05 * meta["abar"] ** 2
    assert (grid.loc[outside, "sigma"] == 0).all()
    # σ̄ = ā²(1 − |s|² + V P) against p̄ + (ā² − r̄²): the same terms, a few roundings of each
    scale = np.abs(profile["p"]) + np.abs(profile["network"])
    assert np.all(np.abs(profile["sigma"] - (profile["p"] + profile["network"])) <= 8 * EPS * scale + 8 * EPS)
    # the front arc, radius ā: closed form (cos, sin, hypot; ≤ 4 roundings)
    assert np.hypot(line.x, line.y).max() == pytest.approx(meta["abar"], rel=1e-12)


def test_radii_measured_on_scenes_are_within_a_pixel_of_the_model():
    exact = friction(radii="noise")
    measured = friction(radii="scenes", noise=0.03)
    px = 2.0  # µm, the default camera; the measurement's claim is one pixel (test_scenes)
    assert (abs(measured["a_um"] - exact["a_um"]) < px).all()
    assert (abs(measured["b_um"] - exact["b_um"]) < px).all()
    assert not np.array_equal(measured["a_um"], exact["a_um"])


def test_replicate_outputs_do_not_depend_on_the_seeds_per_job(tmp_path):
    """The calibration study's all.csv and coverage.csv: same bytes with 1 and with 3 seeds per job."""
    times = np.geomspace(0.1, 3000, 12)
    outputs = {}
    for per_job in (1, 3):
        d = tmp_path / f"per_job{per_job}"
        d.mkdir()
        paths = []
        for first in range(0, 3, per_job):
            rows = analysis.replicate_chunk(MAT, LOADS[:2], times, seeds=range(first, first + per_job),
                                            noise_levels_m=[5e-7, 2e-6])
            paths.append(d / f"seeds{first}.csv")
            analysis.write_replicate_rows(rows, paths[-1])
        analysis.collect_replicates(paths, d / "all.csv", d / "coverage.csv")
        outputs[per_job] = [(d / f).read_bytes() for f in ("all.csv", "coverage.csv")]
    assert outputs[1] == outputs[3]
    table = pd.read_csv(tmp_path / "per_job1/coverage.csv")
    assert (table["n"] == 3).all() and set(table["noise_a_um"]) == {0.5, 2.0}


def test_branch_table_in_parts_joins_to_the_same_bytes(tmp_path):
    """The branch computed in 2 jobs (each its slice of the points) is the table computed in one."""
    kw = dict(pe_max=10.0, n=3)
    analysis.write_branch(analysis.branch_table(**kw), tmp_path / "whole.csv")
    parts = []
    for k in range(2):
        parts.append(tmp_path / f"part{k}.csv")
        analysis.write_branch(analysis.branch_table(**kw, part=k, parts=2), parts[-1])
    whole = analysis.merge_branch_parts(parts, tmp_path / "joined.csv")
    assert (tmp_path / "joined.csv").read_bytes() == (tmp_path / "whole.csv").read_bytes()
    assert len(whole) == 23 and len(pd.read_csv(parts[0])) == 12  # 20 points below Pe = 1, 3 above
    with pytest.raises(ValueError, match=r"part must be in 0\.\.parts-1, got part=2, parts=2"):
        analysis.branch_table(**kw, part=2, parts=2)


def test_velocities_near_vc_bracket_each_loads_peak():
    v = np.array([1e-6, 1e-5, 1e-4])
    vc = 6.4e-6
    out = synthetic.velocities_near_vc(v, vc, n=5, span=3.0)
    assert np.all(np.diff(out) > 0) and set(v) <= set(out) and len(out) == 8
    assert np.allclose(np.sort(out[~np.isin(out, v)]) / vc, [1 / 3, 3**-0.5, 1, 3**0.5, 3])
    # (above: exp/log round trips of a few ulp, within allclose's default 1e-5)
    assert np.array_equal(synthetic.velocities_near_vc(v, vc, n=0), v)
    assert len(synthetic.velocities_near_vc(v, 1e-5, n=1)) == 3  # v_c itself already in the grid: kept once
    with pytest.raises(ValueError, match="span must be > 1"):
        synthetic.velocities_near_vc(v, vc, n=3, span=1.0)
    d = synthetic.friction_dataset(MAT, LOADS, V, noise_Ft_rel=0.0, radii="noise", seed=0, near_vc=(3, 2.0))
    for load, vc_load in zip(LOADS, MAT.scales(np.asarray(LOADS)).v_c, strict=True):
        got = d["v_mm_s"][d["load_mN"] == load * 1e3] * 1e-3
        assert np.allclose(np.sort(got[~np.isin(np.round(got, 15), np.round(np.asarray(V), 15))]) / vc_load,
                           [0.5, 1, 2])
