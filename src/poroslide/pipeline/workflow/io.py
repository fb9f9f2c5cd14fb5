"""Datasets on disk: the CSV schemas, their validation, checked reads of rule outputs, atomic writes.

Schemas (units in the column names, one row per measurement):

- indentation: ``load_mN, t_s, a_um`` — contact radius a at time t since
  loading, at constant load;
- friction: ``load_mN, v_mm_s, Ft_mN, a_um, b_um`` — steady friction force and
  contact radii across (a) and along (b) the sliding direction.

Every reader check raises `DataError` (a ValueError) with a one-line message
naming the file, the line of the file (the header is line 1; blank lines,
``#`` comment lines and multi-line quoted cells are counted as they are in the
file) and the column, before anything is computed from the file. The checks, in
order:

- the file: exists, is a file, not empty, UTF-8 text (UTF-16 and Windows-1252 named, with
  the line of the first bad byte), no NUL bytes (a file not fully written);
- the header: the columns found are quoted, with the likely cause: a preamble above the header
  (its line named), columns named another way (``a [µm]``, ``a_µm``: the rename), the other
  file's columns (inputs swapped), another delimiter (with decimal commas named);
- a units row right under the header is read as a comment when it gives each column's own unit
  (``mN,s,µm``), an error when it gives another (``ms`` under ``t_s``);
- the cells: a decimal number each (`_NUMBER`; no digit-group underscores or separators, decimal
  commas, typographic minus signs, 'nan' or 'inf': each named), as many fields as the header
  (empty trailing ones dropped; a cut last line and decimal commas named);
- the values: > 0, within `LIMITS` (messages name the likely unit mistake), duplicated rows;
- the curves: distinct loads within `SAME_NOMINAL_LOAD` (loads measured on each row), at least
  `MIN_POINTS_PER_LOAD` indentation points and `MIN_VELOCITIES_PER_LOAD` friction velocities per
  load, a(t) not constant, not falling, without a sharp fall (`SHARP_FALL`: a run appended, a cut
  value), a larger contact at a larger load (a load in N);
- the physics of the set-up (`read_inputs`): friction loads that have an indentation curve (the
  nearest named), ζ = b/a ≤ 1, Ft < Fn, a ≪ R, a²/(2R) < e0, and two plausibility checks that a
  config can relax (``check_plausibility: false``): Ft/Fn not below `MIN_FRICTION_RATIO` on every
  row, a/R not below `MIN_A_OVER_R`.

Values that are legal but unusual issue a `DataWarning` instead: outside the warning range of
`LIMITS`, rows sharing a load and time (or velocity), times restarting within a load (two runs),
one load's first time `FIRST_TIME_RATIO` × the others' (in ms?), a sliding radius above
`MAX_SLIDING_A_OVER_A0` × the indentation plateau (above `IMPOSSIBLE_SLIDING_A_OVER_A0` ×: an error, radii
given as diameters, that ``check_plausibility: false`` turns into a warning).

Rule outputs that other rules read (the fit's ``per_load.csv`` and
``material.json``, the replicate rows) are read back through `read_result_csv`
and `read_result_json`, which check their schema and finiteness; a truncated or
damaged output stops the run with a `DataError` that names the file to delete
and the rule that rebuilds it, instead of being served as valid.

The fit's ``material.json`` is also the one source of the set-up for the rules after
the fit: it carries R_m and e0_m (`SETUP_KEYS`, the config's, with which it fitted) beside
the fitted Ẽ and κ, so that `read_material` gives all four
(`poroslide.material.Material.from_config` reads them).
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd

from poroslide.errors import PoroslideWarning
from poroslide.pipeline.workflow.outputs import (  # noqa: F401 - this module's names too
    FIT_MATERIAL_KEYS,
    PARTIAL,
    SETUP_KEYS,
    DataError,
    _rebuild,
    atomic_path,
    partial_files,
    read_material,
    read_result_json,
)

INDENTATION_COLUMNS = ("load_mN", "t_s", "a_um")
FRICTION_COLUMNS = ("load_mN", "v_mm_s", "Ft_mN", "a_um", "b_um")
#: Optional friction columns: the standard errors of a and b (both or neither; e.g. from fitting each
#: image), and with them the correlation of their errors, ab_corr (default 0). Given, the sliding fit
#: weights the radii by them instead of fitting one common variance.
RADIUS_SE_COLUMNS = ("a_se_um", "b_se_um", "ab_corr")
#: The unit each column's name carries (a units row under the header gives them: ``mN,s,µm``).
UNITS = {"load_mN": "mN", "t_s": "s", "a_um": "µm", "b_um": "µm", "v_mm_s": "mm/s", "Ft_mN": "mN",
         "a_se_um": "µm", "b_se_um": "µm", "ab_corr": "1"}
#: Fewest indentation points per load (the fit has up to 3 parameters).
MIN_POINTS_PER_LOAD = 5
#: Fewest distinct velocities per friction load (the sliding fit's `poroslide.sliding_fit.MIN_POINTS`).
MIN_VELOCITIES_PER_LOAD = 3
#: Loads within this relative distance of each other look like one nominal load measured per row.
SAME_NOMINAL_LOAD = 0.02
#: column -> (error below, error above, likely mistake below, likely mistake above, warn below, warn above).
#: Values outside [error below, error above] raise `DataError`; outside the warning range, `DataWarning`.
LIMITS = {
    "a_um": (1.0, 1e5, "in metres or mm? a_um is the contact radius in µm (150 µm is 150, not 1.5e-4)",
             "in nm? a_um is in µm (larger than 10 cm here)", 10.0, 1e4),
    "b_um": (1.0, 1e5, "in metres or mm? b_um is in µm",
             "in nm? b_um is in µm (larger than 10 cm here)", 10.0, 1e4),
    "t_s": (0.0, 1e6, "", "in ms? t_s is the time since loading in seconds (longer than "
                          "11 days here)", 0.0, 1e5),
    "load_mN": (0.0, 1e6, "", "in µN? load_mN is in mN (more than 1 kN here)", 1.0, 1e5),
    "v_mm_s": (0.0, 1e4, "", "in µm/s? v_mm_s is in mm/s (faster than 10 m/s here)", 0.0, 1e2),
    "Ft_mN": (0.0, 1e6, "", "in µN? Ft_mN is in mN (more than 1 kN here)", 0.0, 1e5),
    "a_se_um": (0.0, 1e5, "", "in nm? a_se_um is in µm", 0.0, 1e4),
    "b_se_um": (0.0, 1e5, "", "in nm? b_se_um is in µm", 0.0, 1e4),
}
#: Smallest load [mN] of a dataset whose loads all lie below it: such a dataset has its loads in N.
LOADS_IN_NEWTON_BELOW_MN = 1.0
#: ζ = b/a may exceed 1 by this much (measurement noise on a and b) before it is an error.
ZETA_TOLERANCE = 0.1
#: a/R above this: the contact is not small against the sphere (the model needs a ≪ R).
MAX_A_OVER_R = 0.1
#: a sliding contact radius above this × the indentation plateau at its load is unusual (a warning).
MAX_SLIDING_A_OVER_A0 = 1.2
#: above this, beyond noise and calibration (the model's sliding contact is never larger than a0): an error
#: (diameters for radii, another unit), unless check_plausibility is false.
IMPOSSIBLE_SLIDING_A_OVER_A0 = 1.8
#: a/R below this: the contact is implausibly small against the sphere (R in mm, or a in m?).
MIN_A_OVER_R = 1e-4
#: Ft/Fn below this on every row: friction 1000× below hydrogel films' (Ft in N?).
MIN_FRICTION_RATIO = 1e-3
#: A data cell: a decimal number (digits with at most one point, an optional exponent). Python's
#: float() also takes digit-group underscores ('6_1.2' is 61.2), 'nan' and 'infinity': not data.
_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")


class DataWarning(PoroslideWarning):
    """A dataset value is legal but unusual (check it; the run goes on)."""


def fmt(x) -> str:
    """A number exactly as Python reads it back (shortest repr), without a trailing '.0'."""
    r = repr(float(x))
    return r[:-2] if r.endswith(".0") else r


def _warn(message):
    import warnings

    # attributed to this module's own frame (stacklevel 2): the caller's frame may have no module
    # name (Snakemake runs the Snakefile with __name__ = None), and Python then drops the warning
    warnings.warn(message, DataWarning, stacklevel=2)


def _cell_hint(text: str, record) -> str:
    """Why a cell is not a number, for the usual spreadsheet and instrument formats (`record`: its row)."""
    if not any(_NUMBER.fullmatch(c) for c in record):
        return (" (a row of text: a units row, a second header or a summary line? delete it or start it "
                "with #)")
    if not _NUMBER.fullmatch(record[0]) and all(_NUMBER.fullmatch(c) or not c for c in record[1:]):
        return " (a summary line, such as a mean? delete it or start it with #)"
    t = text.strip()
    if re.fullmatch(r"[+-]?\d+,\d+(?:[eE][+-]?\d+)?", t):
        return f" (a decimal comma? write {t.replace(',', '.')})"
    if re.fullmatch(r"[+-]?\d{1,3}(?:[ _\u00a0\u202f.,']\d{3})+(?:[.,]\d+)?", t):
        return " (digit-group separators? write the number without them, e.g. 1000.5)"
    if "_" in t and _NUMBER.fullmatch(t.replace("_", "")):
        return f" (a digit-group underscore: write {t.replace('_', '')} if that is the number)"
    if "\u2212" in t or "\u2013" in t:
        return " (a typographic minus sign (U+2212 or U+2013): write -)"
    return ""


def _lines(path: Path, text: str):
    """The file's records (csv module) and the line number where each starts, skipping blank
    lines and lines whose first non-blank character is '#'."""
    physical = []

    def content():
        for n, line in enumerate(text.splitlines(keepends=True), start=1):
            if line.strip() and not line.lstrip().startswith("#"):
                physical.append(n)
                yield line

    reader = csv.reader(content(), skipinitialspace=True, strict=True)
    records = []
    while True:
        consumed = len(physical)
        try:
            rec = next(reader)
        except StopIteration:
            break
        except csv.Error as exc:
            raise DataError(f"{path}: line {physical[-1] if physical else 1}: not a readable CSV "
                            f"line ({exc})") from None
        records.append((physical[consumed], [c.strip() for c in rec]))
    return records


def _delimiter_hint(header, text="") -> str:
    if len(header) == 1:
        for d, name in ((";", "semicolons"), ("\t", "tabs"), ("|", "'|'"), (" ", "spaces")):
            if d in header[0].strip():
                commas = (" with decimal commas (a spreadsheet in a locale that writes 0,5: save it with "
                          "decimal points, or replace each , by . and then each ; by ,)"
                          if d != "," and re.search(r"\d,\d", text) else "")
                return (f" (the header is one column: the file looks separated by {name}{commas}; it must be "
                        f"comma-separated)")
    return ""




def _unit(text: str) -> str:
    """A unit as written in a cell or header, normalised: lower case, no brackets or spaces, µ/μ as u."""
    return re.sub(r"[\[\]() ]", "", text.strip().lower().replace("\u00b5", "u").replace("\u03bc", "u"))


def _column_name(text: str) -> str:
    """A header cell such as 'a [µm]', 'a_µm', 'Load (mN)' written as the schema's names are."""
    t = _unit(text.replace("[", "_").replace("(", "_"))
    return re.sub(r"_+", "_", t.replace("/", "_"))


