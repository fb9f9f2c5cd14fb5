"""Permeability from sliding: the branch interpolant against the solver, exact recovery on
noise-free data, calibrated standard errors on noisy data, the consistency z-score, bad input."""

import math
import types
import warnings

import numpy as np
import pytest

from poroslide import branch_interp, paper
from poroslide.branch_interp import ERROR_BOUND, SHEAR_ERROR_BOUND, VBAR_MAX, branch
from poroslide.contact import contact_at_velocity, contact_at_zeta
from poroslide.errors import DegradedResultWarning
from poroslide.fitting import fit_joint
from poroslide.friction import friction_ratio_error, shear_term
from poroslide.material import Material
from poroslide.sliding_fit import (
    XTOL,
    IdentificationError,
    fit_sliding,
    fit_sliding_joint,
    kappa_consistency,
    kappa_from_peak,
)
from poroslide.synthetic import friction_dataset, indentation_dataset

MATERIAL = Material(**paper.MATERIAL)
LOADS = np.array(paper.LOADS)
#: a span around v_c (6–13 µm/s at the paper's loads) with points on both sides
VELOCITIES = np.geomspace(1e-6, 1e-3, 8)
EPS = np.finfo(float).eps
#: rtol of the contact solves behind the noise-free data (`clean`)
DATA_RTOL = 1e-9


def assert_branch_close(vbar, c):
    """The interpolant within its stated bounds of the exact branch, the solve within its own."""
    br = branch()(vbar)
    assert abs(br.zeta - c.zeta) <= ERROR_BOUND + c.zeta * c.errors["zeta"]
    assert abs(br.abar / c.abar - 1) <= ERROR_BOUND + c.errors["abar"]
    # S = (Ft/Fn)² at α = 0: twice the relative error of Ft/Fn
    assert abs(br.shear / shear_term(c) - 1) <= SHEAR_ERROR_BOUND + 2 * friction_ratio_error(c)


def recovery_tol(se_rel, fit, v, a, v_c, p_norm, friction_data=None, n_friction=None):
    """Bound on |ln θ̂ − ln θ| of a fit to noise-free data, from its relative SE `se_rel`.

    Least squares moves the log-parameters by Δθ = −G r(θ*), r(θ*) the whitened residual at the
    truth; the fit's covariance is (J_wᵀJ_w)⁻¹ in the whitened residuals (geometry divided by s_g,
    ln Ft by s_F), so ‖G_i‖ = se_i, and s ≥ each group's rms: ‖r(θ*)‖ ≤ ‖δ_ab‖/rms_ab +
    ‖δ_F‖/rms_lnFt, δ the data–model mismatch at the truth. Radii: at v ≤ v_c (per point) the disk
    on both sides (rounding, 4 ε a); above, the data's solves (DATA_RTOL in ā and ζ) against the
    interpolant (ERROR_BOUND): 2 (DATA_RTOL + ERROR_BOUND) a, for a and b. `friction_data`: the
    bound on |δ ln Ft| per friction point. Levenberg–Marquardt stops within XTOL·‖p‖."""
    delta = np.where(v <= v_c, 4 * EPS, 2 * (DATA_RTOL + ERROR_BOUND)) * a
    r = np.sqrt(2 * np.sum(delta**2)) / fit.rms_ab
    n_F = fit.n_friction if n_friction is None else n_friction
    if friction_data is not None and n_F:
        r += np.sqrt(n_F) * friction_data / fit.rms_lnFt
    return se_rel * r + XTOL * p_norm


