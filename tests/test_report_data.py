"""The real-data report's computations (poroslide.pipeline.report.data): residuals against the model,
what the data cannot decide, the run's warnings, and the SE formatting."""

import json

import numpy as np
import pandas as pd
import pytest

from poroslide.indentation import contact_radius, static_scales
from poroslide.pipeline.report import data

R, E0, E, KAPPA = 8e-3, 6e-6, 15e6, 3e-17


def _material(loads):
    return dict(R_m=R, e0_m=E0, E_tilde_Pa=E, kappa_m4_per_N_s=KAPPA,
                per_load=[dict(load_mN=L, t0_s=0.0) for L in loads])


def test_indentation_residuals_vanish_on_the_models_own_curve():
    t = np.geomspace(0.05, 500.0, 30)
    rows = []
    for L in (20.0, 150.0):
        a = 1e6 * np.asarray(contact_radius(t, static_scales(R, E0, E, KAPPA, L * 1e-3)))
        rows.append(pd.DataFrame(dict(load_mN=L, t_s=t, a_um=a)))
    res = data.indentation_residuals(pd.concat(rows, ignore_index=True), _material([20.0, 150.0]))
    scale = res.a_um.abs().max()
    assert np.abs(res.residual_um).max() <= 1e-12 * scale
    shifted = pd.concat(rows, ignore_index=True).assign(a_um=lambda d: d.a_um + 0.5)
    assert np.allclose(data.indentation_residuals(shifted, _material([20.0, 150.0])).residual_um, 0.5,
                       atol=1e-9)


def _branch():
    pe = np.geomspace(0.01, 100.0, 40)
    ft = np.sqrt(2) / 3 * np.sqrt(pe)
    return pd.DataFrame(dict(pe=pe, abar=np.where(pe <= 1, 1.0, pe ** -0.1), zeta=np.where(pe <= 1, 1.0, 0.9),
                             Ft_over_Fn=ft, success=True))


def test_friction_residuals_compare_each_datum_with_the_branch_and_leave_out_what_lies_beyond_it():
    b = _branch()
    pe = np.array([0.05, 0.5, 3.0, 1000.0])
    peclet = pd.DataFrame(dict(load_mN=50.0, v_mm_s=pe, Pe=pe, a_over_a0=[1.0, 1.0, 3.0 ** -0.1, 0.5],
                               zeta=[1.0, 1.0, 0.9, 0.5], Ft_over_Fn=1.1 * np.sqrt(2) / 3 * np.sqrt(pe)))
    res = data.friction_residuals(peclet, b)
    # the branch's Ft/Fn is a power law: exact
    assert np.allclose(res.Ft_over_Fn_rel_residual[:3], 0.1, rtol=1e-9)
    assert np.allclose(res.zeta_rel_residual[:2], 0.0) and res.iloc[3].isna()[["model_Ft_over_Fn",
                                                                               "model_zeta"]].all()


def _peclet(pe, loads=(30.0, 300.0)):
    return pd.DataFrame([dict(load_mN=L, Pe=p) for L in loads for p in pe])


def _sliding(success=True, message="converged"):
    return pd.DataFrame([dict(fit="joint", load_mN=np.nan, success=success, message=message)])


def _per_load(loads=(30.0, 300.0)):
    return pd.DataFrame([dict(load_mN=L, success=True, message="converged") for L in loads])


def test_undecided_names_what_the_data_lack_with_their_own_numbers():
    assert data.undecided(_peclet([0.1, 0.5, 2.0, 5.0, 9.0]), _sliding(), _per_load()) == []
    below = data.undecided(_peclet([0.01, 0.1, 0.5]), _sliding(False, "v_c not identified: all v <= v_c"),
                           _per_load())
    assert any("every datum below Pe = 1" in s and "0.01–0.5" in s for s in below)
    assert any("κ from sliding" in s and "all v <= v_c" in s for s in below)
    spurious = data.undecided(_peclet([0.01, 0.1, 0.5]), _sliding(), _per_load())
    assert any("returned a v_c although no datum lies above Pe = 1" in s for s in spurious)
    one = data.undecided(_peclet([0.1, 0.5, 0.7, 2.0, 3.0, 4.0], loads=(80.0,)), _sliding(),
                         _per_load((80.0,)))
    assert one == ["Whether τ and v_c scale with the load as one material predicts: one load (80 mN) in the "
                   "friction data."]
    bounds = pd.DataFrame(dict(load_mN=[30.0, 300.0], valid=[False, True]))
    assert any("at 30 mN" in s for s in data.undecided(_peclet([0.1, 0.5, 2.0, 5.0, 9.0]), _sliding(),
                                                       _per_load(),
                                                         bounds))


def test_log_warnings_are_gathered_once_without_the_tools_notices(tmp_path):
    (tmp_path / "fit").mkdir()
    (tmp_path / "fit" / "a.log").write_text(
        "some output\n/x/y.py:12: DegradedResultWarning: contact at Pe=5: error bound exceeds rtol\n"
        "/x/y.py:12: DegradedResultWarning: contact at Pe=5: error bound exceeds rtol\n"
        "[IPKernelApp] WARNING | Kernel is running over TCP without encryption.\n")
    (tmp_path / "b.log").write_text("/z.py:3: RuntimeWarning: overflow\n")
    w = data.log_warnings(tmp_path)
    assert [(r["source"], r["category"]) for r in w] == [("job b", "RuntimeWarning"),
                                                          ("job fit/a", "DegradedResultWarning")]


@pytest.mark.parametrize("x, se, text", [
    (43.0459e6, 62601.6, "43.046 ± 0.063 MPa"),
    (0.512, 0.0018, "0.5120 ± 0.0018"),
    (5.4914e-18, 2.01e-20, "(5.491 ± 0.020) × 10⁻¹⁸"),
    (2.0, 0.0, "2.00"),
])
def test_values_with_se_carry_the_unit_and_never_round_the_se_away(x, se, text):
    unit, scale = ("MPa", 1e-6) if "MPa" in text else ("", 1.0)
    assert data.value_with_se(x, se, unit, scale) == text


def test_input_files_give_rows_loads_and_checksums(tmp_path):
    ind = tmp_path / "my ind.csv"
    ind.write_text("load_mN,t_s,a_um\n" + "".join(f"40,{t:g},{50 + t:g}\n" for t in (0.1, 1, 10, 100, 1000)))
    fri = tmp_path / "f.csv"
    fri.write_text("load_mN,v_mm_s,Ft_mN,a_um,b_um\n40,0.01,5,150,150\n40,0.1,8,150,150\n40,1,9,140,120\n")
    t = data.input_files(ind, fri).set_index("kind")
    assert t.loc["indentation", "rows"] == 5 and t.loc["friction", "loads_mN"] == "40"
    import hashlib
    assert t.loc["friction", "sha256"] == hashlib.sha256(fri.read_bytes()).hexdigest()
    assert json.dumps(list(t.loc["indentation"].index))  # plain columns, serialisable
