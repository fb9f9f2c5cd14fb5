"""Bad input stops with one line naming the field, file and row: configuration and CSV datasets."""

import copy
import os
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from poroslide.pipeline.workflow import io
from poroslide.pipeline.workflow.config import ConfigError, input_dirs, validate

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT = yaml.safe_load((ROOT / "workflow" / "config.yaml").read_text())


def with_change(path, value):
    cfg = copy.deepcopy(DEFAULT)
    *keys, last = path.split(".")
    d = cfg
    for k in keys:
        d = d[k]
    if value is DELETE:
        del d[last]
    else:
        d[last] = value
    return cfg


class _Delete:
    """The value of a case that removes the key (its repr names it: test ids must be the same in
    every xdist worker, which an object's address is not)."""

    def __repr__(self):
        return "<deleted>"


DELETE = _Delete()


def test_default_config_is_valid():
    assert validate(copy.deepcopy(DEFAULT), SCHEMA)["synthetic"] is True


def test_validation_fills_in_the_schemas_defaults():
    """An optional key left out reads as its schema default (what its absence means); keys given,
    and workflow/config.yaml as a whole, are left as they are (but for benchmarks.run, null: synthetic
    mode only, which becomes true)."""
    expected = copy.deepcopy(DEFAULT)
    expected["benchmarks"]["run"] = True
    assert validate(copy.deepcopy(DEFAULT), SCHEMA) == expected
    cfg = copy.deepcopy(DEFAULT)
    for key in ("inputs", "cavitation_loads_mN", "sliding"):
        del cfg[key]
    del cfg["scenes"]["figures"], cfg["model"]["branch_jobs"], cfg["friction"]["near_vc"]
    cfg["sliding"] = {"friction": "circular"}
    validate(cfg, SCHEMA)
    assert cfg["inputs"] == {"indentation": None, "friction": None}
    assert cfg["cavitation_loads_mN"] == [] and cfg["model"]["branch_jobs"] == 1
    assert cfg["sliding"] == {"friction": "circular", "noise_ab_um": [0.5, 2.0],
                              "images": {"n": 40, "cameras": [{"photons_full_scale": 2.0e4,
                                                               "read_noise": 4.0},
                                                              {"photons_full_scale": 2.0e3,
                                                               "read_noise": 12.0}]}}
    assert cfg["friction"]["near_vc"] == {"n": 0, "span": 3.0}
    nulls = {"load_mN": None, "v_mm_s": None}
    assert cfg["scenes"]["figures"] == {"cavitation": nulls, "contact_low": nulls, "contact_high": nulls,
                                        "shape_inset": dict(nulls, v_over_vc=20.0)}
    other = copy.deepcopy(DEFAULT)
    del other["sliding"]
    validate(other, SCHEMA)["sliding"]["noise_ab_um"].append(9.0)  # each config gets its own copy
    assert validate(with_change("sliding", DELETE), SCHEMA)["sliding"]["noise_ab_um"] == [0.5, 2.0]


def test_setup_from_config_is_r_and_e0():
    from poroslide.pipeline.workflow.config import setup_from_config

    cfg = validate(copy.deepcopy(DEFAULT), SCHEMA)
    assert setup_from_config(cfg) == {"R_m": 25.9e-3, "e0_m": 3.1e-6}
    assert setup_from_config(cfg, truth=True) == {"R_m": 25.9e-3, "e0_m": 3.1e-6, "E_tilde_Pa": 43.0e6,
                                                  "kappa_m4_per_N_s": 5.5e-18}


