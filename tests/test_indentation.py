"""Static indentation: scales, the creep law and its inversion (MODEL §1)."""

import mpmath as mp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from poroslide import paper
from poroslide.indentation import contact_radius, creep_time, depth_deficit, depth_fraction, static_scales

PAPER, LOADS = paper.MATERIAL, np.array(paper.LOADS)
EPS = np.finfo(float).eps


def exact_u_and_deficit(s: float):
    """u(s) and 1 − u(s) at 50 digits: x − tanh x = s, u = tanh x, 1 − u = 2/(1 + e^{2x})."""
    with mp.workdps(50):
        s = mp.mpf(s)
        x0 = mp.cbrt(3 * s) if s < 1 else s + 1
        x = mp.findroot(lambda x: x - mp.tanh(x) - s, x0)
        return mp.tanh(x), 2 / (1 + mp.exp(2 * x))


S_GRID = np.concatenate([np.logspace(-12, np.log10(300), 181), [0.0493, 0.04931, 2.999, 3.0, 3.001]])


@pytest.mark.parametrize("s", S_GRID)
def test_inversion_matches_mpmath_to_1e14(s):
    """The stated accuracy of depth_fraction (relative 1e-14 for 1e-12 ≤ s ≤ 300), of u and 1 − u."""
    u_ref, d_ref = exact_u_and_deficit(s)
    assert abs(depth_fraction(s) - float(u_ref)) <= 1e-14 * float(u_ref)
    assert abs(depth_deficit(s) - float(d_ref)) <= 1e-14 * float(d_ref)


def test_inversion_limits_and_far_tail():
    assert depth_fraction(0.0) == 0.0 and depth_deficit(0.0) == 1.0
    assert depth_fraction(np.inf) == 1.0 and depth_deficit(np.inf) == 0.0
    s = np.linspace(300, 1000, 701)
    d = depth_deficit(s)
    assert np.isfinite(d).all() and (d >= 0).all() and (np.diff(d) <= 0).all()
    # 1 − u ≈ 2 e^{−2(s+1)} (relative correction O(e^{−2s}), below 1e-260 here) until it leaves the
    # normal range near s ≈ 354; s are integers, so 2(s + 1) is exact and both sides are one exp
    # and a product (a few ulp)
    ok = s < 350
    np.testing.assert_allclose(d[ok], 2 * np.exp(-2 * (s[ok] + 1)), rtol=1e-14)
    assert d[s > 375].max() == 0.0  # below the smallest subnormal
    assert (depth_fraction(s) == 1.0).all()


def test_inversion_is_monotone_across_regime_switches():
    s = np.sort(np.concatenate([np.logspace(-14, 3, 4000), np.linspace(0.04, 0.06, 2001),
                                np.linspace(2.9, 3.1, 2001)]))
    u, d = depth_fraction(s), depth_deficit(s)
    assert (np.diff(u) >= 0).all() and (np.diff(d) <= 0).all()
    # u and d from one x: d = 1 − x or u = 1 − D (one rounding), or u = tanh x and
    # d = 2/(1 + e^{2x}) (tanh and exp within 4 ulp, numpy's SIMD bound, plus two operations):
    # ≤ 4 ulp(u) + 6 ulp(d) + the rounding of the sum
    atol = 4 * np.spacing(u) + 6 * np.spacing(d) + np.spacing(1.0) / 2
    assert np.all(np.abs(u + d - 1.0) <= atol)


def test_small_time_asymptote():
    s = np.logspace(-12, -8, 20)
    # u = x(1 − x²/5 + …), x = (3s)^⅓: the first term left out is (3s)^⅔/5 ≤ 2e-6 at s = 1e-8
    np.testing.assert_allclose(depth_fraction(s), np.cbrt(3 * s), rtol=1e-5)


@settings(max_examples=300, deadline=None)
@given(st.one_of(st.just(0.0), st.floats(min_value=1e-90, max_value=0.999999)))
def test_round_trip_u(u):
    """depth_fraction inverts creep_time (u ≥ 1e-90 keeps s = u³/3 a normal float).

    The inverse is well conditioned (|d ln u/d ln s| ≤ 1/3): depth_fraction's 1e-14 plus a third
    of creep_time's few ulp, within rel=1e-13."""
    s = creep_time(u)
    assert depth_fraction(s) == pytest.approx(u, rel=1e-13, abs=1e-300)


@settings(max_examples=200, deadline=None)
@given(st.floats(min_value=0.0, max_value=1e3), st.floats(min_value=0.0, max_value=1e3))
def test_monotone_property(s1, s2):
    lo, hi = sorted((s1, s2))
    assert depth_fraction(lo) <= depth_fraction(hi)
    assert depth_deficit(lo) >= depth_deficit(hi) >= 0