#: |δ ln Ft| of the friction data against the model: extension, √S from the data's solves
#: (½·2·DATA_RTOL through J, ā, ζ) against the interpolant's (½ SHEAR_ERROR_BOUND); circular
#: (v ≤ v_c), the closed form (√2/3)√(v/v_c) on both sides (rounding, 8 ε)
FRICTION_DELTA = {"none": None, "extension": 0.5 * SHEAR_ERROR_BOUND + 2 * DATA_RTOL, "circular": 8 * EPS}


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
def test_package_data_is_what_the_build_script_makes(monkeypatch):
    """A fresh build against the shipped series, within the bound that their node values carry.

    Both interpolate node values (w = √(1 − ζ), ln ā at the Lobatto nodes) that are each within
    their solves' error bounds of the exact branch: the fresh ones within their own `errors` (recorded
    here), the shipped ones within the shipped max_node_error (a bound on every field of every
    node). The difference of the interpolants is the interpolant of the node differences β_k:
    |Δ(u)| ≤ Σ_k |ℓ_k(u)| β_k (ℓ_k the Lagrange basis), plus the rounding of the two fits to their
    node values and of their evaluation, (n + 1) ε Σ|c| each. ζ = 1 − w²: |Δζ| = (w_a + w_b)|Δw|."""
    import poroslide.contact as contact_pkg

    solved = []

    def recording(vbar, **kw):
        c = contact_at_velocity(vbar, **kw)
        solved.append(c)
        return c

    monkeypatch.setattr(contact_pkg, "contact_at_velocity", recording)
    built = branch_interp.build()
    fresh, shipped = branch_interp.from_dict(built), branch()
    e_ship = shipped.meta["max_node_error"]
    n = branch_interp.DEGREE
    assert len(solved) == n + 1
    # node differences: the exact point's ζ (and ā) within both solves' bounds
    zeta_f = np.array([c.zeta for c in solved])
    w_f = np.sqrt(1 - zeta_f)
    at_nodes = shipped(np.exp(branch_interp.nodes()))
    w_s = np.sqrt(1 - at_nodes.zeta)
    d_zeta = zeta_f * (np.array([c.errors["zeta"] for c in solved]) + e_ship)
    beta_w = np.where(w_f + w_s > 0, d_zeta / np.maximum(w_f + w_s, 1e-300), 0.0)  # node 0: the disk, exact
    beta_a = np.array([c.errors["abar"] for c in solved]) + e_ship
    # Lagrange basis at the Chebyshev–Lobatto nodes x_k = −cos(πk/n) (barycentric weights)
    v = np.geomspace(1.0001, VBAR_MAX, 400)
    x = 2 * np.log(v) / branch_interp.U_MAX - 1
    xk = -np.cos(np.pi * np.arange(n + 1) / n)
    lam = (-1.0) ** np.arange(n + 1) * np.where((np.arange(n + 1) == 0) | (np.arange(n + 1) == n), 0.5, 1.0)
    diff = x[:, None] - xk[None, :]
    hit = diff == 0  # v̄ = VBAR_MAX is the last node
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = lam / diff
        ell = np.abs(ratio / ratio.sum(axis=1, keepdims=True))
    on_node = hit.any(axis=1)
    ell[on_node] = hit[on_node]
    rounding = lambda c, d: 2 * (n + 1) * EPS * (np.abs(c).sum() + np.abs(d).sum())  # noqa: E731
    a, b = fresh(v), shipped(v)
    dw = ell @ beta_w + rounding(fresh.coef_w, shipped.coef_w)
    bound_zeta = (np.sqrt(1 - a.zeta) + np.sqrt(1 - b.zeta)) * dw + 2 * EPS
    bound_abar = ell @ beta_a + rounding(fresh.coef_lna, shipped.coef_lna) + 2 * EPS
    assert np.all(np.abs(a.zeta - b.zeta) <= bound_zeta)
    assert np.all(np.abs(np.log(a.abar / b.abar)) <= bound_abar)
    # (measured: bounds 1.3e-10 on ζ and 7e-11 on ln ā for a max_node_error of 1.5e-11, against
    # differences ≤ 1e-14; the shipped data carry one max_node_error for every node and field, ā's,
    # which bounds w loosely near v̄ = 1, where w is small)


def test_derivatives_are_those_of_the_values():
    """Central differences in u = ln v̄ with h and 2h: the truncation error of the h-difference is
    ≈ 1/3 of their difference (bounded by it), the rounding ≤ 2 r |f|/(2h) with r = (n + 1) ε Σ|c|
    the evaluation's relative rounding (the series are of w, ln ā, ln S; ζ = 1 − w² is of size 1)."""
    br, h = branch(), 1e-5
    u = np.linspace(0.01, np.log(VBAR_MAX) - 0.01, 50)
    at = lambda d: br(np.exp(u + d))  # noqa: E731
    hi, lo, mid, hi2, lo2 = at(h), at(-h), at(0.0), at(2 * h), at(-2 * h)
    for name, coef in (("abar", br.coef_lna), ("zeta", br.coef_w), ("shear", br.coef_lns)):
        fd = (getattr(hi, name) - getattr(lo, name)) / (2 * h)
        fd2 = (getattr(hi2, name) - getattr(lo2, name)) / (4 * h)
        r = (len(coef) + 1) * EPS * np.abs(coef).sum()
        scale = np.maximum(np.abs(getattr(mid, name)), 1.0 if name == "zeta" else 0.0)
        tol = np.abs(fd - fd2) + 2 * r * scale / h
        assert np.all(np.abs(getattr(mid, f"d{name}_du") - fd) <= tol), name