CONFIG_CASES = [
    ("material.R_m", -1.0, r"^config: material\.R_m must be > 0, got -1\.0$"),
    ("material.R_m", 0.0, r"^config: material\.R_m must be > 0, got 0\.0$"),
    ("material.e0_m", 0, r"^config: material\.e0_m must be > 0"),
    ("material.E_tilde_Pa", -43e6, r"^config: material\.E_tilde_Pa must be > 0"),
    ("material.kappa_m4_per_N_s", 0.0, r"^config: material\.kappa_m4_per_N_s must be > 0"),
    ("material.E_tilde_Pa", DELETE, r"^config: material\.E_tilde_Pa is required when synthetic is true"),
    ("loads_mN", [], r"^config: loads_mN must have at least 1 item"),
    ("loads_mN", [50, 200, 50], r"^config: loads_mN must not contain duplicates"),
    ("loads_mN", [50, -200], r"^config: loads_mN\.1 must be > 0"),
    ("velocities_mm_s", [0.01, 0.001, 0.1], r"^config: velocities_mm_s must be strictly increasing"),
    ("velocities_mm_s", [0.0, 0.1, 0.2], r"^config: velocities_mm_s\.0 must be > 0"),
    ("velocities_mm_s", [-1e-3, 0.1, 0.2], r"^config: velocities_mm_s\.0 must be > 0"),
    ("indentation.noise_a_um", -0.1, r"^config: indentation\.noise_a_um must be >= 0"),
    ("friction.noise_Ft_rel", -0.01, r"^config: friction\.noise_Ft_rel must be >= 0"),
    ("friction.noise_ab_um", "lots", r"^config: friction\.noise_ab_um must be of type number"),
    ("friction.near_vc.span", 1.0, r"^config: friction\.near_vc\.span must be > 1, got 1\.0$"),
    ("friction.near_vc.n", -1, r"^config: friction\.near_vc\.n must be >= 0, got -1$"),
    ("friction.near_vc.n", 5.0, r"^config: friction\.near_vc\.n must be an integer: write 5, not 5\.0$"),
    ("friction.near_vc", {"n": 5}, r"^config: friction\.near_vc: 'span' is a required property$"),
    ("indentation.t_min_s", 5000.0, r"^config: indentation\.t_min_s must be < indentation\.t_max_s"),
    ("indentation.n_times", 3, r"^config: indentation\.n_times must be >= 5"),
    ("model.pe_max", 1.0, r"^config: model\.pe_max must be > 1"),
    ("model.rtol", 1e-20, r"^config: model\.rtol must be >= 1e-13"),
    ("seed", -3, r"^config: seed must be >= 0"),
    ("colour", "blue", r"^config: unknown key\(s\) 'colour' in \(top level\)"),
    ("material.nu", 0.45, r"^config: unknown key\(s\) 'nu' in material"),
    ("synthetic", "yes", r"^config: synthetic must be of type boolean"),
]


@pytest.mark.parametrize("path, value, message", CONFIG_CASES,
                         ids=[c[0] + "=" + repr(c[1]) for c in CONFIG_CASES])
def test_bad_config_value(path, value, message):
    with pytest.raises(ConfigError, match=message) as exc:
        validate(with_change(path, value), SCHEMA)
    assert "\n" not in str(exc.value)


def test_real_data_mode_needs_existing_inputs(tmp_path):
    cfg = with_change("synthetic", False)
    with pytest.raises(ConfigError, match=r"^config: inputs\.indentation must name a CSV file"):
        validate(cfg, SCHEMA)
    cfg["inputs"] = {"indentation": str(tmp_path / "nope.csv"), "friction": str(tmp_path / "f.csv")}
    with pytest.raises(ConfigError, match=r"^config: inputs\.indentation: file not found"):
        validate(cfg, SCHEMA)


# ---- CSV files ---------------------------------------------------------------------------

GOOD_INDENTATION = "load_mN,t_s,a_um\n" + "".join(f"{L},{t},{50 + t}\n" for L in (50, 200)
                                                 for t in range(1, 7))
GOOD_FRICTION = ("load_mN,v_mm_s,Ft_mN,a_um,b_um\n"
                 "50,0.001,8.0,104.0,104.0\n"
                 "50,0.01,9.0,103.0,102.0\n"
                 "50,0.1,7.0,90.0,70.0\n"
                 "200,0.01,100.0,146.0,140.0\n"
                 "200,0.1,90.0,139.0,120.0\n"
                 "200,1,60.0,120.0,80.0\n")


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_good_files_read_back(tmp_path):
    df = io.read_indentation(write(tmp_path, "i.csv", GOOD_INDENTATION))
    assert list(df.columns) == ["load_mN", "t_s", "a_um"] and len(df) == 12
    fr = io.read_friction(write(tmp_path, "f.csv", GOOD_FRICTION))
    assert fr["Ft_mN"].tolist() == [8.0, 9.0, 7.0, 100.0, 90.0, 60.0]


