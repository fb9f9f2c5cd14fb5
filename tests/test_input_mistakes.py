"""The mistakes of a lab with its own files, each stopped with its reason and no stale or missing output.

The data are tests/data/mistakes/: `clean/` is a consistent real-data set (indentation and friction
drawn from the model for R = 12.7 mm, e0 = 5 µm, Ẽ = 20 MPa, κ = 2e-17 m⁴/(N s), loads 30, 120 and
480 mN, with noise) and its config; every other folder holds only what a mistake changes (a file, or
the config), the rest is taken from `clean/`. Each case asserts the exception or the exit status, the
one line that says what is wrong, and that nothing was written. The unit cases call the checks the
workflow runs; the slow ones run snakemake on the case's folder (``-s <clone>/Snakefile -d <folder>``).
"""

import copy
import os
import re
import shutil
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from poroslide.fitting import fit_joint, fit_load
from poroslide.pipeline.derived.analysis import fit_indentation_table, peclet_mismatch, peclet_table
from poroslide.pipeline.workflow import io
from poroslide.pipeline.workflow.config import (
    ConfigError,
    check_data_loads,
    check_files,
    input_dirs,
    merge,
    validate,
)

ROOT = Path(__file__).resolve().parents[1]
MISTAKES = ROOT / "tests" / "data" / "mistakes"
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT = yaml.safe_load((ROOT / "workflow" / "config.yaml").read_text())
R, E0 = 12.7e-3, 5.0e-6  # the set-up of tests/data/mistakes/clean


def folder(tmp_path, name) -> Path:
    """The case `name` as a run's folder: clean/'s files, with the case's own in their place."""
    run = tmp_path / name
    run.mkdir()
    for f in (MISTAKES / "clean").iterdir():
        shutil.copy(f, run / f.name)
    for f in (MISTAKES / name).iterdir():
        shutil.copy(f, run / f.name)
    return run


def files(path):
    return sorted(str(p.relative_to(path)) for p in path.rglob("*") if p.is_file())


def one_line(exc_info, pattern):
    message = str(exc_info.value)
    assert "\n" not in message, message
    assert re.search(pattern, message), f"{pattern!r} not in {message!r}"
    return message


def read(run, **kwargs):
    return io.read_inputs(run / "indentation.csv", run / "friction.csv", R=R, e0=E0, **kwargs)


def merged(user):
    """workflow/config.yaml with `user` merged over it, as Snakemake merges --configfile."""
    return merge(copy.deepcopy(DEFAULT), copy.deepcopy(user))


def test_the_clean_case_passes_every_check(tmp_path):
    run = folder(tmp_path, "clean")
    with warnings.catch_warnings():
        warnings.simplefilter("error", io.DataWarning)
        ind, fr = read(run)
    assert sorted(set(ind.load_mN)) == sorted(set(fr.load_mN)) == [30, 120, 480]
    per_load, material = fit_indentation_table(ind, R=R, e0=E0)
    assert material["success"] and per_load["success"].all()
    assert peclet_mismatch(peclet_table(fr, per_load), "friction.csv") is None


# ---- 1. a warning the checks compute reaches the user -------------------------------------------

def test_a_warning_survives_a_caller_without_a_module_name(tmp_path):
    """Snakemake runs the Snakefile with __name__ = None; a warning attributed to such a frame is
    dropped by Python. Friction radii 1.3 × the indentation plateau (another calibration) must still be
    reported."""
    run = folder(tmp_path, "radii-other-calibration")
    code = compile("read_inputs(ind, fr, R=R, e0=E0)", "Snakefile", "exec")
    namespace = {"__name__": None, "read_inputs": io.read_inputs, "ind": run / "indentation.csv",
                 "fr": run / "friction.csv", "R": R, "E0": E0}
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", io.DataWarning)
        exec(code, namespace)
    messages = [str(w.message) for w in caught if issubclass(w.category, io.DataWarning)]
    assert any(re.search(r"friction\.csv: line \d+, column a_um: .* is 1\.3\d* × the largest indentation "
                         r"radius .* are both files in µm, and radii \(not "
                         r"diameters\)\?$", m) for m in messages), messages


