"""The Pe > 1 contact solver: mathematics of the unit problem, the branch, hard cases, input checks."""

import dataclasses
import types

import numpy as np
import pytest

import poroslide
from poroslide.contact import Resolution, solve_unit, zeta_limit
from poroslide.contact import domain, quadrature
from poroslide.contact.branch import PE_ASYMPTOTIC, _asymptotic_result, contact_at_zeta
from poroslide.contact.lightning import fit_harmonic, pole_offsets
from poroslide.contact.unit import RESIDUAL_SAFETY, ContactSolverError, _abs_moment_slices, off_axis_minimum
from poroslide.sliding import pressure_circular, stress_circular


# ---- geometry and quadrature ------------------------------------------------------------

@pytest.mark.parametrize("zeta", [1.0, 0.8, 0.56, 0.4])
def test_closed_forms_of_the_domain_match_quadrature(zeta):
    z, dz = quadrature.boundary_rule(zeta)
    assert (np.sum(np.conj(z) * dz) / 2j).real == pytest.approx(domain.area(zeta), rel=1e-14)
    zz, w = quadrature.area_rule_upper(zeta)
    assert 2 * np.sum(w * (1 - np.abs(zz) ** 2)) == pytest.approx(domain.integral_network(zeta), rel=1e-11)
    assert 2 * np.sum(w * zz.real * np.abs(zz) ** 2) == pytest.approx(domain.integral_x_r2(zeta), abs=1e-11)


def test_polar_radius_traces_the_ellipse():
    th = np.linspace(np.pi / 2, 3 * np.pi / 2, 50)
    rho = domain.polar_radius(th, 0.6)
    x, y = rho * np.cos(th), rho * np.sin(th)
    np.testing.assert_allclose((x / 0.6) ** 2 + y**2, 1.0, rtol=1e-14)


# ---- the lightning solver -----------------------------------------------------------------

def test_lightning_converges_root_exponentially():
    """Boundary misfit falls like exp(−c√N): log(residual) is linear in √N with c > 1."""
    ns = [8, 12, 16, 20, 24]
    res = [fit_harmonic(0.6, lambda z: z.real * np.abs(z) ** 2, Resolution(n, n)).residual for n in ns]
    slope = np.polyfit(np.sqrt(ns), np.log(res), 1)[0]
    assert slope < -4.0
    assert res[-1] < 1e-11


def test_lightning_poles_cluster_toward_the_junction():
    beta = pole_offsets(30)
    assert beta.max() == pytest.approx(1.0) and beta.min() < 1e-7
    ratios = beta[1:] / beta[:-1]
    assert (ratios > 1).all() and (np.diff(ratios) < 0).all()  # tapered: spacing shrinks toward the junction


def test_harmonic_fit_reproduces_a_known_harmonic_function():
    """Data Re(z³ + 1/(z − 2)) has that function as exact solution: error ≤ residual (maximum principle)."""
    g = lambda z: (z**3 + 1 / (z - 2)).real
    fit = fit_harmonic(0.7, g, Resolution(24, 24))
    rng = np.random.default_rng(0)
    th = rng.uniform(0, 2 * np.pi, 500)
    z = rng.uniform(0, 1, 500) * domain.polar_radius(th, 0.7) * np.exp(1j * th)
    assert np.max(np.abs(fit(z) - g(z))) <= fit.residual * 1.0001
    assert fit.residual < 1e-8  # the pole at z = 2 limits the polynomial part to ~2^-24


@pytest.mark.parametrize("zeta", [0.99, 0.7, 0.4])
@pytest.mark.parametrize("degree", [35, 48])
def test_newton_form_of_the_polynomial_part_matches_the_arnoldi_recurrence(zeta, degree):
    """The fit evaluates its polynomial part Σ c_k q_k in Newton form at Leja points of the unit
    disk (O(degree) per point); the Arnoldi recurrence that defines the basis is the reference,
    on ∂D, next to it and deep inside, and toward the junction."""
    from poroslide.contact.lightning import _arnoldi_eval, _evaluate

    fit = fit_harmonic(zeta, lambda z: z.real * np.abs(z) ** 2, Resolution(degree, degree))
    th = np.linspace(0, 2 * np.pi, 1500, endpoint=False)
    edge = domain.polar_radius(th, zeta) * np.exp(1j * th)
    junction = 1j * (1 - np.geomspace(1e-12, 1e-2, 30))
    z = np.concatenate([edge * r for r in (1.0, 0.999, 0.9, 0.5, 0.1)] + [junction])
    c = fit.coef.real[: degree + 1]
    ref = _arnoldi_eval(z, fit.H) @ c
    s = fit.poles.imag
    no_poles = (s, np.zeros_like(s), np.zeros_like(s))
    newton = _evaluate(z, fit.nodes, fit.newton, no_poles, derivative=False)
    assert np.max(np.abs(newton - ref)) <= 5e-15 * max(1.0, np.max(np.abs(ref)))


