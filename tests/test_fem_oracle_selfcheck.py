"""Self-checks of the independent FEM oracle ``poroslide_oracle.fem_contact``.

These test the oracle itself (exact solution at ζ = 1, measured convergence
orders, a manufactured solution on a ζ < 1 domain, and that the Richardson
error estimate really bounds the error), not the package under test.
"""

import numpy as np
import pytest

from poroslide_oracle import fem_contact as fc

pytestmark = pytest.mark.slow  # the oracle's own checks, with the FEM comparison (CI: pytest -m slow)


# ---------------------------------------------------------------- ζ = 1
def test_zeta_one_exact_solution():
    """P_h → x(1 − r²) like h³ pointwise, IP = 0, V → 1 at (−1, 0)."""
    rng = np.random.default_rng(1)
    r = np.sqrt(rng.random(2000)) * 0.999
    th = rng.random(2000) * np.pi
    q = np.array([r * np.cos(th), r * np.sin(th)])
    exact = q[0] * (1 - r**2)
    setup = fc.make_setup(1.0)
    assert not setup.mollify and setup.x_t < -0.999   # minimiser on ∂D
    errs, sols = [], []
    for L in (4, 5):
        s = fc.solve_unit_fem(1.0, L, setup)
        errs.append(np.abs(s.P(q) - exact).max())
        sols.append(s)
    assert errs[1] < 1e-5
    assert np.log2(errs[0] / errs[1]) > 2.6            # ≈ 3 (measured 3.03)
    for s in sols:
        assert abs(s.IP) < 1e-12                       # exact IP = 0
    assert abs(sols[1].V - 1.0) < 2e-4                 # measured 8e-5
    assert abs(sols[1].V - 1.0) < abs(sols[0].V - 1.0)
    assert sols[1].x_min < -0.999
    # the mean-value point evaluation reproduces P(−0.5, 0) = −0.375, h⁴
    em = [abs(fc.Mollified(s.basis, s.u, -0.5, -0.5, 0.4)(-0.5) + 0.375)
          for s in sols]
    assert em[1] < 1e-7 and em[0] / em[1] > 12, em     # measured 2.4e-8


def test_closed_form_I0():
    """I0 closed form against the FE-free tensor quadrature of 1 − r²."""
    # 1 − r² restricted to D(ζ) via the manufactured quadrature helper:
    zeta = 0.6
    r, wr = np.polynomial.legendre.leggauss(12)
    r, wr = 0.5 * (r + 1), 0.5 * wr
    t, wt = np.polynomial.legendre.leggauss(40)
    t, wt = 0.5 * np.pi * t, 0.5 * np.pi * wt
    R, T = np.meshgrid(r, t)
    W = np.outer(wt, wr) * R
    right = np.sum(W * (1 - R**2))
    x, y = -zeta * R * np.cos(T), R * np.sin(T)
    left = zeta * np.sum(W * (1 - x**2 - y**2))
    assert abs(right + left - fc.I0(zeta)) < 1e-13


# ------------------------------------------------------ ζ = 0.7 sequence
@pytest.fixture(scope="module")
def seq07():
    setup = fc.make_setup(0.7)
    assert setup.target is None and setup.mollify
    return setup, [fc.solve_unit_fem(0.7, L, setup) for L in (3, 4, 5, 6, 7)]


def test_convergence_orders_zeta_07(seq07):
    """Measured orders of IP and V approach 4 (h⁴ log h, curvature jump)."""
    _, sols = seq07
    o_ip = fc.observed_orders([s.IP for s in sols])
    o_v = fc.observed_orders([s.V for s in sols[1:]])
    # measured: IP 3.94 3.96 3.98 ; V (levels 4..7) 3.86 3.92
    assert np.all((o_ip[-2:] > 3.85) & (o_ip[-2:] < 4.15)), o_ip
    assert np.all((o_v > 3.75) & (o_v < 4.15)), o_v
    # the probed (interpolated) minimum is much rougher, but consistent
    for s in sols[2:]:
        assert abs(s.V_interp - s.V) < 1e-5 * s.V
        assert abs(s.x_min_interp - s.x_min) < 1e-3