CSV_CASES = [
    ("indentation", GOOD_INDENTATION.replace("a_um", "radius"),
     r"i\.csv: missing column\(s\) a_um; found 'load_mN', 't_s', 'radius'; required: load_mN, t_s, a_um"),
    ("indentation", GOOD_INDENTATION.replace("50,3,53", "50,3,abc"),
     r"i\.csv: line 4, column a_um: 'abc' is not a finite number"),
    ("indentation", GOOD_INDENTATION.replace("50,3,53", "50,3,"),
     r"i\.csv: line 4, column a_um: '' is not a finite number"),
    ("indentation", GOOD_INDENTATION.replace("50,3,53", "50,3,nan"),
     r"i\.csv: line 4, column a_um: 'nan' is not a finite number"),
    ("indentation", GOOD_INDENTATION.replace("50,3,53", "50,3,inf"),
     r"i\.csv: line 4, column a_um: 'inf' is not a finite number"),
    ("indentation", GOOD_INDENTATION.replace("50,3,53", "50,-3,53"),
     r"i\.csv: line 4, column t_s: -3 must be > 0"),
    ("indentation", GOOD_INDENTATION.replace("50,3,53", "50,3,-53"),
     r"i\.csv: line 4, column a_um: -53 must be > 0"),
    ("indentation", GOOD_INDENTATION + "600,1,80\n600,2,81\n",
     r"i\.csv: load_mN=600 has 2 point\(s\); at least 5 are needed"),
    ("indentation", "load_mN,t_s,a_um\n", r"i\.csv: no data rows"),
    ("friction", GOOD_FRICTION.replace("Ft_mN,", ""), r"f\.csv: missing column\(s\) Ft_mN"),
    ("friction", GOOD_FRICTION.replace("0.001", "0"), r"f\.csv: line 2, column v_mm_s: 0 must be > 0"),
    ("friction", GOOD_FRICTION.replace("140.0", "x"),
     r"f\.csv: line 5, column b_um: 'x' is not a finite number$"),
]


@pytest.mark.parametrize("kind, text, message", CSV_CASES,
                         ids=[f"{c[0]}-{i}" for i, c in enumerate(CSV_CASES)])
def test_bad_csv(tmp_path, kind, text, message):
    name = "i.csv" if kind == "indentation" else "f.csv"
    reader = io.read_indentation if kind == "indentation" else io.read_friction
    with pytest.raises(io.DataError, match=message) as exc:
        reader(write(tmp_path, name, text))
    assert "\n" not in str(exc.value)


def test_missing_file(tmp_path):
    with pytest.raises(io.DataError, match=r"file not found"):
        io.read_friction(tmp_path / "absent.csv")


def test_atomic_write_leaves_no_partial_file(tmp_path):
    target = tmp_path / "out.csv"
    io.write_csv(pd.DataFrame({"a": [1.0]}), target)
    before = target.read_bytes()

    class Boom(pd.DataFrame):
        def to_csv(self, *a, **k):
            Path(a[0]).write_text("partial")
            raise RuntimeError("disk full")

    with pytest.raises(RuntimeError):
        io.write_csv(Boom({"a": [2.0]}), target)
    assert target.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"]


def test_every_writer_goes_through_atomic_path_with_normal_permissions(tmp_path):
    """CSV, JSON, NPZ and figure files: no temporary file left, permissions from the umask."""

    from poroslide.pipeline import figures

    io.write_csv({"a": np.arange(3.0)}, tmp_path / "t.csv")
    io.write_json({"x": 1}, tmp_path / "t.json")
    io.write_npz(tmp_path / "t.npz", x=np.arange(4))
    plt = figures.style()
    fig, ax = plt.subplots()
    ax.plot([0, 1])
    figures.save(fig, tmp_path / "f.png", tmp_path / "f.pdf")
    plt.close(fig)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["f.pdf", "f.png", "t.csv", "t.json", "t.npz"]
    mask = os.umask(0)
    os.umask(mask)
    assert {p.stat().st_mode & 0o777 for p in tmp_path.iterdir()} == {0o666 & ~mask}


def test_conda_env_pins_match_environment_txt():
    pins = [line.strip() for line in (ROOT / "environment.txt").read_text().splitlines()
            if line.strip() and not line.startswith(("#", "-e"))]
    env = yaml.safe_load((ROOT / "workflow" / "envs" / "poroslide.yaml").read_text())
    pip = next(d for d in env["dependencies"] if isinstance(d, dict))["pip"]
    assert sorted(pip) == sorted(pins)


def _real_data_user(tmp_path, **extra):
    """A real-data config written by a user, its CSVs beside it in `tmp_path`/data."""
    (tmp_path / "data").mkdir(exist_ok=True)
    for kind in ("indentation", "friction"):
        (tmp_path / "data" / f"{kind}.csv").write_text("x\n")
    return dict(synthetic=False, material=dict(R_m=5e-3, e0_m=8e-6),
                inputs=dict(indentation="indentation.csv", friction="friction.csv"), **extra)


def _merged(user):
    cfg = copy.deepcopy(DEFAULT)
    for k, v in user.items():
        cfg[k] = dict(cfg[k], **v) if isinstance(v, dict) and isinstance(cfg.get(k), dict) else v
    return cfg