# ---- 3. friction data that the sliding fit cannot use ---------------------------------------------

@pytest.mark.parametrize("name, pattern", [
    ("two-velocities",
     r"friction\.csv: load_mN=120 has 2 velocities; the sliding fit needs at least 3 per load"),
    ("one-row-friction",
     r"friction\.csv: load_mN=30 has 1 velocity; the sliding fit needs at least 3 per load"),
])
def test_fewer_than_three_velocities_at_a_load(tmp_path, name, pattern):
    run = folder(tmp_path, name)
    before = files(run)
    with pytest.raises(io.DataError) as err:
        read(run)
    one_line(err, pattern)
    assert files(run) == before


def test_the_config_asks_for_three_velocities():
    with pytest.raises(ConfigError) as err:
        validate(merged({"velocities_mm_s": [0.01, 0.1]}), SCHEMA)
    one_line(err, r"^config: velocities_mm_s must have at least 3 item\(s\)")


# ---- 4. a key given twice in a config file ----------------------------------------------------------

@pytest.mark.parametrize("name, pattern", [
    ("material-pasted-twice",
     r"config\.yaml: line 8: key 'material' is given twice \(first on line 3\); YAML would keep the "
     r"last silently"),
    ("user-then-default-copy", r"config\.yaml: line 12: key 'synthetic' is given twice \(first on line 1\)"),
])
def test_a_key_given_twice_is_an_error_with_its_lines(tmp_path, name, pattern):
    run = folder(tmp_path, name)
    with pytest.raises(ConfigError) as err:
        check_files([run / "config.yaml"])
    one_line(err, pattern)


def test_a_key_given_twice_inside_a_section(tmp_path):
    f = tmp_path / "mine.yaml"
    f.write_text("synthetic: false\nmaterial:\n  R_m: 12.7e-3\n  e0_m: 5.0e-6\n  R_m: 25.9e-3\n")
    with pytest.raises(ConfigError) as err:
        check_files([f])
    one_line(err, r"mine\.yaml: line 5: key 'R_m' is given twice \(first on line 3\)")


def test_the_workflow_defaults_have_no_key_twice():
    check_files([ROOT / "workflow" / "config.yaml", *sorted((ROOT / "tests" / "configs").glob("*.yaml"))])


# ---- 5. unit mistakes that magnitudes show --------------------------------------------------------

@pytest.mark.parametrize("name, pattern, warning", [
    ("Ft-in-N", r"friction\.csv: line \d+, column Ft_mN: every Ft/Fn is below 0\.001 .*Ft_mN in N\?.*"
                r"check_plausibility: false$", r"every Ft/Fn is below 0\.001"),
    ("radii-as-diameters",
     r"friction\.csv: line \d+, column a_um: .* is 2\.0\d × the largest indentation radius .* radii \(not "
     r"diameters\)\?; if this range is intended, set check_plausibility: false$",
     r"is 2\.0\d × the largest indentation radius"),
])
def test_an_implausible_magnitude_stops_unless_intended(tmp_path, name, pattern, warning):
    """Friction in N, radii given as diameters: a stop with the likely mistake; check_plausibility: false
    (the range intended) turns it into a warning."""
    run = folder(tmp_path, name)
    with pytest.raises(io.DataError) as err:
        read(run)
    one_line(err, pattern)
    with pytest.warns(io.DataWarning, match=warning):
        read(run, plausible=False)