def test_evaluation_paths_agree_with_the_pole_terms_written_out():
    """f and f' of a fit by its three evaluation paths (Python scalars for one or two points, one
    matrix product for small sets, a loop over the pole pairs for large ones) against the pole
    terms summed one by one as β(γ/(z − p) + γ̄/(z − p̄)), toward the junction and inside."""
    from poroslide.contact import lightning

    fit = fit_harmonic(0.8, lambda z: z.real * np.abs(z) ** 2, Resolution(35, 35))
    rng = np.random.default_rng(2)
    z = np.concatenate([1j * (1 - np.geomspace(1e-12, 1e-2, 40)) + 1e-13,
                        (rng.random(3000) - 0.8) * 0.6 + 1j * rng.random(3000) * 0.99])
    n, c = len(fit.poles), fit.coef.real[fit.H.shape[1] + 1 :]  # the pairs' c₁, then their c₂
    gamma = fit.beta * (c[:n] + 1j * c[n:])
    R, Rc = 1.0 / (z[:, None] - fit.poles), 1.0 / (z[:, None] - np.conj(fit.poles))
    poles_f = R @ gamma + Rc @ np.conj(gamma)
    poles_d = -(R * R) @ gamma - (Rc * Rc) @ np.conj(gamma)
    no_poles = (fit.poles.imag, np.zeros(n), np.zeros(n))
    poly_f, poly_d = lightning._evaluate(z, fit.nodes, fit.newton, no_poles, derivative=True, both=True)
    ref_f, ref_d = poly_f + poles_f, poly_d + poles_d
    scale_f, scale_d = np.maximum(1.0, np.abs(ref_f)), np.maximum(1.0, np.abs(ref_d))
    # Python scalars, matrix product (twice), loop over the pairs
    for idx in (slice(0, 1), slice(0, 2), slice(0, 40), slice(40, 130), slice(None)):
        f, d = fit.analytic_and_derivative(z[idx])
        assert np.max(np.abs(f - ref_f[idx]) / scale_f[idx]) <= 2e-15, idx
        assert np.max(np.abs(d - ref_d[idx]) / scale_d[idx]) <= 2e-15, idx
    assert len(z) * n > lightning.POLE_MATRIX_MAX >= 130 * n and lightning.SCALAR_MAX >= 2


def test_derivative_of_the_fit_matches_finite_differences():
    sol = solve_unit(0.7)
    z = np.array([-0.3 + 0.2j, 0.4 - 0.1j])
    h = 1e-6
    gx, gy = sol.grad_P(z)
    np.testing.assert_allclose(gx, (sol.P(z + h) - sol.P(z - h)) / (2 * h), rtol=1e-7)
    np.testing.assert_allclose(gy, (sol.P(z + 1j * h) - sol.P(z - 1j * h)) / (2 * h), rtol=1e-7)


# ---- the unit problem --------------------------------------------------------------------

@pytest.mark.parametrize("zeta", [0.95, 0.7, 0.5])
def test_unit_solution_solves_the_poisson_problem(zeta):
    sol = solve_unit(zeta)
    # P = 0 on the boundary, to the reported residual
    t = np.linspace(-np.pi, np.pi, 2001)
    zb = domain.polar_radius(t, zeta) * np.exp(1j * t)
    assert np.max(np.abs(sol.P(zb))) <= RESIDUAL_SAFETY * sol.residual and sol.residual < 1e-12
    # −∇²P = 8x inside (five-point stencil)
    z = np.array([0.2 + 0.1j, -0.3 * zeta + 0.3j, -0.5 * zeta])
    h = 1e-3
    lap = (sol.P(z + h) + sol.P(z - h) + sol.P(z + 1j * h) + sol.P(z - 1j * h) - 4 * sol.P(z)) / h**2
    np.testing.assert_allclose(-lap, 8 * z.real, atol=1e-5)


@pytest.mark.parametrize("zeta", [0.999, 0.9, 0.7, 0.56, 0.45])
def test_minimiser_is_interior_on_the_axis_in_the_trailing_half(zeta):
    sol = solve_unit(zeta)
    assert -zeta < sol.x_min < 0 and sol.P_min < 0
    ratio, where = off_axis_minimum(sol, n=80)
    assert ratio >= sol.V * (1 - 1e-12)
    # locally a minimum across the axis too
    y = 1e-3
    r = lambda z: (1 - abs(z) ** 2) / -sol.P(np.array([z]))[0]
    assert r(sol.x_min + 1j * y) > sol.V and r(sol.x_min + 1e-3) > sol.V and r(sol.x_min - 1e-3) > sol.V


