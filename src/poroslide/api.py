"""Your own gel, in SI units: predictions and fits with arrays in and tables out.

The physics modules work in the paper's scaled variables (v̄ = v/v_c, ā = a/a0, ζ = b/a, Pe);
this module is the dimensional layer over them, for a `Material` (sphere radius R, film
thickness e0, oedometric modulus Ẽ, κ = permeability/viscosity) and its loads:

- `predict_indentation`: the contact radius a(t) after a step load (MODEL §1);
- `predict_sliding`: the steady sliding contact and friction over velocities, across Pe ≤ 1
  (the circular contact, closed forms) and Pe > 1 (the asymmetric branch, MODEL §3–4), with
  each value's error bound. By default the branch comes from the shipped Chebyshev
  interpolant (`poroslide.branch_interp`, ~1 µs per point, ≤ 1e-10 on ā and ζ); with
  ``method="solver"``, or beyond the interpolant's range (v/v_c > 1e5), from the contact
  solver (`poroslide.contact`, ~10–100 ms per point);
- `fit_indentation`, `fit_sliding`: Ẽ and κ from your indentation curves or sliding data,
  given as arrays or as a CSV file read through the workflow's validation
  (`poroslide.pipeline.workflow.io`), returning results with covariance and ``to_dict()``.

Every column name carries its unit (``_m``, ``_s``, ``_N``, ``_m_s``; no suffix:
dimensionless). Inputs outside what a hydrogel film gives raise a one-line `ValueError`
naming the quantity and the likely unit mistake (`Material.check`), unless
``check_plausible=False``.

Examples
--------
>>> from poroslide.api import Material, predict_sliding
>>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
>>> t = predict_sliding(gel, Fn=0.1, v_m_s=[1e-7, 1e-5, 1e-3])
>>> t["regime"].tolist()
['Pe<=1', 'Pe<=1', 'Pe>1']
>>> [round(float(z), 3) for z in t["zeta"]], round(float(t["v_c_m_s"][0]) * 1e6, 2)
([1.0, 1.0, 0.507], 11.98)
"""

from __future__ import annotations

import dataclasses
import io as _io
import os
import tempfile
from collections.abc import Callable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from . import _checks
from .branch_interp import ERROR_BOUND, SHEAR_ERROR_BOUND, VBAR_MAX, branch
from .indentation import contact_radius
from .material import Material

__all__ = ["Material", "Table", "predict_indentation", "predict_sliding", "fit_indentation", "fit_sliding"]

#: Ways `predict_sliding` computes the Pe > 1 branch.
METHODS = ("interpolant", "solver")
#: Regime labels of the ``regime`` column.
REGIMES = ("Pe<=1", "Pe>1")

#: Units of the columns the predictions write ("" = dimensionless).
UNITS = {
    "Fn_N": "N",
    "t_s": "s",
    "a_m": "m",
    "a_over_a0": "",
    "delta_m": "m",
    "v_m_s": "m/s",
    "vbar": "",
    "Pe": "",
    "regime": "",
    "b_m": "m",
    "zeta": "",
    "Ft_over_Fn": "",
    "Ft_N": "N",
    "lift_N": "N",
    "lift_fraction": "",
    "a0_m": "m",
    "tau_s": "s",
    "v_c_m_s": "m/s",
    "method": "",
    "a_rel_error": "",
    "zeta_abs_error": "",
    "Ft_rel_error": "",
    "lift_fraction_abs_error": "",
}

_ROUND = 4 * np.finfo(float).eps  # a few roundings of the dimensional products


