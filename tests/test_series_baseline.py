"""The paper's plain harmonic series and its Appendix B marching procedure (the baseline).

Tolerances come from the solutions' own bounds (`residual` with RESIDUAL_SAFETY, `err_V`,
`err_IP`, `abs_moment_error`), from the condition of the least-squares fit (`cond`), or from the
rounding of a closed form (k·ε with k stated)."""

import mpmath as mp
import numpy as np
import pytest

import poroslide
from poroslide.contact import domain, solve_unit
from poroslide.contact.baseline import paper_branch, paper_procedure, paper_procedure_at_peclet
from poroslide.contact.dissipation import J_NODES_CHECK, _abs_moment, abs_moment_error
from poroslide.contact.series import RESIDUAL_SAFETY, monomial_moments, solve_unit_series
from poroslide.contact.unit import _ratio, off_axis_minimum

EPS = np.finfo(float).eps


def series_J_error(s) -> float:
    """`dissipation.abs_moment_error` for a series solution (which has no err_J): its misfit bound and
    the difference to the coarser rule."""
    return abs_moment_error(s, s.J, _abs_moment(s, J_NODES_CHECK))


def ratio(sol, x) -> float:
    """The contact-condition ratio (1 − x²)/(−P) of a solution on the axis at x."""
    return float(_ratio(np.array([x]), sol.P(np.array([x + 0j])))[0])


# ---- the plain series ---------------------------------------------------------------------

def test_series_is_exact_on_the_disk():
    """ζ = 1: h = r cos θ, so P = x(1 − |s|²), α = e₁, V = 1, IP = 0, J = π/12."""
    sol = solve_unit_series(1.0, 12)
    expected = np.zeros(13)
    expected[1] = 1.0
    # the data are fitted exactly (zero residual): backward-stable least squares leaves
    # |Δα| ≤ m·cond·ε (m collocation points; cond ≈ 1.4 here; measured 4 ε)
    d_alpha = sol.n_points * sol.cond * EPS
    np.testing.assert_allclose(sol.alpha, expected, rtol=0, atol=d_alpha)
    # misfit and P: Σ|Δα_n| |z|ⁿ ≤ (N + 1)·d_alpha, plus the few roundings of P and of the data
    assert sol.residual <= 13 * d_alpha + 8 * EPS
    z = 0.9 * np.sqrt(np.linspace(0, 1, 7))[:, None] * np.exp(1j * np.linspace(0, 2 * np.pi, 11))[None, :]
    np.testing.assert_allclose(sol.P(z), z.real * (1 - np.abs(z) ** 2), rtol=0, atol=13 * d_alpha + 8 * EPS)
    assert (sol.V, sol.x_min, sol.err_V) == (1.0, -1.0, 0.0)  # the limit of a 0/0 ratio at x = −1
    # IP = −∫∫x|s|² + Σ α_n m_n, exactly 0: Σ|m_n| d_alpha plus the closed forms' rounding
    assert abs(sol.IP) <= np.abs(monomial_moments(1.0, 12)).sum() * d_alpha + 8 * EPS
    assert abs(sol.J - np.pi / 12) <= series_J_error(sol)


@pytest.mark.parametrize("zeta", [1.0, 0.7, 0.3])
def test_monomial_moments_match_polar_quadrature(zeta):
    """∫∫_D rⁿ cos nθ dA in closed form against ∫ cos nθ ρ(θ)ⁿ⁺²/(n+2) dθ, n ≤ 40, by mpmath's
    Gauss–Legendre at 20 digits on the left half (where ρ is analytic; the right half, ρ = 1, is
    2 sin(nπ/2)/(n(n+2)) exactly). The reference is exact to double precision, so the tolerance is
    the closed form's rounding: a binomial sum of n + 1 terms of total size ≤ πζ/(n + 2) (binom.pmf
    and the sum, ≤ (n + 16) ε of it) and the right half (a few ε). numpy's 200-node Gauss–Legendre
    rule is not a usable reference at this level: its weights carry relative errors up to 2e-11
    (measured against mpmath), 9e-15 on these integrals."""
    m = monomial_moments(zeta, 40)
    z = mp.mpf(zeta)
    with mp.workdps(20):
        for n in range(41):
            power = -mp.mpf(n + 2) / 2

            def integrand(t, n=n, power=power):  # cos(nθ) ρ(θ)^power, bound to this n
                return mp.cos(n * t) * (mp.cos(t) ** 2 / z**2 + mp.sin(t) ** 2) ** power

            # the integrand is even about θ = π: twice the quarter [π/2, π]
            left = 2 * mp.quad(integrand, [mp.pi / 2, mp.pi], method="gauss-legendre") / (n + 2)
            right = mp.pi / 2 if n == 0 else 2 * mp.sin(n * mp.pi / 2) / (n * (n + 2))
            assert abs(m[n] - float(left + right)) <= (n + 16) * EPS * np.pi * (0.5 + zeta / (n + 2)), n
    assert m[0] == pytest.approx(domain.area(zeta), rel=1e-15)  # π(1 + ζ)/2 both ways: ≤ 4 roundings


@pytest.mark.parametrize("zeta", [0.7, 0.56])
def test_series_residual_decays_algebraically(zeta):
    """The curvature jump at ±i limits the series to an algebraic rate, about N⁻².

    The misfits are truncation errors: even at N = 160 (cond ~1e16) the BLAS kernels move them by
    ≤ 4% (measured), against windows of 30% and more on the rates."""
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
    assert cond[0] < 1e3 and cond[2] > 1e9 and cond[1] < cond[2]  # orders of magnitude: 21, 3e5, 2e11


