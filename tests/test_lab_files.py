"""Input files as real labs make them: instrument exports, spreadsheets in other locales, per-row
loads, repeated runs, mixed units, half-written files, friction sweeps and a(t) shapes.

Every case is a folder of tests/data/lab/<id>/ (indentation.csv and/or friction.csv, trimmed to what
shows the problem; the clean reference of all of them is export-clean-reference, a subset of
tests/configs/realdata with R = 25.9 mm, e0 = 3.1 µm). Each case states what a careful user should
get, not what the code does today:

- error: `DataError` with a one-line message naming the file (its path), the line as the file has
  it and/or the column, and the likely mistake (every regex of the case must match the message,
  in any order, with the case's folder stripped from the paths so that a case's id cannot match);
- ok: the file is legal and read as the clean reference is (same rows and values; `lines` as in the
  file), with no `DataWarning`;
- warn: read, with a one-line `DataWarning` matching the case's regexes.

In every case the case's folder is unchanged afterwards (nothing written, moved or touched).

The policy the cases follow:

- a file's layout is strict: the header is its first line that is not blank nor a # comment, and every
  later such line is a data row; anything else (a preamble, a summary, a second header, NUL bytes)
  is an error naming its line and how to fix it (delete it, or start it with #) -- skipping lines
  silently would hide lost or foreign data. The one exception is a units row right under the header
  that agrees with the units in the column names (``mN,s,µm``): it is read as a comment; one that
  disagrees (``ms`` under ``t_s``) is an error;
- what cannot change a value is accepted: CRLF, a UTF-8 BOM, quoted cells, extra columns (ignored),
  another column order, empty trailing fields, (non-breaking) spaces around a cell;
- a cell is a plain decimal number: decimal commas, digit-group separators, typographic minus signs
  and other encodings than UTF-8 are errors that name the format (a silent conversion could guess
  wrong: '1,000' is 1 or 1000);
- rows are grouped into curves by their exact load; loads measured per row (within 2 % of each
  other) are an error asking for the nominal load, even when each group has enough points;
- under constant load a(t) grows: a constant a(t), or one that falls clearly (a run appended with the
  clock not reset, a file cut in a number), is an error; noise dips on the plateau are not;
- two runs at one load in one file (times restarting) are legal but fitted as one curve: a warning;
- a value inconsistent with the rest of the file by a unit factor is an error when no physics allows
  it (0.6 mN with a larger radius than 50 mN), a warning when it is only unusual (one curve's times
  1000 × later than the others', velocities up to 1 m/s).
"""

import hashlib
import os
import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest

from poroslide.pipeline.workflow import io

LAB = Path(__file__).resolve().parent / "data" / "lab"
R, E0 = 25.9e-3, 3.1e-6  # the set-up of tests/configs/realdata
REFERENCE = LAB / "export-clean-reference"

TRUNCATED = r"(truncated|cut|incomplete|not (fully |completely )?written|crash)"
RENAME = r"(did you mean|rename|write)\b[^;]*\b(load_mN|t_s|a_um)\b"
DIGIT_GROUPS = r"(thousands|digit-group|digit group)[ -]separator"


@dataclass(frozen=True)
class Case:
    id: str
    klass: str  # export, locale, per-row-load, repeated-run, units, partial, friction, shape
    outcome: str  # error, ok, warn
    read: str  # indentation (read_indentation), inputs (read_inputs on the folder's two files, R and E0),
    #            inputs-swapped (read_inputs(friction.csv, indentation.csv))
    patterns: tuple = ()  # error/warn: regexes that must all match the message
    subject: str = "indentation"  # ok/warn with read_inputs: the file the expectations below are about (the
    #                               other file of the folder is the clean reference and must read as it)
    rows: int | None = None  # ok/warn: rows read
    loads: tuple | None = None  # ok/warn: the distinct loads read
    same_as_reference: bool = False  # ok: the rows are those of export-clean-reference (in any order)
    lines: tuple | None = None  # ok: the line of each row in the file (df.attrs["lines"])
    why: str = field(default="", compare=False)


