"""The Pe > 1 contact solver: mathematics of the unit problem, the branch, hard cases, input checks.

Tolerances come from the bound each compared number carries: the result's `errors`, `J_error`,
`lift_error`, the unit solution's `residual`, `err_V`, `err_J`, or, where two computations of
the same function are compared, the rounding of the sums and evaluations involved
(`sum_rounding`, k·ε·scale with k stated), or a Richardson estimate of a discretisation error.
"""

import dataclasses
import types

import numpy as np
import pytest

import poroslide
from poroslide.branch_interp import branch
from poroslide.contact import Resolution, domain, guide, quadrature, solve_unit, zeta_limit
from poroslide.contact.branch import PE_ASYMPTOTIC, SLOPE_SAFETY, _asymptotic_result, contact_at_zeta
from poroslide.contact.dissipation import abs_moment_slices
from poroslide.contact.lightning import fit_harmonic, pole_offsets
from poroslide.contact.unit import (
    RESIDUAL_SAFETY,
    ROUNDING_V,
    ContactSolverError,
    off_axis_minimum,
    relative_errors,
)
from poroslide.sliding import pressure_circular, stress_circular

EPS = np.finfo(float).eps


def sum_rounding(terms) -> float:
    """Bound on the rounding of np.sum(terms), each term formed with a few roundings:
    (⌈log2 N⌉ + 16) ε Σ|term|. numpy adds blocks of up to 128 terms eight-way unrolled (≤ 16
    additions per partial sum, three to join the eight), then pairwise (⌈log2 N⌉ levels); the
    remaining margin covers the roundings in forming each term."""
    a = np.abs(np.asarray(terms)).ravel()
    return float((np.ceil(np.log2(max(a.size, 2))) + 16) * EPS * a.sum())


def newton_scales(z, nodes, newton):
    """(Σ_k |a_k| Π_{j<k} |z − z_j|, the same for the z-derivative of each product): the scales of
    the rounding of the Newton form and of its derivative, evaluated by Horner's scheme (whose
    error is ≤ 2 (degree + 1) ε times them)."""
    prod, dprod = np.ones(len(z)), np.zeros(len(z))
    s_f, s_d = np.full(len(z), abs(newton[0])), np.zeros(len(z))
    for k in range(1, len(newton)):
        t = np.abs(z - nodes[k - 1])
        dprod = dprod * t + prod
        prod = prod * t
        s_f += abs(newton[k]) * prod
        s_d += abs(newton[k]) * dprod
    return s_f, s_d


def root_find_miss(r) -> float:
    """Bound on |ln(Pe_solve/Pe)| for a result of the root find in Pe: its point q is within dq of
    the root (`branch._newton`: dq = (|F| + eF)/slope, stored as SLOPE_SAFETY·dq), and F = ln Pe
    moves at the guide's slope d ln Pe/dq."""
    return guide.load().slope(r._q, 0) * r._dq / SLOPE_SAFETY


def slopes_in_ln_pe(vbar: float) -> tuple[float, float]:
    """(dζ/d ln Pe, d ln ā/d ln Pe) on the branch at v̄, from the shipped interpolant (its slopes are
    good to far better than the 10% margin they are given where used): with u = ln v̄,
    ln Pe = u − ln ā."""
    b = branch()(vbar)
    dlnpe_du = 1.0 - float(b.dabar_du / b.abar)
    return float(b.dzeta_du) / dlnpe_du, float(b.dabar_du / b.abar) / dlnpe_du


# ---- geometry and quadrature ------------------------------------------------------------

@pytest.mark.parametrize("zeta", [1.0, 0.8, 0.56, 0.4])
def test_closed_forms_of_the_domain_match_quadrature(zeta):
    """The rules integrate these polynomials to rounding: the difference is within the rounding
    bound of their sums (the closed forms' few roundings fit in its margin)."""
    z, dz = quadrature.boundary_rule(zeta)
    terms = np.conj(z) * dz / 2j
    assert abs(np.sum(terms).real - domain.area(zeta)) <= sum_rounding(terms)
    zz, w = quadrature.area_rule_upper(zeta)
    terms = 2 * w * (1 - np.abs(zz) ** 2)
    assert abs(np.sum(terms) - domain.integral_network(zeta)) <= sum_rounding(terms)
    terms = 2 * w * zz.real * np.abs(zz) ** 2
    assert abs(np.sum(terms) - domain.integral_x_r2(zeta)) <= sum_rounding(terms)


