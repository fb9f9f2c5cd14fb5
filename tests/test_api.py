"""The dimensional API (`poroslide.api`): predictions against the solver and closed forms, over
drawn set-ups; fits from arrays and from CSV files against a known truth."""

import csv
import json
import math
import warnings

import numpy as np
import pytest

from poroslide import api
from poroslide.api import Material, fit_indentation, fit_sliding, predict_indentation, predict_sliding
from poroslide.contact import contact_at_velocity
from poroslide.friction import alpha_linear, friction_ratio, friction_ratio_error
from poroslide.indentation import creep_time
from poroslide.synthetic import indentation_dataset

PAPERLESS = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)


def draw_setup(rng):
    """A gel within the plausible ranges: R 2–50 mm, e0 1–20 µm, Ẽ 0.3–200 MPa, κ 1e-20–1e-15,
    one to five loads chosen so that δ∞ stays below e0/3 and a0/R in range."""
    while True:
        m = Material(
            R=10 ** rng.uniform(-2.7, -1.3),
            e0=10 ** rng.uniform(-6, -4.7),
            E_tilde=10 ** rng.uniform(5.5, 8.3),
            kappa=10 ** rng.uniform(-20, -15),
        )
        # δ∞ = sqrt(Fn e0/(π R Ẽ)) ≤ e0/3  ⇔  Fn ≤ π R Ẽ e0/9
        fmax = np.pi * m.R * m.E_tilde * m.e0 / 9
        loads = np.sort(fmax * 10 ** rng.uniform(-3, 0, size=rng.integers(1, 6)))
        try:
            m.check(loads)
        except ValueError:
            continue
        return m, loads


SEEDS = list(range(12))


@pytest.mark.parametrize("seed", SEEDS)
def test_interpolant_agrees_with_the_solver_within_both_bounds(seed):
    """Drawn gels and velocity ranges: every field of the interpolant path lies within the sum of
    both paths' error bounds of the solver path (a few points each: the solver costs ~50 ms)."""
    rng = np.random.default_rng([seed, 26])
    m, loads = draw_setup(rng)
    v_c = float(np.min(m.scales(loads).v_c))
    v = v_c * 10 ** rng.uniform(-1, 4.5, size=3)
    fast = predict_sliding(m, loads, v)
    slow = predict_sliding(m, loads, v, method="solver")
    assert set(fast["method"]) <= {"disk", "interpolant"} and set(slow["method"]) <= {"disk", "solver"}
    for col, err, kind in [
        ("a_m", "a_rel_error", "rel"),
        ("b_m", None, "b"),
        ("zeta", "zeta_abs_error", "abs"),
        ("Ft_N", "Ft_rel_error", "rel"),
        ("lift_fraction", "lift_fraction_abs_error", "abs"),
        ("Pe", "a_rel_error", "rel"),
    ]:
        x, y = fast[col], slow[col]
        if kind == "rel":
            bound = (fast[err] + slow[err]) * np.abs(y)
        elif kind == "abs":
            bound = fast[err] + slow[err]
        else:  # b = ζ a: relative bound e_a + e_ζ/ζ
            bound = (fast["a_rel_error"] + slow["a_rel_error"]) * y + (
                fast["zeta_abs_error"] + slow["zeta_abs_error"]
            ) * fast["a_m"]
        assert np.all(np.abs(x - y) <= bound), (col, seed, np.max(np.abs(x - y) - bound))


def test_solver_path_is_the_library_solver_with_its_bounds():
    """Row by row, the solver path is `contact_at_velocity` in SI: a = a0 ā, b = a ζ, Ft = Fn Ft/Fn,
    the lift π/2 − ā⁴I0 in units of the load, each with the contact's own bounds."""
    v = np.array([3e-5, 1e-3, 3e-2])
    t = predict_sliding(PAPERLESS, 0.12, v, method="solver")
    sc = PAPERLESS.scales(0.12)
    for k, vk in enumerate(v):
        c = contact_at_velocity(float(vk / sc.v_c))
        assert t["a_m"][k] == pytest.approx(float(sc.a0) * c.abar, rel=4e-16)
        assert t["zeta"][k] == c.zeta and t["Pe"][k] == pytest.approx(c.pe, rel=1e-15)
        assert t["Ft_over_Fn"][k] == pytest.approx(friction_ratio(c), rel=1e-15)
        assert t["Ft_rel_error"][k] >= friction_ratio_error(c)
        assert t["lift_fraction"][k] == pytest.approx(c.lift / (np.pi / 2), abs=c.lift_error * c.lift + 1e-12)


