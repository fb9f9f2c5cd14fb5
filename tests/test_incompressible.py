"""The incompressible thin-layer bound on a/a0, against a numerical obstacle problem."""

import numpy as np
import pytest
from scipy.optimize import brentq
from scipy.sparse import diags
from scipy.sparse.linalg import spsolve

from poroslide import incompressible as ic
from poroslide import paper
from poroslide.indentation import static_scales

EPS = np.finfo(float).eps

def obstacle_radius(R, k, Fn, n=1200):
    """Contact radius from the discrete obstacle problem: minimise ∫(k/2 p'² − d p) r dr over p ≥ 0
    (d = δ − r²/2R, p(r_max) = 0, the contact radius free) by a primal-dual active-set method, then
    choose δ so that ∫ p dA = Fn. Shares only the equation with the closed form: no detachment
    condition is imposed. Returns (contact radius, δ, grid step h)."""
    a_scale = (96 * R * k * Fn / np.pi) ** (1 / 6)
    r = np.linspace(0.0, 2.0 * a_scale, n + 1)
    h = r[1] - r[0]
    rm = 0.5 * (r[1:] + r[:-1])
    w = h * r
    w[0] = h**2 / 8  # trapezoid weights of r dr at the centre
    c = k * rm / h  # stiffness of each element
    main = np.zeros(n + 1)
    main[:-1] += c
    main[1:] += c
    A = diags([main[:-1], -c[:-1], -c[:-1]], [0, 1, -1], format="csc")  # p(r_max) = 0 eliminated

    def solve(delta):
        b = w[:-1] * (delta - r[:-1] ** 2 / (2 * R))
        active = r[:-1] > 1.5 * np.sqrt(2 * R * delta)  # a start only: the loop settles the set
        for _ in range(n):
            p = np.zeros(n)
            free = ~active
            p[free] = spsolve(A[free][:, free].tocsc(), b[free])
            lam = A @ p - b
            new = lam - main[:-1] * p > 0  # the complementarity function, scaled by the stiffness
            if np.array_equal(new, active):
                break
            active = new
        else:
            raise RuntimeError("active set did not settle")
        assert p.min() >= -1e-12 * p.max() and lam[active].min(initial=0.0) >= -1e-12 * np.abs(b).max()
        return np.append(p, 0.0)

    def force(delta):
        return 2 * np.pi * np.sum(w * solve(delta)) - Fn

    delta = brentq(force, 0.05 * a_scale**2 / R, 0.6 * a_scale**2 / R, xtol=1e-15 * a_scale**2 / R)
    p = solve(delta)
    return r[p > 0].max() + h / 2, delta, h


@pytest.mark.parametrize("interface", ["slip", "stick"])
def test_closed_form_matches_the_obstacle_problem(interface):
    R, e0, Fn = 0.02, 3e-6, 0.2
    mu = 3e6
    k = ic.flux_coefficient(e0, mu, interface)
    a_num, delta_num, h = obstacle_radius(R, k, Fn)
    a = float(ic.contact_radius(R, e0, mu, Fn, interface))
    # the discrete contact line lies in the cell after the last positive node, whose midpoint is
    # returned: within h/2 of it, and the discrete free boundary within h/2 of the exact one
    assert abs(a_num - a) <= h
    # δ converges as h² (measured: 2.3e-6 at n = 1200, 9.3e-6 at 600): Richardson, doubled
    _, delta_coarse, _ = obstacle_radius(R, k, Fn, n=600)
    assert abs(delta_num - a**2 / (4 * R)) <= 2 * abs(delta_num - delta_coarse) / 3


def test_pressure_carries_the_load_and_detaches_smoothly():
    R, e0, mu, Fn = 0.025, 2e-6, 4e6, 0.3
    k = ic.flux_coefficient(e0, mu)
    a = float(ic.contact_radius(R, e0, mu, Fn))
    r = np.linspace(0, a, 20001)
    h = r[1] - r[0]
    p = ic.pressure(r, a, R, k)
    # trapezoid rule: Euler–Maclaurin error h²/12 (f'(a) − f'(0)) for f = 2π p r (f'(a) = 0, f'(0) =
    # 2π p(0)), doubled for the next term and rounding
    assert abs(2 * np.pi * np.trapezoid(p * r, r) - Fn) <= 2 * h**2 / 12 * 2 * np.pi * p[0]
    # one-sided first difference at r = a: error h/2 |p''|, p'' from the last three points, doubled
    p2 = abs(p[-1] - 2 * p[-2] + p[-3]) / h**2
    assert p[-1] == 0 and abs(np.gradient(p, r)[-1]) <= h * p2
    # the thin-layer equation k ∇²p = −(δ − r²/2R) with δ = a²/4R, by finite differences: p is a
    # quartic in r, so the truncation is h²-small (~1e-10 relative); rounding dominates: p to 4 ε,
    # each central difference divides by h (two of them), 1/r and r· together ≤ 2
    lap = np.gradient(r * np.gradient(p, r), r)[1:-1] / r[1:-1]
    atol = 2 * 4 * EPS * k * p.max() / h**2
    source = -(a**2 / (4 * R) - r[1:-1][100:-100] ** 2 / (2 * R))
    assert np.allclose(k * lap[100:-100], source, rtol=0, atol=atol)


