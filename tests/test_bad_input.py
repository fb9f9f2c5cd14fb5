"""Bad input and damaged outputs: one line naming the file, line, column or field, nothing written.

Every case asserts the exception (or, end to end, the exit status), its one-line message and that
no file was written. The unit cases run the validators the workflow runs before any job
(`poroslide.pipeline.workflow.io`, `poroslide.pipeline.workflow.config`); the slow cases run snakemake in a
scratch copy of the repository on the configs in tests/configs/ (shared helpers from test_workflow).
"""

import copy
import json
import re
import warnings
from pathlib import Path

import pytest
import yaml

from poroslide.pipeline.workflow import io
from poroslide.pipeline.workflow.config import ConfigError, merge, validate

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ROOT / "tests" / "configs"
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT = yaml.safe_load((ROOT / "workflow" / "config.yaml").read_text())
IND = (CONFIGS / "realdata" / "indentation.csv").read_text()
FRI = (CONFIGS / "realdata" / "friction.csv").read_text()
R, E0 = 25.9e-3, 3.1e-6  # the set-up of tests/configs/realdata (see tests/configs/real_data.yaml)


# ---- helpers -----------------------------------------------------------------------------------

def lines(text):
    return text.splitlines(keepends=True)


def set_cell(text, line, column, value):
    """`text` with the cell of `column` on (1-based) `line` replaced."""
    ls = lines(text)
    header = ls[0].strip().split(",")
    cells = ls[line - 1].rstrip("\n").split(",")
    cells[header.index(column)] = str(value)
    ls[line - 1] = ",".join(cells) + "\n"
    return "".join(ls)


def scale_column(text, column, factor):
    ls = lines(text)
    header = ls[0].strip().split(",")
    k = header.index(column)
    out = [ls[0]]
    for line in ls[1:]:
        cells = line.rstrip("\n").split(",")
        cells[k] = repr(float(cells[k]) * factor)
        out.append(",".join(cells) + "\n")
    return "".join(out)


def insert(text, after_line, extra):
    ls = lines(text)
    return "".join(ls[:after_line] + [extra] + ls[after_line:])


def raises_one_line(tmp_path, exc_type, pattern, fn, *args, **kwargs):
    """`fn` raises `exc_type` whose single-line message matches `pattern`; `tmp_path` is unchanged."""
    before = sorted(p.name for p in tmp_path.rglob("*"))
    with pytest.raises(exc_type) as err:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", io.DataWarning)
            fn(*args, **kwargs)
    message = str(err.value)
    assert "\n" not in message, message
    assert re.search(pattern, message), f"{pattern!r} not in {message!r}"
    assert sorted(p.name for p in tmp_path.rglob("*")) == before
    return message


def merged(user):
    """workflow/config.yaml with `user` merged over it, as Snakemake merges --configfile."""
    return merge(copy.deepcopy(DEFAULT), copy.deepcopy(user))


# ---- CSV files on their own --------------------------------------------------------------------