def test_below_critical_velocity_the_closed_forms_hold():
    """v ≤ v_c: the static disk (a = b = a0), Pe = v/v_c, Ft/Fn = (√2/3)√Pe, no lift; v_c = 4Ẽκ/a0 and
    τ = a0²/(4κẼ) (MODEL §1–2) recomputed here from the static contact a0 = (4 R e0 Fn/(πẼ))^¼."""
    Fn = np.array([0.02, 0.2])
    a0 = (4 * PAPERLESS.R * PAPERLESS.e0 * Fn / (np.pi * PAPERLESS.E_tilde)) ** 0.25
    v_c = 4 * PAPERLESS.E_tilde * PAPERLESS.kappa / a0
    v = np.geomspace(1e-4, 1.0, 7) * v_c.min()
    t = predict_sliding(PAPERLESS, Fn, v)
    A0, VC = np.repeat(a0, len(v)), np.repeat(v_c, len(v))
    np.testing.assert_allclose(t["a0_m"], A0, rtol=1e-14)
    np.testing.assert_allclose(t["v_c_m_s"], VC, rtol=1e-14)
    np.testing.assert_allclose(t["tau_s"], A0**2 / (4 * PAPERLESS.kappa * PAPERLESS.E_tilde), rtol=1e-14)
    assert set(t["regime"]) == {"Pe<=1"} and set(t["method"]) == {"disk"}
    np.testing.assert_allclose(t["a_m"], A0, rtol=1e-14)
    np.testing.assert_array_equal(t["b_m"], t["a_m"])
    np.testing.assert_allclose(t["Pe"], t["v_m_s"] / VC, rtol=1e-14)
    np.testing.assert_allclose(t["Ft_over_Fn"], np.sqrt(2) / 3 * np.sqrt(t["Pe"]), rtol=1e-14)
    np.testing.assert_allclose(t["Ft_N"], t["Fn_N"] * t["Ft_over_Fn"], rtol=1e-15)
    assert np.all(t["lift_N"] == 0)


def test_beyond_the_interpolant_the_solver_takes_over():
    v_c = float(PAPERLESS.scales(0.1).v_c)
    with warnings.catch_warnings():  # far out, J's bound may exceed rtol: its row says by how much
        warnings.simplefilter("ignore")
        t = predict_sliding(PAPERLESS, 0.1, [0.5 * v_c, 10 * v_c, 3e5 * v_c])
    assert t["method"].tolist() == ["disk", "interpolant", "solver"]
    assert t["regime"].tolist() == ["Pe<=1", "Pe>1", "Pe>1"]
    with pytest.raises(ValueError, match=r"v_m_s = .* beyond the branch's range"):
        predict_sliding(PAPERLESS, 0.1, 2e12 * v_c)


def test_closure_enters_the_friction_as_the_scalar_path_does():
    alpha = alpha_linear(0.05)
    v = np.array([2e-5, 1e-3])
    t = predict_sliding(PAPERLESS, 0.1, v, alpha=alpha, method="solver")
    sc = PAPERLESS.scales(0.1)
    for k, vk in enumerate(v):
        c = contact_at_velocity(float(vk / sc.v_c))
        assert t["Ft_over_Fn"][k] == pytest.approx(friction_ratio(c, alpha), rel=1e-14)
        assert t["Ft_rel_error"][k] >= 0.99 * friction_ratio_error(c, alpha)


def test_indentation_prediction_solves_the_creep_law():
    """a(t) = a0 √u with t/τ = artanh(u) − u (MODEL §1): the closed-form inverse, checked through the
    forward law; a(0) = 0 and a → a0."""
    t = np.concatenate([[0.0], np.geomspace(1e-3, 1e3, 30)])
    out = predict_indentation(PAPERLESS, [0.05, 0.3], t)
    u = out["a_over_a0"] ** 2
    assert out.nrows == 2 * len(t)
    assert np.all(out["a_m"][out["t_s"] == 0] == 0)
    ok = (u > 1e-6) & (u < 1 - 1e-9)
    s = out["t_s"][ok] / out["tau_s"][ok]
    np.testing.assert_allclose(creep_time(u[ok]), s, rtol=1e-9)
    np.testing.assert_allclose(out["delta_m"], out["a_m"] ** 2 / (2 * PAPERLESS.R), rtol=1e-15)


@pytest.mark.parametrize(
    "field, value, match",
    [
        ("E_tilde", 20.0, r"E_tilde = 20 Pa is outside .*in Pa"),  # 20 MPa typed as 20
        ("kappa", 2e-9, r"kappa = 2e-09 .*outside"),
        ("e0", 5.0, r"a0/R|depth"),  # 5 µm typed as 5
    ],
)
def test_implausible_input_is_one_line_naming_the_field(field, value, match):
    values = dict(R=PAPERLESS.R, e0=PAPERLESS.e0, E_tilde=PAPERLESS.E_tilde, kappa=PAPERLESS.kappa)
    values[field] = value
    m = Material(**values)
    with pytest.raises(ValueError, match=match) as err:
        predict_sliding(m, 0.1, 1e-5)
    assert "\n" not in str(err.value)