def _header_hint(header, columns, records) -> str:
    """Why the header lacks `columns`: a preamble above it, columns named another way, or the other file."""
    for n, rec in records[1:50]:
        if all(c in rec for c in columns):
            return (f" (the header is on line {n}: lines above it, an instrument's preamble, must be deleted "
                    "or start with #)")
    named = {_column_name(h): h for h in header}
    renames = [f"{named[c.lower()]!r} to {c}" for c in columns if c not in header and c.lower() in named]
    if renames:
        return f" (rename {', '.join(renames)}: write the header as {','.join(columns)})"
    other = FRICTION_COLUMNS if tuple(columns) == INDENTATION_COLUMNS else INDENTATION_COLUMNS
    if all(c in header for c in other):
        kind = "friction" if other == FRICTION_COLUMNS else "indentation"
        return (f" (it has the columns of the {kind} file: are inputs.indentation and inputs.friction "
                "swapped?)")
    return ""


NEWLINE = b"\n"


def _decode(path: Path, raw: bytes) -> str:
    if raw[:2] in (b"\xff\xfe", b"\xfe\xff"):
        raise DataError(f"{path}: not a readable CSV file (UTF-16 text: save it as UTF-8, e.g. 'CSV UTF-8')")
    nul = raw.find(b"\x00")
    if nul >= 0:
        line = raw[:nul].count(NEWLINE) + 1
        raise DataError(f"{path}: line {line}: NUL bytes: the file was not fully written "
                        f"(a crash while saving?); write it again")
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(NEWLINE) + 1
        byte = raw[exc.start]
        try:
            shown = f" ({bytes([byte]).decode('cp1252')!r} in Windows-1252)"
        except UnicodeDecodeError:
            shown = ""
        raise DataError(f"{path}: line {line}: not a readable CSV file (not UTF-8 text: byte "
                        f"0x{byte:02x} at byte {exc.start}{shown}; saved as Windows-1252/ANSI? save it "
                        "as 'CSV UTF-8')") from None