# (id, kind, file content (str or bytes), pattern of the message)
CSV_CASES = [
    ("empty-0-bytes", "indentation", "",
     r"i\.csv: file is empty \(0 bytes\); expected a header line load_mN,t_s,a_um"),
    ("only-comments", "indentation", "# nothing yet\n\n# still nothing\n",
     r"i\.csv: no header line; expected load_mN,t_s,a_um"),
    ("header-only", "friction", "load_mN,v_mm_s,Ft_mN,a_um,b_um\n", r"f\.csv: no data rows$"),
    ("semicolons", "indentation", IND.replace(",", ";"),
     r"i\.csv: missing column\(s\) load_mN, t_s, a_um; found 'load_mN;t_s;a_um' \(the header is one column: "
     r"the file looks separated by semicolons; it must be comma-separated\)"),
    ("tabs", "friction", FRI.replace(",", "\t"), r"f\.csv: missing column\(s\) .*separated by tabs"),
    ("header-with-spaces-inside", "indentation", IND.replace("load_mN,t_s,a_um", "load mN,t s,a um"),
     r"i\.csv: missing column\(s\) load_mN, t_s, a_um; found 'load mN', 't s', 'a um'; required: "
     r"load_mN, t_s, a_um"),
    ("renamed-column", "indentation", IND.replace("a_um", "radius"), r"found 'load_mN', 't_s', 'radius'"),
    ("missing-friction-column", "friction", FRI.replace("Ft_mN,", "", 1),
     r"f\.csv: missing column\(s\) Ft_mN"),
    ("text-cell", "indentation", set_cell(IND, 4, "a_um", "abc"),
     r"i\.csv: line 4, column a_um: 'abc' is not a finite number"),
    ("empty-cell", "indentation", set_cell(IND, 4, "a_um", ""),
     r"i\.csv: line 4, column a_um: '' is not a finite number"),
    ("nan-cell", "indentation", set_cell(IND, 5, "t_s", "nan"),
     r"i\.csv: line 5, column t_s: 'nan' is not a finite number"),
    ("inf-cell", "friction", set_cell(FRI, 3, "Ft_mN", "inf"),
     r"f\.csv: line 3, column Ft_mN: 'inf' is not a finite number"),
    ("overflowing-cell", "indentation", set_cell(IND, 6, "a_um", "1e400"),
     r"i\.csv: line 6, column a_um: '1e400' is not a finite number"),
    ("a-1e300", "indentation", set_cell(IND, 6, "a_um", "1e300"),
     r"i\.csv: line 6, column a_um: 1e\+300 is outside \[1, 100000\]: in nm\? a_um is in µm"),
    ("a-in-metres", "indentation", scale_column(IND, "a_um", 1e-6),
     r"i\.csv: line 2, column a_um: 5\.66\d*e-05 is outside \[1, 100000\]: in metres or mm\? a_um is the "
     r"contact radius in µm"),
    ("t-in-ms", "indentation", scale_column(IND, "t_s", 1e3),
     r"i\.csv: line 12, column t_s: 1175195\.802 is outside \[0, 1000000\]: in ms\? t_s is the time since "
     r"loading in seconds"),
    ("loads-in-newton", "indentation", scale_column(IND, "load_mN", 1e-3),
     r"i\.csv: line 14, column load_mN: every load is below 1 mN \(largest 0\.6\): in N\? load_mN is in mN"),
    ("friction-loads-in-newton", "friction", scale_column(scale_column(FRI, "load_mN", 1e-3), "Ft_mN", 1e-3),
     r"f\.csv: line 6, column load_mN: every load is below 1 mN"),
    ("friction-a-in-metres", "friction", scale_column(FRI, "a_um", 1e-6),
     r"f\.csv: line 2, column a_um: .* in metres or mm\?"),
    ("v-in-um-per-s", "friction", scale_column(FRI, "v_mm_s", 1e5),
     r"f\.csv: line 5, column v_mm_s: 100000 is outside \[0, 10000\]: in µm/s\? v_mm_s is in mm/s"),
    ("Ft-in-uN", "friction", scale_column(FRI, "Ft_mN", 1e4),
     r"f\.csv: line 6, column Ft_mN: .* is outside .*in µN\?"),
    ("negative-time", "indentation", set_cell(IND, 4, "t_s", "-3"),
     r"i\.csv: line 4, column t_s: -3 must be > 0"),
    ("zero-radius", "indentation", set_cell(IND, 7, "a_um", "0"),
     r"i\.csv: line 7, column a_um: 0 must be > 0"),
    ("zero-velocity", "friction", set_cell(FRI, 2, "v_mm_s", "0.0"),
     r"f\.csv: line 2, column v_mm_s: 0 must be > 0"),
    ("too-few-points", "indentation", IND + "200,1,150\n200,2,152\n",
     r"i\.csv: load_mN=200 has 2 point\(s\); at least 5 are needed"),
    ("extra-field", "indentation", set_cell(IND, 9, "a_um", "80,81"),
     r"i\.csv: line 9: 4 field\(s\), the header \(line 1\) has 3"),
    ("duplicated-row", "indentation", IND + lines(IND)[2],
     r"i\.csv: lines 3 and 26 are the same row \(load_mN=50, t_s=0\.2552766096, a_um=65\.99083035\); a "
     r"duplicated row would be fitted as an independent measurement: remove it"),
    ("duplicated-file", "friction", FRI + "".join(lines(FRI)[1:]),
     r"f\.csv: lines 2 and 10 are the same row"),
    ("not-utf8", "indentation", IND.encode() + b"50,9\xff,60\n",
     r"i\.csv: line 26: not a readable CSV file \(not UTF-8 text"),
    ("unterminated-quote", "indentation", IND + '50,"3000.5,80\n',
     r"i\.csv: line 26: not a readable CSV line"),
    # line numbers count blank lines, comment lines and multi-line quoted cells as the file has them
    ("line-after-blank-lines", "indentation", set_cell(insert(insert(IND, 3, "\n"), 3, "\n"), 9, "a_um", "x"),
     r"i\.csv: line 9, column a_um: 'x' is not a finite number"),
    ("line-after-comments", "indentation", set_cell(insert(IND, 2, "# image 2 was blurred\n"), 10, "t_s",
                                                    "?"),
     r"i\.csv: line 10, column t_s: '\?' is not a finite number"),
    ("line-after-multiline-cell", "indentation",
     "load_mN,t_s,a_um,note\n50,1,60,\"two\nlines\"\n50,2,61,\n50,3,x,\n",
     r"i\.csv: line 5, column a_um: 'x' is not a finite number"),
    # the set-up's physics, on the friction file alone
    ("zeta-2.5", "friction", set_cell(FRI, 4, "b_um", 2.5 * 82.84787649),
     r"f\.csv: line 4, columns b_um, a_um: ζ = b/a = 2\.5 > 1: .*columns swapped\?"),
    ("Ft-twice-Fn", "friction", set_cell(FRI, 7, "Ft_mN", 1200),
     r"f\.csv: line 7, column Ft_mN: 1200 is not below the load load_mN = 600 \(Ft/Fn = 2\): are "
     r"both in mN\?"),
]