def test_polar_radius_traces_the_ellipse():
    th = np.linspace(np.pi / 2, 3 * np.pi / 2, 50)
    rho = domain.polar_radius(th, 0.6)
    x, y = rho * np.cos(th), rho * np.sin(th)
    # closed form: ρ, cos, sin, the products, squares and sum are ≤ 16 roundings (16 ε < 1e-14)
    np.testing.assert_allclose((x / 0.6) ** 2 + y**2, 1.0, rtol=1e-14)


# ---- the lightning solver -----------------------------------------------------------------

def test_lightning_converges_root_exponentially():
    """Boundary misfit falls like exp(−c√N): log(residual) is linear in √N with c > 1.

    The misfits are truncation errors, not rounding (the BLAS kernels move them by ~1e-4
    relative): the slope (measured −5.5) and the last misfit (2.6e-12) are claims on the rate."""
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

    def g(z):
        return (z**3 + 1 / (z - 2)).real

    fit = fit_harmonic(0.7, g, Resolution(24, 24))
    rng = np.random.default_rng(0)
    th = rng.uniform(0, 2 * np.pi, 500)
    z = rng.uniform(0, 1, 500) * domain.polar_radius(th, 0.7) * np.exp(1j * th)
    # the sampled misfit's bound (RESIDUAL_SAFETY: the maximum may lie between the samples)
    assert np.max(np.abs(fit(z) - g(z))) <= RESIDUAL_SAFETY * fit.residual
    assert fit.residual < 1e-8  # truncation: the pole at z = 2 limits the polynomial part (measured 1e-9)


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
    Q = _arnoldi_eval(z, fit.H)
    ref = Q @ c
    s = fit.poles.imag
    no_poles = (s, np.zeros_like(s), np.zeros_like(s))
    newton = _evaluate(z, fit.nodes, fit.newton, no_poles, derivative=False)
    # each form sums degree + 1 terms: Horner's scheme in Newton form, rounding ≤ 2 (degree + 1) ε
    # Σ|a_k| Π|z − z_j| (up to 25 times Σ|c_k q_k| near z = 0, measured), and the Arnoldi
    # recurrence and product, ≤ 2 (degree + 1) ε Σ|c_k q_k(z)| (measured: ≤ 0.07 of the sum)
    scale = np.abs(Q) @ np.abs(c) + newton_scales(z, fit.nodes, fit.newton)[0]
    assert np.all(np.abs(newton - ref) <= 2 * (degree + 1) * EPS * scale)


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
    # rounding of sums of 2n pole terms and of Horner's scheme for the degree + 1 polynomial terms
    # (`newton_scales`), for the path tested and the reference each (measured: ≤ 0.02 of it)
    k = 2 * (2 * n + fit.H.shape[1] + 1) * EPS
    s_f, s_d = newton_scales(z, fit.nodes, fit.newton)
    tol_f = k * (s_f + np.abs(R) @ np.abs(gamma) + np.abs(Rc) @ np.abs(gamma))
    tol_d = k * (s_d + np.abs(R * R) @ np.abs(gamma) + np.abs(Rc * Rc) @ np.abs(gamma))
    # Python scalars, matrix product (twice), loop over the pairs
    for idx in (slice(0, 1), slice(0, 2), slice(0, 40), slice(40, 130), slice(None)):
        f, d = fit.analytic_and_derivative(z[idx])
        assert np.all(np.abs(f - ref_f[idx]) <= tol_f[idx]), idx
        assert np.all(np.abs(d - ref_d[idx]) <= tol_d[idx]), idx
    assert len(z) * n > lightning.POLE_MATRIX_MAX >= 130 * n and lightning.SCALAR_MAX >= 2


def test_derivative_of_the_fit_matches_finite_differences():
    sol = solve_unit(0.7)
    z = np.array([-0.3 + 0.2j, 0.4 - 0.1j])
    h = 1e-6
    gx, gy = sol.grad_P(z)
    # central differences: truncation h²|P‴|/6 ~ 1e-11, rounding ≤ 4 ε |P|/h ~ 4e-10, against
    # |∇P| ≥ 0.03 here: ≤ 1.5e-8 relative, within rtol
    np.testing.assert_allclose(gx, (sol.P(z + h) - sol.P(z - h)) / (2 * h), rtol=1e-7)
    np.testing.assert_allclose(gy, (sol.P(z + 1j * h) - sol.P(z - 1j * h)) / (2 * h), rtol=1e-7)