def test_area_integral_of_P_by_two_independent_quadratures():
    sol = solve_unit(0.6)
    zz, w = quadrature.area_rule_upper(0.6)
    assert 2 * np.sum(w * sol.P(zz)) == pytest.approx(sol.IP, rel=1e-11)


def test_disk_limit_is_the_closed_form():
    sol = solve_unit(1.0)
    z = np.array([0.3 + 0.4j, -0.5 - 0.1j])
    np.testing.assert_allclose(sol.P(z), pressure_circular(z.real, z.imag, 1.0), rtol=1e-15)
    assert sol.V == 1.0 and sol.IP == 0.0


def test_no_contact_below_zeta_inf():
    zi = zeta_limit()
    assert 0.3915 < zi < 0.3916
    with pytest.raises(ContactSolverError, match="zeta_inf"):
        solve_unit(zi - 0.01)


# ---- the branch --------------------------------------------------------------------------

def test_paper_check_value_zeta_at_pe_50():
    r = poroslide.contact_at_peclet(50.0)
    assert r.success and abs(r.zeta - 0.56) <= 0.01


@pytest.mark.parametrize("pe", [1.5, 10.0, 300.0])
def test_contact_satisfies_its_defining_conditions(pe):
    r = poroslide.contact_at_peclet(pe)
    assert r.success and r.error <= 1e-10
    assert r.pe == pytest.approx(pe, rel=1e-10)
    # V = Pe ā² at the target differs from the unit solve's V by its miss of the target (≤ rtol)
    assert abs(r.force_balance()) <= 1e-10
    assert r.vbar == pytest.approx(r.pe * r.abar, rel=1e-14)
    # σ̄ ≥ 0 in the contact and just touches 0 at the interior point (x_min ā, 0)
    th = np.linspace(-np.pi, np.pi, 181)
    s = np.linspace(0, 1, 120)[1:-1]
    rho = domain.polar_radius(th, r.zeta)[:, None] * s[None, :] * r.abar
    x, y = rho * np.cos(th)[:, None], rho * np.sin(th)[:, None]
    assert r.stress(x, y).min() > -1e-10
    xm = r.unit.x_min * r.abar
    assert abs(r.stress(xm, 0.0)) < 1e-10
    # p̄ = 0 on the contact line, and the front arc is a circle of radius ā
    xl, yl = r.contact_line(400)
    assert np.max(np.abs(r.unit.P((xl + 1j * yl) / r.abar))) < 1e-12
    front = xl >= 0
    np.testing.assert_allclose(np.hypot(xl[front], yl[front]), r.abar, rtol=1e-14)


def test_branch_is_monotone():
    pes = np.geomspace(1.001, 1e4, 15)
    rs = [poroslide.contact_at_peclet(p, rtol=1e-8) for p in pes]
    zeta = np.array([r.zeta for r in rs])
    abar = np.array([r.abar for r in rs])
    assert (np.diff(zeta) < 0).all() and (np.diff(abar) < 0).all()
    assert (zeta > zeta_limit()).all()


def test_continuity_at_pe_1_from_above():
    """ζ, ā → 1 and the fields → the closed form; the expansion matches the solver in the overlap."""
    x, y = np.array([0.5, -0.5, -0.9, 0.1]), np.array([0.0, 0.3, 0.0, -0.8])
    for pe in [1 + 1e-4, 1 + 1e-5, 1 + 2e-6]:
        r = poroslide.contact_at_peclet(pe)
        w = np.sqrt(1 - r.zeta)
        rep = np.finfo(float).eps / w**2  # relative rounding of 1 − ζ and 1 − ā in double
        rep += r.errors["zeta"] / (2 * w**2)  # w = √(1 − ζ) from the ζ the result vouches for
        assert r.status == 0
        assert (r.pe - 1) / w == pytest.approx(2.0, rel=5 * w + rep)  # Pe − 1 = 2w + O(w²)
        assert (1 - r.abar) / w**2 == pytest.approx(2 / (3 * np.pi), rel=10 * w + 10 * rep)
        np.testing.assert_allclose(r.pressure(x, y), pressure_circular(x, y, 1.0), atol=10 * w)
        np.testing.assert_allclose(r.stress(x, y), stress_circular(x, y, 1.0), atol=10 * w)
    below = poroslide.contact_at_peclet(PE_ASYMPTOTIC * 0.99 + 1)
    above = poroslide.contact_at_peclet(PE_ASYMPTOTIC * 1.01 + 1)
    assert below.status == 2 and above.status == 0
    expansion = _asymptotic_result(above.pe)  # the expansion, just past where it hands over
    assert above.zeta == pytest.approx(expansion.zeta, abs=1e-15)
    assert above.abar == pytest.approx(expansion.abar, abs=1e-15)