def test_disk_below_vc_and_continuous_at_vc():
    br = branch()
    below = br(np.array([1e-3, 0.5, 1.0]))
    np.testing.assert_array_equal(below.abar, 1.0)
    np.testing.assert_array_equal(below.zeta, 1.0)
    # (√2/3)² Pe, 2 roundings
    np.testing.assert_allclose(below.shear, 2 * np.array([1e-3, 0.5, 1.0]) / 9, rtol=1e-15)
    u = 1e-9
    above = br(np.exp(u))
    # continuous at v̄ = 1: at u = 0 the series give their fit's miss of the node values (w = 0,
    # ln ā = 0), computed here exactly (fsum of Σ c_k T_k(−1)), plus the evaluation's rounding
    # (n + 1) ε Σ|c|; on the branch w ≈ u/2, so ζ moves by u²/4 and ln ā by (2/(3π)) u²/4
    def at_zero(c):
        miss = abs(math.fsum(ck * (-1) ** k for k, ck in enumerate(c)))
        return miss + (len(c) + 1) * EPS * np.abs(c).sum()

    w0 = at_zero(br.coef_w) + u
    assert abs(above.zeta - 1) <= w0**2 + EPS
    assert abs(np.log(above.abar)) <= at_zero(br.coef_lna) + u**2 + 2 * EPS
    # slopes: dζ/du = −2w w' ≈ −u/2, d ln ā/du ≈ −u/(3π) (w' ≈ 1/2), to rounding: |w| ≤ w0 and
    # |w'|, |d ln ā/du| from their series ≤ their coefficient sums at rounding (Σ|c'|(n + 1) ε)
    dw = np.polynomial.chebyshev.chebder(br.coef_w) * 2 / br.u_max
    dlna = np.polynomial.chebyshev.chebder(br.coef_lna) * 2 / br.u_max
    assert abs(above.dzeta_du) <= 2 * w0 * (0.5 + at_zero(dw) + u) + EPS
    assert abs(above.dabar_du) <= u / (3 * np.pi) * 2 + at_zero(dlna)
    # S: continuous at 1 with slope dS/du = S (S = 2v̄/9 below), within the stated bound
    assert abs(above.shear / (2 / 9) - 1) <= SHEAR_ERROR_BOUND + 2 * u


def test_extrapolation_is_flagged():
    out = branch()(np.array([10.0, 2 * VBAR_MAX]))
    assert out.extrapolated.tolist() == [False, True]
    assert 0 < out.abar[1] < out.abar[0] and out.zeta[1] < out.zeta[0]


# ---- recovery on noise-free data ---------------------------------------------------------