# ---- the unit problem --------------------------------------------------------------------

@pytest.mark.parametrize("zeta", [0.95, 0.7, 0.5])
def test_unit_solution_solves_the_poisson_problem(zeta):
    sol = solve_unit(zeta)
    # P = 0 on the boundary, to the reported residual
    t = np.linspace(-np.pi, np.pi, 2001)
    zb = domain.polar_radius(t, zeta) * np.exp(1j * t)
    # the misfit's bound, plus the rounding of these boundary points (a few ulp, |∇P| ≤ 2) and of P
    assert np.max(np.abs(sol.P(zb))) <= RESIDUAL_SAFETY * sol.residual + 8 * EPS
    assert sol.residual < 1e-12  # truncation at the default resolution (measured ≤ 1.9e-13)
    # −∇²P = 8x inside (five-point stencil): its O(h²) error from Richardson (h and 2h), doubled,
    # plus the rounding 8·4 ε max|P|/h² of the stencil
    z = np.array([0.2 + 0.1j, -0.3 * zeta + 0.3j, -0.5 * zeta])

    def lap(h):
        return (sol.P(z + h) + sol.P(z - h) + sol.P(z + 1j * h) + sol.P(z - 1j * h) - 4 * sol.P(z)) / h**2

    h = 1e-3
    tol = 2 * np.abs(lap(h) - lap(2 * h)) / 3 + 32 * EPS / h**2
    assert np.all(np.abs(-lap(h) - 8 * z.real) <= tol)


@pytest.mark.parametrize("zeta", [0.999, 0.9, 0.7, 0.56, 0.45])
def test_minimiser_is_interior_on_the_axis_in_the_trailing_half(zeta):
    sol = solve_unit(zeta)
    assert -zeta < sol.x_min < 0 and sol.P_min < 0
    ratio, where = off_axis_minimum(sol, n=80)
    assert ratio >= sol.V * (1 - ROUNDING_V)  # the ratio's rounding (library's floor)
    # locally a minimum across the axis too
    y = 1e-3

    def r(z):
        return (1 - abs(z) ** 2) / -sol.P(np.array([z]))[0]

    assert r(sol.x_min + 1j * y) > sol.V and r(sol.x_min + 1e-3) > sol.V and r(sol.x_min - 1e-3) > sol.V


def test_area_integral_of_P_by_two_independent_quadratures():
    """Both integrate the same fitted P (the boundary form is exact for it: g is harmonic), so
    they differ by rounding: the area sum's bound, twice (the boundary sum has fewer terms)."""
    sol = solve_unit(0.6)
    zz, w = quadrature.area_rule_upper(0.6)
    terms = 2 * w * sol.P(zz)
    assert abs(np.sum(terms) - sol.IP) <= 2 * sum_rounding(terms)


def test_disk_limit_is_the_closed_form():
    sol = solve_unit(1.0)
    z = np.array([0.3 + 0.4j, -0.5 - 0.1j])
    # two forms of x(1 − r²), ≤ 4 roundings each, no cancellation at these points: 8 u < 1e-15
    np.testing.assert_allclose(sol.P(z), pressure_circular(z.real, z.imag, 1.0), rtol=1e-15)
    assert sol.V == 1.0 and sol.IP == 0.0  # constants of DiskSolution


def test_no_contact_below_zeta_inf():
    zi = zeta_limit()
    assert 0.3915 < zi < 0.3916  # ζ∞ = 0.391553…; the guide fixes it far better than this window
    with pytest.raises(ContactSolverError, match="zeta_inf"):
        solve_unit(zi - 0.01)


# ---- the branch --------------------------------------------------------------------------

def test_paper_check_value_zeta_at_pe_50():
    r = poroslide.contact_at_peclet(50.0)
    assert r.success and abs(r.zeta - 0.56) <= 0.01


