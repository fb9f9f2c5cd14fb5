"""Tables for people: what the notebooks display (the CSV files keep every digit).

`for_people` turns a DataFrame into a pandas ``Styler``: the chosen columns under headers with
units, no index column, numbers with significant digits chosen per column (powers of ten
written ×10ⁿ, minus signs as −), a word instead of NaN, and long text left-aligned and wrapped,
never truncated.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

#: Fixed-point notation for 10^LOW <= |x| < 10^HIGH, ×10ⁿ notation outside.
LOW, HIGH = -3, 5
_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def number(x, digits: int = 3, signed: bool = False, missing: str = "—") -> str:
    """`x` with `digits` significant digits: ``0.0123``, ``43.1``, ``5.50 × 10⁻¹⁸``, ``−1.2``.

    `signed` writes a + before positive values; NaN, None and ±inf give `missing`."""
    if x is None or isinstance(x, str):
        return missing if x is None else x
    x = float(x)
    if not math.isfinite(x):
        return missing
    if x == 0:
        return "0"
    e = math.floor(math.log10(abs(x)))
    if round(abs(x), digits - 1 - e) >= 10.0 ** (e + 1):  # 9.996 with 3 digits rounds to 10.0
        e += 1
    if LOW <= e < HIGH:
        decimals = digits - 1 - e
        text = f"{abs(x):.{decimals}f}" if decimals >= 0 else f"{round(abs(x), decimals):.0f}"
    else:
        text = f"{abs(x) / 10.0 ** e:.{digits - 1}f} × 10{str(e).translate(_SUPERSCRIPT)}"
    sign = "−" if x < 0 else ("+" if signed else "")
    return sign + text


def _formatter(spec, signed: bool, missing: str):
    """A cell formatter from a column's spec: significant digits (int), "int", "text" or a callable."""
    if callable(spec):
        return spec
    if spec == "int":
        return lambda v: missing if _missing(v) else f"{int(round(float(v))):d}".replace("-", "−")
    if spec == "text":
        return lambda v: missing if _missing(v) else ("yes" if v is True else "no" if v is False else str(v))
    return lambda v: ("yes" if v else "no") if isinstance(v, (bool, np.bool_)) else number(v, int(spec), signed, missing)


def _missing(v) -> bool:
    return v is None or (isinstance(v, float) and not math.isfinite(v))


def for_people(df, columns: Mapping[str, str], *, digits: int | Mapping[str, object] = 3,
               signed=(), missing: str | Mapping[str, str] = "—", caption: str | None = None):
    """A Styler showing `columns` of `df` (a mapping source column → header with unit, in the
    order shown).

    Parameters
    ----------
    digits : int or mapping
        Per source column: significant digits (int), ``"int"``, ``"text"`` or a callable
        value → str; a single int applies to every numeric column. Text (object) columns are
        shown as they are, left-aligned and wrapped.
    signed : iterable of str
        Columns whose positive values get a + (differences, z-scores).
    missing : str or mapping
        What NaN stands for (per column, e.g. ``{"load": "joint"}``); default an em dash.
    """
    missing_of = (lambda c: missing.get(c, "—")) if isinstance(missing, Mapping) else (lambda c: missing)
    unknown = [c for c in columns if c not in df.columns]
    if unknown:
        raise KeyError(f"for_people: no column(s) {', '.join(unknown)}; the table has {', '.join(map(str, df.columns))}")
    from pandas.api.types import is_bool_dtype, is_numeric_dtype

    shown = df[list(columns)].reset_index(drop=True)
    formats, text_columns = {}, []
    for c in columns:
        is_text = not (is_numeric_dtype(shown[c]) or is_bool_dtype(shown[c]))
        spec = digits.get(c, "text" if is_text else 3) if isinstance(digits, Mapping) else (
            "text" if is_text else digits)
        if spec == "text":
            text_columns.append(columns[c])
        formats[columns[c]] = _formatter(spec, c in set(signed), missing_of(c))
    shown = shown.rename(columns=dict(columns))
    styler = shown.style.format(formats).hide(axis="index")
    numeric = [h for h in shown.columns if h not in text_columns]
    styler = styler.set_properties(subset=numeric, **{"text-align": "right", "white-space": "nowrap",
                                                      "font-variant-numeric": "tabular-nums"})
    if text_columns:
        styler = styler.set_properties(subset=text_columns, **{"text-align": "left", "white-space": "normal",
                                                               "min-width": "12em", "max-width": "42em"})
    styler = styler.set_table_styles([
        {"selector": "th", "props": [("text-align", "left"), ("vertical-align", "bottom")]},
        {"selector": "td", "props": [("vertical-align", "top")]},
    ])
    if caption:
        styler = styler.set_caption(caption)
    return styler