def test_shapes_are_preserved():
    assert np.shape(depth_fraction(np.zeros((3, 4)))) == (3, 4)
    assert isinstance(depth_fraction(0.5), float)


def test_scales_identities(paper):
    """Closed forms against the library's: ≤ 8 roundings of u = ε/2 on each side (≤ 9e-16 < 1e-15
    where rtol=1e-15; powers and square roots add their ulp, rtol=1e-14 there)."""
    sc = static_scales(Fn=LOADS, **paper)
    R, e0, E, k = paper["R"], paper["e0"], paper["E_tilde"], paper["kappa"]
    np.testing.assert_allclose(sc.a0, (4 * R * e0 * LOADS / (np.pi * E)) ** 0.25, rtol=1e-15)
    np.testing.assert_allclose(sc.a0, np.sqrt(2 * R * sc.delta_inf), rtol=1e-15)
    # Appendix A: τ = (1/2κ) (R e0 Fn/(π Ẽ³))^½ = a0²/(4κẼ)
    np.testing.assert_allclose(sc.tau, np.sqrt(R * e0 * LOADS / (np.pi * E**3)) / (2 * k), rtol=1e-14)
    np.testing.assert_allclose(sc.v_c * sc.tau / sc.a0, 1.0, rtol=1e-15)  # Pe = 1 at v_c, a = a0
    np.testing.assert_allclose(sc.p0, E * sc.a0**2 / (2 * R * e0), rtol=1e-14)
    # the static force balance: ∫∫ Ẽ(a0² − r²)/(2Re0) dA = Fn
    np.testing.assert_allclose(np.pi * E * sc.a0**4 / (4 * R * e0), LOADS, rtol=1e-14)


def test_creep_law_against_darcy_ode(paper):
    """Integrate the thin-film ODE directly: Fn = πRẼδ²/e0 + πR²δ²δ'/(2e0κ)."""
    Fn = 0.2
    R, e0, E, k = paper["R"], paper["e0"], paper["E_tilde"], paper["kappa"]
    sc = static_scales(Fn=Fn, **paper)

    def rhs(t, y):
        d = y[0]
        return [(Fn - np.pi * R * E * d * d / e0) * 2 * e0 * k / (np.pi * R * R * d * d)]

    t_end = 5 * float(sc.tau)
    t0 = 1e-6 * float(sc.tau)
    d0 = float(sc.delta_inf * depth_fraction(t0 / sc.tau))
    t_eval = np.linspace(0.01, 1, 50) * t_end
    sol = solve_ivp(rhs, (t0, t_end), [d0], t_eval=t_eval, rtol=1e-12, atol=1e-22, method="DOP853")
    # the ODE contracts toward δ∞, so its global error is at most the sum of the local ones
    # (rtol 1e-12 per step, a few hundred steps) plus the start's 1e-14: ≤ 1e-9 < rtol
    np.testing.assert_allclose(sol.y[0], sc.delta_inf * depth_fraction(t_eval / sc.tau), rtol=1e-8)


def test_contact_radius_before_and_after_loading(paper):
    sc = static_scales(Fn=0.05, **paper)
    a = contact_radius(np.array([-1.0, 0.0, 1e9]), sc)
    # at t/τ ~ 1e8, u = 1 in double: a = a0 √1 exactly
    assert a[0] == 0 and a[1] == 0 and a[2] == pytest.approx(float(sc.a0), rel=1e-15)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(Fn=-0.1), "Fn"),
        (dict(Fn=0.0), "Fn"),
        (dict(Fn=np.nan), "Fn"),
        (dict(R=0.0), "R"),
        (dict(e0=-1e-6), "e0"),
        (dict(E_tilde=np.inf), "E_tilde"),
        (dict(kappa="x"), "kappa"),
    ],
)
def test_scales_reject_bad_input(paper, kwargs, field):
    args = dict(paper, Fn=0.2)
    args.update(kwargs)
    with pytest.raises(ValueError, match=rf"^{field} must"):
        static_scales(**args)


@pytest.mark.parametrize("bad", [-1.0, np.nan, [0.1, -2.0], "a", 1 + 2j])
def test_inversion_rejects_bad_input(bad):
    with pytest.raises(ValueError, match=r"^s must"):
        depth_fraction(bad)
    with pytest.raises(ValueError, match=r"^s must"):
        depth_deficit(bad)


def test_creep_time_rejects_out_of_range():
    with pytest.raises(ValueError, match=r"^u must be in \[0, 1\)"):
        creep_time(1.0)