def test_ratio_scales_as_load_to_minus_one_twelfth():
    loads = np.array([0.01, 0.1, 1.0])
    ratio, _ = ic.bound_ratio(0.02, 3e-6, 30e6, loads)
    # closed form (powers): a few roundings each, within 1e-13
    np.testing.assert_allclose(ratio[1:] / ratio[:-1], 10 ** (-1 / 12), rtol=1e-13)


def test_paper_values_are_matched_in_scaling():
    """Against the paper's Perriot values: same load dependence, values within 10 %."""
    ratio, a = ic.bound_ratio(paper.R, paper.E0, paper.E_TILDE, np.array(paper.LOADS))
    target = np.array(paper.A_OVER_A0_INCOMPRESSIBLE)
    assert np.all(np.abs(ratio / target - 1) < 0.10)
    assert np.all(a / paper.E0 > 15)  # thin layer: a ≫ e0
    a0 = static_scales(paper.R, paper.E0, paper.E_TILDE, 1.0, np.array(paper.LOADS)).a0
    np.testing.assert_allclose(ratio, a / a0)  # the same quotient: a rounding or two (rtol 1e-7)


def test_shear_modulus_and_bad_input():
    assert float(ic.shear_modulus(43e6, 0.45)) == pytest.approx(43e6 * 0.1 / 1.1, rel=1e-15)  # ≤ 4 roundings
    with pytest.raises(ValueError, match="nu must lie"):
        ic.shear_modulus(43e6, 0.5)
    with pytest.raises(ValueError, match="interface must be one of"):
        ic.contact_radius(0.02, 3e-6, 1e6, 0.1, interface="glued")
    with pytest.raises(ValueError, match="Fn"):
        ic.contact_radius(0.02, 3e-6, 1e6, -0.1)


# --- the finite layer and the thin-layer limit's range of validity ------------------------------------

def transfer_compliance(s, nu):
    """C(s) of a bonded layer (unit thickness and μ) from the elasticity equations of one Fourier mode,
    integrated across the layer as a first-order system y' = A y, y = (U, W, T, S) (u_x = U sin kx,
    u_z = W cos kx, σ_xz = T sin kx, σ_zz = S cos kx): U = W = 0 at the substrate, T = 0 and S = −1
    at the surface. Shares nothing with the closed form but the problem."""
    from scipy.linalg import expm

    lam, k = 2 * nu / (1 - 2 * nu), s  # λ/μ
    A = np.array([[0, k, 1, 0],
                  [-lam * k / (lam + 2), 0, 0, 1 / (lam + 2)],
                  [k * k * (lam + 2) - k * k * lam**2 / (lam + 2), 0, 0, k * lam / (lam + 2)],
                  [0, 0, -k, 0]], float)
    M = expm(A)
    T0, S0 = np.linalg.solve(M[2:, 2:], [0.0, -1.0])
    W = M[1, 2:] @ [T0, S0]
    return -W * (2 / (1 - nu)) * k / 2  # w̃ = 2 C p̃ / (E* k), E* = 2μ/(1 − ν)


@pytest.mark.parametrize("nu", [0.3, 0.45, 0.4999])
def test_layer_compliance_solves_the_elasticity_equations(nu):
    s = np.array([0.05, 0.3, 1.0, 2.0, 4.0])
    C = ic.layer_compliance(s, nu) + 1
    # the transfer matrix grows as e^{2s}: it loses cond ~ e^{2s}/(λ + 2) of ε; 1e-9 covers s = 4 a hundred
    # times
    np.testing.assert_allclose(C, [transfer_compliance(x, nu) for x in s], rtol=1e-9)


def test_layer_compliance_has_the_half_space_and_the_thin_layer_limits():
    s = np.array([1e-3, 1e-2])
    # next terms are O(s²) relative: below 2 s² here
    np.testing.assert_allclose(ic.layer_compliance(s, 0.5) + 1, 2 * s**3 / 3, rtol=2 * s[-1] ** 2)
    nu = 0.45
    np.testing.assert_allclose(ic.layer_compliance(s, nu) + 1, s * (1 - 2 * nu) / (2 * (1 - nu) ** 2),
                               rtol=2 * s[-1])  # O(s) relative for a compressible film
    # the half-space beyond a few e0: C − 1 ≈ −4s² e^{−2s}/κ (κ = 3 − 4ν), here below 5 s² e^{−2s}
    assert 0 < -ic.layer_compliance(20.0, nu) < 5 * 20.0**2 * np.exp(-40.0)