def test_extrapolation_estimate_contains_finer_result(seq07):
    """Tableau on levels 3–6 vs 4–7: the estimate of the first bounds the
    difference (real problem, no exact solution)."""
    _, sols = seq07
    for key in ("IP", "V"):
        vals = [getattr(s, key) for s in sols]
        b1, e1, _ = fc.richardson(vals[:-1])
        b2, e2, _ = fc.richardson(vals[1:])
        assert abs(b2 - b1) <= e1, (key, b1, b2, e1)
        assert e2 < e1
    ip, eip, _ = fc.richardson([s.IP for s in sols[1:]])
    v, ev, _ = fc.richardson([s.V for s in sols[1:]])
    assert eip < 1e-9 * abs(ip) and ev < 1e-8 * v


def test_minimiser_on_axis_offaxis_scan(seq07):
    """A 2-D scan finds no ratio below the on-axis minimum."""
    _, sols = seq07
    s = sols[2]
    gmin, x, y = fc.offaxis_scan(s, ntheta=60, nrad=40)
    assert gmin >= s.V_interp * (1 - 1e-5)
    assert -0.7 < s.x_min < 0 and fc.dist_to_boundary(s.x_min, 0.7) > 0.1


# ------------------------------------------------------- manufactured
def test_manufactured_solution_and_error_bound():
    """u = (1 − (x/ζ)² − y²)(1 − r²) on D(0.75): orders, and the Richardson
    error estimate bounds the true error of ∫u and of the mean-value point
    value u(−0.4, 0)."""
    zeta, x0 = 0.75, -0.4
    u, f, s, Iex = fc.manufactured(zeta)
    # u really vanishes on the whole boundary
    phi = np.linspace(-0.5 * np.pi, 0.5 * np.pi, 101)
    circle = np.array([np.cos(phi), np.sin(phi)])
    ellipse = np.array([-zeta * np.cos(phi), np.sin(phi)])
    assert np.abs(u(circle)).max() < 1e-14
    assert np.abs(u(ellipse)).max() < 1e-14
    uex = u(np.array([x0, 0.0]))
    rho = 0.9 * fc.dist_to_boundary(x0, zeta)
    Is, Ps = [], []
    for L in (3, 4, 5, 6):
        I, Pm, ev = fc.solve_manufactured(zeta, L, x0, rho)
        Is.append(I)
        Ps.append(Pm)
    errI = np.abs(np.array(Is) - Iex)
    errP = np.abs(np.array(Ps) - uex)
    assert np.all(np.diff(errI) < 0) and np.all(np.diff(errP) < 0)
    oI = np.log2(errI[:-1] / errI[1:])
    oP = np.log2(errP[:-1] / errP[1:])
    assert np.all(oI > 3.8) and np.all(oP > 3.8), (oI, oP)  # 3.94 3.97 3.99
    for vals, ex in ((Is, Iex), (Ps, uex)):
        best, est, _ = fc.richardson(vals)
        assert abs(best - ex) <= est, (best - ex, est)
        assert abs(best - ex) < 1e-10
        assert est < 1e-8


# ------------------------------------------------------- Pe round trip
def test_contact_at_peclet_round_trip():
    """ζ(Pe = 50) reproduces Pe = 50 under an independent extrapolation
    and is close to the paper's ζ ≈ 0.56."""
    c = fc.contact_at_peclet_fem(50.0, levels=(2, 3, 4))
    assert abs(c.zeta - 0.56) < 0.01
    assert c.err_zeta < 1e-5 and c.err_abar < 1e-6
    e = fc.extrapolated(c.zeta, levels=(2, 3, 4))
    assert abs(e.pe - 50.0) <= 5 * e.err_pe + 1e-9, (e.pe, e.err_pe)
    assert abs(e.abar - c.abar) <= c.err_abar + e.err_abar