@pytest.mark.parametrize("pe", [1.5, 10.0, 300.0])
def test_contact_satisfies_its_defining_conditions(pe):
    r = poroslide.contact_at_peclet(pe)
    u = r.unit
    assert r.success and r.error <= 1e-10  # rtol, the default
    assert abs(r.pe / pe - 1) <= r.errors["pe"]  # the target, kept (rounding only)
    # V = Pe ā² at the target differs from the unit solve's V by the root find's miss of the
    # target; ā makes the force balance exact (to rounding) for the solve's own V
    dV = abs(r.V - u.V)
    assert dV <= r.V * 1.01 * root_find_miss(r)  # (1.01: e^x − 1 against x at x ≤ 1e-10)
    assert abs(r.force_balance()) <= r.abar**4 * abs(u.IP) * dV + 8 * EPS * 0.5 * np.pi
    assert abs(r.vbar - r.pe * r.abar) <= EPS * r.vbar  # one rounding
    # σ̄ ≥ 0 in the contact and just touches 0 at the interior point (x_min ā, 0): σ̄ =
    # ā²(1 − |s|² + V P), and the fit's ratio (1 − |s|²)/(−P) ≥ V_solve − 2 err_V in D, so σ̄ ≥
    # −ā² |P| (|V − V_solve| + 2 err_V), and at x_min σ̄ = ā² P_min (V − V_solve); plus rounding
    th = np.linspace(-np.pi, np.pi, 181)
    s = np.linspace(0, 1, 120)[1:-1]
    rho = domain.polar_radius(th, r.zeta)[:, None] * s[None, :] * r.abar
    x, y = rho * np.cos(th)[:, None], rho * np.sin(th)[:, None]
    P_max = float(np.max(np.abs(u.P((x + 1j * y) / r.abar))))
    rounding = 16 * EPS * r.abar**2 * (1 + r.V * P_max)
    assert r.stress(x, y).min() >= -(r.abar**2 * P_max * (dV + 2 * u.err_V) + rounding)
    xm = u.x_min * r.abar
    assert abs(r.stress(xm, 0.0)) <= r.abar**2 * abs(u.P_min) * dV + rounding
    # p̄ = 0 on the contact line (to the misfit's bound, plus the rounding of the points: a few
    # ulp, |∇P| ≤ 2), and the front arc is a circle of radius ā (closed form, ≤ 4 roundings)
    xl, yl = r.contact_line(400)
    assert np.max(np.abs(u.P((xl + 1j * yl) / r.abar))) <= RESIDUAL_SAFETY * r.residual + 8 * EPS
    front = xl >= 0
    np.testing.assert_allclose(np.hypot(xl[front], yl[front]), r.abar, rtol=1e-14)


def test_branch_is_monotone():
    """Strictly decreasing beyond the error bounds of neighbouring points."""
    pes = np.geomspace(1.001, 1e4, 15)
    rs = [poroslide.contact_at_peclet(p, rtol=1e-8) for p in pes]
    zeta = np.array([r.zeta for r in rs])
    abar = np.array([r.abar for r in rs])
    e_z = np.array([r.errors["zeta"] for r in rs]) * zeta
    e_a = np.array([r.errors["abar"] for r in rs]) * abar
    assert (np.diff(zeta) < -(e_z[1:] + e_z[:-1])).all() and (np.diff(abar) < -(e_a[1:] + e_a[:-1])).all()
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
    assert (below.method, below.status) == ("expansion", 0) and (above.method, above.status) == ("solve", 0)
    expansion = _asymptotic_result(above.pe)  # the expansion, just past where it hands over
    for name in ("zeta", "abar"):  # each within its own bound of the exact point at this Pe
        a, b = getattr(above, name), getattr(expansion, name)
        assert abs(a - b) <= a * above.errors[name] + b * expansion.errors[name], name


def test_pe_one_plus_1e_minus_9():
    """Exact arithmetic: 1 − ζ = w² ≈ 2.5e-19 is below half an ulp of 1, so ζ and ā round to 1."""
    r = poroslide.contact_at_peclet(1 + 1e-9)
    assert r.success and r.status == 0 and r.method == "expansion"
    assert 0 <= 1 - r.zeta < 1e-18 and 0 <= 1 - r.abar < 1e-18
    assert r.pe == 1 + 1e-9


