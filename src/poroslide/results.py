"""One result vocabulary for every solver and fit of the library, and every status table.

Every result type (`ContactResult`, `BaselineResult`, `LoadFit`, `JointFit`, `SlidingFit`,
`SlidingJointFit`) derives from `Result`, as SciPy's results derive from ``OptimizeResult``:

- ``status`` is an integer and **0 means success, for every type**; any other value is a reason
  the result is not usable, and its meaning is in that type's table below (one table per type,
  all in this module). A status is never reused with another meaning within a type.
- ``success`` is ``status == 0``.
- ``message`` is the status's sentence, with the numbers of the case filled in.
- ``nfev`` counts the evaluations of the expensive function (unit-domain solves, series
  solves, residual evaluations) and ``nit`` the iterations (root-find steps, sweeps,
  Jacobian evaluations of Levenberg–Marquardt).
- ``to_dict()`` gives the public fields as plain Python (floats, lists, strings): JSON-ready.
- results are read-only and support ``result["name"]`` and ``keys()`` as a mapping would.

SciPy's own ``least_squares`` codes (1–4 converged, 0 evaluation limit) are translated here
by `from_least_squares` and never leak into a result.

A computation that cannot be carried out at all raises instead (see `poroslide.errors`).

Examples
--------
>>> from poroslide.results import STATUS, describe
>>> STATUS["ContactResult"][0]
'converged: estimated relative error of every field within rtol'
>>> describe("SlidingFit", 1)
'the optimizer reached its evaluation limit before converging'
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Mapping
from types import MappingProxyType
from typing import Any, ClassVar

import numpy as np

#: The status tables, read-only: for each result type (its `Result.kind`: ``"ContactResult"``,
#: ``"BaselineResult"``, ``"LoadFit"``, ``"JointFit"``, ``"SlidingFit"``, ``"SlidingJointFit"``),
#: status code → meaning, 0 = success everywhere; a joint fit shares its per-load fit's table.
#: Sentences with ``{…}`` fields are filled with the numbers of the case in the result's
#: ``message`` (`describe`).
STATUS: Mapping[str, Mapping[int, str]] = MappingProxyType(
    {
        "ContactResult": MappingProxyType(
            {
                0: "converged: estimated relative error of every field within rtol",
                1: "estimated error exceeds rtol at the finest resolution (zeta too close to zeta_inf)",
                2: "minimiser of the contact condition is not on the symmetry axis",
                3: "root find did not reach rtol (iteration limit); the estimate says how far it is",
            }
        ),
        "BaselineResult": MappingProxyType(
            {
                0: "converged: both conditions hold, each within one step of being violated",
                1: "stopped: the series found no admissible contact (zeta at or below zeta_inf)",
                2: "stopped: max_solves series solves used before both conditions held",
                3: "stopped: zeta or abar would leave (0, 1]",
            }
        ),
        "LoadFit": MappingProxyType(
            {
                0: "converged: τ inside the sampled times, parameters identified ({optimizer})",
                1: "the optimizer stopped without converging after {nfev} evaluations ({optimizer})",
                2: "{where}τ = {tau:.3g} s lies outside the sampled times [{tmin:.3g}, {tmax:.3g}] s: "
                "{why}, so τ and Ẽ are not measured",
                3: "parameters not identified: {what}",
                4: "{where}δ∞ = a0²/(2R) = {delta:.3g} m is not below the film thickness e0 = {e0:.3g} m: "
                "check the units of R, e0 and a",
                5: "the loads do not share one material: at Fn = {Fn!r} N the rms residual under the joint "
                "Ẽ, κ is {ratio:.3g} × that of the load's own fit (a0 ∝ Fn^(1/4) violated: a load in "
                "another unit or a mislabelled curve?)",
                6: "{where}{name} = {value:.3g}{unit} is outside what a hydrogel film gives, "
                "[{lo:g}, {hi:g}]: {hint} (if this range is intended, fit with check_plausible=False; in "
                "the workflow, check_plausibility: false)",
                7: "the loads do not share one material, and the curve at Fn = {Fn!r} N is not one creep "
                "curve: its own fit's rms residual is {ratio:.3g} × the median of the other loads' (two "
                "runs at one load mixed, or a load that changed during the run?)",
            }
        ),
        "SlidingFit": MappingProxyType(
            {
                0: "converged: {optimizer}",
                1: "the optimizer reached its evaluation limit before converging",
                2: "the friction point selection (v <= v_c) or the group variances did not settle",
                3: "not identified: {reason}",
            }
        ),
    }
)
# The joint fits share their per-load fit's table.
STATUS = MappingProxyType({**STATUS, "JointFit": STATUS["LoadFit"], "SlidingJointFit": STATUS["SlidingFit"]})

#: SciPy ``least_squares`` / MINPACK convergence codes (the only place they appear) → the reason.
_LEAST_SQUARES_CONVERGED = {
    1: "gradient norm below gtol",
    2: "relative reduction of the cost below ftol",
    3: "relative step below xtol",
    4: "cost reduction and step below ftol and xtol",
}


def describe(kind: str, status: int, **details: Any) -> str:
    """The sentence of `status` in the table of result type `kind`, with `details` filled in.

    Parameters
    ----------
    kind : str
        A result type's name, a key of `STATUS` (e.g. ``"ContactResult"``).
    status : int
        A code of that type's table.
    **details
        The fields the sentence names (e.g. ``optimizer``, ``tau``).

    Returns
    -------
    str
        The sentence; fields not given are left as they are in the table.

    Raises
    ------
    KeyError
        If `kind` or `status` is not in the tables.

    See Also
    --------
    STATUS : the tables.

    Examples
    --------
    >>> describe("ContactResult", 3)
    'root find did not reach rtol (iteration limit); the estimate says how far it is'
    """
    template = STATUS[kind][status]
    try:
        return template.format(**details)
    except (KeyError, IndexError):
        return template


def from_least_squares(code: int) -> tuple[int, str]:
    """Translate a SciPy ``least_squares`` status into (0 or 1, the optimizer's reason).

    Parameters
    ----------
    code : int
        ``OptimizeResult.status`` of ``scipy.optimize.least_squares`` (method "lm" or "trf").

    Returns
    -------
    status : int
        0 when SciPy reports convergence (its codes 1–4), 1 when it stopped at the evaluation
        limit (its code 0).
    reason : str
        What converged (e.g. "relative step below xtol") or "evaluation limit reached".

    Raises
    ------
    ValueError
        For SciPy's code −1 (improper input), which a fit must not return as a result.

    See Also
    --------
    describe : the sentence of a status.

    Examples
    --------
    >>> from_least_squares(3)
    (0, 'relative step below xtol')
    >>> from_least_squares(0)
    (1, 'evaluation limit reached')
    """
    code = int(code)
    if code in _LEAST_SQUARES_CONVERGED:
        return 0, _LEAST_SQUARES_CONVERGED[code]
    if code == 0:
        return 1, "evaluation limit reached"
    raise ValueError(f"least_squares status {code} (improper input) is not a result")


def _plain(x: Any) -> Any:
    """x as plain Python for JSON, or `_SKIP` when it is not data (a solution object)."""
    if isinstance(x, Result):
        return x.to_dict()
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        return float(x)
    if isinstance(x, str) or x is None:
        return x
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, Mapping):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (tuple, list)):
        return [_plain(v) for v in x]
    return _SKIP


_SKIP = object()


class Result(Mapping):
    """Base of every result type: ``status`` (0 = success), ``success``, ``message``, ``nfev``,
    ``nit``, read access by key and `to_dict`.

    Subclasses are frozen dataclasses with the fields ``status``, ``nfev`` and ``nit`` (and,
    where the sentence has the numbers of the case, ``_message``: the sentence filled in), and
    set `kind`, their key of `STATUS`.

    See Also
    --------
    STATUS : the meaning of each status, per type.

    Examples
    --------
    >>> from poroslide.contact import contact_at_peclet
    >>> r = contact_at_peclet(2.0)
    >>> isinstance(r, Result), r.kind, r.success, r["status"]
    (True, 'ContactResult', True, 0)
    >>> r.message == STATUS["ContactResult"][0]
    True
    >>> sorted(r.to_dict())[:4]
    ['V', 'abar', 'error', 'errors']
    """

    #: key of this type's table in `STATUS`
    kind: ClassVar[str] = ""
    status: int
    nfev: int
    nit: int

    @property
    def success(self) -> bool:
        """True when ``status`` is 0."""
        return self.status == 0

    @property
    def message(self) -> str:
        """The sentence of ``status`` from the type's table, with the case's numbers."""
        return getattr(self, "_message", "") or describe(self.kind, self.status)

    def _public(self) -> list[str]:
        names = [f.name for f in dataclasses.fields(self) if not f.name.startswith("_")]  # type: ignore[arg-type]
        for extra in ("success", "message"):
            if extra not in names:
                names.append(extra)
        return names

    def __getitem__(self, key: str) -> Any:
        if key not in self._public():
            raise KeyError(key)
        return getattr(self, key)

    def __iter__(self) -> Iterator[str]:
        return iter(self._public())

    def __len__(self) -> int:
        return len(self._public())

    def to_dict(self) -> dict[str, Any]:
        """The public fields with ``success`` and ``message`` as plain Python (JSON-ready).

        Returns
        -------
        dict
            Numbers as float/int, arrays as lists, nested results as dicts; fields that are
            not data (unit-domain solutions) are left out.
        """
        out = {}
        for name in self._public():
            value = _plain(getattr(self, name))
            if value is not _SKIP:
                out[name] = value
        return out

    # Mapping gives __eq__ by items; results compare by identity, as the dataclasses declare.
    __eq__ = object.__eq__
    __hash__ = object.__hash__
