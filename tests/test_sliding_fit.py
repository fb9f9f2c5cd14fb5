"""Permeability from sliding: the branch interpolant against the solver, exact recovery on
noise-free data, calibrated standard errors on noisy data, the consistency z-score, bad input."""

import warnings

import numpy as np
import pytest

from poroslide import branch_interp, paper
from poroslide.branch_interp import ERROR_BOUND, SHEAR_ERROR_BOUND, VBAR_MAX, branch
from poroslide.contact import contact_at_velocity, contact_at_zeta
from poroslide.errors import DegradedResultWarning
from poroslide.fitting import fit_joint
from poroslide.friction import shear_term
from poroslide.material import Material
from poroslide.sliding_fit import (IdentificationError, fit_sliding, fit_sliding_joint, kappa_consistency,
                                   kappa_from_peak)
from poroslide.synthetic import friction_dataset, indentation_dataset

MATERIAL = Material(**paper.MATERIAL)
LOADS = np.array(paper.LOADS)
#: a span around v_c (6–13 µm/s at the paper's loads) with points on both sides
VELOCITIES = np.geomspace(1e-6, 1e-3, 8)


def assert_branch_close(vbar, c):
    br = branch()(vbar)
    assert abs(br.zeta - c.zeta) <= ERROR_BOUND
    assert abs(br.abar / c.abar - 1) <= ERROR_BOUND
    assert abs(br.shear / shear_term(c) - 1) <= SHEAR_ERROR_BOUND


# ---- the interpolant -------------------------------------------------------------------

@pytest.mark.parametrize("vbar", [1.07, 47.0])
def test_interpolant_matches_the_solver_between_nodes(vbar):
    assert_branch_close(vbar, contact_at_velocity(vbar, rtol=1e-10))


@pytest.mark.parametrize("zeta", [0.999, 0.9, 0.7, 0.56, 0.45, 0.41])
def test_interpolant_matches_exact_branch_points(zeta):
    """contact_at_zeta solves at a given ζ (no root find): an independent point (v̄, ā, ζ) of the branch."""
    c = contact_at_zeta(zeta, rtol=1e-11)
    assert c.success and 1 < c.vbar < VBAR_MAX
    assert_branch_close(c.vbar, c)


@pytest.mark.slow
def test_interpolant_error_on_random_points():
    rng = np.random.default_rng(3)
    for vbar in np.r_[1.0 + 3e-4, 3.3, 910.0, 2.2e4, np.exp(rng.uniform(0, np.log(VBAR_MAX), 25))]:
        assert_branch_close(float(vbar), contact_at_velocity(float(vbar), rtol=1e-10))


@pytest.mark.slow
def test_package_data_is_what_the_build_script_makes():
    fresh = branch_interp.from_dict(branch_interp.build())
    v = np.geomspace(1.0001, VBAR_MAX, 400)
    a, b = fresh(v), branch()(v)
    assert np.max(np.abs(a.zeta - b.zeta)) <= 1e-11
    assert np.max(np.abs(a.abar / b.abar - 1)) <= 1e-11


def test_derivatives_are_those_of_the_values():
    br, h = branch(), 1e-5
    u = np.linspace(0.01, np.log(VBAR_MAX) - 0.01, 50)
    hi, lo, mid = br(np.exp(u + h)), br(np.exp(u - h)), br(np.exp(u))
    for name in ("abar", "zeta", "shear"):
        fd = (getattr(hi, name) - getattr(lo, name)) / (2 * h)
        np.testing.assert_allclose(getattr(mid, f"d{name}_du"), fd, rtol=1e-6, atol=1e-9)