class Table:
    """Columns of equal length, each a NumPy array, with their units: what the predictions return.

    Read-only, indexed by column name (``t["a_m"]``) as a DataFrame is: ``len(t)`` is the number
    of rows and iterating gives the column names. One row per (load, time)
    or (load, velocity), loads in the order given. `to_csv` writes it (every number
    round-trips exactly), `to_frame` gives a pandas DataFrame.

    Parameters
    ----------
    columns : mapping of str to array_like
        The columns, all of one length.
    units : mapping of str to str, optional
        Unit of each column ("" for dimensionless); defaults to `UNITS`.
    meta : mapping, optional
        What the table was computed from (the material, the method, the error bounds).

    Raises
    ------
    ValueError
        If the columns do not all have one length.

    See Also
    --------
    predict_sliding, predict_indentation

    Examples
    --------
    >>> t = Table({"x": [1.0, 2.0], "y": [3.0, 4.0]}, units={"x": "m", "y": ""})
    >>> len(t), t.columns
    (2, ('x', 'y'))
    >>> print(t.to_csv(), end="")
    x,y
    1.0,3.0
    2.0,4.0
    """

    def __init__(
        self,
        columns: Mapping[str, Any],
        units: Mapping[str, str] | None = None,
        meta: Mapping[str, Any] | None = None,
    ):
        cols = {str(k): np.asarray(v) for k, v in columns.items()}
        lengths = {k: v.shape for k, v in cols.items()}
        if len({s for s in lengths.values()}) > 1 or any(len(s) != 1 for s in lengths.values()):
            raise ValueError(f"Table columns must be 1-D and of one length, got shapes {lengths}")
        for v in cols.values():
            v.setflags(write=False)
        self._cols = cols
        units = UNITS if units is None else units
        self.units = {k: units.get(k, "") for k in cols}
        self.meta = dict(meta or {})

    @property
    def columns(self) -> tuple[str, ...]:
        """The column names, in order."""
        return tuple(self._cols)

    @property
    def nrows(self) -> int:
        """The number of rows."""
        return len(next(iter(self._cols.values()))) if self._cols else 0

    def __getitem__(self, name: str) -> np.ndarray:
        return self._cols[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._cols)

    def __len__(self) -> int:
        return self.nrows

    def __contains__(self, name: object) -> bool:
        return name in self._cols

    def keys(self):
        """The column names, as a mapping's ``keys()`` (so that ``dict(t)`` works).

        Returns
        -------
        collections.abc.KeysView of str
            The column names, in order (the same as `columns`).
        """
        return self._cols.keys()

    def __repr__(self) -> str:
        return f"Table({self.nrows} rows: {', '.join(self.columns)})"

    def to_dict(self) -> dict[str, list]:
        """The columns as lists of plain Python values (JSON-ready).

        Returns
        -------
        dict
            Column name → list.
        """
        return {k: v.tolist() for k, v in self._cols.items()}

    def to_frame(self):
        """The table as a pandas DataFrame (needs pandas: ``pip install poroslide[pipeline]``).

        Returns
        -------
        pandas.DataFrame
            One column per column of the table, ``attrs["units"]`` and ``attrs["meta"]`` set.
        """
        import pandas as pd

        df = pd.DataFrame({k: v for k, v in self._cols.items()})
        df.attrs.update(units=dict(self.units), meta=dict(self.meta))
        return df

    def to_csv(self, path: str | os.PathLike | None = None) -> str | None:
        """Write the table as CSV: a header of the column names, each number as the shortest
        decimal that reads back as the same double (at most 17 significant digits).

        Parameters
        ----------
        path : str or path-like, optional
            Where to write; the file appears whole or not at all (written beside it, then
            renamed). Without a path the CSV is returned as a string.

        Returns
        -------
        str or None
            The CSV text when `path` is None.
        """
        buf = _io.StringIO()
        buf.write(",".join(self.columns) + "\n")
        cells = [_cells(v) for v in self._cols.values()]
        for row in zip(*cells, strict=True):
            buf.write(",".join(row) + "\n")
        text = buf.getvalue()
        if path is None:
            return text
        _atomic_write(Path(path), text)
        return None


def _cells(v: np.ndarray) -> list[str]:
    """The column's cells: floats as the shortest decimal that reads back as the same double."""
    if v.dtype.kind == "f":
        return list(map(float.__repr__, v.tolist()))
    if v.dtype.kind == "b":
        return ["true" if x else "false" for x in v.tolist()]
    return list(map(str, v.tolist()))


def _atomic_write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _material(material) -> Material:
    if isinstance(material, Material):
        return material
    if isinstance(material, Mapping):
        return Material.from_config(material)
    raise TypeError(
        f"material must be a poroslide Material or a mapping with R_m, e0_m, E_tilde_Pa, "
        f"kappa_m4_per_N_s, got {type(material).__name__}"
    )


def _loads(Fn) -> np.ndarray:
    Fn = _checks.positive("Fn", Fn)
    Fn = np.atleast_1d(Fn).astype(float)
    if Fn.ndim != 1:
        raise ValueError(f"Fn must be a load or a 1-D sequence of loads [N], got shape {Fn.shape}")
    return Fn