@pytest.mark.parametrize("name, pattern", [
    ("v-in-um-per-s",
     r"friction\.csv: lines .*: at v/v_c = .* the contact is round .*is v_mm_s in mm/s \(not µm/s\)"),
    ("t-in-ms", r"friction\.csv: lines .*: at v/v_c = .* the contact is round .*t_s of the indentation file "
                r"in seconds \(not ms\)"),
])
def test_velocities_or_times_in_another_unit_are_named_after_the_fit(tmp_path, name, pattern):
    """The contact shape says where v/v_c lies: round far above v_c is 1000 × off, in v or in t."""
    run = folder(tmp_path, name)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", io.DataWarning)
        ind, fr = read(run)
    per_load, material = fit_indentation_table(ind, R=R, e0=E0)
    assert material["success"]  # the fit alone cannot see it
    why = peclet_mismatch(peclet_table(fr, per_load), "friction.csv")
    assert why and "\n" not in why and re.search(pattern, why), why


def test_the_radius_in_mm_stops_the_config(tmp_path):
    run = folder(tmp_path, "R-in-mm")
    user = yaml.safe_load((run / "config.yaml").read_text())
    with pytest.raises(ConfigError) as err:
        validate(merged(user), SCHEMA, user=user, input_dirs=input_dirs([run / "config.yaml"]))
    one_line(err, r"^config: material\.R_m = 12\.7 m is outside the plausible range \[0\.0001, 1\] m: R_m is "
                  r"the sphere radius in metres")


def curve(load_mN):
    ind = pd.read_csv(MISTAKES / "clean" / "indentation.csv")
    g = ind[ind.load_mN == load_mN]
    return g.t_s.to_numpy(), g.a_um.to_numpy() * 1e-6


@pytest.mark.parametrize("kwargs, pattern", [
    (dict(R=R, e0=E0, Fn=30.0),
     r"^Ẽ = .* Pa is outside what a hydrogel film gives, \[1000, 1e\+09\]: is Fn in N"),
    (dict(R=R * 1e3, e0=E0, Fn=0.03), r"^(Ẽ|a0/R) = .* is outside what a hydrogel film gives"),
])
def test_library_fits_outside_hydrogel_films_fail_with_the_likely_mistake(kwargs, pattern):
    t, a = curve(30)
    fit = fit_load(t, a, **kwargs)
    assert not fit.success and fit.status == 6 and re.search(pattern, fit.message), fit.message
    assert fit_load(t, a, **kwargs, check_plausible=False).success  # the range intended
    good = fit_load(t, a, R=R, e0=E0, Fn=0.03)
    assert good.success and 1e6 < good.E_tilde < 1e8


def test_the_joint_fit_checks_its_material_too():
    curves = [(F * 1e-3 * 1000, *curve(F)) for F in (30, 120, 480)]  # loads in N written as mN
    joint = fit_joint(curves, R=R, e0=E0)
    assert not joint.success and joint.status == 6 and "is Fn in N" in joint.message, joint.message


# ---- 6. a(t) that is no creep curve ----------------------------------------------------------------

@pytest.mark.parametrize("name, pattern", [
    ("flat-a", r"indentation\.csv: load_mN=120: a_um is 150 on every row \(lines 16–29\): a constant a\(t\)"),
    ("decreasing-a", r"indentation\.csv: load_mN=120: a_um falls with t_s .*are t_s and a_um swapped"),
])
def test_flat_or_falling_a_of_t_is_refused_before_the_fit(tmp_path, name, pattern):
    run = folder(tmp_path, name)
    with pytest.raises(io.DataError) as err:
        read(run)
    one_line(err, pattern)


# ---- 7. a cell is a decimal number ------------------------------------------------------------------

def test_a_digit_group_underscore_is_not_a_number(tmp_path):
    run = folder(tmp_path, "digit-group-underscore")
    with pytest.raises(io.DataError) as err:
        read(run)
    one_line(err, r"indentation\.csv: line 7, column t_s: '1_0\.36532188' is not a finite number \(a "
                  r"digit-group underscore: write 10\.36532188 if that is the number\)")


# ---- 8. the rows and the load at fault -------------------------------------------------------------

