"""Pe ≤ 1 closed forms (MODEL §2, paper Appendix C), each checked by quadrature or its defining equation."""

import numpy as np
import pytest
from scipy.integrate import dblquad

from poroslide import paper, sliding
from poroslide.indentation import static_scales

PAPER = paper.MATERIAL
EPS = np.finfo(float).eps


def polar(f, n=64):
    """∫∫ over the unit disk by tensor Gauss (exact for the polynomials here)."""
    r, wr = np.polynomial.legendre.leggauss(n)
    r, wr = 0.5 * (r + 1), 0.5 * wr
    th = np.linspace(0, 2 * np.pi, 2 * n, endpoint=False)
    R, TH = np.meshgrid(r, th, indexing="ij")
    vals = f(R * np.cos(TH), R * np.sin(TH))
    return float(np.sum(wr[:, None] * R * vals) * (2 * np.pi / (2 * n)))


def polar_rounding(f, n=64):
    """Rounding bound of `polar`: (⌈log2 N⌉ + 16) ε ∫∫|f| for its N = 2n² terms (numpy's blocked
    pairwise sum and a few roundings per term; see test_contact.sum_rounding)."""
    return (np.ceil(np.log2(2 * n * n)) + 16) * EPS * polar(lambda x, y: np.abs(f(x, y)), n)


@pytest.mark.parametrize("pe", [1e-3, 0.3, 1.0])
def test_force_balance(pe):
    """The rule is exact for these polynomials: the sums are within their rounding bound."""
    stress = lambda x, y: sliding.stress_circular(x, y, pe)  # noqa: E731
    pressure = lambda x, y: sliding.pressure_circular(x, y, pe)  # noqa: E731
    assert abs(polar(stress) - np.pi / 2) <= polar_rounding(stress)
    assert abs(polar(pressure)) <= polar_rounding(pressure)  # no lift at Pe ≤ 1


def test_pressure_solves_the_darcy_equation():
    """∇²p̄ = −8 v̄ x̄ (v̄ = Pe at ā = 1) inside and p̄ = 0 on r̄ = 1."""
    pe, h = 0.7, 1e-3
    x, y = np.meshgrid(np.linspace(-0.6, 0.6, 7), np.linspace(-0.6, 0.6, 7))

    def p(x, y):
        return sliding.pressure_circular(x, y, pe)

    lap = (p(x + h, y) + p(x - h, y) + p(x, y + h) + p(x, y - h) - 4 * p(x, y)) / h**2
    # p is a cubic, for which the five-point stencil is exact: rounding only, of p (4 ε |p| each,
    # stencil weights summing to 8 in magnitude) and of x ± h (ε |∇p|, |∇p| ≤ 3 pe), over h²
    atol = (32 * EPS * np.max(np.abs(p(x, y))) + 8 * EPS * 3 * pe) / h**2
    np.testing.assert_allclose(lap, -8 * pe * x, rtol=0, atol=atol)
    th = np.linspace(0, 2 * np.pi, 50)
    # on the circle 1 − r² is the rounding of cos² + sin² (cos and sin within 4 ulp): ≤ 16 ε
    np.testing.assert_allclose(p(np.cos(th), np.sin(th)), 0, atol=16 * EPS * pe)


def test_normalized_pressure_matches_dimensional_equation():
    """p̄ from p = v r (a0² − r²) cosθ/(8 R e0 κ) (paper Eq. p_circ) divided by 2Fn/(π a0²).

    This is the check behind the erratum on the paper's Fn-form of p (a factor 4). Closed forms
    on both sides (a0 through two square roots, its fourth power cancels): ≤ 40 ε, within 1e-13.
    """
    Fn, R, e0, k = 0.2, PAPER["R"], PAPER["e0"], PAPER["kappa"]
    sc = static_scales(Fn=Fn, **PAPER)
    a0 = float(sc.a0)
    v = 0.4 * float(sc.v_c)
    pe = v * float(sc.tau) / a0
    x, y = 0.3 * a0, -0.2 * a0
    r2 = x * x + y * y
    p = v * x * (a0**2 - r2) / (8 * R * e0 * k)
    assert p / float(sc.p0) == pytest.approx(float(sliding.pressure_circular(x / a0, y / a0, pe)), rel=1e-13)
    # the paper's printed form Fn/(2π a0²)(1 − r²/a0²) Pe x/a0 is 4 times smaller
    printed = Fn / (2 * np.pi * a0**2) * (1 - r2 / a0**2) * pe * x / a0
    assert p / printed == pytest.approx(4.0, rel=1e-13)