def test_pe_one_plus_1e_minus_9():
    r = poroslide.contact_at_peclet(1 + 1e-9)
    assert r.success and r.status == 2
    assert 0 <= 1 - r.zeta < 1e-18 and 0 <= 1 - r.abar < 1e-18
    assert r.pe == 1 + 1e-9


def test_pe_at_or_below_1_is_the_circular_contact():
    for pe in [1e-6, 0.5, 1.0]:
        r = poroslide.contact_at_peclet(pe)
        assert (r.zeta, r.abar, r.vbar, r.status) == (1.0, 1.0, pe, 1)
        assert r.J == pytest.approx(np.pi * pe / 12, rel=1e-15)
        np.testing.assert_allclose(r.stress(0.3, -0.2), stress_circular(0.3, -0.2, pe), rtol=1e-15)


def test_hard_case_pe_1e4_reports_its_error():
    r = poroslide.contact_at_peclet(1e4)
    assert r.success and r.error <= 1e-10 and r.residual < 1e-12
    assert r.pe == pytest.approx(1e4, rel=1e-10)


def test_near_zeta_inf_the_solver_says_it_cannot_reach_rtol():
    """At Pe = 1e12 = PE_MAX (ζ − ζ∞ ≈ 6e-5, min P ≈ −1e-8) rtol = 1e-10 is out of reach: success is False."""
    r = poroslide.contact_at_peclet(1e12)
    assert not r.success and r.status == 3 and r.error > 1e-10
    assert "zeta_inf" in r.message
    assert r.zeta - zeta_limit() < 1e-4


def test_velocity_and_peclet_parametrizations_agree():
    r = poroslide.contact_at_velocity(20.0)
    q = poroslide.contact_at_peclet(r.pe)
    assert r.vbar == pytest.approx(20.0, rel=1e-10)
    assert q.zeta == pytest.approx(r.zeta, rel=1e-9) and q.abar == pytest.approx(r.abar, rel=1e-9)
    assert poroslide.contact_at_velocity(0.5).pe == 0.5


def test_contact_at_zeta_is_consistent_with_the_root_find():
    r = poroslide.contact_at_peclet(7.0)
    q = contact_at_zeta(r.zeta)
    assert q.pe == pytest.approx(7.0, rel=1e-9) and q.abar == pytest.approx(r.abar, rel=1e-12)


def test_lift_and_J_integrals():
    r = poroslide.contact_at_peclet(30.0)
    # lift = ∫∫ p̄ = π/2 − ∫∫ (ā² − r̄²) by force balance
    network = r.abar**4 * domain.integral_network(r.zeta)
    assert r.lift == pytest.approx(np.pi / 2 - network, rel=1e-12)
    assert r.lift > 0 and r.lift_error < 1e-10
    # J against the slice area rule (independent of J's contour form) and a midpoint rule (error ~h²)
    J_fine = r.vbar * r.abar**6 * _abs_moment_slices(r.unit, n=24, n_samples=60)
    assert abs(r.J - J_fine) <= r.J_error * r.J and r.J_error <= 1e-10
    assert r.J == pytest.approx(J_fine, rel=1e-12)
    n_th, n_r = 1200, 600
    th = (np.arange(n_th) + 0.5) / n_th * np.pi
    rho = domain.polar_radius(th, r.zeta)
    u = (np.arange(n_r) + 0.5) / n_r
    R = rho[:, None] * u[None, :] * r.abar
    x, y = R * np.cos(th)[:, None], R * np.sin(th)[:, None]
    J_mid = 2 * np.sum(np.abs(r.pressure(x, y) * x) * R * rho[:, None] * r.abar) * (np.pi / n_th) / n_r
    assert r.J == pytest.approx(J_mid, rel=1e-5)