def _units_row(path, n, rec, header, columns) -> bool:
    """True when the row under the header holds the units of the column names (read as a comment);
    `DataError` when it holds a unit other than its column's."""
    if any(_NUMBER.fullmatch(c) for c in rec) or len(rec) > len(header):
        return False
    cells = dict(zip(header, rec, strict=False))  # a shorter row: its missing cells read as empty
    units = {c: _unit(cells.get(c, "")) for c in columns}
    if not all(re.fullmatch(r"[a-z/]{1,5}", u or "") for u in units.values()):
        return False
    for c, u in units.items():
        if u != _unit(UNITS[c]):
            raise DataError(f"{path}: line {n}, column {c}: the units row gives {cells[c].strip()!r}, but "
                            f"{c} is in {UNITS[c]}: convert the column (the values are read as written)")
    return True


def _row_hint(rec, header, n, last, cut) -> str:
    """Why a row has another number of fields than the header."""
    if cut and n == last:
        return " (the last line, without an end of line: the file was cut?)"
    if len(rec) > len(header) and all(re.fullmatch(r"\d+", c) for c in rec):
        return " (decimal commas in a comma-separated file? write 0.5, not 0,5)"
    return ""


def _read(path, columns, optional=()) -> tuple[pd.DataFrame, np.ndarray]:
    """The `columns` of a CSV file as floats (and those of `optional` that its header has), and the file
    line of each row."""
    path = Path(path)
    if not path.exists():
        raise DataError(f"{path}: file not found")
    if path.is_dir():
        raise DataError(f"{path}: is a directory, not a CSV file")
    if path.stat().st_size == 0:
        raise DataError(f"{path}: file is empty (0 bytes); expected a header line {','.join(columns)} "
                        "and data rows")
    text = _decode(path, path.read_bytes())
    records = _lines(path, text)
    if not records:
        raise DataError(f"{path}: no header line; expected {','.join(columns)}")
    (_, header), rows = records[0], records[1:]
    missing = [c for c in columns if c not in header]
    if missing:
        found = ", ".join(repr(h[:40]) for h in header[:20])
        hint = _header_hint(header, columns, records) or _delimiter_hint(header, text)
        raise DataError(f"{path}: missing column(s) {', '.join(missing)}; found {found}{hint}; "
                        f"required: {', '.join(columns)}")
    columns = tuple(columns) + tuple(c for c in optional if c in header)
    if rows and _units_row(path, rows[0][0], rows[0][1], header, columns):
        rows = rows[1:]
    if not rows:
        raise DataError(f"{path}: no data rows")
    index = [header.index(c) for c in columns]
    lines = np.array([n for n, _ in rows])
    values = np.empty((len(rows), len(columns)))
    last, cut = rows[-1][0], not text.endswith(("\n", "\r"))
    for i, (n, rec) in enumerate(rows):
        while len(rec) > len(header) and rec[-1] == "":
            rec = rec[:-1]  # empty cells beyond the header's width (a spreadsheet's formatted columns)
        if len(rec) != len(header):
            raise DataError(f"{path}: line {n}: {len(rec)} field(s), the header (line {records[0][0]}) has "
                            f"{len(header)}{_row_hint(rec, header, n, last, cut)}")
        for j, (k, c) in enumerate(zip(index, columns, strict=True)):
            x = float(rec[k]) if _NUMBER.fullmatch(rec[k]) else math.nan
            if not math.isfinite(x):
                hint = _cell_hint(rec[k], rec) or _row_hint(rec, header, n, last, cut)
                raise DataError(f"{path}: line {n}, column {c}: {rec[k]!r} is not a finite number{hint}")
            values[i, j] = x
    df = pd.DataFrame(values, columns=list(columns))
    if cut:
        df.attrs["cut_line"] = int(last)
    return df, lines