@pytest.mark.parametrize("kind, text, pattern", [c[1:] for c in CSV_CASES], ids=[c[0] for c in CSV_CASES])
def test_bad_csv_file(tmp_path, kind, text, pattern):
    path = tmp_path / ("i.csv" if kind == "indentation" else "f.csv")
    (path.write_bytes if isinstance(text, bytes) else path.write_text)(text)
    reader = io.read_indentation if kind == "indentation" else io.read_friction
    raises_one_line(tmp_path, io.DataError, pattern, reader, path)


def test_missing_file_and_directory(tmp_path):
    raises_one_line(tmp_path, io.DataError, r"absent\.csv: file not found$", io.read_indentation,
                    tmp_path / "absent.csv")
    (tmp_path / "d.csv").mkdir()
    raises_one_line(tmp_path, io.DataError, r"d\.csv: is a directory, not a CSV file$", io.read_friction,
                    tmp_path / "d.csv")


def test_harmless_variations_are_read(tmp_path):
    """Spaces around names and values, a BOM, comments, blank lines, CRLF: the same table."""
    ref = io.read_indentation(write(tmp_path, "ref.csv", IND))
    variants = [IND.replace(",", " , "), "\ufeff" + IND, "# my data\n\n" + IND + "\n# end\n",
                IND.replace("\n", "\r\n")]
    for k, text in enumerate(variants):
        assert io.read_indentation(write(tmp_path, f"v{k}.csv", text)).equals(ref), k


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


# ---- legal but unusual: warnings, the run goes on ----------------------------------------------

WARNING_CASES = [
    ("small-radius", "indentation", scale_column(IND, "a_um", 0.1),
     r"i\.csv: line 2, column a_um: 5\.66\d* is unusual \(below 10\)"),
    ("long-creep", "indentation", set_cell(IND, 25, "t_s", 2e5),
     r"i\.csv: line 25, column t_s: 200000 is unusual \(above 100000"),
    ("repeated-time", "indentation", set_cell(IND, 3, "t_s", "0.1"),
     r"i\.csv: lines 2 and 3 share load_mN=50, t_s=0\.1 with different values"),
]


@pytest.mark.parametrize("kind, text, pattern", [c[1:] for c in WARNING_CASES],
                         ids=[c[0] for c in WARNING_CASES])
def test_unusual_values_warn_in_one_line(tmp_path, kind, text, pattern):
    path = write(tmp_path, "i.csv" if kind == "indentation" else "f.csv", text)
    reader = io.read_indentation if kind == "indentation" else io.read_friction
    with pytest.warns(io.DataWarning) as rec:
        reader(path)
    assert any(re.search(pattern, str(w.message)) for w in rec), [str(w.message) for w in rec]
    assert all("\n" not in str(w.message) for w in rec)


# ---- the two files against each other and the set-up (R, e0) -----------------------------------