@pytest.mark.parametrize("zeta", [0.999999, 0.9999, 0.99, 0.95, 0.87, 0.8, 0.7, 0.55, 0.45, 0.393])
def test_contour_form_of_J_matches_the_slice_area_rule(zeta):
    """J by boundary integrals only (Green's identities on D and on D− = {P < 0}, `_abs_moments`)
    against the rule it replaced, which integrates D− as an area in slices (n = 24, 60 samples
    per slice), from next to the disk to next to ζ∞; the error bound `err_J` covers the
    difference, and the coarser rule of the bound is itself close."""
    from poroslide.contact.unit import J_NODES, J_NODES_CHECK, _abs_moments

    sol = solve_unit(zeta, Resolution.for_rtol(1e-10))
    area = _abs_moment_slices(sol, n=24, n_samples=60)
    (J, dropped), (J_check, _) = _abs_moments(sol, (J_NODES, J_NODES_CHECK))
    assert J == sol.J and abs(J - area) <= sol.err_J
    assert abs(J - area) <= 5e-15 and abs(J_check - area) <= 5e-14
    assert 0.0 <= dropped <= 1e-14


@pytest.mark.parametrize("zeta", [0.9999, 0.95, 0.7, 0.45, 0.393])
def test_boundary_form_of_the_whole_moment_matches_the_area_rule(zeta):
    """∫∫_D |x| P dA by Green's identity on the boundary (what J uses) against the polar area
    rule it replaced (Gauss panels in θ and r, ~150 000 points at n = 24), and the polynomial
    part's closed form against the area rule alone."""
    from poroslide.contact.unit import _whole_moment, _whole_moment_polar

    sol = solve_unit(zeta, Resolution(35, 35))
    area = _whole_moment_polar(sol, n=24)
    assert abs(_whole_moment(sol) - area) <= 1e-15
    assert abs(_whole_moment(sol, n=10) - area) <= 1e-15

    poly = types.SimpleNamespace(  # P = −x|s|² alone (h = 0)
        zeta=zeta, P=lambda z: -z.real * np.abs(z) ** 2,
        grad_P=lambda z: (-3 * z.real**2 - z.imag**2, -2 * z.real * z.imag))
    assert _whole_moment(poly) == pytest.approx(_whole_moment_polar(poly, n=24), abs=1e-15)


def test_result_is_immutable_and_fields_vanish_outside():
    r = poroslide.contact_at_peclet(3.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.zeta = 0.5
    assert r.pressure(2.0, 0.0) == 0.0 and r.stress(0.0, 1.5) == 0.0
    assert r.pressure(np.zeros((2, 3)), 0.1).shape == (2, 3)


# ---- input checks --------------------------------------------------------------------------

@pytest.mark.parametrize("pe", [0.0, -1.0, np.nan, np.inf, 2e12, 1e308])
def test_contact_at_peclet_rejects_bad_pe(pe):
    with pytest.raises(ValueError, match=r"^pe must"):
        poroslide.contact_at_peclet(pe)


@pytest.mark.parametrize("pe", ["fast", "50", [2.0, 3.0], 1j, None, True, np.array([2.0])])
def test_contact_at_peclet_rejects_non_real_pe(pe):
    with pytest.raises(TypeError, match=r"^pe must be a real number"):
        poroslide.contact_at_peclet(pe)


@pytest.mark.parametrize("rtol", [0.0, 1e-16, 0.5, np.nan])
def test_rtol_out_of_range(rtol):
    with pytest.raises(ValueError, match=r"^rtol must"):
        poroslide.contact_at_peclet(2.0, rtol=rtol)


def test_rtol_must_be_a_number():
    with pytest.raises(TypeError, match=r"^rtol must be a real number"):
        poroslide.contact_at_peclet(2.0, rtol="1e-8")


def test_contact_at_velocity_rejects_bad_vbar():
    with pytest.raises(ValueError, match=r"^vbar must be finite and > 0, got -2.0"):
        poroslide.contact_at_velocity(-2.0)


def test_fields_reject_nan_points():
    r = poroslide.contact_at_peclet(2.0)
    with pytest.raises(ValueError, match=r"^x must not contain NaN"):
        r.pressure(np.nan, 0.0)


@pytest.mark.parametrize("zeta", [0.95, 0.56, 0.4])
def test_quadrature_rules_integrate_monomials_to_degree_50(zeta):
    """Both rules against the closed-form moments ∫∫_D Re z^n dA of `series.monomial_moments`."""
    from poroslide.contact.series import monomial_moments

    exact = monomial_moments(zeta, 50)
    z, dz = quadrature.boundary_rule(zeta)
    zz, w = quadrature.area_rule_upper(zeta)
    for n in range(51):
        assert (np.sum(z**n * np.conj(z) * dz) / 2j).real == pytest.approx(exact[n], abs=1e-14)
        assert 2 * np.sum(w * (zz**n).real) == pytest.approx(exact[n], abs=1e-14)