def _check_values(df, lines, path):
    """Each column > 0 and within `LIMITS` (errors name the likely unit mistake), then warnings."""
    for c in df.columns:
        v = df[c].to_numpy()
        if (v <= 0).any():
            i = int(np.flatnonzero(v <= 0)[0])
            raise DataError(f"{path}: line {lines[i]}, column {c}: {fmt(v[i])} must be > 0")
        lo, hi, why_lo, why_hi, warn_lo, warn_hi = LIMITS[c]
        for bad, why in ((v < lo, why_lo), (v > hi, why_hi)):
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                raise DataError(f"{path}: line {lines[i]}, column {c}: {fmt(v[i])} is outside [{fmt(lo)}, "
                                f"{fmt(hi)}]: {why}")
        for bad, side, why in ((v < warn_lo, "below", why_lo), (v > warn_hi, "above", why_hi)):
            if bad.any():
                i = int(np.flatnonzero(bad)[0])
                likely = f": {why.split('(')[0].strip()}" if why else ""
                _warn(f"{path}: line {lines[i]}, column {c}: {fmt(v[i])} is unusual ({side} "
                      f"{fmt(warn_lo if side == 'below' else warn_hi)}); check its unit{likely}")
    loads = df["load_mN"].to_numpy()
    if loads.max() < LOADS_IN_NEWTON_BELOW_MN:
        i = int(np.argmax(loads))
        raise DataError(f"{path}: line {lines[i]}, column load_mN: every load is below "
                        f"{fmt(LOADS_IN_NEWTON_BELOW_MN)} mN (largest {fmt(loads[i])}): in N? load_mN is in "
                        "mN (0.05 N is 50)")


def _check_duplicates(df, lines, path, key):
    """Identical rows are one measurement counted twice: an error; rows sharing `key` only warn."""
    dup = df.duplicated(keep=False).to_numpy()
    if dup.any():
        first = int(np.flatnonzero(dup)[0])
        same = np.flatnonzero((df.to_numpy() == df.to_numpy()[first]).all(axis=1))
        row = ", ".join(f"{c}={fmt(df[c].iloc[first])}" for c in df.columns)
        raise DataError(f"{path}: lines {lines[same[0]]} and {lines[same[1]]} are the same row ({row}); a "
                        "duplicated row would be fitted as an independent measurement: remove it")
    shared = df.duplicated(subset=list(key), keep=False).to_numpy()
    if shared.any():
        first = int(np.flatnonzero(shared)[0])
        keys = df[list(key)].to_numpy()
        pair = np.flatnonzero((keys == keys[first]).all(axis=1))[:2]
        _warn(f"{path}: lines {lines[pair[0]]} and {lines[pair[1]]} share "
              f"{', '.join(f'{c}={fmt(df[c].iloc[first])}' for c in key)} with different values; repeated "
              f"measurements are fitted as independent data")