@pytest.fixture(scope="module")
def clean():
    """Noise-free friction data at the paper's loads (model radii, friction with α = 0)."""
    return friction_dataset(MATERIAL, LOADS, VELOCITIES, noise_Ft_rel=0.0, radii="noise", noise_ab_m=0.0,
                            seed=1,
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
    p_norm = np.hypot(np.log(f.v_c), np.log(f.a0))
    def tol(se, x):
        return recovery_tol(se / x, f, v, a, float(sc.v_c), p_norm, FRICTION_DELTA[friction])

    assert abs(np.log(f.v_c / float(sc.v_c))) <= tol(f.v_c_se, f.v_c)
    assert abs(np.log(f.a0 / float(sc.a0))) <= tol(f.a0_se, f.a0)
    assert abs(np.log(f.kappa / MATERIAL.kappa)) <= tol(f.kappa_se, f.kappa)
    assert abs(np.log(f.E_tilde / MATERIAL.E_tilde)) <= tol(f.E_tilde_se, f.E_tilde)
    # the optimum's residual is at most the mismatch at the truth (recovery_tol's δ)
    assert f.rms_ab <= 2 * (DATA_RTOL + ERROR_BOUND) * a.max()


def test_noise_free_recovery_with_a0_given_and_circular_friction(clean):
    Fn, v, a, b, Ft = load_data(clean, 1)
    sc = MATERIAL.scales(Fn)
    f = fit_sliding(v, a, b, Ft=Ft, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, a0=float(sc.a0), friction="circular")
    assert f.success and f.a0_fixed and f.a0 == float(sc.a0) and f.a0_se == 0
    assert f.n_friction == int(np.sum(v <= sc.v_c)) >= 2
    def tol(se, x):
        return recovery_tol(se / x, f, v, a, float(sc.v_c), abs(np.log(f.v_c)), FRICTION_DELTA["circular"])

    assert abs(np.log(f.v_c / float(sc.v_c))) <= tol(f.v_c_se, f.v_c)
    assert abs(np.log(f.kappa / MATERIAL.kappa)) <= tol(f.kappa_se, f.kappa)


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
    def tol(se, x):
        p_norm = np.hypot(np.log(f.v_c), np.log(f.a0))
        return recovery_tol(se / x, f, v[m], a[m], float(sc.v_c), p_norm, FRICTION_DELTA["circular"])

    assert abs(np.log(f.v_c / float(sc.v_c))) <= tol(f.v_c_se, f.v_c)
    assert abs(np.log(f.a0 / float(sc.a0))) <= tol(f.a0_se, f.a0)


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
    data = [load_data(clean, k) for k in range(len(LOADS))]
    j = fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0, friction=friction)
    assert j.success, j.message
    v_c = MATERIAL.scales(LOADS).v_c
    v, a = (np.concatenate([d[i] for d in data]) for i in (1, 2))
    v_c_of = np.concatenate([np.full(len(d[1]), vc) for d, vc in zip(data, v_c, strict=True)])
    n_F = int(np.sum(v <= v_c_of)) if friction == "circular" else 0
    p_norm = np.linalg.norm([np.log(j.E_tilde), np.log(j.kappa)])
    def tol(se_rel):
        return recovery_tol(se_rel, j, v, a, v_c_of, p_norm, FRICTION_DELTA[friction], n_F)

    assert abs(np.log(j.kappa / MATERIAL.kappa)) <= tol(j.kappa_se / j.kappa)
    assert abs(np.log(j.E_tilde / MATERIAL.E_tilde)) <= tol(j.E_tilde_se / j.E_tilde)
    assert np.all(np.abs(np.log(j.v_c / v_c)) <= tol(j.v_c_se / j.v_c))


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


# ---- the workflow's tables (poroslide.pipeline.derived.sliding) -------------------------------