def test_disk_below_vc_and_continuous_at_vc():
    br = branch()
    below = br(np.array([1e-3, 0.5, 1.0]))
    np.testing.assert_array_equal(below.abar, 1.0)
    np.testing.assert_array_equal(below.zeta, 1.0)
    np.testing.assert_allclose(below.shear, 2 * np.array([1e-3, 0.5, 1.0]) / 9, rtol=1e-15)  # (√2/3)² Pe
    above = br(1 + 1e-9)
    # continuous at v̄ = 1 to the rounding of the series' fit to its node values (≤ 16 ε; 8 ε measured)
    eps = np.finfo(float).eps
    assert abs(above.zeta - 1) <= 16 * eps and abs(above.abar - 1) <= 16 * eps
    assert abs(above.dzeta_du) < 1e-8 and abs(above.dabar_du) < 1e-8
    assert above.shear == pytest.approx(2 / 9, rel=1e-7)


def test_extrapolation_is_flagged():
    out = branch()(np.array([10.0, 2 * VBAR_MAX]))
    assert out.extrapolated.tolist() == [False, True]
    assert 0 < out.abar[1] < out.abar[0] and out.zeta[1] < out.zeta[0]


# ---- recovery on noise-free data ---------------------------------------------------------

@pytest.fixture(scope="module")
def clean():
    """Noise-free friction data at the paper's loads (model radii, friction with α = 0)."""
    return friction_dataset(MATERIAL, LOADS, VELOCITIES, noise_Ft_rel=0.0, radii="noise", noise_ab_m=0.0, seed=1,
                            rtol=1e-9)


def load_data(d, k, with_friction=True):
    m = d["load_mN"] == LOADS[k] * 1e3
    out = (LOADS[k], d["v_mm_s"][m] * 1e-3, d["a_um"][m] * 1e-6, d["b_um"][m] * 1e-6)
    return out + ((d["Ft_mN"][m] * 1e-3,) if with_friction else ())


@pytest.mark.parametrize("k", range(len(LOADS)))
@pytest.mark.parametrize("friction", ["none", "extension"])
def test_noise_free_recovery_per_load(clean, k, friction):
    Fn, v, a, b, Ft = load_data(clean, k)
    sc = MATERIAL.scales(Fn)
    f = fit_sliding(v, a, b, Ft=Ft, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, friction=friction)
    assert f.success and f.n_above >= 2, f.message
    assert f.v_c == pytest.approx(float(sc.v_c), rel=1e-6)
    assert f.a0 == pytest.approx(float(sc.a0), rel=1e-6)
    assert f.kappa == pytest.approx(MATERIAL.kappa, rel=1e-6)
    assert f.E_tilde == pytest.approx(MATERIAL.E_tilde, rel=1e-6)
    assert f.rms_ab < 1e-9 * float(sc.a0)


def test_noise_free_recovery_with_a0_given_and_circular_friction(clean):
    Fn, v, a, b, Ft = load_data(clean, 1)
    sc = MATERIAL.scales(Fn)
    f = fit_sliding(v, a, b, Ft=Ft, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, a0=float(sc.a0), friction="circular")
    assert f.success and f.a0_fixed and f.a0 == float(sc.a0) and f.a0_se == 0
    assert f.n_friction == int(np.sum(v <= sc.v_c)) >= 2
    assert f.v_c == pytest.approx(float(sc.v_c), rel=1e-6)
    assert f.kappa == pytest.approx(MATERIAL.kappa, rel=1e-6)


def test_circular_friction_alone_identifies_vc_below_pe1(clean):
    """Every point below v_c: the shape is the static disk, only Ft/Fn = (√2/3)√(v/v_c) carries v_c."""
    Fn, v, a, b, Ft = load_data(clean, 0)
    sc = MATERIAL.scales(Fn)
    m = v <= sc.v_c
    assert m.sum() >= 3
    with pytest.raises(IdentificationError, match="does not identify v_c"):
        fit_sliding(v[m], a[m], b[m], R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn)
    f = fit_sliding(v[m], a[m], b[m], Ft=Ft[m], R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, friction="circular")
    assert f.success and f.n_above == 0 and f.n_friction == m.sum()
    assert f.v_c == pytest.approx(float(sc.v_c), rel=1e-6)
    assert f.a0 == pytest.approx(float(sc.a0), rel=1e-6)