def test_dissipation_integral_and_G_poro():
    """(1/R)∫∫|p x| dA = a0 Fn Pe/(6R) and G_poro = that/(π a0) = Fn Pe/(6πR), by adaptive quadrature."""
    Fn, R = 0.6, PAPER["R"]
    sc = static_scales(Fn=Fn, **PAPER)
    a0, p0, pe = float(sc.a0), float(sc.p0), 0.8

    def integrand(y, x):
        return abs(p0 * sliding.pressure_circular(x / a0, y / a0, pe) * x) / R

    W, err = dblquad(integrand, -a0, a0, lambda x: -np.sqrt(a0**2 - x**2), lambda x: np.sqrt(a0**2 - x**2),
                     epsabs=0, epsrel=1e-11)
    # within the quadrature's own error estimate (plus the closed forms' few roundings)
    rel = err / W + 16 * EPS
    assert W == pytest.approx(a0 * Fn * pe / (6 * R), rel=rel)
    assert W / (np.pi * a0) == pytest.approx(sliding.energy_release_poro(Fn, R, pe), rel=rel)
    assert sliding.dissipation_circular(pe) == pytest.approx(W * R / (p0 * a0**3), rel=rel)


def test_friction_stress_force_and_value_at_pe_1():
    Fn, R, e0, E = 0.2, PAPER["R"], PAPER["e0"], PAPER["E_tilde"]
    sc = static_scales(Fn=Fn, **PAPER)
    pe = np.array([0.1, 0.5, 1.0])
    sigma_f = sliding.friction_stress_circular(E, Fn, R, e0, pe)
    # closed forms (square roots, a0 from static_scales): ≤ 20 ε, within 1e-14
    # energy balance: σf² e0/E* = G_poro with E* = Ẽ/3
    np.testing.assert_allclose(sigma_f**2 * e0 / (E / 3), sliding.energy_release_poro(Fn, R, pe), rtol=1e-14)
    # Ft = σf π a0² = (√2/3) Fn √Pe, ≈ 0.47 Fn at Pe = 1 (the paper's "≈ 0.5")
    np.testing.assert_allclose(sigma_f * np.pi * sc.a0**2 / Fn, sliding.friction_ratio_circular(pe),
                               rtol=1e-14)
    assert sliding.friction_ratio_circular(1.0) == pytest.approx(np.sqrt(2) / 3, rel=1e-15)


def test_peclet_and_critical_velocity():
    sc = static_scales(Fn=0.05, **PAPER)
    vc = sc.v_c  # static_scales is the one place v_c is computed
    # closed forms: v_c (3 roundings), τ = a0²/(4κẼ) (4), Pe = vτ/a (2) and ×3: ≤ 12 roundings of
    # u = ε/2, within 8 ε
    assert float(vc) == pytest.approx(4 * PAPER["E_tilde"] * PAPER["kappa"] / float(sc.a0), rel=8 * EPS)
    assert float(sliding.peclet(vc, sc.a0, sc.tau)) == pytest.approx(1.0, rel=8 * EPS)
    # MODEL §2: Pe = v̄ a0/a
    assert float(sliding.peclet(3 * vc, 0.5 * sc.a0, sc.tau)) == pytest.approx(6.0, rel=8 * EPS)


@pytest.mark.parametrize("pe", [0.0, -0.5, 1.5, np.nan])
def test_circular_forms_reject_pe_outside_0_1(pe):
    with pytest.raises(ValueError, match=r"^pe must"):
        sliding.stress_circular(0.1, 0.1, pe)


def test_peclet_rejects_bad_input():
    with pytest.raises(ValueError, match=r"^v must be finite and > 0"):
        sliding.peclet(-1e-6, 1e-4, 10.0)
    with pytest.raises(ValueError, match=r"^a must be finite and > 0"):
        sliding.peclet(1e-6, 0.0, 10.0)
