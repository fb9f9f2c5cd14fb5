"""The paper's plain harmonic series and its Appendix B marching procedure (the baseline)."""

import numpy as np
import pytest

import poroslide
from poroslide.contact import domain, solve_unit
from poroslide.contact.baseline import paper_branch, paper_procedure, paper_procedure_at_peclet
from poroslide.contact.series import monomial_moments, solve_unit_series
from poroslide.contact.unit import off_axis_minimum


# ---- the plain series ---------------------------------------------------------------------

def test_series_is_exact_on_the_disk():
    """ζ = 1: h = r cos θ, so P = x(1 − |s|²), α = e₁, V = 1, IP = 0, J = π/12."""
    sol = solve_unit_series(1.0, 12)
    expected = np.zeros(13)
    expected[1] = 1.0
    np.testing.assert_allclose(sol.alpha, expected, atol=1e-14)
    assert sol.residual < 1e-14
    z = 0.9 * np.sqrt(np.linspace(0, 1, 7))[:, None] * np.exp(1j * np.linspace(0, 2 * np.pi, 11))[None, :]
    np.testing.assert_allclose(sol.P(z), z.real * (1 - np.abs(z) ** 2), atol=1e-14)
    assert (sol.V, sol.x_min, sol.err_V) == (1.0, -1.0, 0.0)  # the limit of a 0/0 ratio at x = −1
    assert sol.IP == pytest.approx(0.0, abs=1e-15)
    assert sol.J == pytest.approx(np.pi / 12, rel=1e-12)


@pytest.mark.parametrize("zeta", [1.0, 0.7, 0.3])
def test_monomial_moments_match_polar_quadrature(zeta):
    """∫∫_D rⁿ cos nθ dA in closed form against ∫ cos nθ ρ(θ)ⁿ⁺²/(n+2) dθ, n ≤ 40
    (Gauss–Legendre, 200 nodes on each half, where ρ is analytic)."""
    x, w = np.polynomial.legendre.leggauss(200)
    th = np.concatenate([0.5 * np.pi * x, np.pi + 0.5 * np.pi * x])
    w = np.concatenate([w, w]) * 0.5 * np.pi
    rho = domain.polar_radius(th, zeta)
    n = np.arange(41)[:, None]
    expected = np.sum(w * np.cos(n * th) * rho ** (n + 2) / (n + 2), axis=1)
    m = monomial_moments(zeta, 40)
    np.testing.assert_allclose(m, expected, rtol=0, atol=1e-14)
    assert m[0] == pytest.approx(domain.area(zeta), rel=1e-15)


@pytest.mark.parametrize("zeta", [0.7, 0.56])
def test_series_residual_decays_algebraically(zeta):
    """The curvature jump at ±i limits the series to an algebraic rate, about N⁻²."""
    ns = np.array([10, 20, 40, 80, 160])
    res = np.array([solve_unit_series(zeta, int(n)).residual for n in ns])
    assert np.all(np.diff(res) < 0)
    rate = -np.polyfit(np.log(ns), np.log(res), 1)[0]
    assert 1.5 < rate < 3.0  # measured: 2.3 (ζ = 0.7), 2.0 (ζ = 0.56)
    local = np.log(res[:-1] / res[1:]) / np.log(2)
    assert np.all((local > 1) & (local < 4))
    assert res[-1] > 1e-7  # not spectral: N = 160 still leaves ~1e-6


def test_monomial_matrix_becomes_ill_conditioned():
    cond = [solve_unit_series(0.6, n).cond for n in (10, 40, 80)]
    assert cond[0] < 1e3 and cond[2] > 1e9 and cond[1] < cond[2]


@pytest.mark.parametrize("zeta", [0.9, 0.7, 0.56, 0.45])
@pytest.mark.parametrize("n_terms", [10, 40])
def test_series_agrees_with_lightning_within_its_own_bound(zeta, n_terms):
    s, u = solve_unit_series(zeta, n_terms), solve_unit(zeta)
    assert abs(s.V - u.V) <= s.err_V + u.err_V
    assert abs(s.IP - u.IP) <= s.err_IP + u.err_IP
    assert s.I0 == u.I0
    z = np.array([-0.3 * zeta + 0.2j, 0.5 - 0.4j, 0.0])
    np.testing.assert_allclose(s.P(z), u.P(z), rtol=0, atol=s.residual + u.residual)
    assert s.x_min == pytest.approx(u.x_min, abs=0.05)


def test_series_solution_works_where_a_unit_solution_does():
    s, u = solve_unit_series(0.7, 40), solve_unit(0.7)
    assert abs(s.J - u.J) <= s.residual * domain.area(0.7)
    om, where = off_axis_minimum(s)
    assert om >= s.V * (1 - 1e-3) and abs(where.imag) < 0.05
    z = np.array([-0.3 + 0.2j, 0.4 + 0.1j])
    for gs, gu in zip(s.grad_P(z), u.grad_P(z)):
        np.testing.assert_allclose(gs, gu, atol=1e-3)