def test_noisy_radii_all_below_v_c_do_not_identify_v_c():
    """Noise on a and b at velocities all below v_c: the shape is the static disk, so no v_c may be
    fitted to the noise (a real-data run with every point at Pe < 1 once gave one)."""
    Fn = float(LOADS[1])
    vc = float(MATERIAL.scales(Fn).v_c)
    v = vc * np.geomspace(0.01, 0.9, 8)
    for seed in range(20):
        d = friction_dataset(MATERIAL, [Fn], v, noise_Ft_rel=0.0, noise_ab_m=1e-6, seed=seed, radii="noise")
        with pytest.raises(IdentificationError, match="does not identify v_c"):
            fit_sliding(v, d["a_um"] * 1e-6, d["b_um"] * 1e-6, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn)


@pytest.mark.parametrize("friction", ["none", "circular"])
def test_noise_free_recovery_joint(clean, friction):
    j = fit_sliding_joint([load_data(clean, k) for k in range(len(LOADS))], R=MATERIAL.R, e0=MATERIAL.e0,
                          friction=friction)
    assert j.success, j.message
    assert j.kappa == pytest.approx(MATERIAL.kappa, rel=1e-6)
    assert j.E_tilde == pytest.approx(MATERIAL.E_tilde, rel=1e-6)
    np.testing.assert_allclose(j.v_c, MATERIAL.scales(LOADS).v_c, rtol=1e-6)


# ---- noisy data: standard errors --------------------------------------------------------

def noisy(d, k, rng, sigma, sigma_F=0.0):
    Fn, v, a, b, Ft = load_data(d, k)
    n = len(v)
    return (Fn, v, a + sigma * rng.standard_normal(n), b + sigma * rng.standard_normal(n),
            Ft * np.exp(sigma_F * rng.standard_normal(n)))


def within_binomial(hits, n, nominal):
    return abs(hits / n - nominal) <= 3 * np.sqrt(nominal * (1 - nominal) / n)


@pytest.mark.slow
@pytest.mark.parametrize("friction", ["none", "extension"])
def test_standard_errors_are_calibrated(clean, friction):
    """±1 SE and ±2 SE cover v_c (per load) and κ (joint) at 68.3% / 95.4% over replicates (3σ binomial)."""
    rng = np.random.default_rng(11)
    n_rep, sigma = 150, 1.0e-6
    truth_vc = MATERIAL.scales(LOADS[1]).v_c
    z_vc, z_k = [], []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DegradedResultWarning)
        for _ in range(n_rep):
            data = [noisy(clean, k, rng, sigma, 0.03) for k in range(len(LOADS))]
            Fn, v, a, b, Ft = data[1]
            f = fit_sliding(v, a, b, Ft=Ft, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, friction=friction)
            z_vc.append((np.log(f.v_c) - np.log(truth_vc)) / (f.v_c_se / f.v_c))
            j = fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0, friction=friction)
            z_k.append((np.log(j.kappa) - np.log(MATERIAL.kappa)) / (j.kappa_se / j.kappa))
    for z in (np.abs(z_vc), np.abs(z_k)):
        assert within_binomial(np.sum(z <= 1), n_rep, 0.6827), np.mean(z <= 1)
        assert within_binomial(np.sum(z <= 2), n_rep, 0.9545), np.mean(z <= 2)


# ---- the two κ: indentation against sliding --------------------------------------------

