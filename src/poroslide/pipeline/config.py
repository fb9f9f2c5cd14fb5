"""Validation of the workflow configuration.

The structure (keys, types, ranges) is checked against the JSON schema in
``workflow/schemas/config.schema.yaml``; what a schema cannot say (sorted
velocities, inputs present in real-data mode) is checked here. Either way the
result is one `ConfigError` whose one-line message names the field
(``material.R_m``) and says what is allowed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


class ConfigError(ValueError):
    """The workflow configuration is invalid."""


def _field(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def _schema_message(err) -> str:
    where = _field(err.absolute_path)
    v = err.validator
    if v == "additionalProperties":
        extra = sorted(set(err.instance) - set(err.schema.get("properties", {})))
        return f"config: unknown key(s) {', '.join(map(repr, extra))} in {where}; allowed: {', '.join(err.schema['properties'])}"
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
        return f"config: {where} must be of type {err.validator_value}, got {err.instance!r}"
    return f"config: {where}: {err.message}"


def validate(config: dict, schema_path) -> dict:
    """Check `config` against the schema and the rules below; return it unchanged.

    Rules beyond the schema: t_min_s < t_max_s; Ẽ and κ given in synthetic mode;
    velocities strictly increasing; real-data mode
    (``synthetic: false``) needs ``inputs.indentation`` and ``inputs.friction``
    naming existing files.
    """
    import jsonschema
    import yaml

    schema = yaml.safe_load(Path(schema_path).read_text())
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
    if errors:
        raise ConfigError(_schema_message(errors[0]))
    ind = config["indentation"]
    if ind["t_min_s"] >= ind["t_max_s"]:
        raise ConfigError(f"config: indentation.t_min_s must be < indentation.t_max_s, got {ind['t_min_s']!r} >= {ind['t_max_s']!r}")
    if config["synthetic"]:
        for key in ("E_tilde_Pa", "kappa_m4_per_N_s"):
            if key not in config["material"]:
                raise ConfigError(f"config: material.{key} is required when synthetic is true (it is the truth)")
    v = np.asarray(config["velocities_mm_s"], dtype=float)
    if (np.diff(v) <= 0).any():
        raise ConfigError(f"config: velocities_mm_s must be strictly increasing, got {config['velocities_mm_s']!r}")
    if not config["synthetic"]:
        inputs = config.get("inputs") or {}
        for key in ("indentation", "friction"):
            p = inputs.get(key)
            if not p:
                raise ConfigError(f"config: inputs.{key} must name a CSV file when synthetic is false")
            if not Path(p).is_file():
                raise ConfigError(f"config: inputs.{key}: file not found: {p}")
    return config
