"""Friction: the paper's Pe ≤ 1 law and this project's Pe > 1 extension (MODEL §4)."""

import numpy as np
import pytest

import poroslide
from poroslide import friction, paper, sliding
from poroslide.indentation import static_scales

PAPER = paper.MATERIAL
EPS = np.finfo(float).eps


@pytest.mark.parametrize("pe", [0.01, 0.4, 1.0])
def test_reduces_to_the_paper_below_pe_1(pe):
    # closed forms: √(2 J (1+ζ)² ā³/(3π)) with J = π Pe/12 against (√2/3)√Pe, ≤ 12 roundings
    assert friction.friction_ratio_at_peclet(pe) == pytest.approx(sliding.friction_ratio_circular(pe),
                                                                  rel=1e-14)


def test_continuous_at_pe_1():
    """Lipschitz at Pe = 1 with the slope of the disk's law, (√2/6)/√Pe ≈ 0.236 (measured 0.2357 on
    the branch side up to 1 + 1e-5; 0.25 bounds it), to the result's own error bound."""
    at1 = friction.friction_ratio_at_peclet(1.0)
    for d in [1e-9, 1e-7, 1e-5]:
        c = poroslide.contact_at_peclet(1 + d)
        f = friction.friction_ratio(c)
        assert abs(f - at1) <= 0.25 * d + f * friction.friction_ratio_error(c) + 4 * EPS


def test_extension_formula_from_dimensional_energy_balance():
    """(e0/E*)(σf² + α σn²) = G_poro with G_poro = (1/R)∫∫|p x|dA/(π a), Ft = σf A, in SI units."""
    Fn, R, e0, E = 0.6, PAPER["R"], PAPER["e0"], PAPER["E_tilde"]
    sc = static_scales(Fn=Fn, **PAPER)
    a0, p0 = float(sc.a0), float(sc.p0)
    c = poroslide.contact_at_peclet(20.0)
    alpha = friction.alpha_linear(0.002)
    W = p0 * a0**3 * c.J / R  # (1/R) ∫∫ |p x| dA
    G = W / (np.pi * c.abar * a0)
    # the same J on both sides: closed forms, ≤ 12 roundings (p0 a0³ = 2 Fn a0/π through a0)
    assert G == pytest.approx(friction.energy_release_poro(c, Fn, R), rel=1e-14)
    A = c.area * a0**2
    sigma_n = Fn / A
    g_term, a_term = G * (E / 3) / e0, alpha(c.zeta) * sigma_n**2
    sigma_f2 = g_term - a_term
    # the difference amplifies each side's ≤ 16 ε by (g + a)/(g − a); the square root halves it;
    # the same for the library's form
    rel = 16 * EPS * (g_term + a_term) / sigma_f2
    assert np.sqrt(sigma_f2) * A / Fn == pytest.approx(friction.friction_ratio(c, alpha), rel=rel)


def test_G_poro_is_of_order_one_J_per_m2_at_pe_1():
    c = poroslide.contact_at_peclet(1.0)
    G = friction.energy_release_poro(c, 0.2, PAPER["R"])
    # the disk: closed forms on both sides (J = π/12), a few roundings
    assert G == pytest.approx(sliding.energy_release_poro(0.2, PAPER["R"], 1.0), rel=1e-14)
    assert 0.1 < G < 10


def test_closure_errors_are_configuration_errors():
    c = poroslide.contact_at_peclet(50.0)
    with pytest.raises(friction.FrictionClosureError, match=r"sigma_f\^2 would be negative"):
        friction.friction_ratio(c, friction.alpha_linear(10.0))
    with pytest.raises(friction.FrictionClosureError, match=r"vanish at zeta=1"):
        friction.friction_ratio(c, lambda z: 0.01)
    with pytest.raises(friction.FrictionClosureError, match=r">= 0"):
        friction.friction_ratio(c, lambda z: -(1 - z))
    with pytest.raises(ValueError, match=r"^alpha0 must be finite and >= 0"):
        friction.alpha_linear(-1.0)


def test_alpha_reduces_friction_above_pe_1_only():
    alpha = friction.alpha_linear(0.05)
    c1, c10 = poroslide.contact_at_peclet(0.8), poroslide.contact_at_peclet(10.0)
    assert friction.friction_ratio(c1, alpha) == friction.friction_ratio(c1)  # exact: α(1) = 0, √(S − 0)
    assert friction.friction_ratio(c10, alpha) < friction.friction_ratio(c10)