@pytest.mark.parametrize("user, run, cavitation", [
    ({}, True, [700, 1000]),                               # the default run: the paper's Fig. 3 loads
    ({"loads_mN": [30.0, 100.0]}, True, []),              # own loads: the largest data load
    ({"loads_mN": [30.0], "cavitation_loads_mN": [90.0]}, True, [90.0]),
    ({"benchmarks": {"run": False, "quick": False, "full": False}}, False, [700, 1000]),
])
def test_run_dependent_defaults_in_synthetic_mode(user, run, cavitation):
    cfg = validate(_merged(user), SCHEMA, user=user)
    assert cfg["benchmarks"]["run"] is run and cfg["cavitation_loads_mN"] == cavitation


def test_real_data_runs_skip_benchmarks_and_the_papers_cavitation_loads_unless_asked(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    user = _real_data_user(tmp_path)
    dirs = {"indentation": tmp_path / "data", "friction": tmp_path / "data"}
    cfg = validate(_merged(user), SCHEMA, user=user, input_dirs=dirs)
    assert cfg["benchmarks"]["run"] is False and cfg["cavitation_loads_mN"] == []
    asked = dict(user, benchmarks={"run": True, "quick": True, "full": False}, cavitation_loads_mN=[50.0])
    cfg = validate(_merged(asked), SCHEMA, user=asked, input_dirs=dirs)
    assert cfg["benchmarks"]["run"] is True and cfg["cavitation_loads_mN"] == [50.0]


def test_the_old_benchmarks_key_names_its_new_name():
    user = {"benchmarks": {"enabled": False}}
    with pytest.raises(ConfigError, match=r"^config: benchmarks\.enabled has been renamed: write "
                                          r"benchmarks\.run "):
        validate(_merged(user), SCHEMA, user=user)


def test_relative_inputs_are_read_from_the_config_files_folder(tmp_path, monkeypatch):
    """The last config file that sets inputs.<kind> gives its folder; inside the working directory the
    path stays relative (messages show the user's names), outside it becomes absolute; --config values
    are read from the working directory."""
    user = _real_data_user(tmp_path)
    first, mine = tmp_path / "first.yaml", tmp_path / "data" / "mine.yaml"
    first.write_text(yaml.safe_dump({"inputs": {"friction": "elsewhere.csv"}}))
    mine.write_text(yaml.safe_dump(user))
    dirs = input_dirs([first, mine])
    assert dirs == {"indentation": tmp_path / "data", "friction": tmp_path / "data"}
    assert input_dirs([mine], {"inputs": {"friction": "f.csv"}}) == {"indentation": tmp_path / "data"}
    monkeypatch.chdir(tmp_path)
    cfg = validate(_merged(user), SCHEMA, user=user, input_dirs=dirs)
    assert cfg["inputs"] == {"indentation": "data/indentation.csv", "friction": "data/friction.csv"}
    (tmp_path / "run").mkdir()
    monkeypatch.chdir(tmp_path / "run")
    cfg = validate(_merged(user), SCHEMA, user=user, input_dirs=dirs)
    assert cfg["inputs"]["friction"] == str(tmp_path / "data" / "friction.csv")
    with pytest.raises(ConfigError, match=r"inputs\.indentation: file not found: .*indentation\.csv \(a "
                                          r"relative path is read from the folder of the config file "
                                          r"that gives it"):
        validate(_merged(user), SCHEMA, user=user, input_dirs={"indentation": tmp_path, "friction": tmp_path})


def test_the_reader_knows_the_columns_the_generator_writes(tmp_path):
    """A friction dataset measured on images (its radii's standard errors and correlation) is read back
    with every column: the generator's and the reader's column names are the same."""
    from poroslide import synthetic

    assert synthetic.RADIUS_SE_COLUMNS == io.RADIUS_SE_COLUMNS
    table = pd.DataFrame({"load_mN": [50.0] * 3, "v_mm_s": [0.01, 0.1, 1.0], "Ft_mN": [5.0, 9.0, 12.0],
                          "a_um": [100.0, 95.0, 90.0], "b_um": [100.0, 80.0, 60.0],
                          "a_se_um": [0.01, 0.01, 0.02], "b_se_um": [0.02, 0.03, 0.04],
                          "ab_corr": [0.1, 0.2, 0.3]})
    path = tmp_path / "friction.csv"
    table.to_csv(path, index=False)
    back = io.read_friction(path)
    for column in io.FRICTION_COLUMNS + io.RADIUS_SE_COLUMNS:
        assert np.allclose(back[column], table[column], rtol=1e-15), column