def test_sliding_table_and_comparison(clean):
    pd = pytest.importorskip("pandas")
    from poroslide.pipeline.derived.sliding import SLIDING_COLUMNS, comparison_table, fit_sliding_table

    df = pd.DataFrame(clean)
    # 50 mN: all below v_c
    slow = df[(df.load_mN == 50) & (df.v_mm_s * 1e-3 <= float(MATERIAL.scales(0.05).v_c))]
    df = pd.concat([df[df.load_mN != 50], slow])
    t = fit_sliding_table(df, R=MATERIAL.R, e0=MATERIAL.e0)
    assert list(t.columns) == SLIDING_COLUMNS and len(t) == 6
    bad = t[(t.fit == "load") & (t.load_mN == 50)].iloc[0]
    assert not bad.success and bad.status == 3 and "does not identify v_c" in bad.message

    def kappa_tol(row, loads_mN, params):  # recovery_tol from the table's columns (geometry only)
        g = df[df.load_mN.isin(loads_mN)]
        v, a = g.v_mm_s.to_numpy() * 1e-3, g.a_um.to_numpy() * 1e-6
        v_c = MATERIAL.scales(g.load_mN.to_numpy() * 1e-3).v_c
        fit = types.SimpleNamespace(rms_ab=row.rms_ab_m, n_friction=0)
        p_norm = np.linalg.norm(np.log(np.asarray(params, float)))
        return recovery_tol(row.kappa_se_m4_per_N_s / row.kappa_m4_per_N_s, fit, v, a, v_c, p_norm)

    def load_tol(load_mN):
        row = t[(t.fit == "load") & (t.load_mN == load_mN)].iloc[0]
        return kappa_tol(row, [load_mN], [row.v_c_m_s, row.a0_m])

    good = t[(t.fit == "load") & (t.load_mN == 200)].iloc[0]
    assert abs(np.log(good.kappa_m4_per_N_s / MATERIAL.kappa)) <= load_tol(200)
    joint = t[t.fit == "joint"]  # the 50 mN disk still pins a0, hence Ẽ
    j0 = joint.iloc[0]
    tol_joint = kappa_tol(j0, joint.load_mN, [j0.E_tilde_Pa, j0.kappa_m4_per_N_s])
    assert joint.success.all() and abs(np.log(j0.kappa_m4_per_N_s / MATERIAL.kappa)) <= tol_joint
    sc = MATERIAL.scales(LOADS)
    per_load = pd.DataFrame(dict(load_mN=LOADS * 1e3, kappa_m4_per_N_s=2 * MATERIAL.kappa,
                                 kappa_se_m4_per_N_s=0.1 * MATERIAL.kappa, E_tilde_Pa=MATERIAL.E_tilde,
                                 E_tilde_se_Pa=1e6, a0_m=sc.a0, a0_se_m=1e-7))
    material = dict(kappa_m4_per_N_s=MATERIAL.kappa, kappa_se_m4_per_N_s=0.1 * MATERIAL.kappa,
                    E_tilde_Pa=MATERIAL.E_tilde, E_tilde_se_Pa=1e6)
    c = comparison_table(t, per_load, material)
    k_load = c[(c.fit == "load") & (c.quantity == "kappa_m4_per_N_s")]
    # ratio = κ_sliding/(2κ), z = ln(ratio)/√(0.05² + se_s²) (relative SE 0.1κ/2κ): off by the
    # sliding κ's recovery bound (per-load fits, as above), and z by the sliding SE's share
    tols = np.array([load_tol(m) for m in k_load.load_mN])
    se_s = k_load.sliding_se / k_load.sliding
    assert len(k_load) == 2 and np.all(np.abs(np.log(k_load.ratio / 0.5)) <= tols)
    z0 = np.log(0.5) / 0.05
    assert np.all(np.abs(k_load.z - z0) <= tols / 0.05 + abs(z0) * (se_s / 0.05) ** 2)
    k_joint = c[(c.fit == "joint") & (c.quantity == "kappa_m4_per_N_s")].iloc[0]
    assert abs(np.log(k_joint.ratio)) <= tol_joint and abs(k_joint.z) <= tol_joint / 0.1  # material SE 0.1κ/κ


def test_paper_table_reads_the_peaks_as_vc():
    pytest.importorskip("pandas")
    from poroslide.pipeline.derived.sliding import paper_table

    t = paper_table()
    assert len(t) == 2 * len(paper.LOADS)
    for _, r in t.iterrows():
        assert r.ratio == pytest.approx(r.v_peak_m_s * r.tau_s / (r.a0_m * r.vbar_peak), rel=1e-12)
        assert r.kappa_indentation_m4_per_N_s == pytest.approx(r.a0_m**2 / (4 * r.tau_s * r.E_tilde_Pa),
                                                               rel=1e-12)
    model = t[t.vbar_peak != 1.0].vbar_peak
    assert model.nunique() == 1 and 1.5 < model.iloc[0] < 2.0
    # the model's friction peak (α = 0) is where Ft/Fn = √S is largest on the branch: the grid's
    # largest point lies within one grid step (in ln v̄) of the maximum of the same interpolant
    v = np.geomspace(1.0, 10.0, 2001)
    assert abs(np.log(v[np.argmax(branch()(v).shear)] / model.iloc[0])) <= np.log(v[1] / v[0])


# ---- the radii's own standard errors ------------------------------------------------------

