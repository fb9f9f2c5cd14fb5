"""The paper's own procedure for the Pe > 1 contact (Appendix B), as a baseline.

Delavoipière et al. find the two unknowns ā = a/a0 and ζ = b/a of the
asymmetric contact at a velocity v̄ = v/v_c > 1 by marching from the circular
contact (ζ = ā = 1) with small fixed increments:

1. decrease ζ by Δζ, recompute the α_n of the plain series so that p̄ = 0 on the
   new contact line, until the contact stress σ̄ ≥ 0 holds inside;
2. decrease ā by Δā, with ζ' = (1 − Δζ)/(1 − Δā), i.e. the rear semi-axis
   b = ζā is kept while the front radius shrinks, recompute the α_n, until the
   force balance ∫∫ σ̄ dĀ = π/2 holds;
3. repeat "until both conditions are satisfied".

With the scaling of MODEL §3 both checks use the unit-domain solution P(·; ζ)
of `series.solve_unit_series` only: σ̄ = ā²(1 − |s|² + V P(s)) with V = v̄ā, so
σ̄ ≥ 0 inside is V ≤ V(ζ) = min_{P<0} (1 − |s|²)/(−P), and
∫∫ σ̄ dĀ = ā⁴ (I0(ζ) + V IP(ζ)). Each step costs one series solve.

Both ā and b only ever decrease, and each step fixes one condition while
pushing the other toward violation (a ζ step raises the lift, an ā step raises
V/V(ζ)), so the march stops at the first state satisfying both, within about
one step of the exact branch point: the error is O(Δζ + Δā) plus the error of
the N-term series. This is the baseline of the speed-against-error comparison
with `branch.contact_at_velocity`.

References
----------
J. Delavoipière, Y. Tran, E. Verneuil, B. Heurtefeu, C.-Y. Hui, A. Chateauminois,
"Friction of poroelastic contacts with thin hydrogel films", Langmuir 34 (2018)
9617–9626, doi:10.1021/acs.langmuir.8b01466 — Appendix B.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import _checks
from ..results import Result
from .series import SeriesSolution, _check_terms, solve_unit_series
from .unit import ContactSolverError

#: Default increments Δζ, Δā and number of terms N.
DZETA = 1e-3
DABAR = 1e-3
N_TERMS = 20
#: Largest increment accepted.
MAX_STEP = 0.1

@dataclass(frozen=True, eq=False)
class BaselineResult(Result):  # made by the march, fields under Attributes: numpydoc ignore=PR01
    """Outcome of the paper's marching procedure.

    Made by `paper_procedure`, `paper_procedure_at_peclet` and `paper_branch`; read-only, and
    readable as a mapping (``r["zeta"]``, ``r.to_dict()``). Every field is dimensionless, in
    the normalized variables of the paper (MODEL §2).

    Attributes
    ----------
    vbar, pe : float
        v/v_c and the Péclet number τv/a = v̄/ā at the final state.
    abar, zeta : float
        a/a0 and b/a at the final state.
    nit : int
        Sweeps (a run of ζ steps followed by a run of ā steps).
    nfev : int
        Series solves, one per step plus the initial one.
    success : bool
        ``status == 0``.
    status : int
        0: converged; otherwise why the march stopped (`poroslide.results.STATUS`).
    message : str
        The status's sentence.
    unit : SeriesSolution
        The series solution on D(ζ) at the final state (the last one solved,
        if the march stopped early).

    See Also
    --------
    poroslide.results.STATUS : the meaning of each ``status`` (table ``"BaselineResult"``).
    poroslide.contact.ContactResult : the result of this project's solver.

    Examples
    --------
    >>> r = paper_procedure(2.0)
    >>> r.success, r.status, r.message
    (True, 0, 'converged: both conditions hold, each within one step of being violated')
    >>> round(r.vbar, 6), r.nfev
    (2.0, 129)
    """

    vbar: float
    pe: float
    abar: float
    zeta: float
    nit: int
    nfev: int
    status: int
    unit: SeriesSolution = field(repr=False)

    kind = "BaselineResult"


class _Stop(Exception):
    """Ends the march early with a status code."""


def _march(target_V, dzeta, dabar, n_terms, max_solves, start=(0, 1.0)):
    """Appendix B's loop from ā = 1 − k Δā, ζ (start = (k, ζ)); target_V(ā) is V = v̄ā
    (or Pe ā²). Returns a BaselineResult and the final (k, ζ)."""
    k, zeta = start  # ā = 1 − k Δā (counted, so that ā carries no rounding drift)
    nfev, nit, status = 0, 0, 0

    def abar(k):
        return 1.0 - k * dabar

    def solve(z):
        nonlocal nfev
        if nfev >= max_solves:
            raise _Stop(2)
        if not 0.0 < z <= 1.0:
            raise _Stop(3)
        nfev += 1
        return solve_unit_series(z, n_terms)

    def contact_violated(sol, a):  # σ̄ < 0 somewhere inside ⇔ V > V(ζ)
        return target_V(a) > sol.V

    def force_too_large(sol, a):  # ∫∫ σ̄ dĀ > π/2
        return a**4 * (sol.I0 + target_V(a) * sol.IP) > 0.5 * np.pi

    try:
        sol = solve(zeta)
        while True:
            nit += 1
            moved = False
            # 1. decrease ζ until σ̄ ≥ 0 holds inside
            while contact_violated(sol, abar(k)):
                sol = solve(zeta - dzeta)
                zeta, moved = zeta - dzeta, True
            # 2. decrease ā until ∫∫ σ̄ dĀ = π/2, keeping b = ζā: ζ' = ζ ā/(ā − Δā)
            while force_too_large(sol, abar(k)):
                if abar(k + 1) <= 0:
                    raise _Stop(3)
                zeta_new = min(zeta * abar(k) / abar(k + 1), 1.0)
                sol = solve(zeta_new)
                zeta, k, moved = zeta_new, k + 1, True
            if not moved:  # 3. both conditions satisfied
                break
    except _Stop as stop:
        (status,) = stop.args
    except ContactSolverError:
        status = 1
    a = abar(k)
    V = target_V(a)
    return BaselineResult(V / a, V / a**2, a, zeta, nit, nfev, status, sol), (k, zeta)


def _check_steps(dzeta, dabar, n_terms, max_solves):
    dzeta = _checks.in_interval("dzeta", dzeta, 0.0, MAX_STEP)
    dabar = _checks.in_interval("dabar", dabar, 0.0, MAX_STEP)
    n_terms = _check_terms(n_terms)
    if max_solves is None:
        max_solves = int(10 * (1 / dzeta + 1 / dabar)) + 100
    elif isinstance(max_solves, bool) or not isinstance(max_solves, (int, np.integer)) or max_solves < 1:
        raise ValueError(f"max_solves must be an integer >= 1 or None, got {max_solves!r}")
    return dzeta, dabar, n_terms, int(max_solves)


def _check_target(name, value):
    x = float(_checks.real_array(name, value, ndim=0))
    if not (np.isfinite(x) and x > 1.0):
        raise ValueError(
            f"{name} must be finite and > 1 (the contact is circular, zeta = abar = 1, "
            f"for {name} <= 1), got {x!r}"
        )
    return x


def paper_procedure(vbar, *, dzeta=DZETA, dabar=DABAR, n_terms=N_TERMS, max_solves=None) -> BaselineResult:
    """ā and ζ at velocity v̄ by the incremental procedure of the paper's Appendix B.

    Parameters
    ----------
    vbar : float
        v/v_c, finite and > 1.
    dzeta, dabar : float
        The increments Δζ and Δā, in (0, 0.1].
    n_terms : int
        N, the highest degree of the plain series (`series.solve_unit_series`),
        in [1, series.MAX_TERMS].
    max_solves : int or None
        Cap on series solves; None allows 10 (1/Δζ + 1/Δā) + 100.

    Returns
    -------
    BaselineResult
        `success` is False, with a message, if the march stops early.

    See Also
    --------
    paper_procedure_at_peclet : the same at a Péclet number.
    paper_branch : several velocities by continuation.
    poroslide.contact.contact_at_velocity : this project's solver at a velocity.

    Notes
    -----
    On success, σ̄ ≥ 0 inside (v̄ā ≤ V(ζ)) and ∫∫ σ̄ dĀ ≤ π/2 hold at the final
    state, and the last step in ζ or ā crossed from violating one of them: ā
    and ζ are biased low by about one step (plus the N-term series error; the
    ζ' rescaling is clipped at ζ = 1 in the first steps near v̄ = 1).

    Examples
    --------
    >>> r = paper_procedure(2.0)  # contact_at_velocity(2.0): ā = 0.97392, ζ = 0.92470
    >>> r.success, round(r.abar, 3), round(r.zeta, 3)
    (True, 0.973, 0.924)
    """
    vbar = _check_target("vbar", vbar)
    steps = _check_steps(dzeta, dabar, n_terms, max_solves)
    return _march(lambda a: vbar * a, *steps)[0]


def paper_procedure_at_peclet(
    pe, *, dzeta=DZETA, dabar=DABAR, n_terms=N_TERMS, max_solves=None
) -> BaselineResult:
    """As `paper_procedure`, for a target Péclet number Pe = v̄/ā (finite, > 1).

    The march is the same with V = Pe ā² in place of v̄ā in both conditions.

    Parameters
    ----------
    pe : float
        The Péclet number τv/a, finite and > 1.
    dzeta, dabar : float
        The increments Δζ and Δā, in (0, 0.1].
    n_terms : int
        N, the highest degree of the plain series (`series.solve_unit_series`),
        in [1, series.MAX_TERMS].
    max_solves : int or None
        Cap on series solves; None allows 10 (1/Δζ + 1/Δā) + 100.

    Returns
    -------
    BaselineResult
        The final state, with Pe kept exactly (v̄ = Pe ā); `success` is False, with a
        message, if the march stops early.

    Raises
    ------
    ValueError
        If `pe` is not finite and > 1, or a step, `n_terms` or `max_solves` is out of range.

    See Also
    --------
    paper_procedure : the same at a velocity v̄.
    poroslide.contact.contact_at_peclet : this project's solver at a Péclet number.

    Examples
    --------
    >>> r = paper_procedure_at_peclet(2.0)  # contact_at_peclet(2.0): ā = 0.97566, ζ = 0.92881
    >>> r.success, r.pe, round(r.abar, 3), round(r.zeta, 3)
    (True, 2.0, 0.975, 0.929)
    """
    pe = _check_target("pe", pe)
    steps = _check_steps(dzeta, dabar, n_terms, max_solves)
    return _march(lambda a: pe * a * a, *steps)[0]


def paper_branch(
    vbars, *, dzeta=DZETA, dabar=DABAR, n_terms=N_TERMS, max_solves=None
) -> list[BaselineResult]:
    """The branch at increasing velocities by continuation, as the paper traces it.

    Appendix B increases v̄ from 1 in small steps; each march here starts from
    the final (ā, ζ) of the previous velocity, which lies above the next branch
    point in both ā and b = ζā, so the march applies unchanged.

    Parameters
    ----------
    vbars : array_like, shape (m,)
        The velocities v/v_c, strictly increasing, each finite and > 1.
    dzeta, dabar : float
        The increments Δζ and Δā, in (0, 0.1].
    n_terms : int
        N, the highest degree of the plain series (`series.solve_unit_series`),
        in [1, series.MAX_TERMS].
    max_solves : int or None
        Cap on the series solves of each march; None allows 10 (1/Δζ + 1/Δā) + 100.

    Returns
    -------
    list of BaselineResult
        One result per velocity, in order; ``nfev`` counts the solves of each march. The
        list stops at the first march that does not succeed (that result included).

    Raises
    ------
    ValueError
        If `vbars` is not 1-D, not strictly increasing or has a value not finite and > 1, or
        a step, `n_terms` or `max_solves` is out of range.

    See Also
    --------
    paper_procedure : one velocity from the circular contact.
    poroslide.contact.trace_branch : this project's solver along the branch.

    Examples
    --------
    >>> rs = paper_branch([1.5, 2.0, 3.0])  # contact_at_velocity: ζ = 0.96875, 0.92470, 0.85427
    >>> [(r.success, round(r.zeta, 3)) for r in rs]
    [(True, 0.969), (True, 0.925), (True, 0.854)]
    """
    vbars = _checks.real_array("vbars", vbars, ndim=1)
    for v in vbars:
        _check_target("vbars", v)
    if np.any(np.diff(vbars) <= 0):
        raise ValueError(f"vbars must be strictly increasing, got {vbars!r}")
    dz, da, nt, ms = _check_steps(dzeta, dabar, n_terms, max_solves)
    results, state = [], (0, 1.0)
    for v in vbars:
        result, state = _march(lambda a, v=float(v): v * a, dz, da, nt, ms, start=state)
        results.append(result)
        if not result.success:
            break
    return results


__all__ = ["BaselineResult", "paper_branch", "paper_procedure", "paper_procedure_at_peclet"]
