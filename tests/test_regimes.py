"""Exponents per friction regime: exact on power laws, honest SE on noisy ones, regimes kept apart."""

import numpy as np
import pandas as pd
import pytest

from poroslide.pipeline.derived.regimes import regime_exponents, regime_points, shared_exponent

EPS = np.finfo(float).eps


def exact_fit_error(A, b, x):
    """(bound on ‖Δx‖₂, bound on the SE of x[0]) of least squares A x ≈ b on exact data (zero
    residual but for rounding), x the computed solution.

    Backward-stable least squares solves a problem with ‖ΔA‖ ≤ m n ε ‖A‖ and ‖Δb‖ ≤ m n ε ‖b‖
    (Higham, Thm 20.3, constants as stated); the data b = ln y carry their own rounding, ≤ (3 +
    |b_i|) ε (the power law and the log). To first order Δx = A⁺(Δb + δb − ΔA x), so ‖Δx‖ ≤
    (m n ε (σ_max ‖x‖ + ‖b‖) + ‖δb‖)/σ_min. The residual of exact data is at most
    ‖δb‖ + m n ε ‖b‖ + σ_max (‖Δx‖ + m n ε ‖x‖), and SE(x₀) = √((AᵀA)⁻¹₀₀ RSS/(m − n)) with
    √((AᵀA)⁻¹₀₀) ≤ 1/σ_min."""
    m, n = A.shape
    sv = np.linalg.svd(A, compute_uv=False)
    mn = m * n * EPS
    db = np.linalg.norm((3 + np.abs(b)) * EPS)
    dx = (mn * (sv[0] * np.linalg.norm(x) + np.linalg.norm(b)) + db) / sv[-1]
    resid = db + mn * np.linalg.norm(b) + sv[0] * (dx + mn * np.linalg.norm(x))
    return dx, resid / (sv[-1] * np.sqrt(m - n))


def design(x, groups):
    """The matrix of `shared_exponent`: ln x and one indicator column per group."""
    labels, index = np.unique(groups, return_inverse=True)
    return np.column_stack([np.log(x), np.eye(len(labels))[index]])


def test_shared_exponent_is_exact_on_a_power_law_with_per_group_prefactors():
    x = np.tile(np.geomspace(1e-3, 1, 7), 3)
    g = np.repeat([50, 200, 600], 7)
    y = np.array([2.0, 5.0, 11.0])[np.repeat([0, 1, 2], 7)] * x**0.37
    e = shared_exponent(x, y, g)
    A = design(x, g)
    dx, se = exact_fit_error(A, np.log(y), np.linalg.lstsq(A, np.log(y), rcond=None)[0])
    assert abs(e.exponent - 0.37) <= dx and e.se <= se and e.n_groups == 3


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
    # t with 20 dof (0.671, 0.941), binomial 3σ over 400 draws (±0.07, ±0.035): statistical, seeded
    assert 0.62 < np.mean(z < 1) < 0.74 and 0.92 < np.mean(z < 2) < 0.98


def test_regimes_separate_the_rise_the_peak_and_the_fall():
    v = np.geomspace(1e-3, 1, 13)
    pe = v / 0.02
    Ft = np.where(pe < 1, np.sqrt(pe), np.where(pe < 3, 1.0 + 0.1 * (pe - 1), 1.2 * (pe / 3) ** -0.5))
    df = pd.DataFrame(dict(load_mN=50.0, v_mm_s=v, Pe=pe, Ft_mN=Ft * 10))
    lab = regime_points(df)
    assert set(lab.loc[lab.Pe < 1, "regime"]) == {"rising"}
    assert lab.loc[lab.Ft_mN.idxmax(), "regime"] == "peak"
    out = regime_exponents(df).set_index("regime")
    for regime, k in (("rising", 0.5), ("falling", -0.5)):  # exact power laws in each regime
        g = lab[lab.regime == regime]
        A = design(g.v_mm_s.to_numpy(), g.load_mN.to_numpy())
        b = np.log(g.Ft_mN.to_numpy())
        dx, _ = exact_fit_error(A, b, np.linalg.lstsq(A, b, rcond=None)[0])
        assert abs(out.loc[regime, "exponent"] - k) <= dx, regime


def test_too_few_points_give_nan_not_a_number_from_nothing():
    df = pd.DataFrame(dict(load_mN=50.0, v_mm_s=[1e-3, 2e-3], Pe=[0.1, 0.2], Ft_mN=[1.0, 1.4]))
    out = regime_exponents(df).set_index("regime")
    assert np.isnan(out.loc["rising", "exponent"]) and out.loc["rising", "n_points"] == 2
    with pytest.raises(ValueError, match="x > 0"):
        shared_exponent([0, 1, 2], [1, 2, 3], [1, 1, 1])