def two_kappas(clean, kappa_friction, seed):
    """κ from the indentation creep (data drawn with the material's κ) and from sliding (data drawn with
    kappa_friction: v_c scales with κ, so the clean data at velocities v·κ'/κ are those of κ')."""
    rng = np.random.default_rng(seed)
    t = np.geomspace(0.1, 3000, 60)
    ind = indentation_dataset(MATERIAL, LOADS, t, noise_a_m=0.5e-6, seed=seed)
    curves = [(F, ind["t_s"][ind["load_mN"] == F * 1e3], ind["a_um"][ind["load_mN"] == F * 1e3] * 1e-6)
              for F in LOADS]
    ji = fit_joint(curves, R=MATERIAL.R, e0=MATERIAL.e0)
    data = []
    for k in range(len(LOADS)):
        Fn, v, a, b, Ft = noisy(clean, k, rng, 1e-6)
        data.append((Fn, v * kappa_friction / MATERIAL.kappa, a, b))
    js = fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0)
    return kappa_consistency(js.kappa, js.kappa_se, ji.kappa, ji.kappa_se)


def test_consistency_zscore_flags_a_different_kappa(clean):
    ratio_same, z_same, _ = two_kappas(clean, MATERIAL.kappa, seed=5)
    ratio_off, z_off, _ = two_kappas(clean, 1.5 * MATERIAL.kappa, seed=5)
    assert abs(z_same) < 3 and abs(ratio_same - 1) < 0.1
    assert z_off > 5 and ratio_off == pytest.approx(1.5, rel=0.1)


def test_kappa_from_peak_is_pe_at_the_peak():
    sc = MATERIAL.scales(0.2)
    # a peak exactly at v_c gives κ_slide = κ_indent; 3× above gives 3×
    assert float(kappa_from_peak(sc.v_c, sc.a0, sc.tau)) == pytest.approx(1.0, rel=1e-14)
    assert float(kappa_from_peak(3 * sc.v_c, sc.a0, sc.tau)) == pytest.approx(3.0, rel=1e-14)


# ---- degraded results and bad input -----------------------------------------------------

def test_single_point_above_vc_is_degraded(clean):
    Fn, v, a, b, _ = load_data(clean, 1)
    vc = float(MATERIAL.scales(Fn).v_c)
    keep = np.flatnonzero(v <= vc).tolist() + [int(np.flatnonzero(v > vc)[0])]
    with pytest.warns(DegradedResultWarning, match="single point"):
        f = fit_sliding(v[keep], a[keep], b[keep], R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn)
    assert f.n_above == 1


@pytest.mark.parametrize("kwargs, error, match", [
    (dict(v=[1e-5, 2e-5], a=[1e-4] * 2, b=[1e-4] * 2), ValueError, "at least 3 points"),
    (dict(v=[1e-5, -2e-5, 3e-5]), ValueError, "v must be finite and > 0"),
    (dict(a=[1e-4, 1e-4]), ValueError, "same shape"),
    (dict(b=[1e-4, np.nan, 1e-4]), ValueError, "b must not contain NaN"),
    (dict(friction="both"), ValueError, "friction must be one of"),
    (dict(friction="circular"), ValueError, "Ft is required"),
    (dict(friction="extension", Ft=[1.0, 2.0]), ValueError, "same shape"),
    (dict(alpha=0.3, friction="extension", Ft=[1e-3] * 3), TypeError, "alpha must be a callable"),
    (dict(Fn=0.0), ValueError, "Fn must be finite and > 0"),
    (dict(a0=-1.0), ValueError, "a0 must be finite and > 0"),
])
def test_bad_input(kwargs, error, match):
    args = dict(v=[1e-6, 1e-5, 1e-4], a=[1e-4] * 3, b=[1e-4] * 3, R=0.026, e0=3e-6, Fn=0.2) | kwargs
    with pytest.raises(error, match=match):
        fit_sliding(**args)


def test_joint_bad_input(clean):
    d = load_data(clean, 0)
    with pytest.raises(ValueError, match="distinct loads"):
        fit_sliding_joint([d, d], R=MATERIAL.R, e0=MATERIAL.e0)
    with pytest.raises(ValueError, match=r"data\[0\] must be"):
        fit_sliding_joint([d[:3]], R=MATERIAL.R, e0=MATERIAL.e0)
    with pytest.raises(ValueError, match="at least one load"):
        fit_sliding_joint([], R=MATERIAL.R, e0=MATERIAL.e0)