@pytest.mark.parametrize("zeta", [0.9, 0.7, 0.56, 0.45])
@pytest.mark.parametrize("n_terms", [10, 40])
def test_series_agrees_with_lightning_within_its_own_bound(zeta, n_terms):
    s, u = solve_unit_series(zeta, n_terms), solve_unit(zeta)
    assert abs(s.V - u.V) <= s.err_V + u.err_V
    assert abs(s.IP - u.IP) <= s.err_IP + u.err_IP
    assert s.I0 == u.I0  # the same closed form
    z = np.array([-0.3 * zeta + 0.2j, 0.5 - 0.4j, 0.0])
    # |P − P_exact| ≤ RESIDUAL_SAFETY·residual for each (maximum principle), plus rounding
    atol = RESIDUAL_SAFETY * (s.residual + u.residual) + 8 * EPS
    np.testing.assert_allclose(s.P(z), u.P(z), rtol=0, atol=atol)
    # the minimiser: each ratio is within its err_V (first order) of the exact one near x_min, so
    # the lightning ratio at the series' minimiser exceeds its minimum by ≤ 2(err_V + err_V), and
    # with curvature R'' at the minimum, |Δx| ≤ √(2·that/R'')
    E = 2 * (s.err_V + u.err_V)
    assert ratio(u, s.x_min) - u.V <= E + 8 * EPS * u.V
    h = 1e-2
    curvature = (ratio(u, u.x_min + h) + ratio(u, u.x_min - h) - 2 * u.V) / h**2
    assert abs(s.x_min - u.x_min) <= np.sqrt(2 * 1.1 * E / curvature)  # 1.1: R'' varies across ±h


def test_series_solution_works_where_a_unit_solution_does():
    s, u = solve_unit_series(0.7, 40), solve_unit(0.7)
    assert abs(s.J - u.J) <= series_J_error(s) + u.err_J
    # off the axis the series' ratio is within its err_V of the exact one, whose minimum is on the
    # axis: no grid point below V − 2 err_V; the smallest within two grid rows (π/2/59 apart) of it
    om, where = off_axis_minimum(s)
    assert om >= s.V - 2 * s.err_V and abs(where.imag) <= 2 * (np.pi / 2) / 59
    # ∇(P_s − P_u), P_s − P_u harmonic with |P_s − P_u| ≤ M = RESIDUAL_SAFETY (η_s + η_u) in D:
    # |∇| ≤ 2M/d at distance d from ∂D (mean-value estimate)
    z = np.array([-0.3 + 0.2j, 0.4 + 0.1j])
    t = np.linspace(-np.pi, np.pi, 20001)
    zb = domain.polar_radius(t, 0.7) * np.exp(1j * t)
    d = np.min(np.abs(z[:, None] - zb[None, :]), axis=1) - np.max(np.abs(np.diff(zb)))
    M = RESIDUAL_SAFETY * (s.residual + u.residual)
    for gs, gu in zip(s.grad_P(z), u.grad_P(z), strict=True):
        assert np.all(np.abs(gs - gu) <= 2 * M / d + 8 * EPS)


# ---- the Appendix B procedure -------------------------------------------------------------

def _error(result, reference):
    return max(abs(result.abar - reference.abar), abs(result.zeta - reference.zeta))


@pytest.mark.parametrize("vbar", [2.0, 20.0])
def test_paper_procedure_converges_to_the_branch_with_the_step(vbar):
    """Error O(Δ): measured ≤ 1.2 Δ over v̄ ∈ [1.5, 30]; smaller Δ, smaller error.

    The marching stops within a step of the crossing in each of ζ and ā (the discrete decisions do
    not move with rounding: the measured errors are the same on every BLAS kernel): 2Δ is that
    step plus the series' own error at the step's resolution."""
    ref = poroslide.contact_at_velocity(vbar)
    coarse = paper_procedure(vbar, dzeta=2e-3, dabar=2e-3)
    fine = paper_procedure(vbar, dzeta=5e-4, dabar=5e-4)
    assert coarse.success and fine.success
    assert _error(fine, ref) < _error(coarse, ref)
    assert _error(coarse, ref) <= 2 * 2e-3
    assert _error(fine, ref) <= 2 * 5e-4
    assert fine.nfev > 3 * coarse.nfev  # cost ∝ 1/Δ
    # closed forms: v̄ kept, Pe = v̄/ā (one or two roundings)
    assert fine.vbar == pytest.approx(vbar, rel=1e-14)
    assert fine.pe == pytest.approx(vbar / fine.abar, rel=1e-14)


def test_final_state_satisfies_both_conditions():
    """The stopping tests recomputed from the same numbers (exact: the same operations)."""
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
    assert round(r.zeta, 2) == 0.56  # ζ = 0.5619: 1.5 steps (0.003) from the rounding boundary 0.565
    assert _error(r, ref) <= 2 * 2e-3


def test_paper_branch_continues_along_the_branch_at_the_cost_of_its_last_point():
    vbars = [2.0, 5.0, 20.0]
    results = paper_branch(vbars, dzeta=2e-3, dabar=2e-3)
    assert [r.success for r in results] == [True] * 3
    for v, r in zip(vbars, results, strict=True):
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