REF = dict(rows=12, loads=(50, 600), same_as_reference=True)  # ok: read as the clean reference

CASES = [
    # ---- instrument exports -------------------------------------------------------------------
    Case("export-clean-reference", "export", "ok", "inputs", **REF, lines=tuple(range(2, 14)),
         why="the reference: both files clean, consistent with R and e0"),
    Case("export-preamble", "export", "error", "indentation",
         (r"^indentation\.csv: ", r"\bline 4\b", r"header", r"(preamble|before|above)", r"#"),
         why="3 key,value lines of the instrument before the header on line 4"),
    Case("export-units-row", "export", "ok", "indentation", **REF, lines=tuple(range(3, 15)),
         why="'mN,s,µm' under the header, the units of the column names: read as a comment"),
    Case("export-trailing-summary", "export", "error", "indentation",
         (r"^indentation\.csv: line 15\b", r"'Mean'", r"summary", r"(#|delete|remove)"),
         why="a blank line, then 'Mean,,137.5' and 'N,12,' summary lines at the end"),
    Case("export-extra-columns", "export", "ok", "indentation", **REF,
         why="frame,load_mN,t_s,a_um,comment: extra columns are ignored"),
    Case("export-crlf", "export", "ok", "indentation", **REF, lines=tuple(range(2, 14)),
         why="Windows line endings"),
    Case("export-bom-crlf", "export", "ok", "indentation", **REF, why="Excel's 'CSV UTF-8': a BOM and CRLF"),
    Case("export-quoted-numbers", "export", "ok", "indentation", **REF,
         why="every cell quoted, the header too"),
    Case("export-trailing-commas", "export", "ok", "indentation", **REF,
         why="every line, the header too, ends with a comma (an empty 4th column)"),
    Case("export-trailing-commas-rows-only", "export", "ok", "indentation", **REF,
         why="data rows end with ',,' (empty formatted cells), the header does not"),
    Case("export-columns-reordered", "export", "ok", "inputs", subject="friction", rows=8, loads=(50, 600),
         same_as_reference=True, why="friction columns v_mm_s,load_mN,b_um,a_um,Ft_mN"),
    Case("export-utf16", "export", "error", "indentation", (r"^indentation\.csv: ", r"UTF-16", r"UTF-8"),
         why="UTF-16 with its BOM (Windows PowerShell 5's Out-File): name the encoding, ask for UTF-8"),
    Case("export-cp1252-units-row", "export", "error", "indentation",
         (r"^indentation\.csv: line 2\b", r"UTF-8", r"(Windows-1252|cp1252|Latin-1|ANSI)"),
         why="Excel's 'CSV (Comma delimited)' on Windows: µ of the units row as byte 0xb5"),
    # ---- spreadsheets saved in other locales ---------------------------------------------------
    Case("locale-semicolon-decimal-comma", "locale", "error", "indentation",
         (r"^indentation\.csv: ", r"semicolons", r"decimal comma"),
         why="'50;0,1;56,61': replacing ; by , would be wrong: the hint must name the decimal commas"),
    Case("locale-comma-decimal-comma", "locale", "error", "indentation",
         (r"^indentation\.csv: line 2: 5 field\(s\)", r"decimal comma"),
         why="'50,0,1,56,61253027': decimal commas with a comma separator give extra fields"),
    Case("locale-quoted-decimal-comma", "locale", "error", "indentation",
         (r"^indentation\.csv: line 2, column t_s: '0,1'", r"decimal comma"), why='50,"0,1","56,61253027"'),
    Case("locale-thousands-comma", "locale", "error", "indentation",
         (r"^indentation\.csv: line 7, column t_s: '1,175\.195802'", DIGIT_GROUPS),
         why='"1,175.195802" (quoted)'),
    Case("locale-thousands-space", "locale", "error", "indentation",
         (r"^indentation\.csv: line 7, column t_s: '1 175\.195802'", DIGIT_GROUPS), why="1 175.195802"),
    Case("locale-thousands-nbsp", "locale", "error", "indentation",
         (r"^indentation\.csv: line 7, column t_s: '1(\\xa0|\xa0| )175\.195802'", DIGIT_GROUPS),
         why="1<U+00A0>175.195802 (a French spreadsheet's group separator)"),
    Case("locale-german-thousands-semicolon", "locale", "error", "indentation",
         (r"^indentation\.csv: ", r"semicolons", r"decimal comma"), why="'50;1.175,195802;104,56' (de_DE)"),
    Case("locale-nbsp-padding", "locale", "ok", "indentation", **REF,
         why="cells padded with non-breaking spaces: whitespace around a number"),
    Case("locale-unicode-minus", "locale", "error", "indentation",
         (r"^indentation\.csv: line 2, column t_s: '1e\u22121'", r"minus"),
         why="t_s = 1e−1 with U+2212 in the exponent: name the typographic minus"),
    Case("locale-micro-sign-header", "locale", "error", "indentation",
         (r"^indentation\.csv: missing column\(s\) a_um; found [^;]*'a_\u00b5m'", RENAME),
         why="a_µm (U+00B5 MICRO SIGN) for a_um: say which column it is meant to be"),
    Case("locale-greek-mu-header", "locale", "error", "indentation",
         (r"^indentation\.csv: missing column\(s\) a_um; found [^;]*'a_\u03bcm'", RENAME),
         why="a_μm (U+03BC GREEK SMALL LETTER MU) for a_um"),
    Case("locale-bracket-units-header", "locale", "error", "indentation",
         (r"^indentation\.csv: missing column\(s\) load_mN, t_s, a_um; found 'load \[mN\]'", RENAME),
         why="'load [mN],t [s],a [µm]': the units belong in the names load_mN, t_s, a_um"),
    # ---- loads measured on each row ------------------------------------------------------------
    Case("per-row-load-one-curve", "per-row-load", "error", "indentation",
         (r"^indentation\.csv: ", r"load_mN", r"\b7 (distinct|different)", r"nominal"),
         why="one 30 mN curve whose 7 rows carry the measured load 29.95..30.06"),
    Case("per-row-load-two-curves", "per-row-load", "error", "indentation",
         (r"^indentation\.csv: ", r"load_mN", r"\b6 (distinct|different)", r"nominal"),
         why="30 ± 0.06 mN and 100 ± 0.1 mN, 6 rows each"),
    Case("per-row-load-rounded-groups", "per-row-load", "error", "indentation",
         (r"^indentation\.csv: ", r"load_mN", r"\b3 (distinct|different)", r"nominal"),
         why="a load cell read to 0.1 mN: 29.9, 30, 30.1 on 5 rows each; today 3 curves fitted silently"),
    Case("per-row-load-friction", "per-row-load", "error", "inputs",
         (r"^friction\.csv: ", r"load_mN", r"nominal"),
         why="friction rows at 50.03, 49.96, ... and 600.4, 599.7, ...: one velocity per 'load'"),
    Case("per-row-load-friction-offset", "per-row-load", "error", "inputs",
         (r"^friction\.csv: load_mN=50\.5 has no indentation curve", r"(nearest|closest)[^;]*\b50\b"),
         why="friction loads 50.5 and 605 (another calibration), indentation 50 and 600: name the nearest"),
    # ---- repeated runs at one load -------------------------------------------------------------
    Case("repeated-run-same-times", "repeated-run", "warn", "indentation",
         (r"^indentation\.csv: line 8\b", r"load_mN=50", r"(two|second|another|new) runs?"),
         rows=12, loads=(50,), why="two runs at 50 mN concatenated, the same times, other radii"),
    Case("repeated-run-offset-times", "repeated-run", "warn", "indentation",
         (r"^indentation\.csv: line 8\b", r"load_mN=50", r"(two|second|another|new) runs?"),
         rows=12, loads=(50,), why="second run's times 0.12, 0.7, ...: none shared, t_s restarts on line 8"),
    Case("repeated-run-header-repeated", "repeated-run", "error", "indentation",
         (r"^indentation\.csv: line 8\b", r"header", r"(repeat|second|again|concatenat)"),
         why="cat run1.csv run2.csv: the header again on line 8"),
    Case("repeated-run-clock-not-reset", "repeated-run", "error", "indentation",
         (r"^indentation\.csv: ", r"load_mN=50", r"\bline 8\b", r"a_um (falls|drops|decreases|shrinks)",
          r"((second|new|another) (run|loading)|reset|restart)"),
         why="second run's times continue the first's clock (1235 s...): a falls 104.6 -> 56 on line 8"),
    # ---- unit mistakes in part of a file -------------------------------------------------------
    Case("units-a-metres-one-load", "units", "error", "indentation",
         (r"^indentation\.csv: line 8, column a_um: ", r"in metres"), why="the 600 mN block's a in metres"),
    Case("units-t-ms-one-load", "units", "error", "indentation",
         (r"^indentation\.csv: line 13, column t_s: ", r"in ms\?"),
         why="the 600 mN block's t in ms, up to 1.2e6"),
    Case("units-t-ms-one-load-short-run", "units", "warn", "indentation",
         (r"^indentation\.csv: ", r"load_mN=600", r"t_s", r"in ms\?"), rows=12, loads=(50, 600),
         why="the 600 mN block's t in ms (100..10840): no limit crossed; its first time 1000 × the others'"),
    Case("units-load-newton-one-load", "units", "error", "indentation",
         (r"^indentation\.csv: ", r"load_mN=0\.6\b", r"in N\?"),
         why="600 mN written 0.6 (N): a larger plateau radius at 0.6 than at 50 is impossible"),
    Case("units-units-row-ms", "units", "error", "indentation",
         (r"^indentation\.csv: line 2, column t_s: ", r"'ms'", r"(seconds|in s\b)"),
         why="units row 'mN,ms,µm' under t_s, and times in ms"),
    Case("units-friction-b-mm-one-load", "units", "error", "inputs",
         (r"^friction\.csv: line 6, column b_um: ", r"(metres or mm|in mm)"), why="the 600 mN rows' b in mm"),
    Case("units-friction-load-newton-one-load", "units", "error", "inputs",
         (r"^friction\.csv: line 6, column (Ft_mN|load_mN)", r"\b0\.6\b", r"in m?N\?"),
         why="the 600 mN rows' load written 0.6 (N), Ft in mN"),
    # ---- partial files -------------------------------------------------------------------------
    Case("partial-truncated-last-line", "partial", "error", "indentation",
         (r"^indentation\.csv: line 13: 2 field\(s\)", TRUNCATED),
         why="'600,1175.195802' and no final newline"),
    Case("partial-cut-mid-number", "partial", "error", "indentation",
         (r"^indentation\.csv: line 13\b", r"a_um", TRUNCATED),
         why="last line '600,1175.195802,19' (194.1563078 cut), no final newline: legal cells, 19 µm"),
    Case("partial-cut-mid-exponent", "partial", "error", "indentation",
         (r"^indentation\.csv: line 13, column a_um: '1\.941563078e\+'", TRUNCATED),
         why="'...,1.941563078e+' at the end of the file"),
    Case("partial-half-row-middle", "partial", "error", "indentation",
         (r"^indentation\.csv: line 5: 2 field\(s\), the header \(line 1\) has 3",),
         why="a half-written row '50,27.6736' on line 5, the rest of the file after it"),
    Case("partial-header-and-units-only", "partial", "error", "indentation",
         (r"^indentation\.csv: no data rows",), why="header and units row, nothing else"),
    Case("partial-nul-tail", "partial", "error", "indentation",
         (r"^indentation\.csv: line 11\b", r"NUL", TRUNCATED),
         why="lines 11-13 are NUL bytes (space allocated, data never flushed)"),
    Case("partial-all-nul", "partial", "error", "indentation", (r"^indentation\.csv: ", r"NUL", TRUNCATED),
         why="4096 NUL bytes"),
    Case("partial-truncated-header", "partial", "error", "indentation",
         (r"^indentation\.csv: missing column\(s\) t_s, a_um; found 'load_mN', 't_'",),
         why="'load_mN,t_' and nothing more"),
    # ---- friction files (read as the workflow reads them, with the reference indentation file) --
    Case("friction-two-velocities", "friction", "error", "inputs",
         (r"^friction\.csv: load_mN=600 has 2 velocities", r"at least 3"),
         why="600 mN swept at 2 velocities"),
    Case("friction-one-row", "friction", "error", "inputs",
         (r"^friction\.csv: ", r"\b1 (velocity|row)\b", r"at least 3"), why="a friction file of one row"),
    Case("friction-a-b-swapped", "friction", "error", "inputs",
         (r"^friction\.csv: line 4, columns b_um, a_um: ", r"swapped"),
         why="the a and b columns' data swapped"),
    Case("friction-Ft-in-newton", "friction", "error", "inputs", (r"^friction\.csv: ", r"Ft_mN", r"in N\?"),
         why="Ft in N: Ft/Fn ~ 2e-4 on every row"),
    Case("friction-v-in-um-per-s", "friction", "warn", "inputs",
         (r"^friction\.csv: ", r"v_mm_s", r"in µm/s\?"), subject="friction", rows=8, loads=(50, 600),
         why="v in µm/s: 1 to 1000 'mm/s', up to 1 m/s, unusual for a hydrogel film"),
    Case("friction-load-without-indentation", "friction", "error", "inputs",
         (r"^friction\.csv: load_mN=200 has no indentation curve in indentation\.csv",
          r"\(its loads: 50, 600\)"),
         why="a 200 mN sweep with no 200 mN indentation curve"),
    Case("friction-files-swapped", "friction", "error", "inputs-swapped",
         (r"^friction\.csv: missing column\(s\) t_s", r"swapped"),
         why="read_inputs(friction.csv, indentation.csv): say the two inputs look swapped"),
    # ---- a(t) shapes ---------------------------------------------------------------------------
    Case("shape-flat", "shape", "error", "indentation",
         (r"^indentation\.csv: load_mN=50\b", r"a_um", r"(constant|flat|same value|every row)"),
         why="a_um = 104.5620116 on all 6 rows of 50 mN"),
    Case("shape-decreasing", "shape", "error", "indentation",
         (r"^indentation\.csv: load_mN=50\b", r"a_um (falls|drops|decreases|shrinks)"),
         why="50 mN's radii in reverse order against increasing t"),
    Case("shape-rows-in-reverse-time", "shape", "ok", "indentation", **REF, lines=tuple(range(2, 14)),
         why="rows from the last time to the first: legal"),
    Case("shape-plateau-noise-dips", "shape", "ok", "indentation", rows=12, loads=(50,),
         why="the full 50 mN curve of realdata: its plateau dips by 0.5 % (104.73 -> 104.16), noise"),
]

