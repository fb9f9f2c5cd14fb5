"""Type checks of the contact package's public arguments (before any computation).

Non-real input raises `TypeError` naming the argument (bool, str, None, complex,
sequences and arrays with one or more dimensions are not real numbers here; a 0-d real
array is); range checks stay with the callers, which raise `ValueError` quoting the value
and what is allowed. For arrays of values, `poroslide.api` evaluates many points at once.
"""

from __future__ import annotations

import numbers

import numpy as np


def check_real(name: str, value) -> float:
    """A real scalar (int, float, a NumPy real scalar or 0-d real array; not bool) as float; NaN
    raises ValueError."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value[()]
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        hint = (" (one value per call: poroslide.api.predict_sliding takes arrays)"
                if isinstance(value, (np.ndarray, list, tuple)) else "")
        raise TypeError(f"{name} must be a real number, got {type(value).__name__} {value!r}{hint}")
    x = float(value)
    if np.isnan(x):
        raise ValueError(f"{name} must not be NaN, got {value!r}")
    return x


def check_integer(name: str, value, *, minimum: int) -> int:
    """An integer (int or NumPy integer; not bool, not a float such as 2.7 or 3.0) >= minimum."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__} {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be an integer >= {minimum}, got {value!r}")
    return int(value)