def read_indentation(path) -> pd.DataFrame:
    """Read and validate an indentation CSV: columns load_mN, t_s, a_um (a(t) at constant load).

    Every check of the module docstring that concerns one file is made before anything is
    computed from it; the first that fails raises with the file, its line and column.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file (comma-separated, a header line, ``#`` comment lines allowed).

    Returns
    -------
    pandas.DataFrame
        The rows, with ``attrs["lines"]`` the line of the file of each row.

    Raises
    ------
    DataError
        If the file, its header, a cell, a value or a curve breaks the schema; one line naming
        the file, the line and the column, with the likely mistake.

    Warns
    -----
    DataWarning
        For values that are legal but unusual.

    See Also
    --------
    read_friction : The friction file.
    poroslide.fitting.fit_joint : Ẽ and κ from these curves.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import numpy as np, pandas as pd
    >>> from poroslide.material import Material
    >>> from poroslide.synthetic import indentation_dataset
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-18)
    >>> data = indentation_dataset(gel, [0.1, 0.3], np.geomspace(0.1, 300, 20), noise_a_m=0.3e-6, seed=7)
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> pd.DataFrame(data).to_csv(folder / "indentation.csv", index=False)
    >>> read_indentation(folder / "indentation.csv").groupby("load_mN").size().to_dict()
    {100.0: 20, 300.0: 20}

    A radius written in metres in the µm column:

    >>> metres = pd.DataFrame({"load_mN": 100.0, "t_s": [1.0, 2.0], "a_um": [1.5e-4, 1.6e-4]})
    >>> metres.to_csv(folder / "metres.csv", index=False)
    >>> read_indentation(folder / "metres.csv")
    Traceback (most recent call last):
    ...
    poroslide.pipeline.workflow.io.DataError: ...metres.csv: line 2, column a_um: 0.00015 is outside ...
    """
    df, lines = _read(path, INDENTATION_COLUMNS)
    _check_values(df, lines, path)
    _check_duplicates(df, lines, path, ("load_mN", "t_s"))
    df.attrs["lines"] = tuple(int(n) for n in lines)
    _check_nominal_loads(df, lines, path)
    counts = df.groupby("load_mN").size()
    few = counts[counts < MIN_POINTS_PER_LOAD]
    if len(few):
        load = few.index[0]
        raise DataError(f"{path}: load_mN={fmt(load)} has {few.iloc[0]} point(s); at least "
                        f"{MIN_POINTS_PER_LOAD} are needed")
    _check_creep(df, lines, path)
    _check_restarts(df, lines, path)
    _check_across_loads(df, lines, path)
    return df


#: a fall of a(t) between two consecutive times larger than this fraction of the curve's range and
#: of its largest radius is not noise: a second run appended, or a value cut short.
SHARP_FALL = (0.3, 0.05)
#: one load's first time this many times the other loads' (median): its times in another unit.
FIRST_TIME_RATIO = 100.0


def _check_across_loads(df, lines, path):
    """What the loads say about each other: the contact grows with the load (a0 ∝ Fn^¼: a load
    10 × smaller with a larger largest radius is in another unit), and the first times are alike (one
    curve's 100 × later than the others' is in ms: a warning)."""
    g = df.groupby("load_mN", sort=True)
    amax, tmin = g["a_um"].max(), g["t_s"].min()
    loads = amax.index.to_numpy()
    for i, small in enumerate(loads):
        for big in loads[i + 1:]:
            if big >= 10 * small and amax[small] > 1.2 * amax[big]:
                row = int(np.flatnonzero(df["load_mN"].to_numpy() == small)[0])
                raise DataError(f"{path}: line {lines[row]}, column load_mN: load_mN={fmt(small)} has a "
                                f"larger contact ({fmt(amax[small])} µm) than load_mN={fmt(big)} "
                                f"({fmt(amax[big])} µm), but the contact grows with the load: in N? load_mN "
                                "is in mN (0.6 N is 600)")
    if len(loads) > 1:
        for load in loads:
            others = float(np.median(tmin.drop(load)))
            if tmin[load] >= FIRST_TIME_RATIO * others:
                row = int(np.flatnonzero(df["load_mN"].to_numpy() == load)[0])
                _warn(f"{path}: line {lines[row]}, column t_s: the first time of load_mN={fmt(load)}, "
                      f"{fmt(tmin[load])}, is {tmin[load] / others:.3g} × the other loads' ({fmt(others)}): "
                      "in ms? t_s is in seconds")


def _check_restarts(df, lines, path):
    """A curve whose times fall back in file order (0.1, …, 1200, 0.1, …) holds two runs: a warning."""
    for load, g in df.groupby("load_mN", sort=True):
        t = g["t_s"].to_numpy()
        back = np.flatnonzero(np.diff(t) < 0)
        if len(back) == 1 and t[back[0] + 1] <= t[: back[0] + 1].min() * 10:
            before, at = g.index[back[0]], g.index[back[0] + 1]
            _warn(f"{path}: line {lines[at]}: t_s restarts at {fmt(t[back[0] + 1])} at load_mN={fmt(load)} "
                  f"(after {fmt(t[back[0]])} on line {lines[before]}): two runs at one load? they are fitted "
                  "as one curve; give each run its own file or keep one")


def _check_nominal_loads(df, lines, path):
    """Distinct loads within `SAME_NOMINAL_LOAD` of each other are one load measured on each row."""
    loads = np.unique(df["load_mN"].to_numpy())
    close = np.flatnonzero(loads[1:] / loads[:-1] - 1 <= SAME_NOMINAL_LOAD)
    if len(close):
        end = close[0] + 1  # the run of loads, each within SAME_NOMINAL_LOAD of the one before
        while end + 1 < len(loads) and loads[end + 1] / loads[end] - 1 <= SAME_NOMINAL_LOAD:
            end += 1
        near = loads[close[0]:end + 1]
        rows = np.flatnonzero(np.isin(df["load_mN"].to_numpy(), near))
        raise DataError(f"{path}: lines {lines[rows[0]]} to {lines[rows[-1]]}, column load_mN: {len(near)} "
                        f"distinct loads lie within {SAME_NOMINAL_LOAD:.0%} of each other ({fmt(near.min())} "
                        f"to {fmt(near.max())}): loads measured on each row? rows are grouped into curves by "
                        "their exact load: write the curve's nominal load on each of its rows")