def test_two_runs_at_one_load_are_named_by_their_lines_and_load(tmp_path):
    run = folder(tmp_path, "two-runs-at-30mN")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", io.DataWarning)
        ind = io.read_indentation(run / "indentation.csv")
    messages = [str(w.message) for w in caught]
    # the first row of the second run (line 44) shares load and time with line 2, not with line 3
    assert any(re.search(r"lines 2 and 44 share load_mN=30, t_s=0\.3 with "
                         r"different values", m) for m in messages)
    assert any(re.search(r"line 44: t_s restarts at 0\.3 at load_mN=30 .*two runs "
                         r"at one load\?", m) for m in messages)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        _, material = fit_indentation_table(ind, R=R, e0=E0)
    assert not material["success"] and material["status"] == 7
    assert re.search(r"the curve at Fn = 0\.03 N is not one creep curve", material["message"]), \
        material["message"]


# ---- 10. messages that say what to do ----------------------------------------------------------------

def test_loads_mN_in_real_data_mode_must_be_the_files_loads(tmp_path):
    """A subset would be silently ignored (every load of the files is analysed): refused; the files'
    own loads (a config shared with synthetic runs) are fine."""
    run = folder(tmp_path, "loads-in-real-mode")
    user = yaml.safe_load((run / "config.yaml").read_text())
    config = validate(merged(user), SCHEMA, user=user, input_dirs=input_dirs([run / "config.yaml"]))
    with pytest.raises(ConfigError) as err:
        check_data_loads(config, user, [30.0, 120.0, 480.0])
    one_line(err, r"^config: loads_mN = \[30, 120\] but the loads of inputs\.indentation are 30, 120, 480: a "
                  r"real-data run analyses every load of your files")
    check_data_loads(config, dict(user, loads_mN=[480, 30, 120]), [30.0, 120.0, 480.0])


def test_a_tilde_in_inputs_is_the_home_folder(tmp_path, monkeypatch):
    run = folder(tmp_path, "inputs-with-tilde")
    monkeypatch.setenv("HOME", str(run))
    user = yaml.safe_load((run / "config.yaml").read_text())
    config = validate(merged(user), SCHEMA, user=user, input_dirs=input_dirs([run / "config.yaml"]))
    assert Path(config["inputs"]["indentation"]) == run / "indentation.csv"


def test_a_variable_in_inputs_is_named_in_the_message(tmp_path, monkeypatch):
    run = folder(tmp_path, "inputs-with-variable")
    monkeypatch.setenv("DATA", str(run))
    user = yaml.safe_load((run / "config.yaml").read_text())
    with pytest.raises(ConfigError) as err:
        validate(merged(user), SCHEMA, user=user, input_dirs=input_dirs([run / "config.yaml"]))
    one_line(err, r"^config: inputs\.indentation: file not found: .*\$DATA/indentation\.csv .*environment "
                  r"variables such as \$HOME are not expanded")


def test_loads_measured_on_each_row_are_named(tmp_path):
    run = folder(tmp_path, "per-row-loads")
    with pytest.raises(io.DataError) as err:
        read(run)
    one_line(err, r"indentation\.csv: lines 2 to 15, column load_mN: 14 distinct loads lie within 2% of each "
                  r"other \(29\.\d+ to 30\.\d+\): loads measured on each row\?.*nominal load")


