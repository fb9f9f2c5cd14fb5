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


#: Significant digits of a value shown with its SE at most (more would be noise to a reader).
MAX_DIGITS = 6


def with_se(x, se, digits: int = 2, signed: bool = False, missing: str = "—") -> str:
    """`x` ± its standard error `se`: the SE to `digits` significant digits, `x` to the same decimal
    place: ``0.4971 ± 0.0018``, ``−0.600 ± 0.050``, ``(4.3100 ± 0.0063) × 10⁷`` (the power of ten of
    the larger outside 10^LOW..10^HIGH, shared); `x` to at most `MAX_DIGITS` significant digits, the
    SE then to that decimal place (``(2.09988 ± 0.00009) × 10⁻¹⁷``, or ``± <0.00001`` below it). An SE that is
    NaN, None or not positive gives `number(x)`; an x
    that is NaN or None gives `missing`."""
    if x is None or not math.isfinite(float(x)):
        return missing
    x = float(x)
    if se is None or not math.isfinite(float(se)) or float(se) <= 0:
        return number(x, 3, signed, missing)
    se = float(se)
    p = math.floor(math.log10(max(abs(x), se)))
    p = 0 if LOW <= p < HIGH else p
    xs, ss = x / 10.0**p, se / 10.0**p
    e = math.floor(math.log10(ss))
    if round(ss, digits - 1 - e) >= 10.0 ** (e + 1):  # 0.00996 to 2 digits is 0.010
        e += 1
    d = digits - 1 - e
    if xs != 0:  # x to at most MAX_DIGITS significant digits (a very precise x: the SE to fewer digits)
        d = min(d, MAX_DIGITS - 1 - math.floor(math.log10(abs(xs))))
    fmt = (lambda v: f"{abs(v):.{d}f}") if d >= 0 else (lambda v: f"{round(abs(v), d):.0f}")
    sign = "−" if xs < 0 and float(fmt(xs)) != 0 else ("+" if signed else "")
    shown = fmt(ss) if float(fmt(ss)) > 0 else "<" + (f"{10.0 ** -d:.{d}f}" if d > 0 else f"{10.0 ** -d:.0f}")
    text = f"{sign}{fmt(xs)} ± {shown}"
    return text if p == 0 else f"({text}) × 10{str(p).translate(_SUPERSCRIPT)}"


def join_words(items, last: str = "and") -> str:
    """Items in a sentence: "a", "a and b", "a, b and c"."""
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + f" {last} " + items[-1] if items else ""


def _formatter(spec, signed: bool, missing: str):
    """A cell formatter from a column's spec: significant digits (int), "int", "text" or a callable."""
    if callable(spec):
        return spec
    if spec == "int":
        return lambda v: missing if _missing(v) else f"{int(round(float(v))):d}".replace("-", "−")
    if spec == "text":
        return lambda v: missing if _missing(v) else ("yes" if v is True else "no" if v is False else str(v))
    return lambda v: (("yes" if v else "no") if isinstance(v, (bool, np.bool_))
                      else number(v, int(spec), signed, missing))


def _integral(column) -> bool:
    """All finite values of a numeric column are whole numbers (and not booleans)."""
    from pandas.api.types import is_bool_dtype

    if is_bool_dtype(column):
        return False
    v = np.asarray(column, dtype=float)
    v = v[np.isfinite(v)]
    return len(v) > 0 and bool(np.all(v == np.round(v))) and bool(np.all(np.abs(v) < 10.0 ** HIGH))


def _missing(v) -> bool:
    return v is None or (isinstance(v, float) and not math.isfinite(v))


def for_people(df, columns: Mapping[str, str], *, digits: int | Mapping[str, object] = 3,
               signed=(), missing: str | Mapping[str, str] = "—", scale: Mapping[str, float] | None = None,
               caption: str | None = None):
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
    scale : mapping, optional
        Factors applied to columns before display, to show them in the header's unit
        (e.g. ``{"delta_inf_m": 1e9}`` under "δ∞ (nm)").
    """
    missing_of = (lambda c: missing.get(c, "—")) if isinstance(missing, Mapping) else (lambda c: missing)
    unknown = [c for c in columns if c not in df.columns]
    if unknown:
        raise KeyError(f"for_people: no column(s) {', '.join(unknown)}; the table has "
                       f"{', '.join(map(str, df.columns))}")
    from pandas.api.types import is_bool_dtype, is_numeric_dtype

    shown = df[list(columns)].reset_index(drop=True)
    for c, factor in (scale or {}).items():
        shown[c] = shown[c] * factor
    formats, text_columns, long_columns = {}, [], []
    for c in columns:
        is_text = not (is_numeric_dtype(shown[c]) or is_bool_dtype(shown[c]))
        explicit = isinstance(digits, Mapping) and c in digits
        spec = digits.get(c, "text" if is_text else 3) if isinstance(digits, Mapping) else (
            "text" if is_text else digits)
        if not explicit and not is_text and _integral(shown[c]):
            spec = "int"  # loads, counts: 50, not 50.0
        if spec == "text" or is_bool_dtype(shown[c]):
            text_columns.append(columns[c])
        if spec == "text" and shown[c].astype(str).str.len().max() > 40:
            long_columns.append(columns[c])
        formats[columns[c]] = _formatter(spec, c in set(signed), missing_of(c))
    shown = shown.rename(columns=dict(columns))
    return _aligned(shown.style.format(formats).hide(axis="index"), shown.columns, text_columns, long_columns,
                    caption)


def _aligned(styler, headers, text_columns, long_columns, caption):
    """`for_people`'s alignment: numbers right in tabular figures, short text left on one line,
    long text wrapped in a readable measure; the table's header and cell styles and caption."""
    numeric = [h for h in headers if h not in text_columns]
    styler = styler.set_properties(subset=numeric, **{"text-align": "right", "white-space": "nowrap",
                                                      "font-variant-numeric": "tabular-nums"})
    short = [h for h in text_columns if h not in long_columns]
    if short:
        styler = styler.set_properties(subset=short, **{"text-align": "left", "white-space": "nowrap"})
    if long_columns:  # long text wraps in a readable measure; many such columns share ~54em of a page
        least = f"{max(6.0, min(12.0, 54.0 / len(long_columns))):g}em"
        styler = styler.set_properties(subset=long_columns, **{"text-align": "left", "white-space": "normal",
                                                               "min-width": least, "max-width": "42em"})
    styler = styler.set_table_styles([
        {"selector": "th", "props": [("text-align", "left"), ("vertical-align", "bottom")]},
        {"selector": "td", "props": [("vertical-align", "top")]},
    ])
    if caption:
        styler = styler.set_caption(caption)
    return styler


