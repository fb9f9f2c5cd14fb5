"""A Chebyshev interpolant of the steady sliding branch against ln v̄ (MODEL §3, §4).

The contact shape on the branch, ā = a/a0 and ζ = b/a, is a function of
v̄ = v/v_c alone. Fits of sliding data evaluate it thousands of times, so this
module stores it as Chebyshev series in u = ln v̄ on [0, U_MAX] (v̄ ∈ [1, 1e5]):

- w(u) = √(1 − ζ), the variable in which the branch is regular at Pe = 1
  (w ≈ (v̄ − 1)/2 there: `contact.branch`); ζ = 1 − w²;
- ln ā(u);
- ln S(u), S = 2 J (1 + ζ)² ā³/(3π), the shear term of this project's friction
  extension ((Ft/Fn)² = S − α(ζ), `friction.shear_term`).

All three are analytic on [0, U_MAX] (ζ → ζ∞ only as v̄ → ∞), so
interpolation at DEGREE + 1 Chebyshev–Lobatto nodes converges geometrically:
the coefficients fall below 1e-13 by degree 48 for w and ln ā.

Accuracy (stated and tested in tests/test_sliding_fit.py against
`contact_at_velocity` and `contact_at_zeta` off the nodes): |Δζ| and |Δā|/ā
≤ ERROR_BOUND = 1e-10 on [1, 1e5], a bound that covers the solver's own error
at the nodes (estimated ≤ 2e-11 for the shipped data, rtol 1e-12 asked) and at
the test points; measured: ≤ 1e-12 (benchmarks/bench_sliding_fit.py). S only to
1e-7 (its quadrature of |P x| is noisier).

For v̄ ≤ 1 the contact is the disk: ā = ζ = 1, S = 2v̄/9 (exact). Above 1e5 the
series are continued linearly in u (`extrapolated` is True there): callers flag
such results as degraded.

The coefficients are package data (`data/branch_chebyshev.json`), built by
`python -m poroslide.branch_interp` (about a minute: one `contact_at_velocity`
per node); a slow test rebuilds them and compares.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from functools import lru_cache
from importlib import resources

import numpy as np
from numpy.polynomial import chebyshev as cheb

#: v̄ range of the series: [1, VBAR_MAX].
VBAR_MAX = 1e5
U_MAX = float(np.log(VBAR_MAX))
#: Degree of the series (DEGREE + 1 Lobatto nodes).
DEGREE = 48
#: Solver tolerance asked at the nodes, and the estimated error a node must meet.
NODE_RTOL = 1e-12
NODE_ACCEPT = 1e-10
#: Stated bound on |Δζ| and |Δā|/ā of the interpolant on [1, VBAR_MAX] (tested).
ERROR_BOUND = 1e-10
#: Stated bound on |ΔS|/S (tested).
SHEAR_ERROR_BOUND = 1e-7
DATA_FILE = "branch_chebyshev.json"


@dataclass(frozen=True)
class BranchValues:
    """ā, ζ, the shear term S and their derivatives with respect to u = ln v̄, elementwise.

    Made by calling a `BranchInterpolant`; every field has the shape of the v̄ given.

    Parameters
    ----------
    abar : numpy.ndarray
        ā = a/a0.
    zeta : numpy.ndarray
        ζ = b/a.
    shear : numpy.ndarray
        S = 2 J (1 + ζ)² ā³/(3π), (Ft/Fn)² with α ≡ 0.
    dabar_du, dzeta_du, dshear_du : numpy.ndarray
        Their derivatives d/d ln v̄.
    extrapolated : numpy.ndarray of bool
        True above `VBAR_MAX`, where the series are continued linearly in u.
    """

    abar: np.ndarray
    zeta: np.ndarray
    shear: np.ndarray
    dabar_du: np.ndarray
    dzeta_du: np.ndarray
    dshear_du: np.ndarray
    extrapolated: np.ndarray


@dataclass(frozen=True, eq=False)
class BranchInterpolant:
    """Chebyshev series of w = √(1 − ζ), ln ā and ln S in x = 2u/u_max − 1, u = ln v̄.

    The shipped one is `branch`; `from_dict` reads one, `build` computes one.

    Parameters
    ----------
    u_max : float
        Upper end of the series in u = ln v̄ (`U_MAX`).
    coef_w, coef_lna, coef_lns : numpy.ndarray
        Chebyshev coefficients of w, ln ā and ln S.
    meta : dict
        degree, rtol and max_node_error of the build.
    """

    u_max: float
    coef_w: np.ndarray
    coef_lna: np.ndarray
    coef_lns: np.ndarray
    meta: dict
    #: the six series' coefficients as columns (set in __post_init__; not an argument)
    _C: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        # columns: w, ln ā, ln S and their derivatives d/du, as coefficients of T_0 … T_n
        scale = 2.0 / self.u_max
        cols = [self.coef_w, self.coef_lna, self.coef_lns]
        cols += [np.r_[cheb.chebder(c) * scale, 0.0] for c in cols]
        object.__setattr__(self, "_C", np.stack(cols, axis=1))

    def __call__(self, vbar) -> BranchValues:
        """The branch at v̄: values and derivatives d/d ln v̄.

        Parameters
        ----------
        vbar : float or array_like
            v̄ = v/v_c, > 0 (the disk for v̄ ≤ 1).

        Returns
        -------
        BranchValues
            ā, ζ, S and their derivatives, of the shape of `vbar`.
        """
        vbar = np.asarray(vbar, dtype=float)
        u = np.log(vbar)
        on = u > 0
        x = 2.0 * np.clip(u, 0.0, self.u_max) / self.u_max - 1.0
        beyond = np.maximum(u - self.u_max, 0.0)
        # T_k(x) = cos(k arccos x): one matrix product evaluates all six series
        T = np.cos(np.arccos(np.clip(x, -1.0, 1.0))[..., None] * np.arange(self._C.shape[0]))
        F = T @ self._C
        w, lna, lns = (F[..., i] + F[..., i + 3] * beyond for i in range(3))
        dw, dlna, dlns = F[..., 3], F[..., 4], F[..., 5]
        abar = np.where(on, np.exp(lna), 1.0)
        zeta = np.where(on, 1.0 - w * w, 1.0)
        shear = np.where(on, np.exp(lns), 2.0 * vbar / 9.0)
        return BranchValues(
            abar=abar, zeta=zeta, shear=shear,
            dabar_du=np.where(on, abar * dlna, 0.0), dzeta_du=np.where(on, -2.0 * w * dw, 0.0),
            dshear_du=np.where(on, shear * dlns, shear), extrapolated=u > self.u_max,
        )


def nodes(degree: int = DEGREE, u_max: float = U_MAX) -> np.ndarray:
    """The Chebyshev–Lobatto nodes in u = ln v̄ on [0, u_max], increasing.

    Parameters
    ----------
    degree : int, optional
        Degree of the series (degree + 1 nodes).
    u_max : float, optional
        Upper end in u.

    Returns
    -------
    numpy.ndarray
        The nodes.
    """
    return u_max * (1.0 - np.cos(np.pi * np.arange(degree + 1) / degree)) / 2.0


def build(degree: int = DEGREE, u_max: float = U_MAX, rtol: float = NODE_RTOL) -> dict:
    """Solve the branch at the nodes and return the series as a JSON-ready dict.

    Parameters
    ----------
    degree : int, optional
        Degree of the series.
    u_max : float, optional
        Upper end in u = ln v̄.
    rtol : float, optional
        Solver tolerance at the nodes.

    Returns
    -------
    dict
        u_max, degree, rtol, max_node_error, coef_w, coef_lna, coef_lns (`from_dict` reads it).

    Raises
    ------
    RuntimeError
        If a node's contact misses `NODE_ACCEPT`.
    """
    from .contact import contact_at_velocity
    from .friction import shear_term

    u = nodes(degree, u_max)
    w, lna, lns, err = [], [], [], []
    for ui in u:
        c = contact_at_velocity(float(np.exp(ui)), rtol=rtol)
        if not c.error <= NODE_ACCEPT:
            raise RuntimeError(f"contact_at_velocity({np.exp(ui)!r}) failed at a node: {c.message}")
        w.append(np.sqrt(1.0 - c.zeta))
        lna.append(np.log(c.abar))
        lns.append(np.log(shear_term(c)))
        err.append(c.error)
    x = 2.0 * u / u_max - 1.0
    fit = lambda f: cheb.chebfit(x, np.asarray(f), degree).tolist()  # noqa: E731 (interpolation: deg = n − 1)
    return dict(u_max=u_max, degree=degree, rtol=rtol, max_node_error=float(max(err)),
                coef_w=fit(w), coef_lna=fit(lna), coef_lns=fit(lns))


def from_dict(d: dict) -> BranchInterpolant:
    """The interpolant of a dict made by `build` (or read from the package data).

    Parameters
    ----------
    d : dict
        The keys of `build`'s result.

    Returns
    -------
    BranchInterpolant
        The interpolant.
    """
    meta = {k: d[k] for k in ("degree", "rtol", "max_node_error")}
    return BranchInterpolant(float(d["u_max"]), np.array(d["coef_w"]), np.array(d["coef_lna"]),
                             np.array(d["coef_lns"]), meta)


@lru_cache(maxsize=1)
def branch() -> BranchInterpolant:
    """The shipped interpolant of the branch (package data, read once).

    Returns
    -------
    BranchInterpolant
        ā, ζ and S against v̄ on [1, `VBAR_MAX`], to `ERROR_BOUND`.

    See Also
    --------
    poroslide.contact.contact_at_velocity : The solver the interpolant stands for.
    poroslide.sliding_fit.fit_sliding : Its main user.

    Examples
    --------
    >>> b = branch()(50.0)
    >>> print(f"abar = {float(b.abar):.8f}, zeta = {float(b.zeta):.8f}")
    abar = 0.60017398, zeta = 0.53468301
    """
    text = resources.files("poroslide").joinpath("data", DATA_FILE).read_text(encoding="utf-8")
    return from_dict(json.loads(text))


def main(argv=None) -> None:
    """Rebuild the package data: python -m poroslide.branch_interp [--out PATH]."""
    import argparse
    from pathlib import Path

    p = argparse.ArgumentParser(description=main.__doc__)
    p.add_argument("--out", default=str(Path(__file__).parent / "data" / DATA_FILE))
    args = p.parse_args(argv)
    d = build()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(f".{out.name}.tmp")
    tmp.write_text(json.dumps(d, indent=1) + "\n", encoding="utf-8")
    tmp.replace(out)
    print(f"wrote {out}: degree {d['degree']}, max node error {d['max_node_error']:.3g}")


if __name__ == "__main__":
    main()