def _check_creep(df, lines, path):
    """Under a constant load the contact grows with time (creep): a constant a(t) is not a creep curve,
    and one that falls clearly (beyond its scatter) is reversed or not at constant load."""
    for load, g in df.groupby("load_mN", sort=True):
        order = np.argsort(g["t_s"].to_numpy(), kind="stable")
        a = g["a_um"].to_numpy()[order]
        rows = np.asarray(lines)[g.index.to_numpy()[order]]
        if np.ptp(a) == 0:
            raise DataError(f"{path}: load_mN={fmt(load)}: a_um is {fmt(a[0])} on every row (lines "
                            f"{rows.min()}–{rows.max()}): a constant a(t) holds no creep to fit; is a_um the "
                            "measured radius?")
        k = max(len(a) // 3, 1)
        first, last = a[:k].mean(), a[-k:].mean()
        scatter = np.std(np.diff(a)) / np.sqrt(2) if len(a) > 2 else 0.0
        if last < first - 3 * scatter * np.sqrt(2 / k):
            raise DataError(f"{path}: load_mN={fmt(load)}: a_um falls with t_s (mean {first:.4g} µm over its "
                            f"first {k} times, {last:.4g} over its last {k}; lines {rows[0]} to {rows[-1]}): "
                            "under a constant load the contact grows; are t_s and a_um swapped, or is t_s "
                            "not the time since loading?")
        drops = -np.diff(a)
        j = int(np.argmax(drops)) if len(drops) else 0
        if len(drops) and drops[j] > SHARP_FALL[0] * np.ptp(a) and drops[j] > SHARP_FALL[1] * a.max():
            cut = (" (the last line, without an end of line: the file was cut?)"
                   if rows[j + 1] == df.attrs.get("cut_line") else "")
            raise DataError(f"{path}: line {rows[j + 1]}, column a_um: at load_mN={fmt(load)} a_um drops "
                            f"from {fmt(a[j])} to {fmt(a[j + 1])} µm (t_s "
                            f"{fmt(g['t_s'].to_numpy()[order][j + 1])}){cut}: under a constant load the "
                            "contact grows; a second run appended with the clock not reset (t_s restarts at "
                            "each loading), or a value cut short?")


def _check_velocities(df, path):
    """At least `MIN_VELOCITIES_PER_LOAD` distinct velocities at each load."""
    velocities = df.groupby("load_mN")["v_mm_s"].nunique()
    few = velocities[velocities < MIN_VELOCITIES_PER_LOAD]
    if len(few):
        load = few.index[0]
        raise DataError(f"{path}: load_mN={fmt(load)} has {few.iloc[0]} "
                        f"velocit{'y' if few.iloc[0] == 1 else 'ies'}; the sliding fit needs at least "
                        f"{MIN_VELOCITIES_PER_LOAD} per load")


def read_friction(path, *, per_load: bool = True) -> pd.DataFrame:
    """Read and validate a friction CSV: columns load_mN, v_mm_s, Ft_mN, a_um, b_um.

    Optional columns a_se_um, b_se_um (both or neither) and ab_corr give the radii's standard
    errors and the correlation of their errors. Besides the checks of the module docstring:
    ζ = b/a ≤ 1 (up to `ZETA_TOLERANCE`) and Ft < Fn on every row.

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file.
    per_load : bool, optional
        Also require at least `MIN_VELOCITIES_PER_LOAD` velocities at each load (`read_inputs`
        checks them after matching the loads to the indentation file's).

    Returns
    -------
    pandas.DataFrame
        The rows, with ``attrs["lines"]`` the line of the file of each row.

    Raises
    ------
    DataError
        If the file breaks the schema; one line naming the file, the line and the column.

    Warns
    -----
    DataWarning
        For values that are legal but unusual.

    See Also
    --------
    read_indentation : The indentation file.
    poroslide.sliding_fit.fit_sliding : v_c and κ from (v, a, b).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import pandas as pd
    >>> from poroslide.material import Material
    >>> from poroslide.synthetic import friction_dataset
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-18)
    >>> data = friction_dataset(gel, [0.1], [1e-6, 1e-5, 1e-4], noise_Ft_rel=0.05, seed=7,
    ...                         radii="noise", noise_ab_m=0.3e-6)
    >>> path = pathlib.Path(tempfile.mkdtemp()) / "friction.csv"
    >>> pd.DataFrame(data).to_csv(path, index=False)
    >>> df = read_friction(path)
    >>> list(df.columns), len(df)
    (['load_mN', 'v_mm_s', 'Ft_mN', 'a_um', 'b_um'], 3)
    """
    df, lines = _read(path, FRICTION_COLUMNS, RADIUS_SE_COLUMNS)
    given = [c for c in RADIUS_SE_COLUMNS[:2] if c in df.columns]
    if len(given) == 1:
        other = next(c for c in RADIUS_SE_COLUMNS[:2] if c not in given)
        raise DataError(f"{path}: column {given[0]} without {other}: give the standard errors of both radii, "
                        "or neither (the sliding fit then fits one common variance)")
    if "ab_corr" in df.columns and not given:
        raise DataError(f"{path}: column ab_corr without a_se_um and b_se_um: the correlation of the radii's "
                        "errors needs their standard errors")
    corr = df.pop("ab_corr") if "ab_corr" in df.columns else None
    _check_values(df, lines, path)
    if corr is not None:
        bad = np.flatnonzero((corr.abs() > 1).to_numpy())
        if bad.size:
            raise DataError(f"{path}: line {lines[bad[0]]}, column ab_corr: {fmt(corr.iloc[bad[0]])} is "
                            "outside [-1, 1] (a correlation)")
        df["ab_corr"] = corr
    for se, r in zip(RADIUS_SE_COLUMNS[:2], ("a_um", "b_um"), strict=True):  # a_se_um, b_se_um
        if se in df.columns and (df[se] >= df[r]).any():
            i = int(np.flatnonzero((df[se] >= df[r]).to_numpy())[0])
            raise DataError(f"{path}: line {lines[i]}, column {se}: {fmt(df[se].iloc[i])} is not below {r} = "
                            f"{fmt(df[r].iloc[i])}: a standard error as large as the radius; is {se} in µm?")
    _check_duplicates(df, lines, path, ("load_mN", "v_mm_s"))
    df.attrs["lines"] = tuple(int(n) for n in lines)
    zeta = (df["b_um"] / df["a_um"]).to_numpy()
    if (zeta > 1 + ZETA_TOLERANCE).any():
        i = int(np.flatnonzero(zeta > 1 + ZETA_TOLERANCE)[0])
        raise DataError(f"{path}: line {lines[i]}, columns b_um, a_um: ζ = b/a = {zeta[i]:.4g} > 1: the "
                        "contact radius along the sliding (b) cannot exceed the one across it (a) beyond "
                        "noise; columns swapped?")
    mu = (df["Ft_mN"] / df["load_mN"]).to_numpy()
    if (mu >= 1).any():
        i = int(np.flatnonzero(mu >= 1)[0])
        raise DataError(f"{path}: line {lines[i]}, column Ft_mN: {fmt(df['Ft_mN'].iloc[i])} is not below the "
                        f"load load_mN = {fmt(df['load_mN'].iloc[i])} (Ft/Fn = {mu[i]:.3g}): are both in mN?")
    if per_load:
        _check_nominal_loads(df, lines, path)
        _check_velocities(df, path)
    return df


def _implausible(plausible: bool, message: str) -> None:
    """A value outside what a hydrogel film gives: an error, or with `plausible` false (the config's
    ``check_plausibility: false``, the range intended) a warning."""
    if plausible:
        raise DataError(f"{message}; if this range is intended, set check_plausibility: false")
    _warn(message)


def read_inputs(indentation_path, friction_path, *, R: float, e0: float, plausible: bool = True):
    """Both datasets of a real-data run, validated on their own and against the set-up.

    Beyond the readers: every friction load has an indentation curve (loads compared
    exactly), the contact is small against the sphere (`MIN_A_OVER_R` ≤ a/R ≤ `MAX_A_OVER_R`; the
    lower bound only warns with `plausible` false), Ft/Fn not below `MIN_FRICTION_RATIO` on every
    row (also a warning only with `plausible` false), and the
    depth a²/(2R) of the largest radius of each indentation curve is below the film
    thickness e0 (δ∞ < e0), with R and e0 [m] from the config. Returns (indentation, friction).
    """
    ind = read_indentation(indentation_path)
    fr = read_friction(friction_path, per_load=False)
    mu = (fr["Ft_mN"] / fr["load_mN"]).to_numpy()
    if (mu < MIN_FRICTION_RATIO).all():
        i = int(np.argmax(mu))
        _implausible(plausible,
                     f"{friction_path}: line {fr.attrs['lines'][i]}, column Ft_mN: every Ft/Fn is below "
                     f"{MIN_FRICTION_RATIO:g} (largest {mu[i]:.3g}), far below a hydrogel film's friction: "
                     "Ft_mN in N? Ft_mN is in mN (0.02 N is 20)")
    missing = sorted(set(fr["load_mN"]) - set(ind["load_mN"]))
    if missing:
        have = ", ".join(fmt(x) for x in sorted(set(ind["load_mN"])))
        loads = np.array(sorted(set(ind["load_mN"])))
        nearest = loads[np.argmin(np.abs(np.log(loads / missing[0])))]
        off = abs(missing[0] / nearest - 1)
        hint = (f"; the nearest is {fmt(nearest)} ({off:.2g} away): write the same nominal load in both files"
                if off <= 0.1 else "")
        raise DataError(f"{friction_path}: load_mN={fmt(missing[0])} has no indentation curve in "
                        f"{indentation_path} (its loads: {have}){hint}")
    _check_nominal_loads(fr, np.asarray(fr.attrs["lines"]), friction_path)
    _check_velocities(fr, friction_path)
    for path, df in ((indentation_path, ind), (friction_path, fr)):
        a = df["a_um"].max() * 1e-6
        if a / R > MAX_A_OVER_R:
            raise DataError(f"{path}: column a_um: {fmt(a * 1e6)} µm is not small against the sphere radius "
                            f"material.R_m = {fmt(R)} m (a/R = {a / R:.3g} > {MAX_A_OVER_R:g}); R_m is in "
                            "metres, a_um in µm")
        if a / R < MIN_A_OVER_R:
            _implausible(plausible, f"{path}: column a_um: the largest radius, {fmt(a * 1e6)} µm, is only "
                         f"{a / R:.3g} of the sphere radius material.R_m = {fmt(R)} m (below "
                         f"{MIN_A_OVER_R:g}): R_m in mm? R_m is in metres (25 mm is 25.0e-3), a_um in µm")
    plateau = ind.groupby("load_mN")["a_um"].max()
    ratio = (fr["a_um"] / plateau.loc[fr["load_mN"]].to_numpy()).to_numpy()
    if (ratio > MAX_SLIDING_A_OVER_A0).any():
        i = int(np.argmax(ratio))
        message = (f"{friction_path}: line {fr.attrs['lines'][i]}, column a_um: {fmt(fr['a_um'].iloc[i])} is "
                   f"{ratio[i]:.3g} × the largest indentation radius at load_mN={fmt(fr['load_mN'].iloc[i])} "
                   "(sliding shrinks the contact): are both files in µm, and radii (not diameters)?")
        if ratio[i] > IMPOSSIBLE_SLIDING_A_OVER_A0:
            _implausible(plausible, message)
        else:
            _warn(message)
    depth = plateau**2 * 1e-12 / (2 * R)
    deep = depth[depth >= e0]
    if len(deep):
        load = deep.index[0]
        raise DataError(f"{indentation_path}: load_mN={fmt(load)}: the depth a²/(2R) = "
                        f"{deep.iloc[0] * 1e6:.3g} µm of its largest a_um is not below the film thickness "
                        f"material.e0_m = {fmt(e0)} m: check the units of material.R_m, material.e0_m "
                        "(metres) and a_um (µm)")
    return ind, fr


def sha256(path) -> str:
    """The SHA-256 of a file's bytes (hex): what decides whether an input file changed."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            h.update(block)
    return h.hexdigest()


# ---- rule outputs read back by other rules ---------------------------------------------------

def read_result_csv(path, *, columns, rule) -> pd.DataFrame:
    """A CSV rule output with the numeric `columns` (finite) and at least one row."""
    path = Path(path)
    if not path.is_file():
        raise DataError(f"{path}: file not found (output of rule {rule})")
    if path.stat().st_size == 0:
        raise DataError(f"{path}: damaged output of rule {rule} (empty, 0 bytes); {_rebuild(path, rule)}")
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise DataError(f"{path}: damaged output of rule {rule} "
                        f"({str(exc).splitlines()[0] or type(exc).__name__}); "
                        f"{_rebuild(path, rule)}") from None
    missing = [c for c in columns if c not in df.columns]
    if missing or len(df) == 0:
        what = f"missing column(s) {', '.join(missing)}" if missing else "no rows"
        raise DataError(f"{path}: damaged output of rule {rule} ({what}); {_rebuild(path, rule)}")
    for c in columns:
        v = pd.to_numeric(df[c], errors="coerce").to_numpy(dtype=float)
        if not np.isfinite(v).all():
            i = int(np.flatnonzero(~np.isfinite(v))[0])
            cell = df[c].iloc[i]
            shown = "empty cell" if pd.isna(cell) else f"{str(cell)!r}"
            raise DataError(f"{path}: damaged output of rule {rule} (line {i + 2}, column {c}: {shown}, not "
                            f"a finite number); {_rebuild(path, rule)}")
    return df


FIT_PER_LOAD_COLUMNS = ("load_mN", "tau_s", "tau_se_s", "a0_m", "delta_inf_m", "E_tilde_Pa",
                        "kappa_m4_per_N_s")
REPLICATE_COLUMNS = ("estimate", "se", "truth", "seed", "noise_a_um")


def read_fit(per_load_path, material_path, loads_mN=None):
    """The fit's two outputs, checked and consistent with each other (same loads; those of the
    data when `loads_mN` is given): (per_load DataFrame, material dict)."""
    rule = "fit_indentation"
    per_load = read_result_csv(per_load_path, columns=FIT_PER_LOAD_COLUMNS, rule=rule)
    material = read_material(material_path)
    fitted = sorted(per_load["load_mN"])
    joint = sorted(float(r["load_mN"]) for r in material.get("per_load", [])
                   if isinstance(r, dict) and "load_mN" in r)
    expected = sorted(set(loads_mN)) if loads_mN is not None else joint
    for path, got in ((per_load_path, fitted), (material_path, joint)):
        if len(got) != len(expected) or not np.allclose(got, expected, rtol=1e-12, atol=0):
            raise DataError(f"{path}: damaged or stale output of rule {rule} (loads "
                            f"{', '.join(map(fmt, got))}, expected {', '.join(map(fmt, expected))}); "
                            f"{_rebuild(path, rule)}")
    return per_load, material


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
