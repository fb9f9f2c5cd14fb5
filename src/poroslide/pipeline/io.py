"""Datasets on disk: the CSV schemas, their validation, and atomic writes.

Schemas (units in the column names, one row per measurement):

- indentation: ``load_mN, t_s, a_um`` — contact radius a at time t since
  loading, at constant load;
- friction: ``load_mN, v_mm_s, Ft_mN, a_um, b_um`` — steady friction force and
  contact radii across (a) and along (b) the sliding direction.

Every reader check raises `DataError` (a ValueError) with a one-line message
naming the file, the line (the header is line 1) and the column, before
anything is computed from the file.
"""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pandas as pd

INDENTATION_COLUMNS = ("load_mN", "t_s", "a_um")
FRICTION_COLUMNS = ("load_mN", "v_mm_s", "Ft_mN", "a_um", "b_um")
#: Fewest indentation points per load (the fit has up to 3 parameters).
MIN_POINTS_PER_LOAD = 5


class DataError(ValueError):
    """A dataset file does not follow its schema."""


def _read(path, columns) -> pd.DataFrame:
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: file not found")
    try:
        df = pd.read_csv(path, dtype=str, keep_default_na=False, skipinitialspace=True, comment="#")
    except (pd.errors.ParserError, UnicodeDecodeError) as exc:
        raise DataError(f"{path}: not a readable CSV file ({str(exc).splitlines()[0]})") from None
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise DataError(f"{path}: missing column(s) {', '.join(missing)}; required: {', '.join(columns)}")
    if len(df) == 0:
        raise DataError(f"{path}: no data rows")
    out = {}
    for c in columns:
        values = pd.to_numeric(df[c].str.strip(), errors="coerce")
        bad = values.isna() | ~np.isfinite(values.to_numpy(dtype=float, na_value=np.nan))
        if bad.any():
            i = int(np.flatnonzero(bad.to_numpy())[0])
            raise DataError(f"{path}: line {i + 2}, column {c}: {df[c].iloc[i]!r} is not a finite number")
        out[c] = values.to_numpy(dtype=float)
    return pd.DataFrame(out)


def _require_positive(df, path, column, strict=True):
    v = df[column].to_numpy()
    bad = v <= 0 if strict else v < 0
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        rule = "> 0" if strict else ">= 0"
        raise DataError(f"{path}: line {i + 2}, column {column}: {float(v[i])!r} must be {rule}")


def read_indentation(path) -> pd.DataFrame:
    """Read and validate an indentation CSV (see module docstring)."""
    df = _read(path, INDENTATION_COLUMNS)
    for c in INDENTATION_COLUMNS:
        _require_positive(df, path, c)
    counts = df.groupby("load_mN").size()
    few = counts[counts < MIN_POINTS_PER_LOAD]
    if len(few):
        load = few.index[0]
        raise DataError(f"{path}: load_mN={load:g} has {few.iloc[0]} point(s); at least {MIN_POINTS_PER_LOAD} are needed")
    return df


def read_friction(path) -> pd.DataFrame:
    """Read and validate a friction CSV (see module docstring)."""
    df = _read(path, FRICTION_COLUMNS)
    for c in FRICTION_COLUMNS:
        _require_positive(df, path, c)
    return df


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def atomic_path(path, suffix: str | None = None):
    """The one way outputs are written: yields a temporary path beside `path`, renamed onto
    `path` when the block succeeds and removed when it fails.

    The temporary file is hidden (``.<name>.<random><suffix>``), in the same folder (so the
    rename is atomic) and gets the usual permissions (mkstemp alone makes 0600).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=suffix or path.suffix or ".tmp")
    os.close(fd)
    tmp = Path(tmp)
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        yield tmp
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_csv(df, path, float_format: str = "%.10g") -> None:
    """Write a table (a DataFrame, or columns as a dict of arrays) atomically."""
    df = df if isinstance(df, pd.DataFrame) else pd.DataFrame(df)
    with atomic_path(path) as tmp:
        df.to_csv(tmp, index=False, float_format=float_format, lineterminator="\n")


def write_json(obj, path) -> None:
    """Write JSON atomically, keys sorted, so that equal content gives equal bytes."""
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(obj, indent=2, sort_keys=True) + "\n", encoding="utf-8")


def write_npz(path, **arrays) -> None:
    """Write arrays to an .npz atomically (uncompressed, deterministic bytes)."""
    with atomic_path(path, suffix=".npz") as tmp:
        with open(tmp, "wb") as f:
            np.savez(f, **arrays)