def test_finite_layer_contact_tends_to_hertz_as_the_cube_of_a_over_e0():
    """A contact much smaller than the film is Hertz's, 4E*a³/3R = Fn; the substrate stiffens it by a
    relative (a/e0)³ term: the excess over Hertz, divided by (a/e0)³, is one constant (next order
    a/e0 relative: 3 % here, asked to 10 %)."""
    for nu in (0.5, 0.45):
        hertz = 8 / (3 * (1 - nu))
        excess = [(ic.layer_load(x, nu) / hertz - 1) / x**3 for x in (0.01, 0.03)]
        assert 0 < excess[0] < 1 and excess[1] == pytest.approx(excess[0], rel=0.1)


def test_finite_layer_contact_is_converged_in_its_nodes():
    # the default nodes against twice as many: the discretization error, far below the 10 % of the
    # validity range and the 0.005 of the paper's rounding
    for x in (5.0, 30.0):
        for nu in (0.5, 0.45):
            assert ic.layer_load(x, nu) == pytest.approx(ic.layer_load(x, nu, n=12 * int(x) + 240), rel=1e-6)


def test_finite_layer_gives_the_papers_perriot_values():
    """Perriot's layered model, as the paper computes its bound: 0.60, 0.55, 0.50 at 50, 200, 600 mN,
    two digits, so within half a unit of the second digit (0.005), plus the computation's own 1e-6."""
    got = [ic.finite_ratio(paper.R, paper.E0, paper.E_TILDE, F, nu=paper.NU) for F in paper.LOADS]
    np.testing.assert_allclose(got, paper.A_OVER_A0_INCOMPRESSIBLE, rtol=0, atol=0.005 + 1e-6)


def test_validity_range_is_where_the_thin_layer_error_reaches_the_tolerance():
    """The thin-layer a/a0 is high by ≈ 2/(a/e0); `VALID_A_OVER_E0` is where that error falls to
    `TOLERANCE` (measured 19.71, rounded up to 20): within half a unit of a/e0 of it."""
    x = ic.VALID_A_OVER_E0
    at, below = ic.thin_layer_error(x), ic.thin_layer_error(x - 0.5)
    assert at <= ic.TOLERANCE < below
    err = [ic.thin_layer_error(v) for v in (8.0, 40.0)]
    assert err[0] > below and err[1] < at  # falls with a/e0
    assert 0 < err[1] * 40 < 2 and 1.5 < err[0] * 8 < 2.5  # ≈ 2/(a/e0) (1.8 at 40, 2.4 at 8)
    # outside the range the thin-layer "bound" even exceeds the static contact: a/a0 > 1 below a/e0 ≈ 9.4
    mu = float(ic.shear_modulus(1.0, 0.45))
    assert float(ic.bound_ratio(1.0, 1.0, 1.0, np.pi * mu * 9.0**6 / 32)[0]) > 1
    np.testing.assert_array_equal(ic.is_valid(np.array([19.9, 20.0, 35.0]) * 3e-6, 3e-6), [False, True, True])


def test_bounds_table_gets_its_range_of_validity():
    """The table's `valid` is a/e0 ≥ VALID_A_OVER_E0, and its measured thin-layer excess is within the
    tolerance exactly there (thin_error is `thin_layer_error` at that load, to the root finds' 1e-9)."""
    import pandas as pd

    from poroslide.pipeline.derived.analysis import incompressible_validity
    from poroslide.pipeline.derived.report_tables import incompressible_bounds

    R, e0, E = 5e-3, 10e-6, 43e6  # a small sphere on a thick film: contacts 8 and 22 film thicknesses wide
    t = incompressible_validity(incompressible_bounds(R, e0, E, [20.0, 10000.0]), R, e0, E)
    assert isinstance(t, pd.DataFrame) and t.valid.tolist() == [False, True]
    np.testing.assert_allclose(t.a_over_e0, t.a_um * 1e-6 / e0, rtol=1e-15)
    assert t.thin_error[0] > ic.TOLERANCE >= t.thin_error[1] > 0
    assert t.thin_error[1] == pytest.approx(ic.thin_layer_error(t.a_over_e0[1]), rel=1e-6)
    # the thin-layer "bound" above the static contact
    assert (t.a_over_a0_finite < 1).all() and t.a_over_a0[0] > 1


def test_finite_layer_refuses_contacts_wider_than_its_kernel_and_the_table_skips_them():
    from poroslide.pipeline.derived.analysis import incompressible_validity
    from poroslide.pipeline.derived.report_tables import incompressible_bounds

    with pytest.raises(ValueError, match="a/e0 must lie"):
        ic.layer_load(ic.X_MAX, 0.5)
    R, e0, E = 0.05, 0.2e-6, 43e6  # a large sphere on a very thin film: a/e0 ≈ 600
    t = incompressible_validity(incompressible_bounds(R, e0, E, [600.0]), R, e0, E)
    assert t.a_over_e0[0] > ic.FINITE_MAX_A_OVER_E0 and t.valid[0] and np.isnan(t.thin_error[0])
