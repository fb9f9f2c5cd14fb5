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