IND_COLUMNS = ("load_mN", "t_s", "a_um")
FR_COLUMNS = ("load_mN", "v_mm_s", "Ft_mN", "a_um", "b_um")


def reference(name):
    """The clean reference table, parsed here without the code under test (plain comma-separated floats)."""
    rows = (REFERENCE / name).read_text().splitlines()
    header = rows[0].split(",")
    return header, np.array([[float(x) for x in r.split(",")] for r in rows[1:]])


def snapshot(folder):
    """Every entry of `folder` with its size, mtime and content hash."""
    out = {}
    for p in sorted(folder.rglob("*")):
        st = p.stat()
        digest = hashlib.sha256(p.read_bytes()).hexdigest() if p.is_file() else "dir"
        out[str(p.relative_to(folder))] = (st.st_size, st.st_mtime_ns, digest)
    return out


def run(case):
    folder = LAB / case.id
    i, f = folder / "indentation.csv", folder / "friction.csv"
    if case.read == "indentation":
        return io.read_indentation(i), (i,)
    if case.read == "inputs":
        return io.read_inputs(i, f, R=R, e0=E0), (i, f)
    assert case.read == "inputs-swapped"
    return io.read_inputs(f, i, R=R, e0=E0), (i, f)


def shown(message, case):
    """The message with the case's folder stripped from its paths (so that patterns cannot match the id)."""
    return message.replace(str(LAB / case.id) + os.sep, "")


