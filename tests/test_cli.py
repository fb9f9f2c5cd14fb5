"""The `poroslide` command line: the same numbers as the library, one-line errors, nothing written on
failure."""

import csv
import json
import subprocess
import sys
from importlib.metadata import entry_points

import numpy as np
import pytest

from poroslide.api import Material, predict_sliding
from poroslide.synthetic import indentation_dataset

GEL = ["--R", "0.01", "--e0", "5e-6", "--E-tilde", "2e7", "--kappa", "2e-17"]


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "poroslide.cli", *args], capture_output=True, text=True, cwd=cwd
    )


def test_console_script_is_declared():
    (ep,) = [e for e in entry_points(group="console_scripts") if e.name == "poroslide"]
    assert ep.value == "poroslide.cli:main"


def test_predict_writes_the_library_numbers(tmp_path):
    out = tmp_path / "p.csv"
    r = run("predict", *GEL, "--Fn", "0.03,0.12", "--n", "200", "-o", str(out))
    assert r.returncode == 0, r.stderr
    with out.open() as f:
        rows = list(csv.DictReader(f))
    t = predict_sliding(Material(0.01, 5e-6, 2e7, 2e-17), [0.03, 0.12], np.geomspace(1e-7, 1e-2, 200))
    assert len(rows) == t.nrows == 400
    for name in ("v_m_s", "a_m", "b_m", "zeta", "Ft_N", "Pe", "Ft_rel_error"):
        assert np.array_equal([float(x[name]) for x in rows], t[name]), name
    assert {x["regime"] for x in rows} == {"Pe<=1", "Pe>1"}


def test_predict_from_a_material_file_to_stdout(tmp_path):
    (tmp_path / "material.json").write_text(json.dumps(Material(0.01, 5e-6, 2e7, 2e-17).to_dict()))
    r = run("predict", "--material", "material.json", "--Fn", "0.1", "--v", "1e-6,1e-3", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("Fn_N,v_m_s,") and len(lines) == 3


def test_predict_indentation(tmp_path):
    r = run("predict", *GEL, "--Fn", "0.1", "--indentation", "--n", "50", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(r.stdout.splitlines()))
    a = np.array([float(x["a_over_a0"]) for x in rows])
    assert len(rows) == 50 and a[0] == 0 and np.all(np.diff(a) >= 0) and 0 < a[1] < 0.5 and 0.999 < a[-1] <= 1


@pytest.mark.parametrize(
    "args, status, pattern",
    [
        (["predict", "--R", "0.01", "--e0", "5e-6", "--E-tilde", "2e7", "--Fn", "0.1"], 2, "needs --kappa"),
        (["predict", *GEL[:5], "20", *GEL[6:], "--Fn", "0.1"], 1, "E_tilde = 20 Pa is outside"),
        (["predict", *GEL, "--Fn", "0.1,-2"], 2, "--Fn must be finite and > 0"),
        (["predict", *GEL, "--Fn", "0.1", "--v-min", "1e-3", "--v-max", "1e-5"], 2, "--v-min"),
        (["predict", *GEL, "--Fn", "0.1", "--material", "m.json"], 2, "either --material"),
        (["predict", "--material", "missing.json", "--Fn", "0.1"], 1, "missing.json: no such file"),
        (["fit-indentation", "missing.csv", "--R", "0.01", "--e0", "5e-6"], 1, "missing.csv: no such file"),
        (["fit-sliding", "x.csv"], 2, "required: --R, --e0"),
    ],
)
def test_bad_input_is_one_line_and_writes_nothing(tmp_path, args, status, pattern):
    r = run(*args, "-o", "out.csv", cwd=tmp_path) if args[0] == "predict" else run(*args, cwd=tmp_path)
    assert r.returncode == status, (r.stdout, r.stderr)
    assert len(r.stderr.strip().splitlines()) == 1 and pattern in r.stderr, r.stderr
    assert not (tmp_path / "out.csv").exists()


def test_help_has_examples():
    for cmd in ("predict", "fit-indentation", "fit-sliding"):
        r = run(cmd, "--help")
        assert r.returncode == 0 and "examples:" in r.stdout and "poroslide " in r.stdout


def test_fit_indentation_from_a_csv(tmp_path):
    m = Material(0.01, 5e-6, 2e7, 2e-17)
    t = np.geomspace(0.02, 400, 50)
    rows = indentation_dataset(m, [0.03, 0.12, 0.48], t, noise_a_m=0.1e-6, seed=5)
    path = tmp_path / "ind.csv"
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["load_mN", "t_s", "a_um"])
        w.writerows(zip(*(rows[k].tolist() for k in ("load_mN", "t_s", "a_um")), strict=True))
    r = run("fit-indentation", "ind.csv", "--R", "0.01", "--e0", "5e-6", "-o", "fit.json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    fit = json.loads((tmp_path / "fit.json").read_text())
    assert fit["success"] and fit["material"]["E_tilde_Pa"] == fit["E_tilde"]
    assert (
        abs(fit["kappa"] - 2e-17) < 4.5 * fit["kappa_se"]
        and abs(fit["E_tilde"] - 2e7) < 4.5 * fit["E_tilde_se"]
    )
    assert "joint: E_tilde =" in r.stdout
    # the fit's JSON is a material file for predict
    again = run("predict", "--material", "fit.json", "--Fn", "0.1", "--v", "1e-5", cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    row = next(csv.DictReader(again.stdout.splitlines()))
    m = Material(0.01, 5e-6, fit["E_tilde"], fit["kappa"])
    assert float(row["a_m"]) == float(predict_sliding(m, 0.1, 1e-5)["a_m"][0])


def test_fit_errors_name_the_row(tmp_path):
    (tmp_path / "ind.csv").write_text("load_mN,t_s,a_um\n30,0.1,abc\n")
    r = run("fit-indentation", "ind.csv", "--R", "0.01", "--e0", "5e-6", "-o", "fit.json", cwd=tmp_path)
    assert r.returncode == 1 and "ind.csv: line 2, column a_um" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and not (tmp_path / "fit.json").exists()
