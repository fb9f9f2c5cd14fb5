"""Exponents per friction regime: exact on power laws, honest SE on noisy ones, regimes kept apart."""

import numpy as np
import pandas as pd
import pytest

from poroslide.pipeline.regimes import regime_exponents, regime_points, shared_exponent


def test_shared_exponent_is_exact_on_a_power_law_with_per_group_prefactors():
    x = np.tile(np.geomspace(1e-3, 1, 7), 3)
    g = np.repeat([50, 200, 600], 7)
    y = np.array([2.0, 5.0, 11.0])[np.repeat([0, 1, 2], 7)] * x**0.37
    e = shared_exponent(x, y, g)
    assert e.exponent == pytest.approx(0.37, rel=1e-12) and e.se < 1e-10 and e.n_groups == 3


def test_standard_error_covers_the_truth_at_the_nominal_rate():
    rng = np.random.default_rng(4)
    x = np.tile(np.geomspace(1e-3, 1, 8), 3)
    g = np.repeat([1, 2, 3], 8)
    z = []
    for _ in range(400):
        y = x**-0.6 * np.exp(0.05 * rng.standard_normal(x.size))
        e = shared_exponent(x, y, g)
        z.append((e.exponent + 0.6) / e.se)
    z = np.abs(z)
    assert 0.62 < np.mean(z < 1) < 0.74 and 0.92 < np.mean(z < 2) < 0.98  # t with 20 dof, binomial error


def test_regimes_separate_the_rise_the_peak_and_the_fall():
    v = np.geomspace(1e-3, 1, 13)
    pe = v / 0.02
    Ft = np.where(pe < 1, np.sqrt(pe), np.where(pe < 3, 1.0 + 0.1 * (pe - 1), 1.2 * (pe / 3) ** -0.5))
    df = pd.DataFrame(dict(load_mN=50.0, v_mm_s=v, Pe=pe, Ft_mN=Ft * 10))
    lab = regime_points(df)
    assert set(lab.loc[lab.Pe < 1, "regime"]) == {"rising"}
    assert lab.loc[lab.Ft_mN.idxmax(), "regime"] == "peak"
    out = regime_exponents(df).set_index("regime")
    assert out.loc["rising", "exponent"] == pytest.approx(0.5, rel=1e-10)
    assert out.loc["falling", "exponent"] == pytest.approx(-0.5, rel=1e-10)


def test_too_few_points_give_nan_not_a_number_from_nothing():
    df = pd.DataFrame(dict(load_mN=50.0, v_mm_s=[1e-3, 2e-3], Pe=[0.1, 0.2], Ft_mN=[1.0, 1.4]))
    out = regime_exponents(df).set_index("regime")
    assert np.isnan(out.loc["rising", "exponent"]) and out.loc["rising", "n_points"] == 2
    with pytest.raises(ValueError, match="x > 0"):
        shared_exponent([0, 1, 2], [1, 2, 3], [1, 1, 1])


def test_peak_vertex_finds_the_maximum_of_a_log_parabola_between_the_points():
    from poroslide.pipeline.regimes import peak_vertex

    v = np.geomspace(1e-3, 1, 10)
    Ft = np.exp(3.0 - 0.4 * (np.log(v) - np.log(0.0137)) ** 2)
    vp, Fp, how = peak_vertex(v, Ft)
    assert how == "vertex" and vp == pytest.approx(0.0137, rel=1e-10) and Fp == pytest.approx(np.exp(3.0), rel=1e-10)
    assert peak_vertex(v, v**0.5)[2] == "none" and np.isnan(peak_vertex(v, v**0.5)[0])


def test_friction_guides_meet_at_a_corner_and_recover_the_slopes():
    """A broken power law (0.5 below, −0.3 above the corner): shared slopes, prefactors per load and the
    corner are recovered exactly, and the two guides of a load are continuous there."""
    from poroslide.pipeline.regimes import friction_guides

    rows = []
    for load, vc, c in [(50.0, 0.01, 20.0), (600.0, 0.005, 300.0)]:
        v = np.geomspace(1e-3, 1, 13)
        ft = np.where(v < vc, c * (v / vc) ** 0.5, c * (v / vc) ** -0.3)
        rows += [dict(load_mN=load, v_mm_s=x, Ft_mN=f, Pe=x / vc) for x, f in zip(v, ft)]
    g = friction_guides(pd.DataFrame(rows), {50.0: 0.04}).set_index("load_mN")
    assert g.exponent_rising.iloc[0] == pytest.approx(0.5, abs=1e-10)
    assert g.exponent_falling.iloc[0] == pytest.approx(-0.3, abs=1e-10)
    for load, vc in [(50.0, 0.01), (600.0, 0.005)]:
        r = g.loc[load]
        assert r.v_corner_mm_s == pytest.approx(vc, rel=1e-8)
        assert r.prefactor_rising * vc**r.exponent_rising == pytest.approx(r.prefactor_falling * vc**r.exponent_falling)
    assert g.loc[50.0, "paper_v_peak_mm_s"] == 0.04 and np.isnan(g.loc[600.0, "paper_v_peak_mm_s"])