#: Units of the project's column-name suffixes (longest first), for `auto`.
UNIT_SUFFIXES = [("_m4_per_N_s", "m⁴ N⁻¹ s⁻¹"), ("_mm_s", "mm s⁻¹"), ("_m_s", "m s⁻¹"), ("_MPa", "MPa"),
                 ("_mN", "mN"), ("_um", "µm"), ("_Pa", "Pa"), ("_MB", "MB"), ("_s", "s"), ("_m", "m"),
                 ("_N", "N")]
#: Symbols for the words of column names, for `auto`.
SYMBOLS = {"E": "E", "tilde": "~", "kappa": "κ", "tau": "τ", "zeta": "ζ", "abar": "ā", "vbar": "v̄",
           "delta": "δ",
           "inf": "∞", "a0": "a₀", "Ft": "Fₜ", "Fn": "Fₙ", "pe": "Pe", "se": "SE", "rel": "relative",
           "err": "error",
           "sigma": "σ̄", "p": "p̄", "x": "x̄", "n": "number of", "over": "/", "t0": "t₀"}


def header(column: str) -> str:
    """A reader's header for a column named by the project's conventions: ``v_peak_mm_s`` →
    "v peak (mm s⁻¹)", ``E_tilde_se_Pa`` → "Ẽ SE (Pa)", ``tau_s`` → "τ (s)"."""
    base, unit = str(column), None
    for suffix, u in UNIT_SUFFIXES:
        if base.endswith(suffix) and len(base) > len(suffix):
            base, unit = base[: -len(suffix)], u
            break
    words = [SYMBOLS.get(w, w) for w in base.split("_")]
    text = " ".join(words).replace("E ~", "Ẽ").replace("δ ∞", "δ∞").replace(" / ", "/")
    return f"{text} ({unit})" if unit else text


def auto(df, digits: int = 4, **kwargs):
    """`for_people` with headers from the column names (`header`); an index that is not a plain
    row number becomes the first column."""
    import pandas as pd

    if not isinstance(df.index, pd.RangeIndex):
        df = df.reset_index()
    return for_people(df, {c: header(c) for c in df.columns}, digits=digits, **kwargs)


#: The regimes of Fₜ(v) whose exponent the rule `figure_tables` fits (`poroslide.pipeline.derived.regimes`).
REGIMES = ("rising", "falling")


def ft_exponent(guides, regime: str) -> dict:
    """The exponent k of Fₜ ∝ v^k over one friction regime ("rising": the points at Pe < 1;
    "falling": the points past each load's largest Fₜ), its standard error and the number of
    points, read from the table the rule `figure_tables` wrote (results/tables/friction_guides.csv,
    a DataFrame with one row per load, its index or a column ``load_mN``).

    This is the one estimate of these exponents (`regimes.friction_guides`: one slope shared by
    the loads and a prefactor per load, least squares in ln–ln, SE from the residual scatter);
    Fig. 2 and the claims quote it from here rather than refit. NaN (and the points counted)
    where the regime has too few points for the fit."""
    if regime not in REGIMES:
        raise ValueError(f"ft_exponent: regime is one of {', '.join(REGIMES)}, not {regime!r}")
    k = np.asarray(guides[f"exponent_{regime}"], float)
    se = np.asarray(guides[f"exponent_{regime}_se"], float)
    n = np.asarray(guides[f"n_{regime}"], float)
    fitted = np.isfinite(k)
    if fitted.any() and (np.ptp(k[fitted]) > 0 or np.ptp(se[fitted]) > 0):
        raise ValueError(f"ft_exponent: the {regime} exponent is not one slope shared by the "
                         f"loads: {k[fitted]}")
    return dict(exponent=float(k[fitted][0]) if fitted.any() else np.nan,
                se=float(se[fitted][0]) if fitted.any() else np.nan,
                n=int(n[fitted].sum()) if fitted.any() else int(np.nansum(n)),
                n_loads=int(fitted.sum()))
