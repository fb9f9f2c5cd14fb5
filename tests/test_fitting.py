"""Indentation fits: exact recovery on noise-free data, honest standard errors on noisy data."""

import numpy as np
import pytest

from poroslide import paper
from poroslide.fitting import MIN_POINTS, XTOL, fit_joint, fit_load
from poroslide.indentation import contact_radius, static_scales

PAPER, LOADS = paper.MATERIAL, np.array(paper.LOADS)

R, E0 = PAPER["R"], PAPER["e0"]
EPS = np.finfo(float).eps
#: Relative accuracy of the model a(t) = a0 √u(t/τ) as data and as fitted model: depth_fraction's
#: stated 1e-14 (tested against mpmath), halved by the square root, and the products (≤ 4 ε).
MODEL_REL = 0.5e-14 + 4 * EPS


def recovery_tol(se, fit, n, a_max, p_norm):
    """Bound on the error of a fitted log-parameter (relative error of the parameter) on noise-free
    data, from the fit's own standard error `se` (of that log-parameter).

    Least squares moves the parameters by Δθ = −G r(θ*), G = (JᵀJ)⁻¹Jᵀ and r(θ*) the residual
    at the truth, here the data's and the model's rounding: |r_i| ≤ 2 MODEL_REL a_i. The fit's
    covariance is σ̂²(JᵀJ)⁻¹ with σ̂² = RSS/dof, so ‖G_i‖ = se_i/σ̂ exactly and
    |Δθ_i| ≤ (se_i/σ̂) √n 2 MODEL_REL max a. Levenberg–Marquardt stops within XTOL·‖p‖ of the
    optimum (p the log-parameters)."""
    assert fit.rms > 0  # noise-free data are not fitted to the last bit at 60 points
    sigma = fit.rms * np.sqrt(n / fit.dof)
    return se / sigma * np.sqrt(n) * 2 * MODEL_REL * a_max + XTOL * p_norm


def curve(Fn, n=60, t0=0.0, noise=0.0, rng=None, span=(1e-2, 1e2)):
    sc = static_scales(Fn=Fn, **PAPER)
    t = np.logspace(np.log10(span[0] * sc.tau), np.log10(span[1] * sc.tau), n)
    a = contact_radius(t, sc, t0=t0)
    if noise:
        a = a + rng.normal(0.0, noise, a.shape)
    return t, a, sc


@pytest.mark.parametrize("Fn", LOADS)
@pytest.mark.parametrize("offset", [False, True])
def test_noise_free_recovery_per_load(Fn, offset):
    t0 = -0.4 if offset else 0.0
    t, a, sc = curve(Fn, t0=t0)
    f = fit_load(t, a, R=R, e0=E0, Fn=Fn, fit_offset=offset)
    assert f.success
    q = np.log(t.min() - f.t0)  # the offset's parameter, t0 = min t − e^q
    p_norm = np.linalg.norm([np.log(f.a0), np.log(f.tau)] + ([q] if offset else []))
    for value, se, truth in [(f.tau, f.tau_se, float(sc.tau)), (f.a0, f.a0_se, float(sc.a0)),
                             (f.E_tilde, f.E_tilde_se, PAPER["E_tilde"]),
                             (f.kappa, f.kappa_se, PAPER["kappa"])]:
        assert abs(np.log(value / truth)) <= recovery_tol(se / value, f, len(t), a.max(), p_norm)
    if offset:  # t0 = min t − e^q: its SE and stopping error in seconds
        assert abs(f.t0 - t0) <= recovery_tol(f.t0_se, f, len(t), a.max(), p_norm * np.exp(q))


@pytest.mark.parametrize("offset", [False, True])
def test_noise_free_recovery_joint(offset):
    t0 = [-0.2, 0.1, -0.5] if offset else [0.0] * 3
    curves = [(Fn, *curve(Fn, t0=s)[:2]) for Fn, s in zip(LOADS, t0, strict=True)]
    j = fit_joint(curves, R=R, e0=E0, fit_offset=offset)
    n = sum(len(c[1]) for c in curves)
    a_max = max(float(c[2].max()) for c in curves)
    qs = [np.log(c[1].min() - t) for c, t in zip(curves, j.t0, strict=True)]
    p_norm = np.linalg.norm([np.log(j.E_tilde), np.log(j.kappa)] + (qs if offset else []))
    tol = lambda se_rel: recovery_tol(se_rel, j, n, a_max, p_norm)  # noqa: E731
    assert abs(np.log(j.E_tilde / PAPER["E_tilde"])) <= tol(j.E_tilde_se / j.E_tilde)
    assert abs(np.log(j.kappa / PAPER["kappa"])) <= tol(j.kappa_se / j.kappa)
    tau = static_scales(Fn=LOADS, **PAPER).tau
    assert np.all(np.abs(np.log(j.tau / tau)) <= recovery_tol(j.tau_se / j.tau, j, n, a_max, p_norm))
    if offset:
        dt = recovery_tol(j.t0_se, j, n, a_max, p_norm * np.exp(np.array(qs)))
        assert np.all(np.abs(j.t0 - np.array(t0)) <= dt)