def predict_indentation(material, Fn, t_s, *, check_plausible: bool = True) -> Table:
    """The contact radius a(t) after a step load Fn at t = 0, for each load (MODEL §1).

    Parameters
    ----------
    material : Material or mapping
        The set-up and gel (a mapping in the config's keys R_m, e0_m, E_tilde_Pa,
        kappa_m4_per_N_s, e.g. a fit's ``material.json``, is accepted).
    Fn : float or array_like
        Load(s) [N], > 0.
    t_s : array_like
        Times since loading [s], ≥ 0 (a(0) = 0).
    check_plausible : bool
        Refuse a material outside what a hydrogel film gives (`Material.check`).

    Returns
    -------
    Table
        Columns Fn_N, t_s, a_m, a_over_a0 = √u(t/τ), delta_m = a²/(2R) (the indentation depth
        of the sphere), a0_m and tau_s of the load; one row per (load, time). ``meta`` holds
        the material.

    Raises
    ------
    ValueError
        For a load that indents deeper than the film, an implausible material, or times
        that are negative or not finite.

    See Also
    --------
    poroslide.indentation.contact_radius : the same for one load, in the scaled form.

    Examples
    --------
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> t = predict_indentation(gel, 0.1, [0.0, 1.0, 1e4])
    >>> [round(float(x), 4) for x in t["a_over_a0"]]
    [0.0, 0.7705, 1.0]
    """
    m = _material(material)
    loads = _loads(Fn)
    t = _checks.nonnegative("t_s", t_s)
    t = np.atleast_1d(t).astype(float).ravel()
    sc = m.check(loads, plausible=check_plausible)
    a0, tau = np.atleast_1d(sc.a0), np.atleast_1d(sc.tau)
    F = np.repeat(loads, len(t))
    T = np.tile(t, len(loads))
    A0, TAU = np.repeat(a0, len(t)), np.repeat(tau, len(t))
    a = np.concatenate([contact_radius(t, _one(sc, k)) for k in range(len(loads))]) if len(t) else np.empty(0)
    return Table(
        dict(Fn_N=F, t_s=T, a_m=a, a_over_a0=a / A0, delta_m=a**2 / (2 * m.R), a0_m=A0, tau_s=TAU),
        meta=dict(material=m.to_dict()),
    )


def _one(sc, k):
    return dataclasses.replace(
        sc, **{f.name: np.atleast_1d(getattr(sc, f.name))[k] for f in dataclasses.fields(sc)}
    )


def _I0(zeta):
    """I0(ζ) = ∫∫_D (1 − |z|²) dA = π/4 + π ζ (3 − ζ²)/8, on arrays: the closed form of
    `poroslide.contact.domain.integral_network`, written here because importing `poroslide.contact`
    (the solver, 0.35 s) would double the command line's start-up on the interpolant's path
    (tests/test_api.py checks that the two agree)."""
    return 0.25 * np.pi + np.pi * zeta * (3.0 - zeta**2) / 8.0


def _closure(alpha, zeta, shear):
    """α(ζ) at each point, checked as `poroslide.friction.friction_ratio` checks it, and |α'(ζ)|."""
    if alpha is None:
        return np.zeros_like(zeta), np.zeros_like(zeta)
    from .friction import FrictionClosureError

    a = np.array([float(alpha(float(z))) for z in zeta])
    if float(alpha(1.0)) != 0.0:
        raise FrictionClosureError(
            f"alpha(zeta) must vanish at zeta=1 (circular contact), got {alpha(1.0)!r}"
        )
    bad = ~np.isfinite(a) | (a < 0) | (a > shear)
    if bad.any():
        k = int(np.argmax(bad))
        raise FrictionClosureError(
            f"alpha(zeta)={a[k]!r} at zeta={zeta[k]!r} must be finite, >= 0 and at most the "
            f"shear term {shear[k]:.6g} (sigma_f^2 would be negative); choose a smaller closure"
        )
    h = 1e-6 * np.minimum(zeta, 1.0 - zeta)
    d = np.array(
        [
            abs(float(alpha(z + hh)) - float(alpha(z - hh))) / (2 * hh) if hh > 0 else 0.0
            for z, hh in zip(zeta, h, strict=True)
        ]
    )
    return a, d