@pytest.mark.parametrize("name, pattern", [
    ("tab-in-config",
     r"^config: .*config\.yaml: line 4: a tab in the indentation; YAML indents with spaces only$"),
    ("malformed-config", r"^config: .*config\.yaml: line 3, column \d+: not valid YAML \("),
    ("material-pasted-twice", r"^config: .*config\.yaml: line 8: key 'material' is given twice"),
    ("clean", r"^config: .*config\.yaml: valid \(real-data mode\)$"),
])
def test_the_config_checker_names_the_line(tmp_path, name, pattern):
    """What Snakemake reports without a line (YAML errors, tabs) or not at all (keys twice): the
    checker the README's troubleshooting points to."""
    run = folder(tmp_path, name)
    p = subprocess.run([sys.executable, "-m", "poroslide.pipeline.workflow.config", "config.yaml"], cwd=run,
                       capture_output=True, text=True, timeout=120,
                       env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
    assert p.returncode == (0 if name == "clean" else 1), p.stdout + p.stderr
    out = p.stdout.strip().splitlines()
    assert len(out) == 1 and re.search(pattern, out[0]), p.stdout + p.stderr


JOB = """
import sys
from poroslide.pipeline.workflow import joblog
joblog.to_log(sys.argv[1])
print("in the log")
if sys.argv[2] == "fail":
    raise ValueError("friction.csv: load_mN=30 has 2 velocities\\nsecond line")
"""


@pytest.mark.parametrize("outcome", ["ok", "fail"])
def test_a_job_log_is_closed_and_an_error_reaches_the_console(tmp_path, outcome):
    log = tmp_path / "job.log"
    p = subprocess.run([sys.executable, "-X", "dev",
                        "-c", JOB, str(log), outcome], capture_output=True, text=True,
                       timeout=120, env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
    assert "ResourceWarning" not in p.stderr + log.read_text()
    assert "in the log" in log.read_text() and "in the log" not in p.stdout
    if outcome == "ok":
        assert p.returncode == 0 and p.stderr == ""
    else:
        assert p.returncode == 1
        assert p.stderr.strip().splitlines() == [
            f"error: friction.csv: load_mN=30 has 2 velocities (traceback in {log})"]
        assert "Traceback" in log.read_text()


# ---- end to end: snakemake on the case's folder ----------------------------------------------------

def snakemake(run, *args):
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    return subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"), "-d", str(run),
                           "-j2",
                           *args, "--configfile", str(run / "config.yaml")], cwd=run, env=env,
                          capture_output=True,
                          text=True, timeout=900)


def written(run):
    return [f for f in files(run) if f.startswith(("results/", "logs/"))]


@pytest.mark.slow
@pytest.mark.parametrize("name, pattern", [
    ("two-velocities", r"^input error: .*friction\.csv: load_mN=120 has 2 velocities"),
    ("flat-a", r"^input error: .*indentation\.csv: load_mN=120: a_um is 150 on every row"),
    ("Ft-in-N", r"^input error: .*friction\.csv: line \d+, column Ft_mN: every Ft/Fn is below 0\.001"),
    ("material-pasted-twice", r"^config: .*config\.yaml: line 8: key 'material' is given twice"),
    ("user-then-default-copy", r"^config: .*config\.yaml: line 12: key 'synthetic' is given twice"),
    ("loads-in-real-mode",
     r"^config: loads_mN = \[30, 120\] but the loads of inputs\.indentation are 30, 120, 480"),
    ("R-in-mm", r"^config: material\.R_m = 12\.7 m is outside the plausible range"),
    ("radii-as-diameters",
     r"^input error: .*friction\.csv: line \d+, column a_um: .* radii \(not diameters\)\?"),
    ("one-row-friction", r"^input error: .*friction\.csv: load_mN=30 has 1 velocity"),
    ("decreasing-a", r"^input error: .*indentation\.csv: load_mN=120: a_um falls with t_s"),
    ("digit-group-underscore",
     r"^input error: .*indentation\.csv: line 7, column t_s: '1_0\.36532188' is not a finite"),
    ("per-row-loads", r"^input error: .*indentation\.csv: lines 2 to 15, column load_mN: 14 distinct loads"),
])
def test_the_workflow_stops_before_any_job(tmp_path, name, pattern):
    run = folder(tmp_path, name)
    p = snakemake(run)
    assert p.returncode != 0
    assert len([line for line in p.stderr.splitlines() if re.search(pattern, line)]) == 1, p.stderr[-2000:]
    assert written(run) == []