# ---- the workflow's tables (poroslide.pipeline.sliding) -------------------------------

def test_sliding_table_and_comparison(clean):
    pd = pytest.importorskip("pandas")
    from poroslide.pipeline.sliding import SLIDING_COLUMNS, comparison_table, fit_sliding_table

    df = pd.DataFrame(clean)
    slow = df[(df.load_mN == 50) & (df.v_mm_s * 1e-3 <= float(MATERIAL.scales(0.05).v_c))]  # 50 mN: all below v_c
    df = pd.concat([df[df.load_mN != 50], slow])
    t = fit_sliding_table(df, R=MATERIAL.R, e0=MATERIAL.e0)
    assert list(t.columns) == SLIDING_COLUMNS and len(t) == 6
    bad = t[(t.fit == "load") & (t.load_mN == 50)].iloc[0]
    assert not bad.success and bad.status == -1 and "does not identify v_c" in bad.message
    good = t[(t.fit == "load") & (t.load_mN == 200)].iloc[0]
    assert good.kappa_m4_per_N_s == pytest.approx(MATERIAL.kappa, rel=1e-6)
    joint = t[t.fit == "joint"]  # the 50 mN disk still pins a0, hence Ẽ
    assert joint.success.all() and joint.kappa_m4_per_N_s.iloc[0] == pytest.approx(MATERIAL.kappa, rel=1e-6)
    sc = MATERIAL.scales(LOADS)
    per_load = pd.DataFrame(dict(load_mN=LOADS * 1e3, kappa_m4_per_N_s=2 * MATERIAL.kappa,
                                 kappa_se_m4_per_N_s=0.1 * MATERIAL.kappa, E_tilde_Pa=MATERIAL.E_tilde,
                                 E_tilde_se_Pa=1e6, a0_m=sc.a0, a0_se_m=1e-7))
    material = dict(kappa_m4_per_N_s=MATERIAL.kappa, kappa_se_m4_per_N_s=0.1 * MATERIAL.kappa,
                    E_tilde_Pa=MATERIAL.E_tilde, E_tilde_se_Pa=1e6)
    c = comparison_table(t, per_load, material)
    k_load = c[(c.fit == "load") & (c.quantity == "kappa_m4_per_N_s")]
    assert len(k_load) == 2 and np.allclose(k_load.ratio, 0.5, rtol=1e-6)
    assert np.allclose(k_load.z, np.log(0.5) / 0.05, rtol=1e-4)  # relative SE 0.1κ/2κ; sliding SE ≈ 0 here
    k_joint = c[(c.fit == "joint") & (c.quantity == "kappa_m4_per_N_s")].iloc[0]
    assert abs(k_joint.ratio - 1) < 1e-6 and abs(k_joint.z) < 1e-4


def test_paper_table_reads_the_peaks_as_vc():
    pytest.importorskip("pandas")
    from poroslide.pipeline.sliding import paper_table

    t = paper_table()
    assert len(t) == 2 * len(paper.LOADS)
    for _, r in t.iterrows():
        assert r.ratio == pytest.approx(r.v_peak_m_s * r.tau_s / (r.a0_m * r.vbar_peak), rel=1e-12)
        assert r.kappa_indentation_m4_per_N_s == pytest.approx(r.a0_m**2 / (4 * r.tau_s * r.E_tilde_Pa), rel=1e-12)
    model = t[t.vbar_peak != 1.0].vbar_peak
    assert model.nunique() == 1 and 1.5 < model.iloc[0] < 2.0
    # the model's friction peak (α = 0) is where Ft/Fn = √S is largest on the branch
    v = np.geomspace(1.0, 10.0, 2001)
    assert v[np.argmax(branch()(v).shear)] == pytest.approx(model.iloc[0], rel=2e-3)