#: A message is one line a user reads: no longer than this once the case's folder is stripped (a file's
#: content quoted at length, e.g. 4096 NUL bytes, is not a message).
MAX_MESSAGE = 600


def check_message(message, case, files):
    text = shown(message, case)
    assert "\n" not in message and "\r" not in message, f"not one line: {text[:300]!r}"
    assert any(str(p) in message for p in files), f"names no file of the case by its path: {message[:300]!r}"
    missing = [p for p in case.patterns if not re.search(p, text)]
    assert not missing, f"{missing} not in {text[:300]!r}{' ...' if len(text) > 300 else ''}"
    assert len(text) <= MAX_MESSAGE, f"{len(text)} characters: {text[:300]!r} ..."


def check_table(df, case, kind):
    columns = IND_COLUMNS if kind == "indentation" else FR_COLUMNS
    assert set(columns) <= set(df.columns), list(df.columns)
    values = df[list(columns)].to_numpy(dtype=float)
    if case.rows is not None:
        assert len(df) == case.rows
    if case.loads is not None:
        assert tuple(sorted(set(values[:, 0]))) == tuple(float(x) for x in case.loads)
    if case.same_as_reference:
        header, ref = reference(f"{kind}.csv")
        ref = ref[:, [header.index(c) for c in columns]]
        key = lambda a: a[np.lexsort(a.T[::-1])]  # noqa: E731 - rows sorted by load, then the next column
        np.testing.assert_array_equal(key(values), key(ref))
    if case.lines is not None:
        assert tuple(df.attrs.get("lines", ())) == case.lines


