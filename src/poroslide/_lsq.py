"""Levenberg–Marquardt (MINPACK, through `scipy.optimize.least_squares`) on a function that
returns residuals and Jacobian together: the fits of `fitting` and `sliding_fit` share it."""

from __future__ import annotations

import numpy as np


def levenberg_marquardt(fun_jac, p0, *, ftol: float, xtol: float, gtol: float, max_nfev: int):
    """Minimise ½|r(p)|² with `fun_jac(p) -> (r, J)`; returns (the `OptimizeResult`, Jacobian count).

    `least_squares` asks for r and J in separate calls at the same p: a one-entry cache keyed by
    the bytes of p evaluates `fun_jac` once per point.
    """
    from scipy.optimize import least_squares

    cache: dict[bytes, tuple] = {}
    count = [0]

    def get(p):
        key = p.tobytes()
        if key not in cache:
            cache.clear()
            cache[key] = fun_jac(p)
        return cache[key]

    def jac(p):
        count[0] += 1
        return get(p)[1]

    res = least_squares(lambda p: get(p)[0], np.asarray(p0, float), jac=jac, method="lm", x_scale="jac",
                        ftol=ftol, xtol=xtol, gtol=gtol, max_nfev=max_nfev)
    return res, count[0]