def test_pe_at_or_below_1_is_the_circular_contact():
    for pe in [1e-6, 0.5, 1.0]:
        r = poroslide.contact_at_peclet(pe)
        assert (r.zeta, r.abar, r.vbar, r.status, r.method) == (1.0, 1.0, pe, 0, "disk")
        # closed forms, ≤ 4 roundings each (8 u < 1e-15)
        assert r.J == pytest.approx(np.pi * pe / 12, rel=1e-15)
        np.testing.assert_allclose(r.stress(0.3, -0.2), stress_circular(0.3, -0.2, pe), rtol=1e-15)


def test_hard_case_pe_1e4_reports_its_error():
    r = poroslide.contact_at_peclet(1e4)
    # rtol met; the misfit (truncation, measured 2.4e-15) far below what rtol needs
    assert r.success and r.error <= 1e-10 and r.residual < 1e-12
    assert abs(r.pe / 1e4 - 1) <= r.errors["pe"]


def test_near_zeta_inf_the_solver_says_it_cannot_reach_rtol():
    """At Pe = 1e12 = PE_MAX (ζ − ζ∞ ≈ 6e-5, min P ≈ −1e-8) rtol = 1e-10 is out of reach: success is False."""
    r = poroslide.contact_at_peclet(1e12)
    assert not r.success and r.status == 1 and r.error > 1e-10
    assert "zeta_inf" in r.message
    assert r.zeta - zeta_limit() < 1e-4


def test_velocity_and_peclet_parametrizations_agree():
    """r is within its bounds of the exact point at v̄ = 20, whose Pe is within r.errors["pe"] of
    r.pe; q within its bounds of the exact point at Pe = r.pe: ζ and ā differ by both bounds plus
    the branch's slope times that Pe error."""
    r = poroslide.contact_at_velocity(20.0)
    q = poroslide.contact_at_peclet(r.pe)
    assert abs(r.vbar / 20.0 - 1) <= r.errors["vbar"]
    dzeta, dlna = slopes_in_ln_pe(r.vbar)
    shift = 1.1 * r.errors["pe"]
    assert abs(q.zeta - r.zeta) <= q.zeta * q.errors["zeta"] + r.zeta * r.errors["zeta"] + abs(dzeta) * shift
    assert abs(np.log(q.abar / r.abar)) <= q.errors["abar"] + r.errors["abar"] + abs(dlna) * shift
    assert poroslide.contact_at_velocity(0.5).pe == 0.5


def test_contact_at_zeta_is_consistent_with_the_root_find():
    """q solves at r's ζ: its Pe is within q.errors["pe"] of the exact Pe(ζ_r), which is within
    |d ln Pe/dζ| ζ r.errors["zeta"] of 7; both ā come from unit solves at ζ_r, each within its
    solve's bound of the exact ā(ζ_r)."""
    r = poroslide.contact_at_peclet(7.0)
    q = contact_at_zeta(r.zeta)
    dzeta, _ = slopes_in_ln_pe(r.vbar)
    assert abs(np.log(q.pe / 7.0)) <= q.errors["pe"] + 1.1 * r.zeta * r.errors["zeta"] / abs(dzeta)
    assert abs(q.abar / r.abar - 1) <= q.errors["abar"] + relative_errors(r.unit)[1]


def test_lift_and_J_integrals():
    r = poroslide.contact_at_peclet(30.0)
    # lift = ∫∫ p̄ = π/2 − ∫∫ (ā² − r̄²) up to the result's force-balance defect (an identity)
    network = r.abar**4 * domain.integral_network(r.zeta)
    assert abs(r.lift - (np.pi / 2 - network)) <= abs(r.force_balance()) + 8 * EPS * 0.5 * np.pi
    assert r.lift > 0 and r.lift_error < 1e-10
    # J against the slice area rule (independent of J's contour form): within J's bound, and,
    # both rules integrating the same unit solution, within that solution's err_J (scaled)
    J_fine = r.vbar * r.abar**6 * abs_moment_slices(r.unit, n=24, n_samples=60)
    assert abs(r.J - J_fine) <= r.J_error * r.J and r.J_error <= 1e-10
    assert abs(r.J - J_fine) <= r.vbar * r.abar**6 * r.unit.err_J + 8 * EPS * r.J

    def J_mid(n_th, n_r):  # midpoint rule in (θ, r/ρ), error O(h²)
        th = (np.arange(n_th) + 0.5) / n_th * np.pi
        rho = domain.polar_radius(th, r.zeta)
        u = (np.arange(n_r) + 0.5) / n_r
        R = rho[:, None] * u[None, :] * r.abar
        x, y = R * np.cos(th)[:, None], R * np.sin(th)[:, None]
        return 2 * np.sum(np.abs(r.pressure(x, y) * x) * R * rho[:, None] * r.abar) * (np.pi / n_th) / n_r

    fine, coarse = J_mid(1200, 600), J_mid(600, 300)
    # Richardson: the fine rule's error ≈ (fine − coarse)/3 (measured: 2.7438e-6 against 2.7435e-6); doubled
    assert abs(r.J - fine) <= 2 * abs(fine - coarse) / 3