def test_film_thinner_than_the_depth_is_refused_even_unchecked():
    m = Material(R=PAPERLESS.R, e0=5e-9, E_tilde=PAPERLESS.E_tilde, kappa=PAPERLESS.kappa)
    with pytest.raises(ValueError, match="reaches the film thickness"):
        predict_sliding(m, 0.1, 1e-5, check_plausible=False)
    m = Material(R=PAPERLESS.R, e0=PAPERLESS.e0, E_tilde=1e10, kappa=PAPERLESS.kappa)
    assert predict_sliding(m, 0.1, 1e-5, check_plausible=False).nrows == 1


def test_bad_arguments():
    with pytest.raises(ValueError, match="method must be one of"):
        predict_sliding(PAPERLESS, 0.1, 1e-5, method="fast")
    with pytest.raises(ValueError, match="v_m_s"):
        predict_sliding(PAPERLESS, 0.1, [1e-5, -1.0])
    with pytest.raises(ValueError, match="Fn"):
        predict_sliding(PAPERLESS, [0.1, 0.0], 1e-5)
    with pytest.raises(TypeError, match="material must be"):
        predict_sliding("gel", 0.1, 1e-5)


def test_material_from_a_fit_file_mapping():
    t1 = predict_sliding(PAPERLESS.to_dict(), 0.1, [1e-5, 1e-3])
    t2 = predict_sliding(PAPERLESS, 0.1, [1e-5, 1e-3])
    assert t1.to_dict() == t2.to_dict()


def test_table_csv_round_trips_exactly(tmp_path):
    t = predict_sliding(PAPERLESS, [0.03, 0.12], np.geomspace(1e-7, 1e-2, 50))
    path = tmp_path / "out" / "p.csv"
    t.to_csv(path)
    assert [p.name for p in path.parent.iterdir()] == ["p.csv"]  # nothing left beside it
    with path.open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == t.nrows and list(rows[0]) == list(t.columns)
    for name in t.columns:
        if t[name].dtype.kind == "f":
            assert np.array_equal(np.array([float(r[name]) for r in rows]), t[name]), name
        else:
            assert [r[name] for r in rows] == t[name].tolist()
    assert t.units["a_m"] == "m" and t.units["zeta"] == ""
    json.dumps(t.to_dict())
    df = t.to_frame()
    assert list(df.columns) == list(t.columns) and len(df) == t.nrows


def test_table_refuses_ragged_columns():
    with pytest.raises(ValueError, match="one length"):
        api.Table({"x": [1.0, 2.0], "y": [1.0]})


# ---- fits -----------------------------------------------------------------------------------------