def test_peak_vertex_finds_the_maximum_of_a_log_parabola_between_the_points():
    from poroslide.pipeline.derived.regimes import peak_vertex

    v = np.geomspace(1e-3, 1, 10)
    Ft = np.exp(3.0 - 0.4 * (np.log(v) - np.log(0.0137)) ** 2)
    vp, Fp, how = peak_vertex(v, Ft)
    # the parabola through the 5 points around the largest (exact data): its coefficients within
    # `exact_fit_error` (of np.polyfit's column-scaled Vandermonde), carried to the vertex
    # u = −c1/(2 c2) and to c0 + c1 u + c2 u² (whose u-derivative vanishes there)
    lv, lF = np.log(v), np.log(Ft)
    k = int(np.argmax(lF))
    A = np.vander(lv[k - 2 : k + 3], 3)
    scale = np.sqrt((A * A).sum(axis=0))
    c = np.polyfit(lv[k - 2 : k + 3], lF[k - 2 : k + 3], 2)
    dy, _ = exact_fit_error(A / scale, lF[k - 2 : k + 3], c * scale)
    dc2, dc1, dc0 = dy / scale
    u = -c[1] / (2 * c[0])
    du = (dc1 + 2 * abs(u) * dc2) / (2 * abs(c[0])) + 4 * EPS * abs(u)
    dlnF = dc0 + abs(u) * dc1 + u * u * dc2 + 8 * EPS * (abs(c[2]) + abs(c[1] * u) + abs(c[0]) * u * u)
    assert how == "vertex" and abs(np.log(vp / 0.0137)) <= du and abs(np.log(Fp) - 3.0) <= dlnF
    assert peak_vertex(v, v**0.5)[2] == "none" and np.isnan(peak_vertex(v, v**0.5)[0])


def test_friction_guides_meet_at_a_corner_and_recover_the_slopes():
    """A broken power law (0.5 below, −0.3 above the corner): shared slopes, prefactors per load and the
    corner are recovered exactly, and the two guides of a load are continuous there."""
    from poroslide.pipeline.derived.regimes import friction_guides

    rows = []
    for load, vc, c in [(50.0, 0.01, 20.0), (600.0, 0.005, 300.0)]:
        v = np.geomspace(1e-3, 1, 13)
        ft = np.where(v < vc, c * (v / vc) ** 0.5, c * (v / vc) ** -0.3)
        rows += [dict(load_mN=load, v_mm_s=x, Ft_mN=f, Pe=x / vc) for x, f in zip(v, ft, strict=True)]
    df = pd.DataFrame(rows)
    g = friction_guides(df, {50.0: 0.04}).set_index("load_mN")
    # each regime's fit on exact data: slope within `exact_fit_error`; a prefactor ln c = mean(ln
    # y − k ln x) within |Δk| max|ln x| plus rounding; the corner ln v = ln(c_f/c_r)/(k_r − k_f)
    pts = regime_points(df)
    dk, dlnc = {}, {}
    for regime in ("rising", "falling"):
        q = pts[pts.regime == regime]
        A = design(q.v_mm_s.to_numpy(), q.load_mN.to_numpy())
        b = np.log(q.Ft_mN.to_numpy())
        dk[regime], _ = exact_fit_error(A, b, np.linalg.lstsq(A, b, rcond=None)[0])
        lx = np.abs(np.log(q.v_mm_s.to_numpy()))
        dlnc[regime] = dk[regime] * lx.max() + 4 * EPS * (np.abs(b).max() + lx.max())
    assert abs(g.exponent_rising.iloc[0] - 0.5) <= dk["rising"]
    assert abs(g.exponent_falling.iloc[0] + 0.3) <= dk["falling"]
    for load, vc in [(50.0, 0.01), (600.0, 0.005)]:
        r = g.loc[load]
        lv = abs(np.log(vc))
        gap = 0.8 - dk["rising"] - dk["falling"]  # |k_r − k_f| = 0.5 + 0.3, less the slopes' errors
        at_corner = dlnc["rising"] + dlnc["falling"] + lv * (dk["rising"] + dk["falling"])
        assert abs(np.log(r.v_corner_mm_s / vc)) <= at_corner / gap + 4 * EPS * lv
        # continuous at the corner: the two guides' logs at v_c differ by their errors there
        rising = r.prefactor_rising * vc**r.exponent_rising
        falling = r.prefactor_falling * vc**r.exponent_falling
        assert abs(np.log(rising / falling)) <= at_corner + 8 * EPS * lv
    assert g.loc[50.0, "paper_v_peak_mm_s"] == 0.04 and np.isnan(g.loc[600.0, "paper_v_peak_mm_s"])