def test_standard_errors_are_calibrated():
    """Over replicates, |estimate − truth| ≤ 1 SE about 68% of the time (binomial 3σ band).

    Statistical: the draws are seeded, and a kernel's rounding (~1e-15 relative in the estimates
    and SEs) flips a hit only if |estimate − truth| is within that of the SE."""
    rng = np.random.default_rng(7)
    n_rep, hits_tau, hits_E, hits_Ej, hits_kj = 300, 0, 0, 0, 0
    sc = static_scales(Fn=0.2, **PAPER)
    for _ in range(n_rep):
        t, a, _ = curve(0.2, n=40, noise=0.3e-6, rng=rng)
        f = fit_load(t, a, R=R, e0=E0, Fn=0.2)
        hits_tau += abs(f.tau - sc.tau) <= f.tau_se
        hits_E += abs(f.E_tilde - PAPER["E_tilde"]) <= f.E_tilde_se
    for _ in range(100):
        curves = [(Fn, *curve(Fn, n=30, noise=0.3e-6, rng=rng)[:2]) for Fn in LOADS]
        j = fit_joint(curves, R=R, e0=E0)
        hits_Ej += abs(j.E_tilde - PAPER["E_tilde"]) <= j.E_tilde_se
        hits_kj += abs(j.kappa - PAPER["kappa"]) <= j.kappa_se

    def band(n):
        return 3 * np.sqrt(0.68 * 0.32 / n)

    assert abs(hits_tau / n_rep - 0.6827) < band(n_rep)
    assert abs(hits_E / n_rep - 0.6827) < band(n_rep)
    assert abs(hits_Ej / 100 - 0.6827) < band(100)
    assert abs(hits_kj / 100 - 0.6827) < band(100)


def test_residual_rms_matches_noise():
    rng = np.random.default_rng(3)
    t, a, _ = curve(0.6, n=200, noise=0.5e-6, rng=rng)
    f = fit_load(t, a, R=R, e0=E0, Fn=0.6)
    # statistical: the rms of 198 residuals scatters by 1/√(2·198) = 5% relative; 0.15 is 3σ
    assert f.rms == pytest.approx(0.5e-6, rel=0.15)
    assert f.dof == 198


def test_joint_fit_reports_per_load_residuals():
    curves = [(Fn, *curve(Fn)[:2]) for Fn in LOADS]
    j = fit_joint(curves, R=R, e0=E0)
    # noise-free: the optimum's RSS is at most that at the truth, ≤ n (2 MODEL_REL max a)², so
    # each load's rms ≤ 2 MODEL_REL max a √(n/n_k)
    n = sum(len(c[1]) for c in curves)
    n_k = np.array([len(c[1]) for c in curves])
    bound = 2 * MODEL_REL * max(float(c[2].max()) for c in curves) * np.sqrt(n / n_k)
    assert j.rms_per_load.shape == (3,) and (j.rms_per_load <= bound).all()
    assert -1 <= j.corr_E_kappa <= 1