def _indentation_csv(path, m, loads, seed, noise=0.2e-6):
    t = np.geomspace(0.02, 40 * float(np.max(m.scales(loads).tau)), 60)
    rows = indentation_dataset(m, loads, t, noise_a_m=noise, seed=seed)
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["load_mN", "t_s", "a_um"])
        w.writerows(zip(*(rows[k] for k in ("load_mN", "t_s", "a_um")), strict=True))
    return rows


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fit_indentation_from_csv_recovers_the_truth(tmp_path, seed):
    rng = np.random.default_rng([seed, 261])
    m, loads = draw_setup(rng)
    if len(loads) < 2:
        loads = np.array([loads[0] / 4, loads[0]])
    path = tmp_path / "indentation.csv"
    noise = 2e-3 * float(np.min(m.scales(loads).a0))
    rows = _indentation_csv(path, m, loads, seed, noise)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = fit_indentation(path, R=m.R, e0=m.e0)
    assert fit.success, fit.message
    assert len(fit.per_load) == len(loads) and all(f.success for f in fit.per_load)
    for name in ("E_tilde", "kappa"):
        z = (getattr(fit, name) - getattr(m, name)) / getattr(fit, f"{name}_se")
        assert abs(z) < 4.5, (name, z)
    np.testing.assert_allclose(np.sqrt(np.diag(fit.cov)), [fit.E_tilde_se, fit.kappa_se], rtol=1e-12)
    assert fit.cov[0, 1] / np.sqrt(fit.cov[0, 0] * fit.cov[1, 1]) == pytest.approx(
        fit.corr_E_kappa, rel=1e-12
    )
    for f in fit.per_load:
        se = np.sqrt(np.diag(f.cov))
        np.testing.assert_allclose(se, [f.a0_se, f.tau_se, f.E_tilde_se, f.kappa_se], rtol=1e-12)
    assert fit.material.E_tilde == fit.E_tilde and fit.material.R == m.R
    d = json.loads(json.dumps(fit.to_dict()))
    assert d["success"] is True and d["status"] == 0 and len(d["per_load"]) == len(loads)
    # the same curves as arrays (SI) give the same fit
    curves = [
        (L * 1e-3, rows["t_s"][rows["load_mN"] == L], rows["a_um"][rows["load_mN"] == L] * 1e-6)
        for L in np.unique(rows["load_mN"])
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        again = fit_indentation(curves, R=m.R, e0=m.e0)
    assert again.kappa == pytest.approx(fit.kappa, rel=1e-6 * max(1.0, fit.kappa_se / fit.kappa))


def test_fit_indentation_csv_errors_name_the_file_and_row(tmp_path):
    from poroslide.pipeline.workflow.io import DataError

    path = tmp_path / "indentation.csv"
    path.write_text("load_mN,t_s,a_um\n50,0.1,100\n50,-1,101\n")
    with pytest.raises(DataError, match=r"indentation\.csv"):
        fit_indentation(path, R=0.01, e0=5e-6)


def test_fit_sliding_recovers_kappa_from_noisy_radii(tmp_path):
    rng = np.random.default_rng(7)
    loads = np.array([0.03, 0.12, 0.48])
    v = np.geomspace(1e-6, 3e-3, 14)
    noise = 0.2e-6
    rows, lines = [], ["load_mN,v_mm_s,Ft_mN,a_um,b_um"]
    for F in loads:
        p = predict_sliding(PAPERLESS, F, v)
        a = p["a_m"] + noise * rng.standard_normal(len(v))
        b = p["b_m"] + noise * rng.standard_normal(len(v))
        rows.append((F, v, a, b))
        lines += [
            ",".join(repr(float(x)) for x in (F * 1e3, vk * 1e3, f * 1e3, ak * 1e6, bk * 1e6))
            for vk, f, ak, bk in zip(v, p["Ft_N"], a, b, strict=True)
        ]
    fit = fit_sliding(rows, R=PAPERLESS.R, e0=PAPERLESS.e0)
    assert fit.success and len(fit.per_load) == 3
    for name in ("E_tilde", "kappa"):
        z = (getattr(fit, name) - getattr(PAPERLESS, name)) / getattr(fit, f"{name}_se")
        assert abs(z) < 4.5, (name, z)
    np.testing.assert_allclose(np.sqrt(np.diag(fit.cov)), [fit.E_tilde_se, fit.kappa_se], rtol=1e-12)
    for f in fit.per_load:
        np.testing.assert_allclose(
            np.sqrt(np.diag(f.cov)), [f.v_c_se, f.a0_se, f.E_tilde_se, f.kappa_se], rtol=1e-12
        )
    path = tmp_path / "friction.csv"
    path.write_text("\n".join(lines) + "\n")
    from_file = fit_sliding(path, R=PAPERLESS.R, e0=PAPERLESS.e0)
    assert from_file.kappa == pytest.approx(fit.kappa, rel=1e-9)
    assert math.isfinite(json.loads(json.dumps(from_file.to_dict()))["kappa_se"])


def test_contact_functions_take_0d_arrays_and_name_the_array_way():
    c = contact_at_velocity(np.array(3.0))
    assert c.vbar == 3.0
    with pytest.raises(TypeError, match="predict_sliding takes arrays"):
        contact_at_velocity(np.array([3.0, 4.0]))


def test_interpolant_path_needs_neither_the_solver_nor_scipy():
    """What keeps `poroslide predict` fast: the default path imports numpy and the interpolant only."""
    import subprocess
    import sys

    code = (
        "import sys, numpy as np; from poroslide.api import Material, predict_sliding, predict_indentation; "
        "m = Material(0.01, 5e-6, 2e7, 2e-17); "
        "predict_sliding(m, [0.03, 0.1], np.geomspace(1e-7, 1e-2, 100)); "
        "predict_indentation(m, 0.1, [0.0, 1.0]); "
        "print(sorted(k for k in sys.modules if k.startswith(('scipy', 'poroslide.contact', 'pandas'))))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]", out.stdout


def test_the_network_integral_is_the_contact_modules():
    """api._I0 (the lift's I0(ζ), on arrays, without importing the solver) is
    contact.domain.integral_network, to rounding, across the branch's ζ."""
    from poroslide.contact import domain

    zeta = np.linspace(0.3, 1.0, 15)
    ref = np.array([domain.integral_network(float(z)) for z in zeta])
    assert np.allclose(api._I0(zeta), ref, rtol=4 * np.finfo(float).eps, atol=0.0)
