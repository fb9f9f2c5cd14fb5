"""Input checks shared by the public functions.

Every check raises :class:`ValueError` whose one-line message names the
argument, quotes the bad value and states the allowed range, before any
computation is done.
"""

from __future__ import annotations

import numpy as np


def _describe(value) -> str:
    arr = np.asarray(value)
    if arr.ndim == 0:
        return repr(arr.item())
    return f"array of shape {arr.shape}"


def real_array(name: str, value, *, ndim: int | None = None) -> np.ndarray:
    """Return `value` as a float array; reject complex, non-numeric and NaN input."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be real numbers, got {value!r}") from None
    if np.iscomplexobj(value):
        raise ValueError(f"{name} must be real numbers, got complex {_describe(value)}")
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must be {ndim}-dimensional, got {_describe(value)}")
    if np.isnan(arr).any():
        raise ValueError(f"{name} must not contain NaN, got {_describe(value)}")
    return arr


def positive(name: str, value, *, ndim: int | None = None) -> np.ndarray:
    """`value` as float array, every entry finite and > 0."""
    arr = real_array(name, value, ndim=ndim)
    bad = ~(np.isfinite(arr) & (arr > 0))
    if bad.any():
        shown = arr if arr.ndim == 0 else arr[bad][0]
        raise ValueError(f"{name} must be finite and > 0, got {float(shown)!r}")
    return arr


def nonnegative(name: str, value, *, ndim: int | None = None, finite: bool = True) -> np.ndarray:
    """`value` as float array, every entry >= 0 (and finite unless `finite=False`)."""
    arr = real_array(name, value, ndim=ndim)
    ok = arr >= 0
    if finite:
        ok &= np.isfinite(arr)
    if not ok.all():
        shown = arr if arr.ndim == 0 else arr[~ok][0]
        rng = "finite and >= 0" if finite else ">= 0"
        raise ValueError(f"{name} must be {rng}, got {float(shown)!r}")
    return arr


def positive_scalar(name: str, value) -> float:
    """A single finite number > 0."""
    return float(positive(name, value, ndim=0))


def in_interval(name: str, value, lo: float, hi: float, *, closed_hi: bool = True) -> float:
    """A single number in (lo, hi] (or (lo, hi) when ``closed_hi`` is false)."""
    x = float(real_array(name, value, ndim=0))
    ok = lo < x <= hi if closed_hi else lo < x < hi
    if not ok:
        bracket = "]" if closed_hi else ")"
        raise ValueError(f"{name} must be in ({lo:g}, {hi:g}{bracket}, got {x!r}")
    return x


def same_shape(**arrays: np.ndarray) -> None:
    """All arrays must share one shape."""
    shapes = {k: np.shape(v) for k, v in arrays.items()}
    if len(set(shapes.values())) > 1:
        desc = ", ".join(f"{k} {s}" for k, s in shapes.items())
        raise ValueError(f"arrays must have the same shape, got {desc}")