def test_bad_curves_raise_with_a_named_field():
    t, a, _ = curve(0.2)
    with pytest.raises(ValueError, match=r"curve needs at least 5 points"):
        fit_load(t[: MIN_POINTS - 1], a[: MIN_POINTS - 1], R=R, e0=E0, Fn=0.2)
    with pytest.raises(ValueError, match=r"curve t must be finite and > 0"):
        fit_load(np.r_[-1.0, t[1:]], a, R=R, e0=E0, Fn=0.2)
    with pytest.raises(ValueError, match=r"curve a must not contain NaN"):
        fit_load(t, np.r_[np.nan, a[1:]], R=R, e0=E0, Fn=0.2)
    with pytest.raises(ValueError, match=r"same shape"):
        fit_load(t, a[:-1], R=R, e0=E0, Fn=0.2)
    with pytest.raises(ValueError, match=r"curve t must be 1-dimensional"):
        fit_load(t.reshape(6, 10), a.reshape(6, 10), R=R, e0=E0, Fn=0.2)
    with pytest.raises(ValueError, match=r"^Fn must be finite and > 0"):
        fit_load(t, a, R=R, e0=E0, Fn=0.0)
    with pytest.raises(ValueError, match=r"distinct loads"):
        fit_joint([(0.2, t, a), (0.2, t, a)], R=R, e0=E0)
    with pytest.raises(ValueError, match=r"at least one"):
        fit_joint([], R=R, e0=E0)
    with pytest.raises(ValueError, match=r"^curves\[1\] a must be finite and > 0"):
        fit_joint([(0.2, t, a), (0.6, t, -a)], R=R, e0=E0)


# ---- health: success, status, message (the failure rule of poroslide.errors) -----------------

import warnings  # noqa: E402

from poroslide.errors import DegradedResultWarning  # noqa: E402
from poroslide.fitting import STATUS, FitError  # noqa: E402


def test_converged_fit_reports_status_0_and_its_counts():
    t, a, _ = curve(0.2)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        f = fit_load(t, a, R=R, e0=E0, Fn=0.2)
        j = fit_joint([(Fn, *curve(Fn)[:2]) for Fn in LOADS], R=R, e0=E0)
    for r in (f, j):
        assert r.success and r.status == 0 and r.message.startswith("converged")
        assert r.nfev >= r.nit >= 1


def test_flat_curve_is_not_a_successful_fit():
    """No creep in the data: τ below the first image, so the fit reports failure with the reason."""
    rng = np.random.default_rng(1)
    t = np.geomspace(0.1, 3000, 60)
    f = fit_load(t, 100e-6 + rng.normal(0, 0.5e-6, 60), R=R, e0=E0, Fn=0.05)
    assert not f.success and f.status == 2
    assert "lies outside the sampled times [0.1, 3e+03] s" in f.message and "\n" not in f.message


def test_curve_that_has_not_levelled_off_is_not_a_successful_fit():
    """Data only at t ≪ τ: a0 and τ trade off (a ∝ a0 (t/τ)^(1/6)): not identified or τ out of range."""
    t, a, _ = curve(0.2, span=(1e-4, 1e-2))
    rng = np.random.default_rng(5)
    f = fit_load(t, a + rng.normal(0, 0.5e-6, a.shape), R=R, e0=E0, Fn=0.2)
    assert not f.success and f.status in (2, 3), f.message


def test_indentation_deeper_than_the_film_fails_with_a_unit_hint():
    t, a, _ = curve(0.2)
    f = fit_load(t, a, R=R, e0=E0 * 1e-3, Fn=0.2)
    assert not f.success and f.status == 4 and "check the units of R, e0 and a" in f.message


def test_loads_that_disagree_with_one_material_fail_the_joint_fit():
    """One curve labelled with a load 1000× too small (a unit mistake)."""
    curves = [(Fn, *curve(Fn)[:2]) for Fn in LOADS]
    curves[1] = (curves[1][0] * 1e-3, *curves[1][1:])
    j = fit_joint(curves, R=R, e0=E0)
    assert not j.success and j.status == 5
    assert j.message.startswith(f"the loads do not share one material: at Fn = {float(curves[1][0])!r} N")


def test_poorly_resolved_tau_warns_with_the_callers_line():
    """τ near the last sampled time: usable (success) but degraded, warned at the caller."""
    t, a, _ = curve(0.2, span=(1e-2, 2.0))
    with pytest.warns(DegradedResultWarning, match=r"within a factor 3 of the sampled times' end") as rec:
        f = fit_load(t, a, R=R, e0=E0, Fn=0.2)
    assert f.success
    assert rec[0].filename == __file__


def test_fit_that_cannot_start_raises_fit_error():
    """Radii so large that the starting a0 overflows: nothing can be computed."""
    t, _, _ = curve(0.2)
    with pytest.raises(FitError, match=r"^indentation fit could not start"):
        fit_load(t, np.linspace(1.0e308, 1.78e308, t.size), R=R, e0=E0, Fn=0.2)


def test_every_status_has_a_message():
    assert sorted(STATUS) == [0, 1, 2, 3, 4, 5, 6, 7]