@pytest.mark.parametrize("zeta", [0.999999, 0.9999, 0.99, 0.95, 0.87, 0.8, 0.7, 0.55, 0.45, 0.393])
def test_contour_form_of_J_matches_the_slice_area_rule(zeta):
    """J by boundary integrals only (Green's identities on D and on D− = {P < 0}, `_abs_moments`)
    against the rule it replaced, which integrates D− as an area in slices (n = 24, 60 samples
    per slice), from next to the disk to next to ζ∞; the error bound `err_J` covers the
    difference, and the coarser rule of the bound is itself close."""
    from poroslide.contact.dissipation import J_NODES, J_NODES_CHECK, abs_moments

    sol = solve_unit(zeta, Resolution.for_rtol(1e-10))
    area = abs_moment_slices(sol, n=24, n_samples=60)
    (J, dropped), (J_check, _) = abs_moments(sol, (J_NODES, J_NODES_CHECK))
    assert J == sol.J and abs(J - area) <= sol.err_J  # the same computation; the bound
    # the rules integrate the same fitted P: they differ by quadrature error, which the
    # bound's quadrature part |J − J_check| + dropped covers alone, and by the rounding of sums
    # of < 2^16 terms of total size J (`sum_rounding`: 32 ε J; measured ≤ 5 ε J)
    floor = 32 * EPS * J
    assert abs(J - area) <= abs(J - J_check) + dropped + floor
    # the cuts dropped as rounding carry no more than the misfit's share of err_J
    assert 0.0 <= dropped <= RESIDUAL_SAFETY * sol.residual * (2 / 3) * (1 + zeta**2) + floor


@pytest.mark.parametrize("zeta", [0.9999, 0.95, 0.7, 0.45, 0.393])
def test_boundary_form_of_the_whole_moment_matches_the_area_rule(zeta):
    """∫∫_D |x| P dA by Green's identity on the boundary (what J uses) against the polar area
    rule it replaced (Gauss panels in θ and r, ~150 000 points at n = 24), and the polynomial
    part's closed form against the area rule alone."""
    from poroslide.contact.dissipation import _whole_moment, _whole_moment_polar

    sol = solve_unit(zeta, Resolution(35, 35))
    area = _whole_moment_polar(sol, n=24)

    def rounding(s):
        """32 ε ∫∫ |x||P| dA: pairwise sums of ~150 000 area terms (≤ 18 + 16 roundings of
        each, `sum_rounding`) and of the boundary terms, of that total size (the scale from the
        coarser polar rule, n = 14)."""
        absolute = types.SimpleNamespace(zeta=zeta, P=lambda z: np.abs(s.P(z)))
        return 32 * EPS * _whole_moment_polar(absolute, n=14)

    tol = rounding(sol)
    assert abs(_whole_moment(sol) - area) <= tol
    assert abs(_whole_moment(sol, n=10) - area) <= tol

    poly = types.SimpleNamespace(  # P = −x|s|² alone (h = 0)
        zeta=zeta, P=lambda z: -z.real * np.abs(z) ** 2,
        grad_P=lambda z: (-3 * z.real**2 - z.imag**2, -2 * z.real * z.imag))
    assert abs(_whole_moment(poly) - _whole_moment_polar(poly, n=24)) <= rounding(poly)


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
        # the closed form: a binomial sum of n + 1 terms ≤ πζ/(n + 2) in all, and π/2 (right half)
        closed = (n + 16) * EPS * np.pi * (0.5 + zeta / (n + 2))
        terms = z**n * np.conj(z) * dz / 2j
        assert abs(np.sum(terms).real - exact[n]) <= sum_rounding(terms) + closed, n
        terms = 2 * w * (zz**n).real
        assert abs(np.sum(terms) - exact[n]) <= sum_rounding(terms) + closed, n