# ---- the Appendix B procedure -------------------------------------------------------------

def _error(result, reference):
    return max(abs(result.abar - reference.abar), abs(result.zeta - reference.zeta))


@pytest.mark.parametrize("vbar", [2.0, 20.0])
def test_paper_procedure_converges_to_the_branch_with_the_step(vbar):
    """Error O(Δ): measured ≤ 1.2 Δ over v̄ ∈ [1.5, 30]; smaller Δ, smaller error."""
    ref = poroslide.contact_at_velocity(vbar)
    coarse = paper_procedure(vbar, dzeta=2e-3, dabar=2e-3)
    fine = paper_procedure(vbar, dzeta=5e-4, dabar=5e-4)
    assert coarse.success and fine.success
    assert _error(fine, ref) < _error(coarse, ref)
    assert _error(coarse, ref) <= 2 * 2e-3
    assert _error(fine, ref) <= 2 * 5e-4
    assert fine.nfev > 3 * coarse.nfev  # cost ∝ 1/Δ
    assert fine.vbar == pytest.approx(vbar, rel=1e-14)
    assert fine.pe == pytest.approx(vbar / fine.abar, rel=1e-14)


def test_final_state_satisfies_both_conditions():
    r = paper_procedure(5.0, dzeta=2e-3, dabar=2e-3)
    u = r.unit
    assert u.zeta == r.zeta and r.nit >= 2
    V = r.vbar * r.abar
    assert V <= u.V  # σ̄ ≥ 0 inside
    assert r.abar**4 * (u.I0 + V * u.IP) <= 0.5 * np.pi  # ∫∫σ̄ dĀ ≤ π/2 ...
    assert (r.abar + 2e-3) ** 4 * (u.I0 + V * u.IP) > 0.5 * np.pi  # ... within about a step


def test_paper_procedure_at_peclet_recovers_the_paper_check_value():
    """The paper: ζ = 0.56 at Pe = 50."""
    r = paper_procedure_at_peclet(50.0, dzeta=2e-3, dabar=2e-3)
    ref = poroslide.contact_at_peclet(50.0)
    assert r.success and r.pe == pytest.approx(50.0, rel=1e-14)
    assert round(r.zeta, 2) == 0.56
    assert _error(r, ref) <= 2 * 2e-3


def test_paper_branch_continues_along_the_branch_at_the_cost_of_its_last_point():
    vbars = [2.0, 5.0, 20.0]
    results = paper_branch(vbars, dzeta=2e-3, dabar=2e-3)
    assert [r.success for r in results] == [True] * 3
    for v, r in zip(vbars, results):
        assert r.vbar == pytest.approx(v, rel=1e-14)
        assert _error(r, poroslide.contact_at_velocity(v)) <= 2 * 2e-3
    direct = paper_procedure(20.0, dzeta=2e-3, dabar=2e-3)
    assert sum(r.nfev for r in results) <= 1.2 * direct.nfev
    with pytest.raises(ValueError, match="vbars must be strictly increasing"):
        paper_branch([5.0, 2.0])


def test_paper_procedure_reports_an_exhausted_budget():
    r = paper_procedure(20.0, max_solves=50)
    assert not r.success and r.status == 2 and r.nfev == 50 and "max_solves" in r.message


# ---- input checks -----------------------------------------------------------------------

@pytest.mark.parametrize(
    "kwargs, name",
    [
        (dict(vbar=1.0), "vbar"),
        (dict(vbar=0.5), "vbar"),
        (dict(vbar=np.nan), "vbar"),
        (dict(vbar=np.inf), "vbar"),
        (dict(vbar=2 + 1j), "vbar"),
        (dict(vbar="fast"), "vbar"),
        (dict(vbar=2.0, dzeta=0.0), "dzeta"),
        (dict(vbar=2.0, dzeta=0.2), "dzeta"),
        (dict(vbar=2.0, dabar=-1e-3), "dabar"),
        (dict(vbar=2.0, n_terms=0), "n_terms"),
        (dict(vbar=2.0, n_terms=2.5), "n_terms"),
        (dict(vbar=2.0, n_terms=True), "n_terms"),
        (dict(vbar=2.0, n_terms=10_000), "n_terms"),
        (dict(vbar=2.0, max_solves=0), "max_solves"),
    ],
)
def test_paper_procedure_rejects_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name):
        paper_procedure(**kwargs)


def test_other_entry_points_reject_bad_input():
    with pytest.raises(ValueError, match=r"pe must be finite and > 1"):
        paper_procedure_at_peclet(1.0)
    with pytest.raises(ValueError, match=r"zeta must be in \(0, 1\]"):
        solve_unit_series(1.5, 10)
    with pytest.raises(ValueError, match=r"zeta must be in \(0, 1\]"):
        solve_unit_series(0.0, 10)
    with pytest.raises(ValueError, match=r"n_terms must be an integer in \[1, 400\]"):
        solve_unit_series(0.7, 0)