def test_guides_give_each_regimes_span_and_the_peak_with_a_there():
    """The spans are those of the labelled points; a at the peak is a's ln–ln interpolation at v_peak
    (a linear in ln v here, so the interpolation is exact but for rounding, ≤ 8 ε of ln a)."""
    from poroslide.pipeline.derived.regimes import friction_guides

    v = np.geomspace(1e-3, 1, 13)
    vc = 0.01
    ft = np.where(v < vc, 20 * (v / vc) ** 0.5, 20 * (v / vc) ** -0.3)
    a = 100 * v**-0.01
    df = pd.DataFrame(dict(load_mN=50.0, v_mm_s=v, Ft_mN=ft, Pe=v / vc, a_um=a))
    g = friction_guides(df).iloc[0]
    pts = regime_points(df)
    for regime in ("rising", "falling"):
        q = pts[pts.regime == regime]
        assert (g[f"v_min_{regime}_mm_s"], g[f"v_max_{regime}_mm_s"]) == (q.v_mm_s.min(), q.v_mm_s.max())
        assert (g[f"Pe_min_{regime}"], g[f"Pe_max_{regime}"]) == (q.Pe.min(), q.Pe.max())
    assert np.log(g.a_peak_um) == pytest.approx(np.log(100 * g.v_peak_mm_s**-0.01), abs=8 * EPS * np.log(100))
    # no falling regime when the force rises to the fastest velocity: NaN spans, no peak
    rising = friction_guides(df.assign(Ft_mN=20 * v**0.5, Pe=v / 10)).iloc[0]
    assert np.isnan(rising.v_min_falling_mm_s) and np.isnan(rising.v_peak_mm_s) and np.isnan(rising.a_peak_um)


def test_peak_inside_only_where_the_maximum_is_not_at_an_end():
    from poroslide.pipeline.derived.regimes import peak_inside

    x = np.array([0.1, 1.0, 10.0, 100.0])
    assert peak_inside(x, [1, 3, 2, 1]) and peak_inside(x[::-1], [1, 3, 2, 1])
    assert not peak_inside(x, [1, 2, 3, 4]) and not peak_inside(x, [4, 3, 2, 1])
    assert not peak_inside(x[:2], [1, 2])


def test_interior_peaks_mark_a_peak_at_the_end_of_the_data():
    from poroslide.pipeline.derived.analysis import interior_peaks

    pe = np.array([0.1, 0.5, 2.0, 8.0])
    peclet = pd.concat([pd.DataFrame(dict(load_mN=50.0, Pe=pe, Ft_over_Fn=[0.1, 0.3, 0.5, 0.4])),
                        pd.DataFrame(dict(load_mN=600.0, Pe=pe, Ft_over_Fn=[0.1, 0.2, 0.3, 0.35]))])
    law = pd.DataFrame(dict(load_mN=["50", "600", "all"]))
    assert interior_peaks(law, peclet).peak_inside.tolist() == [True, False, True]  # "all": 50 mN has the top


def test_zeta_falls_only_beyond_the_resolution():
    """ζ = 1 within (1 + ζ)·resolution/a at every velocity neither falls nor rises; a drop beyond it falls."""
    from poroslide.pipeline.derived.analysis import zeta_falls
    from poroslide.pipeline.derived.report_tables import zeta_trend

    v = np.array([0.001, 0.01, 0.1, 1.0])
    a = np.full(4, 100.0)
    flat = pd.DataFrame(dict(load_mN=30.0, v_mm_s=v, a_um=a, b_um=a - [0.0, 1.0, 0.5, 1.5], Ft_mN=1.0))
    drop = pd.DataFrame(dict(load_mN=400.0, v_mm_s=v, a_um=a, b_um=[100.0, 99.0, 80.0, 60.0], Ft_mN=1.0))
    friction = pd.concat([flat, drop])
    t = zeta_falls(zeta_trend(friction, 2.0), friction, 2.0).set_index("load_mN")
    # resolution at ζ ≈ 0.985, a = 100 µm, 2 µm pixels: 0.0397; the flat load drops by 0.015 only
    assert not t.falls[30.0] and t.monotone[30.0] and t.falls[400.0] and t.monotone[400.0]
    assert t.largest_fall[400.0] == pytest.approx(0.4, rel=4 * EPS)
    assert t.fall_resolution[400.0] == pytest.approx(1.6 * 2.0 / 100.0, rel=4 * EPS)