def test_given_standard_errors_weight_the_fit_and_set_its_scale(clean):
    """With a_se, b_se given the fit is weighted least squares with known variances: scaling every SE by
    2 leaves the estimates and doubles their SEs (a fitted common σ would absorb the scale), and
    chi2_ab is the reduced χ² against them (1/4 with SEs twice the noise)."""
    rng = np.random.default_rng(3)
    Fn, v, a, b, Ft = noisy(clean, 1, rng, 0.5e-6)
    se = np.full(len(v), 0.5e-6)
    one = fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, a_se=se, b_se=se)
    two = fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, a_se=2 * se, b_se=2 * se)
    free = fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn)
    assert one.radius_se and not free.radius_se
    assert two.v_c == pytest.approx(one.v_c, rel=1e-9) and two.a0 == pytest.approx(one.a0, rel=1e-9)
    assert two.v_c_se == pytest.approx(2 * one.v_c_se, rel=1e-6)
    assert two.kappa_se == pytest.approx(2 * one.kappa_se, rel=1e-6)
    assert two.chi2_ab == pytest.approx(one.chi2_ab / 4, rel=1e-9)
    # equal SEs: the same estimates as the unweighted fit; its SEs are those scaled by √chi2
    assert one.v_c == pytest.approx(free.v_c, rel=1e-7)
    assert free.v_c_se == pytest.approx(one.v_c_se * np.sqrt(one.chi2_ab), rel=1e-3)


@pytest.mark.slow
def test_correlated_radius_errors_are_calibrated(clean):
    """Radii with per-point SEs (varying by 4×) and a-b error correlation ρ = 0.8, as an image gives
    them: given ab_corr the ±1 SE, ±2 SE intervals of the joint κ and Ẽ cover at the nominal rates
    over 200 replicates; ignoring ρ they do not for Ẽ (a0 rests on a and b together)."""
    rng = np.random.default_rng(23)
    rho, n_rep = 0.8, 200
    z = {"kappa": [], "E": [], "E_no_rho": []}
    for _ in range(n_rep):
        data, radius_se, radius_se0 = [], [], []
        for k in range(len(LOADS)):
            Fn, v, a, b, Ft = load_data(clean, k)
            s = np.geomspace(0.2e-6, 0.8e-6, len(v))
            e1, e2 = rng.standard_normal((2, len(v)))
            da, db = s * e1, s * (rho * e1 + np.sqrt(1 - rho**2) * e2)
            data.append((Fn, v, a + da, b + db))
            radius_se.append((s, s, np.full(len(v), rho)))
            radius_se0.append((s, s))
        j = fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0, radius_se=radius_se)
        j0 = fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0, radius_se=radius_se0)
        z["kappa"].append(np.log(j.kappa / MATERIAL.kappa) / (j.kappa_se / j.kappa))
        z["E"].append(np.log(j.E_tilde / MATERIAL.E_tilde) / (j.E_tilde_se / j.E_tilde))
        z["E_no_rho"].append(np.log(j0.E_tilde / MATERIAL.E_tilde) / (j0.E_tilde_se / j0.E_tilde))
    for key in ("kappa", "E"):
        zz = np.abs(z[key])
        assert within_binomial(np.sum(zz <= 1), n_rep, 0.6827), (key, np.mean(zz <= 1))
        assert within_binomial(np.sum(zz <= 2), n_rep, 0.9545), (key, np.mean(zz <= 2))
    assert not within_binomial(np.sum(np.abs(z["E_no_rho"]) <= 1), n_rep, 0.6827)


def test_standard_error_arguments_are_checked(clean):
    Fn, v, a, b, Ft = load_data(clean, 1)
    se = np.full(len(v), 1e-7)
    with pytest.raises(ValueError, match="give both a_se and b_se"):
        fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, a_se=se)
    with pytest.raises(ValueError, match="ab_corr needs a_se and b_se"):
        fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, ab_corr=np.zeros(len(v)))
    with pytest.raises(ValueError, match=r"ab_corr must lie in \[-1, 1\]"):
        fit_sliding(v, a, b, R=MATERIAL.R, e0=MATERIAL.e0, Fn=Fn, a_se=se, b_se=se,
                    ab_corr=np.full(len(v), 1.5))
    data = [load_data(clean, k, with_friction=False) for k in range(len(LOADS))]
    with pytest.raises(ValueError, match="one \\(a_se, b_se\\) per load"):
        fit_sliding_joint(data, R=MATERIAL.R, e0=MATERIAL.e0, radius_se=[(se, se)])