SETUP_CASES = [
    ("load-50.000000001-reported-exactly", IND, FRI.replace("\n50,0.01,", "\n50.000000001,0.01,"), R, E0,
     r"f\.csv: load_mN=50\.000000001 has no indentation curve in .*i\.csv \(its loads: 50, 600\)"),
    ("R-in-um-a-not-small", IND, FRI, 25.9e-6, E0,
     r"i\.csv: column a_um: 194\.5328083 µm is not small against the sphere radius material\.R_m = 2\.59e-05 "
     r"m \(a/R = 7\.51 > 0\.1\); R_m is in metres, a_um in µm$"),
    ("deeper-than-the-film", IND, FRI, R, 3.1e-10,
     r"i\.csv: load_mN=50: the depth a²/\(2R\) = 0\.\d+ µm of its largest a_um is not below the film "
     r"thickness material\.e0_m = 3\.1e-10 m: check the units"),
]


@pytest.mark.parametrize("ind, fri, R_m, e0_m, pattern", [c[1:] for c in SETUP_CASES],
                         ids=[c[0] for c in SETUP_CASES])
def test_inputs_inconsistent_with_each_other_or_the_setup(tmp_path, ind, fri, R_m, e0_m, pattern):
    i, f = write(tmp_path, "i.csv", ind), write(tmp_path, "f.csv", fri)
    raises_one_line(tmp_path, io.DataError, pattern, io.read_inputs, i, f, R=R_m, e0=e0_m)


def test_sliding_radius_larger_than_the_indentation_plateau_warns(tmp_path):
    i, f = write(tmp_path, "i.csv", IND), write(tmp_path, "f.csv",
                                                scale_column(scale_column(FRI, "a_um", 1.5),
                                                                                "b_um", 1.5))
    with pytest.warns(io.DataWarning,
                      match=r"f\.csv: line \d+, column a_um: .* is 1\.\d+ × the largest indentation "
                      r"radius at load_mN=\d+ .*are both files in µm, and radii \(not diameters\)\?$"):
        io.read_inputs(i, f, R=R, e0=E0)


def test_consistent_inputs_pass(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ind, fr = io.read_inputs(write(tmp_path, "i.csv", IND), write(tmp_path, "f.csv", FRI), R=R, e0=E0)
    assert len(ind) == 24 and len(fr) == 8


# ---- configuration: types, magnitudes, real-data mode ------------------------------------------

def bad_config(name):
    return yaml.safe_load((CONFIGS / "bad" / name).read_text())


CONFIG_CASES = [
    # (id, user settings, pattern)
    ("replicates.n-200.0", bad_config("float_for_integer.yaml"),
     r"^config: replicates\.n must be an integer: write 200, not 200\.0$"),
    ("field_grid-201.0", bad_config("float_field_grid.yaml"),
     r"^config: model\.field_grid must be an integer: write 201, not 201\.0$"),
    ("n_times-60.0", {"indentation": {"n_times": 60.0}},
     r"^config: indentation\.n_times must be an integer: write 60"),
    ("seed-true", {"seed": True}, r"^config: seed must be of type integer, got True$"),
    ("e0-5e-6-as-text", bad_config("number_read_as_text.yaml"),
     r"^config: material\.e0_m must be a number, got the text '5e-6' \(YAML .*: write 5\.0e-6\)$"),
    ("E-43.0e6-as-text", {"material": {"E_tilde_Pa": "43.0e6"}},
     r"must be a number, got the text '43\.0e6' .*write 43\.0e\+6\)$"),
    ("R-in-mm", bad_config("radius_in_mm.yaml"),
     r"^config: material\.R_m = 25\.9 m is outside the plausible range \[0\.0001, 1\] m: R_m is the sphere "
     r"radius in metres"),
    ("e0-in-um", bad_config("thickness_in_um.yaml"),
     r"^config: material\.e0_m = 3\.1 m is outside the plausible range \[1e-08, 0\.001\] m: e0_m is the film "
     r"thickness in metres"),
    ("E-in-MPa", {"material": {"E_tilde_Pa": 43.0}},
     r"^config: material\.E_tilde_Pa = 43\.0 Pa is outside the plausible range"),
    ("loads-in-N", bad_config("loads_in_newton.yaml"), r"^config: loads_mN are all below 1 mN .*: in N\?"),
    ("synthetic-film-thinner-than-depth", {"material": {"e0_m": 1.0e-7}},
     r"^config: material: at 1000 mN the depth δ∞ = .* is not below e0_m = 1e-07 m"),
    ("forgot-synthetic-false", bad_config("forgot_synthetic_false.yaml"),
     r"^config: inputs\.indentation is given but synthetic is true: add synthetic: false to "
     r"analyse your files"),
    ("real-data-without-material", bad_config("real_data_without_material.yaml"),
     r"^config: material\.R_m must be given in your config file when synthetic is false \(the default, .* is "
     r"the paper's set-up, not yours\)$"),
    ("real-data-without-e0", dict(bad_config("real_data_without_material.yaml"), material={"R_m": 0.02}),
     r"^config: material\.e0_m must be given in your config file when synthetic is false"),
    ("input-is-a-directory", bad_config("input_is_directory.yaml"),
     r"^config: inputs\.indentation: is a directory, not a CSV file: inputs$"),
]


@pytest.mark.parametrize("user, pattern", [c[1:] for c in CONFIG_CASES], ids=[c[0] for c in CONFIG_CASES])
def test_bad_config(tmp_path, monkeypatch, user, pattern):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "inputs").mkdir()
    write(tmp_path / "inputs", "indentation.csv", IND)
    write(tmp_path / "inputs", "friction.csv", FRI)
    raises_one_line(tmp_path, ConfigError, pattern, validate, merged(user), SCHEMA, user=user)