@pytest.mark.slow
def test_the_workflow_prints_the_input_warning(tmp_path):
    run = folder(tmp_path, "radii-other-calibration")
    p = snakemake(run, "-n")
    assert p.returncode == 0, p.stderr[-2000:]
    assert re.search(r"^input warning: .*friction\.csv: line \d+, column a_um: .* radii \(not "
                     r"diameters\)\?$", p.stderr,
                     re.M), p.stderr[-2000:]
    assert written(run) == []


@pytest.mark.slow
@pytest.mark.parametrize("name", ["v-in-um-per-s", "t-in-ms"])
def test_the_workflow_names_a_unit_mistake_after_the_fit_and_goes_no_further(tmp_path, name):
    run = folder(tmp_path, name)
    p = snakemake(run, "results/peclet.csv")
    assert p.returncode != 0
    lines = [line for line in p.stderr.splitlines() if line.startswith("input error: ")]
    assert len(lines) == 1 and re.search(r"the contact is round .*(not µm/s|not "
                                         r"ms).*check_plausibility: false$",
                                         lines[0]), p.stderr[-2000:]
    assert not (run / "results" / "peclet.csv").exists()
    products = [f for f in written(run)
                if f.startswith("results/") and not f.startswith("results/benchmarks/")]
    assert products == ["results/fit/material.json", "results/fit/per_load.csv"]  # the fit, valid on its own


@pytest.mark.slow
def test_a_replaced_input_with_an_older_time_stamp_is_analysed_again(tmp_path):
    run = folder(tmp_path, "clean")
    assert snakemake(run, "results/peclet.csv").returncode == 0
    before = (run / "results" / "peclet.csv").read_text()
    old = time.time() - 10 * 86400
    edited = tmp_path / "friction.csv"  # the same file with other friction forces, from another folder
    fr = pd.read_csv(run / "friction.csv")
    fr["Ft_mN"] *= 1.1
    fr.to_csv(edited, index=False)
    os.utime(edited, (old, old))
    shutil.copy2(edited, run / "friction.csv")  # as cp -p / rsync -a: the old time stamp kept
    plan = snakemake(run, "results/peclet.csv", "-n")
    assert "rule compute_peclet" in plan.stdout and "Params have changed" in plan.stdout, plan.stdout[-2000:]
    assert snakemake(run, "results/peclet.csv").returncode == 0
    after = pd.read_csv(run / "results" / "peclet.csv")
    assert (run / "results" / "peclet.csv").read_text() != before
    assert np.allclose(after["Ft_mN"], fr["Ft_mN"], rtol=1e-9)
    assert "Nothing to be done" in snakemake(run, "results/peclet.csv", "-n").stdout


@pytest.mark.slow
@pytest.mark.parametrize("case, message", [
    ("malformed-config", "Config file is not valid JSON or YAML"),
    ("tab-in-config", "Config file is not valid JSON or YAML"),
    ("missing-config", "No such file or directory: 'absent.yaml'"),
    ("target-after-configfile", "No such file or directory: 'results/peclet.csv'"),
])
def test_what_snakemake_reports_itself_is_as_the_readme_says(tmp_path, case, message):
    """Snakemake reads --configfile before the workflow: these end in its own messages, which the
    README's troubleshooting names (and the config checker gives the line of the first two)."""
    run = folder(tmp_path, case if (MISTAKES / case).is_dir() else "clean")
    args = {"missing-config": ["--configfile", "absent.yaml"],
            "target-after-configfile": ["--configfile", "config.yaml", "results/peclet.csv"]}.get(
        case, ["--configfile", "config.yaml"])
    p = subprocess.run([sys.executable, "-m", "snakemake", "-s", str(ROOT / "Snakefile"),
                        "-j2", *args], cwd=run,
                       capture_output=True, text=True, timeout=600,
                       env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
    assert p.returncode != 0 and message in p.stderr, p.stderr[-2000:]
    readme = (ROOT / "README.md").read_text()
    assert message.split(": '")[0].split(" '")[0] in readme.replace("\n", " ")
    assert written(run) == []