def _branch_interpolant(vbar):
    """ā, ζ, S and their error bounds from the interpolant, for 1 < v̄ ≤ VBAR_MAX."""
    b = branch()(vbar)
    n = len(vbar)
    return (
        b.abar,
        b.zeta,
        b.shear,
        np.full(n, ERROR_BOUND),
        np.full(n, ERROR_BOUND),
        np.full(n, SHEAR_ERROR_BOUND),
    )


def _branch_solver(vbar, rtol):
    """ā, ζ, S, their error bounds and the solver's status, one `contact_at_velocity` per point."""
    from .contact import contact_at_velocity
    from .friction import shear_term, shear_term_error

    out = np.empty((7, len(vbar)))
    for k, v in enumerate(vbar):
        c = contact_at_velocity(float(v), rtol=rtol)
        e = c.errors
        out[:, k] = (c.abar, c.zeta, shear_term(c), e["abar"], e["zeta"] * c.zeta, shear_term_error(c),
                     c.status)
    return (*out[:6], out[6].astype(int))


def predict_sliding(
    material,
    Fn,
    v_m_s,
    *,
    method: str = "interpolant",
    alpha: Callable[[float], float] | None = None,
    rtol: float = 1e-10,
    check_plausible: bool = True,
) -> Table:
    """The steady sliding contact and friction of a gel at each load and velocity.

    For v ≤ v_c (Pe ≤ 1) the contact is the static disk and Ft/Fn = (√2/3) √Pe (the paper's
    estimate, closed form). Above, the contact is the asymmetric branch of MODEL §3 and the
    friction this project's extension of MODEL §4: (Ft/Fn)² = 2J(1 + ζ)²ā³/(3π) − α(ζ).

    Parameters
    ----------
    material : Material or mapping
        The set-up and gel (or a mapping in the config's keys R_m, e0_m, E_tilde_Pa,
        kappa_m4_per_N_s, e.g. a fit's ``material.json``).
    Fn : float or array_like
        Load(s) [N], > 0.
    v_m_s : float or array_like
        Sliding velocities [m/s], > 0; v/v_c at most 1e12 (the solver's range).
    method : {"interpolant", "solver"}
        How the Pe > 1 branch is computed: the shipped Chebyshev interpolant (v/v_c up to
        1e5, beyond which the solver is used automatically), or the contact solver at every
        point (to `rtol`).
    alpha : callable, optional
        The closure α(ζ) of the friction extension (e.g. `poroslide.friction.alpha_linear`);
        default α ≡ 0.
    rtol : float
        Target relative error of the solver, in [1e-13, 1e-2].
    check_plausible : bool
        Refuse a material outside what a hydrogel film gives (`Material.check`).

    Returns
    -------
    Table
        One row per (load, velocity), with columns Fn_N, v_m_s; vbar = v/v_c, Pe = τv/a,
        regime ("Pe<=1" or "Pe>1"); a_m, b_m (the contact's half-widths across and along the
        sliding, b the rear radius), a_over_a0, zeta = b/a; Ft_over_Fn, Ft_N; lift_N and
        lift_fraction (the share of the load the pore pressure carries); the load's a0_m,
        tau_s, v_c_m_s; method ("disk", "interpolant" or "solver") and the error bounds
        a_rel_error (also Pe's), zeta_abs_error, Ft_rel_error, lift_fraction_abs_error.
        ``meta`` holds the material, the method and ``status``: per row, the solver's status
        (0 = success, `poroslide.results.STATUS["ContactResult"]`; 0 for closed forms and the
        interpolant).

    Raises
    ------
    ValueError
        For an implausible material, a load deeper than the film, velocities ≤ 0 or beyond
        v/v_c = 1e12, or an unknown `method`.
    poroslide.friction.FrictionClosureError
        If `alpha` is negative, does not vanish at ζ = 1 or exceeds the shear term.

    Warns
    -----
    poroslide.errors.DegradedResultWarning
        When a solver point did not meet `rtol` (its row's bounds say how far it is).

    See Also
    --------
    poroslide.contact.contact_at_velocity : one point of the branch, in the scaled variables.
    poroslide.branch_interp : the interpolant and its error bounds.

    Examples
    --------
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> t = predict_sliding(gel, Fn=[0.03, 0.12], v_m_s=[1e-6, 1e-4])
    >>> t.nrows, sorted(set(t["regime"].tolist()))
    (4, ['Pe<=1', 'Pe>1'])
    >>> bool((t["Ft_rel_error"] < 1e-7).all())
    True
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    m = _material(material)
    loads = _loads(Fn)
    v = np.atleast_1d(_checks.positive("v_m_s", v_m_s)).astype(float).ravel()
    if not np.isfinite(v).all():
        raise ValueError(f"v_m_s must be finite, got {v[~np.isfinite(v)][0]!r}")
    sc = m.check(loads, plausible=check_plausible)
    a0, tau, v_c = (np.atleast_1d(x).astype(float) for x in (sc.a0, sc.tau, sc.v_c))
    nv = len(v)
    F, V = np.repeat(loads, nv), np.tile(v, len(loads))
    A0, TAU, VC = np.repeat(a0, nv), np.repeat(tau, nv), np.repeat(v_c, nv)
    vbar = V / VC
    if method == "solver" or (vbar > VBAR_MAX).any():  # the solver's own checks (its import costs ~0.4 s)
        from .contact.branch import PE_MAX, _check_rtol

        rtol = _check_rtol(rtol)
        if (vbar > PE_MAX).any():
            k = int(np.argmax(vbar))
            raise ValueError(
                f"v_m_s = {V[k]:g} is {vbar[k]:.3g} × v_c at Fn = {F[k]:g} N, beyond the branch's range "
                f"v/v_c <= {PE_MAX:g} (there the contact is within 1e-4 of its limiting shape)"
            )
    n = len(vbar)
    abar, zeta, shear = np.ones(n), np.ones(n), 2.0 * vbar / 9.0
    e_a, e_z, e_s = np.zeros(n), np.zeros(n), np.zeros(n)
    how = np.full(n, "disk", dtype=object)
    status = np.zeros(n, dtype=int)
    on = vbar > 1.0
    use_solver = on & ((vbar > VBAR_MAX) | (method == "solver"))
    use_interp = on & ~use_solver
    if use_interp.any():
        i = np.flatnonzero(use_interp)
        abar[i], zeta[i], shear[i], e_a[i], e_z[i], e_s[i] = _branch_interpolant(vbar[i])
        how[i] = "interpolant"
    if use_solver.any():
        i = np.flatnonzero(use_solver)
        abar[i], zeta[i], shear[i], e_a[i], e_z[i], e_s[i], status[i] = _branch_solver(vbar[i], rtol)
        how[i] = "solver"
        if (status[i] != 0).any():
            import warnings

            from .errors import DegradedResultWarning

            k = i[int(np.argmax(status[i] != 0))]
            warnings.warn(
                f"predict_sliding: the solver did not meet rtol={rtol:g} at v/v_c = {vbar[k]:.6g} "
                f"(and {int((status[i] != 0).sum()) - 1} other points): their rows carry the bounds reached",
                DegradedResultWarning,
                stacklevel=2,
            )
    al, dal = _closure(alpha, zeta, shear)
    ratio = np.sqrt(shear - al)
    e_ratio = 0.5 * (shear * e_s + dal * e_z) / np.where(shear - al > 0, shear - al, np.inf) + _ROUND
    e_ratio = np.where(shear - al > 0, e_ratio, np.inf)
    lift = 1.0 - (2.0 / np.pi) * abar**4 * _I0(zeta)  # force balance: ∫∫p̄ dĀ = π/2 − ā⁴ I0(ζ)
    lift = np.where(on, lift, 0.0)  # the disk's pressure is odd in x: no lift (exactly)
    dI0 = np.pi * (3.0 - 3.0 * zeta**2) / 8.0
    e_lift = np.where(on, (2.0 / np.pi) * abar**4 * (4 * _I0(zeta) * e_a + dI0 * e_z) + _ROUND, 0.0)
    a = A0 * abar
    cols = dict(
        Fn_N=F,
        v_m_s=V,
        vbar=vbar,
        Pe=vbar / abar,
        regime=np.where(on, REGIMES[1], REGIMES[0]),
        a_m=a,
        b_m=a * zeta,
        a_over_a0=abar,
        zeta=zeta,
        Ft_over_Fn=ratio,
        Ft_N=F * ratio,
        lift_N=F * lift,
        lift_fraction=lift,
        a0_m=A0,
        tau_s=TAU,
        v_c_m_s=VC,
        method=how.astype(str),
        a_rel_error=e_a + _ROUND,
        zeta_abs_error=e_z + _ROUND * zeta,
        Ft_rel_error=e_ratio,
        lift_fraction_abs_error=e_lift,
    )
    return Table(cols, meta=dict(material=m.to_dict(), method=method, rtol=rtol, status=status.tolist()))


# ---- fits ---------------------------------------------------------------------------------------


def _is_path(data) -> bool:
    return isinstance(data, (str, os.PathLike))


def _indentation_curves(data) -> list[tuple[float, np.ndarray, np.ndarray]]:
    if _is_path(data):
        from .pipeline.workflow import io

        df = io.read_indentation(data)
        return [
            (float(load) * 1e-3, g["t_s"].to_numpy(), g["a_um"].to_numpy() * 1e-6)
            for load, g in df.groupby("load_mN", sort=True)
        ]
    if isinstance(data, Mapping):
        return [(float(F), *(np.asarray(x, float) for x in ta)) for F, ta in data.items()]  # type: ignore[misc]
    if isinstance(data, Sequence) and not isinstance(data, (str, bytes)):
        out = []
        for k, row in enumerate(data):
            if len(row) != 3:
                raise ValueError(f"data[{k}] must be (Fn [N], t [s], a [m]), got {len(row)} items")
            out.append((row[0], np.asarray(row[1], float), np.asarray(row[2], float)))
        return out
    raise TypeError(
        f"data must be a CSV path, a sequence of (Fn, t, a) or a mapping Fn -> (t, a), "
        f"got {type(data).__name__}"
    )


def fit_indentation(data, *, R: float, e0: float, fit_offset: bool = False, check_plausible: bool = True):
    """Ẽ and κ of a gel from its indentation curves a(t) under step loads (MODEL §1).

    Each curve is fitted on its own (τ, a0, and t0 with `fit_offset`), then all together with
    Ẽ and κ shared, as the workflow does.

    Parameters
    ----------
    data : path, sequence of (Fn, t, a), or mapping Fn -> (t, a)
        A CSV file with columns load_mN, t_s, a_um (the workflow's format, read with its
        checks: units, duplicates, one creep curve per load), or the curves in SI: load [N],
        times since loading [s] and contact radii [m], at least 5 points each.
    R, e0 : float
        Sphere radius and film thickness [m].
    fit_offset : bool
        Also fit each curve's loading-time offset t0.
    check_plausible : bool
        Fail (status 6) when Ẽ, κ, δ∞/e0 or a0/R lie outside what a hydrogel film gives.

    Returns
    -------
    poroslide.fitting.JointFit
        The joint fit: ``E_tilde``, ``kappa`` with their standard errors, ``cov`` (2×2, of
        Ẽ and κ), ``material`` (a `Material` with the set-up), per-load τ, a0, t0;
        ``per_load``: each curve's own `poroslide.fitting.LoadFit` (with its own ``cov``).
        ``success``/``status``/``message`` are the joint fit's; check those of ``per_load``
        too.

    Raises
    ------
    poroslide.pipeline.workflow.io.DataError
        For a CSV file that breaks the format (one line naming the file, row and column).
    ValueError
        For curves that are not positive, finite, or have too few points.
    poroslide.fitting.FitError
        When a fit cannot be computed at all.

    See Also
    --------
    poroslide.fitting.fit_load, poroslide.fitting.fit_joint : the fits of one curve and of several.

    Examples
    --------
    >>> import numpy as np
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> t = np.geomspace(0.05, 200, 40)
    >>> curves = [(F, t, predict_indentation(gel, F, t)["a_m"]) for F in (0.03, 0.1, 0.3)]
    >>> fit = fit_indentation(curves, R=10e-3, e0=5e-6)
    >>> fit.success, round(fit.E_tilde / 1e6, 3), round(fit.kappa * 1e17, 3)
    (True, 20.0, 2.0)
    """
    from .fitting import fit_joint, fit_load

    curves = _indentation_curves(data)
    singles = tuple(
        fit_load(t, a, R=R, e0=e0, Fn=F, fit_offset=fit_offset, check_plausible=check_plausible)
        for F, t, a in curves
    )
    joint = fit_joint(curves, R=R, e0=e0, fit_offset=fit_offset, check_plausible=check_plausible)
    return dataclasses.replace(joint, per_load=singles)


def _sliding_data(data, friction: str, radius_se):
    if _is_path(data):
        from .pipeline.derived.sliding import _loads as table_loads
        from .pipeline.workflow import io

        df = io.read_friction(data)
        return table_loads(df, friction)
    if isinstance(data, Sequence) and not isinstance(data, (str, bytes)):
        return list(data), radius_se
    raise TypeError(
        f"data must be a CSV path or a sequence of (Fn, v, a, b[, Ft]), got {type(data).__name__}"
    )


def fit_sliding(
    data,
    *,
    R: float,
    e0: float,
    friction: str = "none",
    alpha: Callable[[float], float] | None = None,
    radius_se=None,
):
    """Ẽ and κ of a gel from the shape of its sliding contacts (and, optionally, friction).

    Each load is fitted on its own (v_c and a0), then all together with Ẽ and κ shared,
    as the workflow does. The contact shape a(v), b(v) carries v_c = 4Ẽκ/a0 through the
    Pe > 1 branch (MODEL §3), so the data need velocities above v_c.

    Parameters
    ----------
    data : path or sequence of (Fn, v, a, b) or (Fn, v, a, b, Ft)
        A CSV file with columns load_mN, v_mm_s, Ft_mN, a_um, b_um and optionally a_se_um,
        b_se_um, ab_corr (the workflow's format, read with its checks), or per load in SI:
        load [N], velocities [m/s], radii a and b [m], friction forces [N] (needed unless
        ``friction="none"``).
    R, e0 : float
        Sphere radius and film thickness [m].
    friction : {"none", "circular", "extension"}
        Which friction law enters the fit, if any (`poroslide.sliding_fit`).
    alpha : callable, optional
        The closure α(ζ) of the extension; default α ≡ 0.
    radius_se : sequence of (a_se, b_se) or (a_se, b_se, ab_corr), optional
        With array data: per load, the standard errors of the radii [m] (and their
        correlation); the CSV's own columns are used for a file.

    Returns
    -------
    poroslide.sliding_fit.SlidingJointFit
        The joint fit (Ẽ, κ with standard errors and ``cov``; per-load a0 and v_c;
        ``material``) with ``per_load``: each load's own `poroslide.sliding_fit.SlidingFit`,
        for the loads whose data identify v_c.

    Raises
    ------
    poroslide.sliding_fit.IdentificationError
        When no load's data identify v_c (every velocity at or below v_c, friction unused).
    poroslide.pipeline.workflow.io.DataError
        For a CSV file that breaks the format.
    ValueError
        For arrays that are not positive or finite, or too few points per load.

    See Also
    --------
    poroslide.sliding_fit.fit_sliding, poroslide.sliding_fit.fit_sliding_joint

    Examples
    --------
    >>> gel = Material(R=10e-3, e0=5e-6, E_tilde=20e6, kappa=2e-17)
    >>> v = np.geomspace(1e-6, 1e-3, 12)
    >>> rows = []
    >>> for F in (0.03, 0.12):
    ...     p = predict_sliding(gel, F, v)
    ...     rows.append((F, v, p["a_m"], p["b_m"]))
    >>> fit = fit_sliding(rows, R=10e-3, e0=5e-6)
    >>> fit.success, round(fit.kappa / 2e-17, 6)
    (True, 1.0)
    """
    from .friction import alpha_zero
    from .sliding_fit import IdentificationError, fit_sliding_joint
    from .sliding_fit import fit_sliding as fit_one

    closure = alpha_zero if alpha is None else alpha
    rows, se = _sliding_data(data, friction, radius_se)
    singles = []
    for k, (F, v, a, b, *Ft) in enumerate(rows):
        s = (None, None, None) if se is None else (tuple(se[k]) + (None,))[:3]
        try:
            singles.append(
                fit_one(
                    v,
                    a,
                    b,
                    R=R,
                    e0=e0,
                    Fn=F,
                    Ft=Ft[0] if Ft else None,
                    friction=friction,
                    alpha=closure,
                    a_se=s[0],
                    b_se=s[1],
                    ab_corr=s[2],
                )
            )
        except IdentificationError:
            continue
    joint = fit_sliding_joint(rows, R=R, e0=e0, friction=friction, alpha=closure, radius_se=se)
    return dataclasses.replace(joint, per_load=tuple(singles))