def test_real_data_config_with_own_material_passes(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "inputs").mkdir()
    write(tmp_path / "inputs", "indentation.csv", IND)
    write(tmp_path / "inputs", "friction.csv", FRI)
    user = yaml.safe_load((CONFIGS / "real_data.yaml").read_text())
    assert validate(merged(user), SCHEMA, user=user)["synthetic"] is False


# ---- damaged rule outputs read back by later rules ---------------------------------------------

def fit_outputs():
    per_load = "load_mN,tau_s,tau_se_s,a0_m,delta_inf_m,E_tilde_Pa,kappa_m4_per_N_s\n" \
               "50,9.1,0.1,0.0001,2e-07,43000000,5.5e-18\n600,40,0.3,0.0002,7e-07,43000000,5.5e-18\n"
    material = dict(R_m=R, e0_m=E0, E_tilde_Pa=43e6, E_tilde_se_Pa=1e5, kappa_m4_per_N_s=5.5e-18,
                    kappa_se_m4_per_N_s=1e-20, success=True,
                    per_load=[dict(load_mN=50.0), dict(load_mN=600.0)])
    return per_load, json.dumps(material)


OUTPUT_CASES = [
    ("material-truncated", lambda p, m: (p, m[: len(m) // 2]),
     r"material\.json: damaged output of rule fit_indentation \(not valid JSON: .*\); delete it and run "
     r"snakemake again to rebuild it \(rule fit_indentation\)$"),
    ("material-empty", lambda p, m: (p, ""),
     r"material\.json: damaged output of rule fit_indentation \(not valid JSON"),
    ("material-nan", lambda p, m: (p, m.replace("43000000.0", "NaN")),
     r"material\.json: damaged output of rule fit_indentation \(E_tilde_Pa is nan, not a finite number\)"),
    ("material-not-an-object", lambda p, m: (p, "[1, 2]"),
     r"material\.json: damaged output .*\(not a JSON object\)"),
    # written before material.json carried the set-up: stale, not served (R_m, e0_m would be missing)
    ("material-without-setup", lambda p, m: (p, m.replace('"R_m": 0.0259, ', "")),
     r"material\.json: damaged or stale output of rule fit_indentation \(no R_m\); delete it and run "
     r"snakemake again to rebuild it \(rule fit_indentation\)$"),
    ("per-load-empty", lambda p, m: ("", m),
     r"per_load\.csv: damaged output of rule fit_indentation \(empty, 0 bytes\)"),
    ("per-load-lost-a-row", lambda p, m: ("".join(lines(p)[:2]), m),
     r"per_load\.csv: damaged or stale output of rule fit_indentation \(loads 50, expected 50, "
     r"600\); delete it"),
    ("per-load-cut-mid-line", lambda p, m: (p[:-25], m),
     r"per_load\.csv: damaged output of rule fit_indentation \(line 3, column delta_inf_m: empty cell, not a "
     r"finite number\)"),
    ("per-load-missing-column", lambda p, m: (p.replace("tau_se_s", "tau_se"), m),
     r"per_load\.csv: damaged output .*\(missing column\(s\) tau_se_s\)"),
]


@pytest.mark.parametrize("damage, pattern", [c[1:] for c in OUTPUT_CASES], ids=[c[0] for c in OUTPUT_CASES])
def test_damaged_fit_output_is_not_served(tmp_path, damage, pattern):
    per_load, material = damage(*fit_outputs())
    p, m = write(tmp_path, "per_load.csv", per_load), write(tmp_path, "material.json", material)
    raises_one_line(tmp_path, io.DataError, pattern, io.read_fit, p, m)


def test_intact_fit_output_reads_back(tmp_path):
    per_load, material = fit_outputs()
    df, mat = io.read_fit(write(tmp_path, "per_load.csv", per_load),
                          write(tmp_path, "material.json", material))
    assert list(df["load_mN"]) == [50, 600] and mat["E_tilde_Pa"] == 43e6
    assert (mat["R_m"], mat["e0_m"]) == (R, E0)  # the set-up, for the rules after the fit


def test_damaged_replicate_rows_name_their_rule(tmp_path):
    p = write(tmp_path, "seed3.csv", "quantity,load_mN,estimate,se,truth,seed\ntau_s,50,9,0.1,9.1,3\n")
    raises_one_line(tmp_path, io.DataError,
                    r"seed3\.csv: damaged output of rule fit_replicate \(missing column\(s\) "
                    r"noise_a_um\); delete it and run snakemake again to rebuild it \(rule fit_replicate\)$",
                    io.read_result_csv, p,
                    columns=io.REPLICATE_COLUMNS, rule="fit_replicate")


def test_partial_files_of_killed_jobs_are_found(tmp_path):
    with pytest.raises(RuntimeError):
        with io.atomic_path(tmp_path / "fig.pdf") as tmp:
            tmp.write_text("half a figure")
            partial = tmp
            raise RuntimeError("killed")
    assert not partial.exists()  # a normal failure cleans up; kill -9 cannot: simulate what it leaves
    left = tmp_path / "sub" / f".fig.pdf{io.PARTIAL}abc123.pdf"
    left.parent.mkdir()
    left.write_text("half")
    (tmp_path / "sub" / "fig.pdf").write_text("a real output")
    assert io.partial_files(tmp_path) == [left]


# ---- end to end: snakemake in a scratch copy (slow) --------------------------------------------

def snakemake_in(tmp_path, configfile, *args, inputs=None):
    """Run snakemake in a scratch copy with test_workflow's small settings and `configfile` over them;
    `inputs` maps names under the scratch directory to file contents."""
    from conftest import Workflow

    cwd = tmp_path / "wf"
    cwd.mkdir(exist_ok=True)
    if not (cwd / "Snakefile").exists():
        # the run-size settings of tests/configs/small.yaml alone (no set-up, no loads): a real-data run
        # analyses the loads of its files, and a loads_mN of the user's must be those
        Workflow.scratch(cwd, yaml.safe_load((CONFIGS / "small.yaml").read_text()))
    (cwd / "mine.yaml").write_text(Path(configfile).read_text())
    for name, text in (inputs or {}).items():
        (cwd / name).parent.mkdir(parents=True, exist_ok=True)
        (cwd / name).write_text(text)
    import os
    import subprocess
    import sys

    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    return cwd, subprocess.run([sys.executable, "-m", "snakemake", "-j2", *args, "--configfile", "small.yaml",
                                "mine.yaml"],
                               cwd=cwd, env=env, capture_output=True, text=True, timeout=900)


def written(cwd):
    """Files the workflow wrote (results, logs, synthetic data)."""
    return sorted(str(p.relative_to(cwd)) for d in ("results", "logs", "data_synthetic") if (cwd / d).exists()
                  for p in (cwd / d).rglob("*") if p.is_file())


REAL_INPUTS = {"inputs/indentation.csv": IND, "inputs/friction.csv": FRI}

WORKFLOW_CASES = [
    ("real_data_without_material.yaml", REAL_INPUTS,
     r"config: material\.R_m must be given in your config file"),
    ("forgot_synthetic_false.yaml", REAL_INPUTS,
     r"config: inputs\.indentation is given but synthetic is true"),
    ("number_read_as_text.yaml", {},
     r"config: material\.e0_m must be a number, got the text '5e-6' .*write 5\.0e-6"),
    ("float_for_integer.yaml", {}, r"config: replicates\.n must be an integer: write 200, not 200\.0"),
    ("../real_data.yaml", {"inputs/indentation.csv": "", "inputs/friction.csv": FRI},
     r"input error: inputs/indentation\.csv: file is empty \(0 bytes\)"),
    ("../real_data.yaml",
     {"inputs/indentation.csv": IND,
      "inputs/friction.csv": FRI.replace("\n50,0.01,", "\n50.000000001,0.01,")},
     r"input error: inputs/friction\.csv: load_mN=50\.000000001 has no indentation curve"),
]


@pytest.mark.slow
@pytest.mark.parametrize("configfile, inputs, pattern", WORKFLOW_CASES,
                         ids=[f"{c[0]}-{i}" for i, c in enumerate(WORKFLOW_CASES)])
def test_workflow_stops_before_any_job(tmp_path, configfile, inputs, pattern):
    cwd, p = snakemake_in(tmp_path, CONFIGS / "bad" / configfile, inputs=inputs)
    assert p.returncode != 0
    lines_ = [line for line in p.stderr.splitlines() if re.search(pattern, line)]
    assert len(lines_) == 1, p.stderr[-2000:]
    assert written(cwd) == []


def flat(text):
    """The indentation curves with a(t) held at each load's last value (no creep), tiny jitter."""
    ls = lines(text)
    rows = [line.rstrip("\n").split(",") for line in ls[1:]]
    last = {r[0]: r[2] for r in rows}
    return ls[0] + "".join(f"{r[0]},{r[1]},{float(last[r[0]]) + 0.01 * (k % 3 - 1):.6f}\n"
                           for k, r in enumerate(rows))


@pytest.mark.slow
def test_flat_indentation_curve_stops_the_fit_with_its_reason(tmp_path):
    cwd, p = snakemake_in(tmp_path, CONFIGS / "real_data.yaml", "results/fit/per_load.csv",
                          inputs={"inputs/indentation.csv": flat(IND), "inputs/friction.csv": FRI})
    assert p.returncode != 0
    msg = [line for line in p.stderr.splitlines() if "indentation fit failed" in line]
    assert msg and re.search(r"inputs/indentation\.csv: indentation fit failed at load_mN=50: τ = .* s lies "
                             r"outside the sampled times", msg[0]), p.stderr[-2000:]
    assert not (cwd / "results" / "fit").exists() or not any((cwd / "results" / "fit").iterdir())


@pytest.mark.slow
def test_paths_a_shell_would_mangle_and_damaged_outputs(tmp_path):
    """Input names with spaces, quotes, $(...), backticks, ;, &, ( and non-ASCII run through the fit and
    the Péclet table (the notebooks: test_paths_a_shell_would_mangle_reach_every_figure); a temporary file
    left by a killed job is removed at the start; a truncated fit output stops the next run with the
    file to delete, and deleting it rebuilds it."""
    cfg = yaml.safe_load((CONFIGS / "weird_paths.yaml").read_text())
    inputs = {cfg["inputs"]["indentation"]: IND, cfg["inputs"]["friction"]: FRI}
    cwd = tmp_path / "wf"
    left = cwd / "results" / "fit" / f".material.json{io.PARTIAL}dead00.json"
    left.parent.mkdir(parents=True)
    left.write_text("half")
    cwd, p = snakemake_in(tmp_path, CONFIGS / "weird_paths.yaml", "results/peclet.csv", inputs=inputs)
    assert p.returncode == 0, p.stderr[-3000:]
    assert not list(cwd.rglob("QA_INJECTED*"))
    assert not left.exists()
    assert len(io.read_result_csv(cwd / "results/peclet.csv", columns=("Pe",), rule="compute_peclet")) == 8

    material = cwd / "results/fit/material.json"
    good = material.read_bytes()
    stat = material.stat()
    material.write_bytes(good[: len(good) // 2])
    import os
    os.utime(material, ns=(stat.st_atime_ns, stat.st_mtime_ns))  # its old mtime: snakemake sees nothing to do
    cwd, p = snakemake_in(tmp_path, CONFIGS / "weird_paths.yaml", "results/peclet.csv")
    assert p.returncode != 0
    assert re.search(r"output error: results/fit/material\.json: damaged output of rule fit_indentation "
                     r"\(not valid JSON: .*\); delete it and run snakemake again to rebuild it \(rule "
                     r"fit_indentation\)", p.stderr), \
        p.stderr[-2000:]
    material.unlink()  # as the message says
    cwd, p = snakemake_in(tmp_path, CONFIGS / "weird_paths.yaml", "results/fit/material.json",
                          "results/peclet.csv")
    assert p.returncode == 0, p.stderr[-3000:]
    assert material.read_bytes() == good


def test_the_workflow_has_one_onstart_handler():
    """Snakemake keeps only the last `onstart:` defined: a second one would silently drop the other's
    work (here: removing the partial files of killed jobs)."""
    handlers = [f.name for f in (ROOT / "workflow").rglob("*.smk") for line in f.read_text().splitlines()
                if line.startswith("onstart:")]
    handlers += [line for line in (ROOT / "Snakefile").read_text().splitlines()
                 if line.startswith("onstart:")]
    assert len(handlers) == 1, handlers
    assert "remove_partial_files()" in (ROOT / "workflow/rules" / handlers[0]).read_text()


@pytest.mark.slow
def test_paths_a_shell_would_mangle_reach_every_figure(other_run):
    """Input names a shell would mangle through a whole real-data build, figure notebooks and report
    included (conftest's `other_run`): every figure is drawn, no injected command ran, no temporary
    file is left, and the names reach papermill intact."""
    cwd, cfg = other_run
    names = cfg["inputs"]
    assert all(c in names["indentation"] + names["friction"] for c in "'\"$();&` ")
    assert not names["friction"].isascii()
    assert not list(cwd.rglob("QA_INJECTED*"))
    figures = sorted(f.stem for f in (cwd / "results" / "figures").glob("*.png"))
    assert figures == sorted(f.stem for f in (ROOT / "notebooks").glob("fig*.py"))
    assert not [f for f in (cwd / "results").rglob("*")
                if f.name.startswith(".") or f.name.endswith(".source.ipynb")]
    for name, key, kind in (("fig02_friction_velocity", "friction_csv", "friction"),
                            ("figS1_indentation", "indentation_csv", "indentation")):
        notebook = json.loads((cwd / f"results/notebooks/{name}.ipynb").read_text())
        assert notebook["metadata"]["papermill"]["parameters"][key] == names[kind]


# ---- the radii's standard errors (optional friction columns) -----------------------------------

def _with_se(text, a_se="0.05", b_se="0.06", corr=None, line=None, value=None):
    """The friction file with columns a_se_um, b_se_um (and ab_corr), `value` in `line`'s first new cell."""
    out = []
    for n, row in enumerate(text.splitlines(), start=1):
        if n == 1:
            extra = ["a_se_um", "b_se_um"] + (["ab_corr"] if corr is not None else [])
            extra = [c for c in extra
                     if (c != "a_se_um" or a_se is not None) and (c != "b_se_um" or b_se is not None)]
        else:
            extra = [a_se, b_se] + ([corr] if corr is not None else [])
            extra = [c for c in extra if c is not None]
            if n == line:
                extra[0] = value
        out.append(",".join([row] + extra))
    return "\n".join(out) + "\n"


def test_radius_standard_errors_are_read_with_their_checks(tmp_path):
    """a_se_um, b_se_um (and ab_corr) are optional: read when given, both or neither, > 0, below the
    radius, a correlation within [-1, 1]; the sliding table then weights by them."""
    df = io.read_friction(write(tmp_path, "ok.csv", _with_se(FRI, corr="0.4")))
    assert list(df.columns[-3:]) == ["a_se_um", "b_se_um", "ab_corr"] and (df.ab_corr == 0.4).all()
    assert "a_se_um" not in io.read_friction(write(tmp_path, "plain.csv", FRI)).columns
    d = tmp_path / "bad"
    d.mkdir()
    raises_one_line(d, io.DataError, r"column a_se_um without b_se_um: give the standard errors of both",
                    io.read_friction, write(tmp_path, "one.csv", _with_se(FRI, b_se=None)))
    raises_one_line(d, io.DataError, r"line 3, column a_se_um: -0\.1 must be > 0",
                    io.read_friction, write(tmp_path, "neg.csv", _with_se(FRI, line=3, value="-0.1")))
    raises_one_line(d, io.DataError, r"line 2, column a_se_um: .* is not below a_um = .*is a_se_um in µm\?",
                    io.read_friction, write(tmp_path, "big.csv", _with_se(FRI, line=2, value="5e4")))
    raises_one_line(d, io.DataError, r"column ab_corr: 1\.5 is outside \[-1, 1\]",
                    io.read_friction, write(tmp_path, "corr.csv", _with_se(FRI, corr="1.5")))
    from poroslide.pipeline.derived.sliding import fit_sliding_table

    table = fit_sliding_table(df, R=R, e0=E0)
    assert table[table.success.astype(bool)].radius_se.astype(bool).all()