@pytest.mark.parametrize("case", CASES, ids=[c.id for c in CASES])
def test_lab_file(case):
    folder = LAB / case.id
    before = snapshot(folder)
    assert before, f"no files for case {case.id}"
    try:
        if case.outcome == "error":
            with pytest.raises(io.DataError) as err, warnings.catch_warnings():
                warnings.simplefilter("ignore", io.DataWarning)
                run(case)
            check_message(str(err.value), case, [folder / "indentation.csv", folder / "friction.csv"])
            return
        with warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always")
            result, files = run(case)
        messages = [str(w.message) for w in rec if issubclass(w.category, io.DataWarning)]
        if case.outcome == "ok":
            assert not messages, messages
        else:
            assert case.outcome == "warn"
            assert messages, "no DataWarning"
            for m in messages:
                assert "\n" not in m, f"not one line: {m!r}"
            failures = []
            for m in messages:
                try:
                    check_message(m, case, files)
                    break
                except AssertionError as exc:
                    failures.append(str(exc))
            else:
                pytest.fail("no warning matches: " + " | ".join(failures))
        if case.read == "indentation":
            check_table(result, case, "indentation")
        else:
            tables = dict(zip(("indentation", "friction"), result, strict=True))
            check_table(tables.pop(case.subject), case, case.subject)
            (other, df), = tables.items()
            check_table(df, Case(case.id, case.klass, "ok",
                                 "inputs", loads=(50, 600), same_as_reference=True),
                        other)
    finally:
        assert snapshot(folder) == before, "the case's folder changed"


def test_every_case_has_its_folder_and_only_its_files():
    assert sorted(p.name for p in LAB.iterdir()) == sorted(c.id for c in CASES)
    for c in CASES:
        names = {p.name for p in (LAB / c.id).iterdir()}
        need = {"indentation.csv"} if c.read == "indentation" else {"indentation.csv", "friction.csv"}
        assert names == need, (c.id, names)
    assert len(CASES) >= 34 and {c.klass for c in CASES} == {
        "export", "locale", "per-row-load", "repeated-run", "units", "partial", "friction", "shape"}
    assert {c.outcome for c in CASES} == {"error", "ok", "warn"}
    assert len({c.id for c in CASES}) == len(CASES)
