"""Validation of the workflow configuration.

The structure (keys, types, ranges) is checked against the JSON schema in
``workflow/schemas/config.schema.yaml``; what a schema cannot say (sorted
velocities, inputs present in real-data mode, plausible magnitudes) is checked
here. Either way the result is one `ConfigError` whose one-line message names
the field (``material.R_m``) and says what is allowed.

Types are strict: ``integer`` means a YAML integer (``200``, not ``200.0``), and a
number that YAML read as text (``5e-6``: YAML needs a dot, ``5.0e-6``) is named
as such.

Real-data mode (``synthetic: false``) is decided from what *the user* wrote, not
from the merged configuration: Snakemake merges ``--configfile`` over the default
``workflow/config.yaml``, so the paper's material is always present there. The
workflow passes the user's own settings (`user`: the merged ``--configfile`` files
and ``--config`` values) and `validate` requires ``material.R_m`` and
``material.e0_m`` among them; ``inputs`` given while ``synthetic`` is true is an
error (a real-data config that forgot ``synthetic: false`` would otherwise analyse
synthetic data).

Relative ``inputs`` paths are read from the folder of the config file that names them (the last
``--configfile`` that sets the key, as Snakemake merges later files over earlier ones), so that a
config file and its data can live anywhere and the workflow can run from any directory
(``snakemake -s <clone>/Snakefile -d <dir> --configfile mine.yaml``); paths given with ``--config``
are read from the working directory. `input_dirs` finds these folders and `validate` resolves them.

Two defaults depend on the run: ``benchmarks.run: null`` becomes true in synthetic mode and false in
real-data mode, and ``cavitation_loads_mN`` of ``workflow/config.yaml`` (the paper's Fig. 3 loads)
applies only to runs on that file's loads: a run whose ``loads_mN`` the user sets, or a real-data
run, takes the empty list (the largest data load) unless the user sets it too.

The config files themselves are read again by `load_yaml` (`check_files`), because Snakemake's YAML
reader keeps the last of a key given twice without a word (a block pasted below the user's, a copy of
``workflow/config.yaml`` appended to one's own) and names no line for a syntax error or a tab:
each is a `ConfigError` with the file and line. ``python -m poroslide.pipeline.workflow.config
mine.yaml`` runs these checks and `validate` before Snakemake reads the file. In real-data mode a
``loads_mN`` of the user's must be the files' loads (`check_data_loads`): every load of the files is
analysed, and a subset would be ignored. ``check_plausibility: false`` turns the plausibility stops of
the data, the fit and the Péclet table into warnings.

Defaults live in the schema (``default``): `validate` fills them into the configuration, so
the workflow reads every key as ``config[...]``, present or not in the user's files.

The set-up of the experiment (the sphere radius R and the film thickness e0) reaches the
rules in one form: `setup_from_config` for what runs before the indentation fit (the
validation of the input files, the fit itself, the synthetic data and replicate studies); the
fit writes it into ``results/fit/material.json`` with its result, and every rule after it reads
it from there (`poroslide.pipeline.workflow.io.read_material`).
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import numpy as np

from poroslide.pipeline.workflow.io import SETUP_KEYS  # the set-up [m], config section ``material``


class ConfigError(ValueError):
    """The workflow configuration is invalid."""


#: field -> (lowest, highest plausible value, unit, what a value outside likely means).
PLAUSIBLE = {
    ("material", "R_m"): (1e-4, 1.0, "m", "R_m is the sphere radius in metres (25 mm is 25.0e-3)"),
    ("material", "e0_m"): (1e-8, 1e-3, "m", "e0_m is the film thickness in metres (3 µm is 3.0e-6)"),
    ("material", "E_tilde_Pa"): (1e3, 1e10, "Pa", "E_tilde_Pa is in Pa (40 MPa is 40.0e+6)"),
    ("material", "kappa_m4_per_N_s"): (1e-24, 1e-10, "m^4/(N s)",
                                       "kappa is permeability/viscosity in m^4/(N s)"),
}
#: The contact radius a0 of the synthetic material must be below this fraction of R (a ≪ R).
MAX_A0_OVER_R = 0.1


def _yaml_number(text: str) -> str:
    """How to write `text` (a number YAML read as a string, e.g. '5e-6') so YAML reads a float
    ('5.0e-6'); '' when `text` is not a finite number."""
    try:
        if not np.isfinite(float(text)):
            return ""
    except ValueError:
        return ""
    mantissa, _, exponent = text.strip().lower().partition("e")
    if "." not in mantissa:
        mantissa += ".0"
    if exponent and exponent[0] not in "+-":
        exponent = "+" + exponent
    return mantissa + (f"e{exponent}" if exponent else "")


def load_yaml(path) -> Any:
    """A YAML config file, read as Snakemake reads it, but with a `ConfigError` naming the file and line
    for what Snakemake would take silently (a key given twice: YAML keeps the last) or report without a
    line (a syntax error, a tab in the indentation)."""
    import yaml

    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"config: {path}: file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"config: {path}: not readable ({exc})") from None

    class Loader(yaml.SafeLoader):
        pass

    def mapping(loader, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = loader.construct_object(key_node, deep=deep)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise ConfigError(f"config: {path}: line {line}: key {key!r} is given twice (first on line "
                                  f"{seen[key]}); YAML would keep the last silently: remove one (to override "
                                  "the defaults, give each key once; the defaults of workflow/config.yaml "
                                  "apply to what you leave out)")
            seen[key] = line
        return loader.construct_mapping(node, deep=deep)

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, mapping)
    for n, line in enumerate(text.splitlines(), start=1):
        if "\t" in line[: len(line) - len(line.lstrip())]:
            raise ConfigError(f"config: {path}: line {n}: a tab in the indentation; YAML indents "
                              "with spaces only")
    try:
        return yaml.load(text, Loader=Loader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        what = " ".join(str(x) for x in (exc.problem, exc.context) if x)
        raise ConfigError(f"config: {path}: line {mark.line + 1}, column {mark.column + 1}: not valid "
                          f"YAML ({what})") from None
    except yaml.YAMLError as exc:
        raise ConfigError(f"config: {path}: not valid YAML ({str(exc).splitlines()[0]})") from None


def check_files(configfiles) -> None:
    """Each ``--configfile`` read by `load_yaml` (its errors are the `ConfigError` s), and a mapping."""
    for f in configfiles:
        data = load_yaml(f)
        if data is not None and not isinstance(data, dict):
            raise ConfigError(f"config: {f}: the file must hold keys (key: value lines), got a "
                              f"{type(data).__name__}")


def _integer(checker, instance):
    return isinstance(instance, int) and not isinstance(instance, bool)


def _field(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


#: (section, old key) -> what replaced it, for the message of a config written for an earlier version.
RENAMED = {("benchmarks", "enabled"): "benchmarks.run (true: always; false: never; null: "
                                      "synthetic mode only)"}


def _schema_message(err) -> str:
    where = _field(err.absolute_path)
    v = err.validator
    if v == "additionalProperties":
        extra = sorted(set(err.instance) - set(err.schema.get("properties", {})))
        renamed = [RENAMED[(where, k)] for k in extra if (where, k) in RENAMED]
        if renamed:
            return f"config: {where}.{extra[0]} has been renamed: write {renamed[0]}"
        return (f"config: unknown key(s) {', '.join(map(repr, extra))} in {where}; "
                f"allowed: {', '.join(err.schema['properties'])}")
    if v == "required":
        return f"config: {where}: {err.message}"
    if v in ("exclusiveMinimum", "minimum", "maximum", "exclusiveMaximum"):
        op = {"exclusiveMinimum": ">", "minimum": ">=", "maximum": "<=", "exclusiveMaximum": "<"}[v]
        return f"config: {where} must be {op} {err.validator_value}, got {err.instance!r}"
    if v == "uniqueItems":
        return f"config: {where} must not contain duplicates, got {err.instance!r}"
    if v == "minItems":
        return f"config: {where} must have at least {err.validator_value} item(s), got {err.instance!r}"
    if v == "type":
        want = err.validator_value
        if want == "integer" and isinstance(err.instance, float) and err.instance.is_integer():
            return f"config: {where} must be an integer: write {int(err.instance)}, not {err.instance!r}"
        if want in ("number", "integer") and isinstance(err.instance, str):
            hint = _yaml_number(err.instance)
            if hint:
                return (f"config: {where} must be a number, got the text {err.instance!r} (YAML "
                        "reads a number as text unless its mantissa has a dot and its exponent a "
                        f"sign: write {hint})")
        return f"config: {where} must be of type {want}, got {err.instance!r}"
    return f"config: {where}: {err.message}"


#: What synthetic data are drawn with besides the set-up: the true material (config ``material``).
TRUTH_KEYS = ("E_tilde_Pa", "kappa_m4_per_N_s")


def setup_from_config(config: dict, *, truth: bool = False) -> dict:
    """The set-up {R_m, e0_m} [m] from a validated config, for what runs before the indentation fit
    writes it into ``material.json``; with `truth`, also the synthetic material's Ẽ and κ (the keys
    of `poroslide.material.Material.from_config`)."""
    keys = SETUP_KEYS + (TRUTH_KEYS if truth else ())
    return {k: config["material"][k] for k in keys}


def _with_defaults(validator_class):
    """`validator_class` that also fills in each absent property's schema ``default`` (a copy)
    before it validates the properties, nested ones included."""
    import jsonschema

    properties = validator_class.VALIDATORS["properties"]

    def fill_then_validate(validator, props, instance, schema):
        if validator.is_type(instance, "object"):
            for name, sub in props.items():
                if "default" in sub and name not in instance:
                    instance[name] = copy.deepcopy(sub["default"])
        yield from properties(validator, props, instance, schema)

    return jsonschema.validators.extend(validator_class, {"properties": fill_then_validate})


def input_dirs(configfiles, overrides: dict | None = None) -> dict:
    """{kind: folder} for each ``inputs.<kind>`` set by a config file: the folder of the last of
    `configfiles` (the ``--configfile`` paths, in order) that sets it; a kind set in `overrides`
    (``--config``) is left out (read from the working directory). Unreadable files are skipped
    (Snakemake has read them already and reports its own errors)."""
    import yaml

    dirs = {}
    for f in configfiles:
        try:
            data = yaml.safe_load(Path(f).read_text())
        except (OSError, yaml.YAMLError):
            continue
        inputs = data.get("inputs") if isinstance(data, dict) else None
        for kind in ("indentation", "friction"):
            if isinstance(inputs, dict) and inputs.get(kind):
                dirs[kind] = Path(f).resolve().parent
    given = (overrides or {}).get("inputs")
    for kind in (given if isinstance(given, dict) else {}):
        dirs.pop(kind, None)
    return dirs


def _resolve_inputs(config: dict, dirs: dict) -> None:
    """Relative ``inputs`` paths read from the folder in `dirs` (in place); a path that ends up inside
    the working directory is written relative to it (messages then show the names the user knows)."""
    cwd = Path.cwd().resolve()
    for kind in ("indentation", "friction"):
        p = config["inputs"].get(kind)
        if p and p.startswith("~"):
            config["inputs"][kind] = str(Path(p).expanduser())
    for kind, base in dirs.items():
        p = config["inputs"].get(kind)
        if not p or Path(p).is_absolute():
            continue
        full = (Path(base) / p).resolve()
        config["inputs"][kind] = str(full.relative_to(cwd)) if full.is_relative_to(cwd) else str(full)


def _run_defaults(config: dict, user: dict) -> None:
    """The defaults that depend on the run (module docstring): benchmarks.run, cavitation_loads_mN."""
    if config["benchmarks"]["run"] is None:
        config["benchmarks"]["run"] = bool(config["synthetic"])
    own_loads = "loads_mN" in user or not config["synthetic"]
    if own_loads and "cavitation_loads_mN" not in user:
        config["cavitation_loads_mN"] = []


def validate(config: dict, schema_path, user: dict | None = None, input_dirs: dict | None = None) -> dict:
    """Check `config` against the schema and the rules below; fill in the schema's defaults
    (in place) and return it.

    `user` holds the settings the user wrote (``--configfile`` files and ``--config``
    merged, without the workflow's defaults); None means `config` is all the user's.
    `input_dirs` ({kind: folder}, from `input_dirs`) are the folders relative ``inputs`` paths
    are read from; absent kinds are read from the working directory.

    Rules beyond the schema: t_min_s < t_max_s; Ẽ and κ given in synthetic mode;
    velocities strictly increasing; magnitudes within `PLAUSIBLE` (the message names the
    likely unit mistake); loads not all below 1 mN (loads in N); in synthetic mode the
    material's δ∞ < e0 and a0 ≪ R at every load; ``inputs`` only with ``synthetic: false``;
    real-data mode (``synthetic: false``) needs ``material.R_m`` and ``material.e0_m`` from
    the user and ``inputs.indentation``, ``inputs.friction`` naming existing files.
    """
    import jsonschema
    import yaml

    schema = yaml.safe_load(Path(schema_path).read_text())
    base = jsonschema.Draft202012Validator
    strict = jsonschema.validators.extend(base, type_checker=base.TYPE_CHECKER.redefine("integer", _integer))
    validator = _with_defaults(strict)(schema)
    errors = sorted(validator.iter_errors(config),
                    key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    if errors:
        raise ConfigError(_schema_message(errors[0]))
    _run_defaults(config, config if user is None else user)
    _resolve_inputs(config, input_dirs or {})
    ind = config["indentation"]
    if ind["t_min_s"] >= ind["t_max_s"]:
        raise ConfigError("config: indentation.t_min_s must be < indentation.t_max_s, got "
                          f"{ind['t_min_s']!r} >= {ind['t_max_s']!r}")
    if config["synthetic"]:
        for key in ("E_tilde_Pa", "kappa_m4_per_N_s"):
            if key not in config["material"]:
                raise ConfigError(f"config: material.{key} is required when synthetic is true (it "
                                  "is the truth)")
    v = np.asarray(config["velocities_mm_s"], dtype=float)
    if (np.diff(v) <= 0).any():
        raise ConfigError("config: velocities_mm_s must be strictly increasing, got "
                          f"{config['velocities_mm_s']!r}")
    _check_magnitudes(config)
    inputs = config["inputs"]
    given = [k for k in ("indentation", "friction") if inputs[k]]
    if config["synthetic"] and given:
        raise ConfigError(f"config: inputs.{given[0]} is given but synthetic is true: add synthetic: false "
                          "to analyse your files (or remove inputs to run on synthetic data)")
    if config["synthetic"]:
        _check_synthetic_material(config)
        return config
    _check_real_data(config, config if user is None else user, input_dirs)
    return config


def _check_real_data(config, user, input_dirs):
    """Real-data mode: the set-up from the user's own files, and both input files present."""
    inputs = config["inputs"]
    mine = user.get("material") if isinstance(user.get("material"), dict) else {}
    for key in ("R_m", "e0_m"):
        if key not in mine:
            raise ConfigError(f"config: material.{key} must be given in your config file when synthetic "
                              f"is false (the default, {config['material'][key]!r} m, is the paper's "
                              "set-up, not yours)")
    for key in ("indentation", "friction"):
        p = inputs[key]
        if not p:
            raise ConfigError(f"config: inputs.{key} must name a CSV file when synthetic is false")
        if not Path(p).exists():
            where = (f" (a relative path is read from the folder of the config file that gives it, "
                     f"{input_dirs[key]})" if input_dirs and key in input_dirs else "")
            if "$" in p:
                where += " (environment variables such as $HOME are not expanded: write the path itself)"
            raise ConfigError(f"config: inputs.{key}: file not found: {p}{where}")
        if not Path(p).is_file():
            raise ConfigError(f"config: inputs.{key}: is a directory, not a CSV file: {p}")


def check_data_loads(config: dict, user: dict, loads_mN) -> None:
    """Real-data mode analyses every load of the files (`loads_mN`, the indentation file's): a
    ``loads_mN`` the user gives must be those loads (a config shared with synthetic runs), not a subset
    that would be silently ignored."""
    if config["synthetic"] or "loads_mN" not in user:
        return
    given, have = sorted(set(map(float, user["loads_mN"]))), sorted(set(map(float, loads_mN)))
    if len(given) != len(have) or not np.allclose(given, have, rtol=1e-9, atol=0):
        raise ConfigError(f"config: loads_mN = {user['loads_mN']!r} but the loads of inputs.indentation are "
                          f"{', '.join(f'{x:g}' for x in have)}: a real-data run analyses every load of your "
                          "files (to leave one out, remove its rows from both files); remove loads_mN or "
                          "give the files' loads")


def _check_magnitudes(config):
    for (section, key), (lo, hi, unit, why) in PLAUSIBLE.items():
        x = config[section].get(key)  # E_tilde_Pa, kappa_m4_per_N_s: only in synthetic mode
        if x is not None and not lo <= x <= hi:
            raise ConfigError(f"config: {section}.{key} = {x!r} {unit} is outside the plausible range "
                              f"[{lo:g}, {hi:g}] {unit}: {why}")
    loads = config["loads_mN"]
    if max(loads) < 1.0:
        raise ConfigError(f"config: loads_mN are all below 1 mN (got {loads!r}): in N? loads_mN is in mN "
                          "(0.05 N is 50)")


def _check_synthetic_material(config):
    """The synthetic truth must satisfy the model's own assumptions at every load: δ∞ < e0, a0 ≪ R."""
    from poroslide.material import Material

    m = Material.from_config(config["material"])
    loads = np.asarray(config["loads_mN"] + config["cavitation_loads_mN"], float)
    sc = m.scales(loads * 1e-3)
    k = int(np.argmax(loads))
    if sc.delta_inf[k] >= m.e0:
        raise ConfigError(f"config: material: at {loads[k]:g} mN the depth δ∞ = {float(sc.delta_inf[k]):.3g} "
                          f"m is not below e0_m = {m.e0!r} m (film thinner than the indentation); check the "
                          "units of the material")
    if sc.a0[k] > MAX_A0_OVER_R * m.R:
        raise ConfigError(f"config: material: at {loads[k]:g} mN the contact radius a0 = "
                          f"{float(sc.a0[k]):.3g} m is not small against R_m = {m.R!r} m (a0/R > "
                          f"{MAX_A0_OVER_R:g}); check the units of the material")


def merge(base: dict, over: dict) -> dict:
    """`over` merged into `base` (in place) as Snakemake merges config files: nested keys one by one."""
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(base.get(k), dict):
            merge(base[k], v)
        else:
            base[k] = v
    return base


def main(argv=None) -> int:
    """``python -m poroslide.pipeline.workflow.config mine.yaml [...]``: check config files as the workflow
    will, before Snakemake reads them, with the file and line of what Snakemake reports without one (a
    YAML syntax error, a tab) or not at all (a key given twice). Prints one line; exit status 1 on an
    error."""
    import argparse

    root = Path(__file__).resolve().parents[4]
    parser = argparse.ArgumentParser(prog="python -m "
                                          "poroslide.pipeline.workflow.config", description=main.__doc__)
    parser.add_argument("configfiles", nargs="+", help="the files given to snakemake --configfile, in order")
    args = parser.parse_args(argv)
    try:
        files = [root / "workflow" / "config.yaml", *args.configfiles]
        check_files(files)
        user: dict = {}
        for f in args.configfiles:
            merge(user, load_yaml(f) or {})
        config = merge(copy.deepcopy(load_yaml(files[0])), copy.deepcopy(user))
        validate(config, root / "workflow" / "schemas" / "config.schema.yaml", user=user,
                 input_dirs=input_dirs(args.configfiles))
    except ConfigError as err:
        print(err)
        return 1
    print(f"config: {', '.join(args.configfiles)}: valid "
          f"({'synthetic' if config['synthetic'] else 'real-data'} mode)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
